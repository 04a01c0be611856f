//! Ground floor beside [`crate::ground`]: the given frequency shapes, track irregularity
//! spectra (`track/`) and the comfort weightings of the body (`weighting`).

pub mod track;
pub mod weighting;
