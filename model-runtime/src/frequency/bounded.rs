//! Whether an RMS exists: a mode without damping that the track excites and an output sees
//! makes `|y(w)|^2` grow like `1 / (w - w0)^2` at its resonance, which no method can
//! integrate. Such a request is an error ([`Unbounded::UndampedMode`]), never a number.

use num_complex::Complex64;

use crate::eigen::modes::Mode;
use crate::frequency::rms::RmsOptions;
use crate::ground::error::{AnalysisError, Unbounded};
use crate::spectra::track::TrackSpectrum;
use crate::system::DynSystem;

pub use crate::ground::error::ZERO_DAMPING;

/// A part of a product below this fraction of the sum of its terms' magnitudes is
/// cancellation: the output does not see the mode, or the inputs do not excite it.
const UNSEEN: f64 = 1e-9;

/// Refuses an RMS of `opts`'s kind at speed `v` (m/s) on `track` when a mode of `modes` with
/// a damping ratio at most [`ZERO_DAMPING`] lies where the spectrum, the weighting and the
/// band let it be excited, some input excites it and some output sees it; names the first.
pub fn check_bounded(
    sys: &DynSystem,
    modes: &[Mode],
    dofs: &[String],
    outputs: &[String],
    track: &dyn TrackSpectrum,
    v: f64,
    opts: &RmsOptions,
) -> Result<(), AnalysisError> {
    for mode in modes.iter().filter(|m| m.damping_ratio <= ZERO_DAMPING) {
        let w = mode.eigenvalue.norm();
        let hz = w / (2.0 * std::f64::consts::PI);
        let in_band = opts.band().map_or(true, |(lo, hi)| lo <= hz && hz <= hi);
        let weighted = opts.weighting.map_or(true, |wt| wt.power(w) > 0.0);
        if !(in_band && weighted && track.angular_psd_times_w_power(w, v, 0) > 0.0) {
            continue;
        }
        if !excited(sys, &mode.shape, w) {
            continue;
        }
        if let Some(o) = (0..sys.out.nrows()).find(|&o| seen(sys, o, &mode.shape)) {
            return Err(AnalysisError::Unbounded(Unbounded::UndampedMode {
                frequency_hz: mode.frequency_hz,
                damping_ratio: mode.damping_ratio + 0.0,
                dof: dofs[mode.dominant].clone(),
                output: outputs[o].clone(),
            }));
        }
    }
    Ok(())
}

/// Whether some input's force `(Ku + iw Cu) u` does work on the shape.
fn excited(sys: &DynSystem, shape: &[Complex64], w: f64) -> bool {
    (0..sys.ku.ncols()).any(|j| {
        let (mut sum, mut size) = (Complex64::new(0.0, 0.0), 0.0);
        for (i, phi) in shape.iter().enumerate() {
            let f = Complex64::new(sys.ku[(i, j)], w * sys.cu[(i, j)]);
            sum += phi * f;
            size += phi.norm() * f.norm();
        }
        size > 0.0 && sum.norm() > UNSEEN * size
    })
}

/// Whether output `o` moves in the shape.
fn seen(sys: &DynSystem, o: usize, shape: &[Complex64]) -> bool {
    let (mut sum, mut size) = (Complex64::new(0.0, 0.0), 0.0);
    for (i, phi) in shape.iter().enumerate() {
        sum += phi * sys.out[(o, i)];
        size += phi.norm() * sys.out[(o, i)].abs();
    }
    size > 0.0 && sum.norm() > UNSEEN * size
}
