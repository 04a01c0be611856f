//! railvib: the reference vehicles of Dumitriu & Dihoru (2021), compiled from `models/`, a
//! registry of compiled vehicles by name, the reference study and the command line.

pub use model_runtime;

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExamples;

pub mod cli;
pub mod comfort_figures;
pub mod figures;
pub mod output;
pub mod plot;
pub mod report;
pub mod study;

/// The compiled vehicle models of `models/`.
pub mod models {
    use model_macro::vehicle;
    use model_runtime::{Compiled, DynModel};

    vehicle!(pub Rigid = "models/rigid.rv");
    vehicle!(pub Flexible = "models/flexible.rv");

    static RIGID: Compiled<Rigid> = Compiled::new();
    static FLEXIBLE: Compiled<Flexible> = Compiled::new();
    static REGISTRY: [&'static dyn DynModel; 2] = [&RIGID, &FLEXIBLE];

    /// Every compiled vehicle.
    pub fn registry() -> &'static [&'static dyn DynModel] {
        &REGISTRY
    }

    /// A compiled vehicle by its file's `vehicle` name (`rigid`, `flexible`).
    pub fn find(name: &str) -> Option<&'static dyn DynModel> {
        REGISTRY.iter().copied().find(|m| m.info().name == name)
    }

    /// Names of the compiled vehicles.
    pub fn names() -> Vec<&'static str> {
        REGISTRY.iter().map(|m| m.info().name.as_str()).collect()
    }

    /// Simulates the compiled vehicle `name` with `overrides` on its generated fixed-size
    /// matrices (see [`model_runtime::timedomain`]); `None` for an unknown name.
    pub fn simulate(
        name: &str,
        overrides: &[(&str, f64)],
        track: &dyn model_runtime::TrackSpectrum,
        v: f64,
        length: f64,
        opts: &model_runtime::timedomain::SimulationOptions,
    ) -> Option<Result<model_runtime::timedomain::Simulation, model_runtime::AnalysisError>> {
        use model_runtime::timedomain::simulate;
        use model_runtime::{Model, ParamSet};
        fn run<M: Model<System = S>, S: model_runtime::LinearSystem>(
            overrides: &[(&str, f64)],
            go: impl Fn(
                &S,
            )
                -> Result<model_runtime::timedomain::Simulation, model_runtime::AnalysisError>,
        ) -> Result<model_runtime::timedomain::Simulation, model_runtime::AnalysisError> {
            let mut p = M::Params::default();
            for (n, x) in overrides {
                p.set(n, *x)?;
            }
            p.check()?;
            let sys = M::assemble(&p);
            let info = M::info();
            model_runtime::modes::check(
                &model_runtime::LinearSystem::to_dyn(&sys),
                &info.dofs,
                &info.inputs,
                &info.outputs,
            )?;
            go(&sys)
        }
        Some(match name {
            "rigid" => run::<Rigid, _>(overrides, |s| simulate(s, track, v, length, opts)),
            "flexible" => run::<Flexible, _>(overrides, |s| simulate(s, track, v, length, opts)),
            _ => return None,
        })
    }
}

pub use models::{Flexible, FlexibleParams, Rigid, RigidParams};
