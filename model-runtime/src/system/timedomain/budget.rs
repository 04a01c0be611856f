//! The bounds of a simulation, checked before anything is allocated: its memory (the
//! profile's generation and the recorded histories) and its work (steps times the square of
//! the coordinates: one dense solve and three products a step).

use super::realisation::{Profile, ProfileOptions, PROFILE_BYTES_PER_POINT};
use crate::ground::error::AnalysisError;

/// The most memory a simulation may take (bytes): 1 GiB.
pub const MAX_SIMULATION_BYTES: f64 = (1u64 << 30) as f64;
/// The most time steps of a simulation, run-in included.
pub const MAX_STEPS: f64 = (1u64 << 25) as f64;
/// The most work of a simulation, steps times coordinates squared.
pub const MAX_WORK: f64 = (1u64 << 31) as f64;

/// The size of a simulation: what its memory and work follow from.
pub struct Size<'a> {
    /// The length (m) and options of the profile generated (`None`: a measured profile,
    /// already in memory).
    pub profile: Option<(f64, &'a ProfileOptions)>,
    /// Time steps, run-in included.
    pub steps: f64,
    /// Steps recorded.
    pub recorded: f64,
    /// Series recorded per step (outputs and inputs).
    pub series: usize,
    /// Coordinates.
    pub dofs: usize,
}

impl Size<'_> {
    /// The memory it needs (bytes): the profile's generation and the recorded series.
    pub fn bytes(&self) -> f64 {
        PROFILE_BYTES_PER_POINT as f64 * self.grid_points()
            + 8.0 * self.series as f64 * self.recorded
    }

    /// The grid points of the profile generated.
    fn grid_points(&self) -> f64 {
        self.profile
            .map_or(0.0, |(length, opts)| Profile::grid_points(length, opts))
    }

    /// Refuses a simulation beyond [`MAX_SIMULATION_BYTES`], [`MAX_STEPS`] or [`MAX_WORK`].
    pub fn check(&self) -> Result<(), AnalysisError> {
        if let Some((_, opts)) = self.profile {
            opts.validate()?;
        }
        let remedy = "a shorter track or a larger time step";
        let bytes = self.bytes();
        if bytes.is_nan() || bytes > MAX_SIMULATION_BYTES {
            return Err(AnalysisError::out_of_range(
                "simulation memory (MiB)",
                (bytes / (1u64 << 20) as f64).ceil(),
                format!(
                    "at most {} MiB (a profile of {:.0} grid points, {PROFILE_BYTES_PER_POINT} \
                     bytes each, and {} series of {:.0} recorded steps, 8 bytes each): {remedy}",
                    MAX_SIMULATION_BYTES / (1u64 << 20) as f64,
                    self.grid_points(),
                    self.series,
                    self.recorded
                ),
            ));
        }
        if self.steps.is_nan() || self.steps > MAX_STEPS {
            return Err(AnalysisError::out_of_range(
                "time steps",
                self.steps,
                format!("at most {MAX_STEPS}: {remedy}"),
            ));
        }
        let work = self.steps * (self.dofs as f64).powi(2);
        if work.is_nan() || work > MAX_WORK {
            return Err(AnalysisError::out_of_range(
                "simulation work (steps x coordinates^2)",
                work,
                format!("at most {MAX_WORK}: {remedy}, or a model with fewer coordinates"),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn size(points: f64, steps: f64, recorded: f64, series: usize, dofs: usize) -> Size<'static> {
        static OPTS: ProfileOptions = ProfileOptions {
            lambda_min: 4.0,
            lambda_max: 200.0,
            dx: 1.0,
            seed: 1,
        };
        // A length of `points - 2` grid steps needs exactly `points` (a power of two).
        Size {
            profile: Some((points - 2.0, &OPTS)),
            steps,
            recorded,
            series,
            dofs,
        }
    }

    #[test]
    fn each_limit_holds_at_it_and_refuses_one_past() {
        // Memory: a profile of 2^24 points (768 MiB) and series filling the rest exactly.
        let profile = PROFILE_BYTES_PER_POINT as f64 * (1u64 << 24) as f64;
        let rest = (MAX_SIMULATION_BYTES - profile) / 8.0;
        assert!(size((1u64 << 24) as f64, 1.0, rest, 1, 1).check().is_ok());
        let e = size((1u64 << 24) as f64, 1.0, rest + 1.0, 1, 1).check();
        assert!(e.unwrap_err().to_string().contains("simulation memory"));
        // The next profile size alone is past the limit.
        let e = size((1u64 << 25) as f64, 1.0, 0.0, 1, 1)
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("33554432 grid points"), "{e}");
        // Steps.
        assert!(size(256.0, MAX_STEPS, 1.0, 1, 1).check().is_ok());
        let e = size(256.0, MAX_STEPS + 1.0, 1.0, 1, 1).check().unwrap_err();
        assert!(e.to_string().contains("time steps"), "{e}");
        // Work: 2^31 = 2^15 steps of 256 coordinates.
        assert!(size(256.0, (1 << 15) as f64, 1.0, 1, 256).check().is_ok());
        let e = size(256.0, (1 << 15) as f64 + 1.0, 1.0, 1, 256)
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("simulation work"), "{e}");
    }

    #[test]
    fn grid_points_are_the_next_power_of_two() {
        let opts = ProfileOptions::default();
        // 1000 m on 5 cm: 20 002 points, so 32 768.
        assert_eq!(Profile::grid_points(1000.0, &opts), 32768.0);
        assert_eq!(Profile::grid_points(f64::MAX, &opts), f64::INFINITY);
    }
}
