//! Requests to the analyses as the command line and the Python package make them, parsed and
//! checked once for both: the model (a registry name or a vehicle file), the track (a
//! spectrum by name, or tables from files), speeds, the PSD grid, the simulated length, the
//! comfort scan, the RMS method and the comfort weighting, and the explanations of the DSL's
//! codes, with the [`Error`] that says what is wrong in the library's own terms. No
//! command-line parsing here (`src/cli/`, the binary's, wraps these).

mod choice;
mod error;
mod explain;
mod model;
mod profile_file;
mod track_file;
mod values;

pub use choice::{Choice, ComfortWeighting, Method};
pub use error::{Arg, Error};
pub use explain::explain;
pub use model::{model, ModelRef};
pub use profile_file::measured_profile;
pub use track_file::{
    clipping_note, track_file, track_files, TrackFile, TrackFileError, MAX_TRACK_FILE_BYTES,
};
pub use values::{
    comfort_points, did_you_mean, frequencies, number, show, speed_kmh, stability_margin, track,
    track_length, MAX_KMH, MIN_KMH,
};
