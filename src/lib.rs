//! railvib: the reference vehicles of Dumitriu & Dihoru (2021), compiled from `models/`, a
//! registry of compiled vehicles by name, the reference study, and the requests and JSON
//! documents the command line ([`cli`], feature `cli`) and the Python package share.

pub use model_runtime;

#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExamples;

#[cfg(doctest)]
#[doc = include_str!("../docs/language.md")]
struct LanguageExamples;

#[cfg(doctest)]
#[doc = include_str!("../docs/analyses.md")]
struct AnalysesExamples;

#[cfg(doctest)]
#[doc = include_str!("../docs/cli.md")]
struct CliExamples;

#[cfg(feature = "cli")]
pub mod cli;
pub mod comfort3d_figures;
pub mod comfort_complete;
pub mod comfort_figures;
pub mod comfort_map;
pub mod fe_comparison;
pub mod figures;
pub mod frf;
pub mod joint_damping;
pub mod json;
pub mod model_plots;
pub mod output;
pub mod plot;
#[cfg(feature = "png")]
pub mod png;
pub mod report;
pub mod request;
pub mod stability_figure;
pub mod stability_study;
pub mod study;

/// The compiled vehicle models of `models/`.
pub mod models {
    use model_macro::vehicle;
    use model_runtime::Model;

    vehicle!(pub Rigid = "models/rigid.rv");
    vehicle!(pub Flexible = "models/flexible.rv");
    vehicle!(pub SeriesDampers = "models/series_dampers.rv");
    vehicle!(pub Inerter = "models/inerter.rv");
    vehicle!(pub AntiBendingBars = "models/anti_bending_bars.rv");
    vehicle!(pub Equipment = "models/equipment.rv");
    vehicle!(pub Articulated = "models/articulated.rv");
    vehicle!(pub Rigid3d = "models/rigid3d.rv");
    vehicle!(pub Flexible3d = "models/flexible3d.rv");

    static REGISTRY: [&'static dyn Model; 9] = [
        &Rigid,
        &Flexible,
        &SeriesDampers,
        &Inerter,
        &AntiBendingBars,
        &Equipment,
        &Articulated,
        &Rigid3d,
        &Flexible3d,
    ];

    /// Every compiled vehicle.
    pub fn registry() -> &'static [&'static dyn Model] {
        &REGISTRY
    }

    /// A compiled vehicle by its file's `vehicle` name (`rigid`, `flexible`, `series_dampers`,
    /// `inerter`, `anti_bending_bars`, `equipment`, `articulated`, `rigid3d`, `flexible3d`).
    pub fn find(name: &str) -> Option<&'static dyn Model> {
        REGISTRY.iter().copied().find(|m| m.info().name == name)
    }

    /// Names of the compiled vehicles.
    pub fn names() -> Vec<&'static str> {
        REGISTRY.iter().map(|m| m.info().name.as_str()).collect()
    }
}

pub use models::{Flexible, FlexibleParams, Rigid, RigidParams};
