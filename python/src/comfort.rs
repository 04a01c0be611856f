//! Ride comfort: EN 12299's and ISO 2631's at the outputs and along the carbody, the comfort
//! map over speed and EN 12299's complete method, each as the JSON of `railvib comfort`.

use pyo3::prelude::*;
use railvib::request::ComfortWeighting;

use crate::args::{overrides, NativeTrack, Set};
use crate::errors::{choice, percentile_choice, py_err, usage};
use crate::model::NativeModel;

#[pymethods]
impl NativeModel {
    /// A comfort map as `railvib comfort --speed A:B:STEP --format json` (the speeds given).
    #[pyo3(signature = (speeds_kmh, weighting, set, track, body, points, percentile))]
    #[allow(clippy::too_many_arguments)]
    fn comfort_map(
        &self,
        py: Python<'_>,
        speeds_kmh: Vec<f64>,
        weighting: &str,
        set: Set,
        track: &NativeTrack,
        body: Option<String>,
        points: usize,
        percentile: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = &track.inner;
        let first = *speeds_kmh
            .first()
            .ok_or_else(|| usage("speeds_kmh: give at least one speed"))?;
        let p = self.prepared_at(&set, first)?;
        let r = railvib::comfort_map::MapRequest {
            speeds_kmh: &speeds_kmh,
            weighting: weighting.weighting(),
            body: body.as_deref(),
            points,
            percentile,
        };
        let model = self.model();
        let rows = py
            .detach(|| {
                railvib::comfort_map::comfort_map(model, &overrides(&set), track, &r, &|_| ())
            })
            .map_err(py_err)?;
        let doc = railvib::comfort_map::map_json(p.info(), &p.describe_track(track), &r, &rows);
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }

    /// EN 12299's complete method as `railvib comfort --method complete --format json`.
    #[pyo3(signature = (speed_kmh, weighting, set, track, percentile, floor, seat_pan, seat_back))]
    #[allow(clippy::too_many_arguments)]
    fn comfort_complete(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        weighting: &str,
        set: Set,
        track: &NativeTrack,
        percentile: &str,
        floor: &str,
        seat_pan: &str,
        seat_back: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = &track.inner;
        let p = self.prepared_at(&set, speed_kmh)?;
        let seat = railvib::model_runtime::complete_comfort::SeatPoints {
            floor,
            seat_pan,
            seat_back,
        };
        let w = weighting.weighting();
        let c = py
            .detach(|| {
                railvib::comfort_complete::complete(&p, speed_kmh, w, track, percentile, seat)
            })
            .map_err(py_err)?;
        let doc = railvib::comfort_complete::complete_json(&p, speed_kmh, w, track, seat, &c);
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }

    /// Comfort at the outputs and along the first output's body, as the JSON text of
    /// `railvib comfort --format json`.
    #[pyo3(signature = (speed_kmh, weighting, set, track, points, percentile))]
    #[allow(clippy::too_many_arguments)]
    fn comfort(
        &self,
        py: Python<'_>,
        speed_kmh: f64,
        weighting: &str,
        set: Set,
        track: &NativeTrack,
        points: usize,
        percentile: &str,
    ) -> PyResult<String> {
        let percentile = percentile_choice(percentile)?;
        let weighting: ComfortWeighting = choice("weighting", weighting)?;
        let track = &track.inner;
        let p = self.prepared_at(&set, speed_kmh)?;
        let doc = py
            .detach(|| {
                railvib::json::comfort_document(
                    &p,
                    speed_kmh,
                    weighting.weighting(),
                    track,
                    None,
                    points,
                    percentile,
                )
            })
            .map_err(py_err)?;
        Ok(serde_json::to_string(&doc).unwrap_or_default())
    }
}
