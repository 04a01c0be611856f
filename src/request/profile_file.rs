//! A measured profile read from its file, for `simulate --track-profile` and
//! `psd --from-profile` and for Python's `track_profile`.

use std::path::Path;

use model_runtime::timedomain::{MeasuredProfile, MAX_PROFILE_FILE_BYTES};

use super::Error;

/// The measured profile in `path` (see [`MeasuredProfile`] for the format), given as the
/// argument `arg` (named in errors); what is wrong with the file names it, with the line and
/// column.
pub fn measured_profile(arg: &str, path: &Path) -> Result<MeasuredProfile, Error> {
    let shown = path.display().to_string();
    let text = model_frontend::read_text_at_most(path, MAX_PROFILE_FILE_BYTES)
        .map_err(|e| Error::usage(format!("{arg}: cannot read `{shown}`: {e}")))?;
    MeasuredProfile::parse(&shown, &text).map_err(|e| Error::usage(format!("{arg} `{shown}`: {e}")))
}
