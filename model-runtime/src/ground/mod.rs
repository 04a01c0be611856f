//! Ground floor: the errors of every analysis and the dense numerics that know nothing of
//! vehicles (Hessenberg QR, jets, quadrature, oscillatory integrals).

pub mod blocks;
pub mod error;
pub mod hqr;
pub mod jet;
pub mod mean_square;
pub mod mean_square_derivative;
pub(crate) mod oscillation;
pub mod quadrature;
pub mod rms_method;
