//! EN 12299's mean comfort N_MV as a design objective: at one floor point, or the worst of the
//! floor points (of one body, or of the vehicle), by the exact percentiles and their exact
//! gradients ([`crate::percentile_gradient`]). The worst is over the floor points the model's
//! outputs define, not a continuous profile: a smooth maximum of the points' values, as for
//! the largest RMS over outputs.

use crate::ground::error::AnalysisError;
use crate::spectra::track::Track;
use crate::spectra::weighting::Weighting;
use crate::studies::analysis::Prepared;
use crate::studies::comfort::Percentile;
use crate::studies::mean_comfort::{floor_points, mean_comfort_of, FloorPoint};
use crate::studies::percentile_gradient::mean_comfort_gradient;

/// Which N_MV is minimised.
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortTarget {
    /// The floor point (its name, as `comfort` lists it), or `None` for the worst.
    pub point: Option<String>,
    /// The body whose floor points the worst is taken over (`None`: every body's).
    pub body: Option<String>,
    /// Wb's variant on z (Wd on x and y).
    pub vertical: Weighting,
}

impl ComfortTarget {
    /// The floor points of `p` this target reads.
    pub fn points(&self, p: &Prepared) -> Result<Vec<FloorPoint>, AnalysisError> {
        let all = floor_points(p)?;
        let on_body: Vec<FloorPoint> = match &self.body {
            None => all.clone(),
            Some(b) => all.iter().filter(|f| &f.body == b).cloned().collect(),
        };
        if on_body.is_empty() {
            let mut valid: Vec<String> = all.iter().map(|f| f.body.clone()).collect();
            valid.dedup();
            return Err(AnalysisError::UnknownBody {
                name: self.body.clone().unwrap_or_default(),
                valid,
            });
        }
        let Some(name) = &self.point else {
            return Ok(on_body);
        };
        match on_body.iter().find(|f| &f.name == name) {
            Some(f) => Ok(vec![f.clone()]),
            None => Err(AnalysisError::UnknownOutput {
                name: name.clone(),
                valid: on_body.iter().map(|f| f.name.clone()).collect(),
            }),
        }
    }

    /// N_MV at each of the target's points at speed `v` (m/s), its percentiles by
    /// `percentile` (the coarse grid takes the bandwidth's, which only ranks its points).
    pub fn values(
        &self,
        p: &Prepared,
        track: &dyn Track,
        v: f64,
        percentile: Percentile,
    ) -> Result<Vec<f64>, AnalysisError> {
        let points = self.points(p)?;
        let at = mean_comfort_of(p, points, track, v, self.vertical, percentile, None)?;
        Ok(at.iter().map(|m| m.n_mv).collect())
    }

    /// N_MV at each point and its gradient by `params` (`[point][parameter]`).
    pub fn gradients(
        &self,
        p: &Prepared,
        track: &dyn Track,
        v: f64,
        params: &[&str],
    ) -> Result<(Vec<f64>, Vec<Vec<f64>>), AnalysisError> {
        let points = self.points(p)?;
        let at = mean_comfort_gradient(p, &points, track, v, self.vertical, params)?;
        Ok(at.into_iter().map(|m| (m.n_mv, m.gradient)).unzip())
    }
}
