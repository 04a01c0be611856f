//! `railvib reproduce`: the study, its nine figures, the comfort, damping, stability,
//! three-plane and finite-element carbody figures (SVG and CSV) and `report.md`.

use std::path::{Path, PathBuf};

use clap::Args;
use std::time::Instant;

use super::progress::Progress;
use super::CliError;
use crate::output::{write_set, OutputError};
use crate::study::{Study, STEPS};

/// Regenerate the paper's Figures 2 to 10, Figures 11 to 18 beyond it (SVG and CSV) and
/// report.md.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output directory; its files are replaced together, or none of them.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
}

impl ReproduceArgs {
    /// Runs the study and writes everything into `--out`.
    pub fn run(&self) -> Result<(), CliError> {
        write_all(&self.out)
    }
}

/// Runs the study and writes everything into `out`.
fn write_all(out: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(out).map_err(|source| OutputError::Io {
        path: out.into(),
        source,
    })?;
    let start = Instant::now();
    let progress = Progress::on_terminal();
    let last = STEPS.len() - 1;
    let study = Study::compute(&mut |k| progress.show(k as f64 / last as f64, STEPS[k]))?;
    let comfort = crate::comfort_figures::ComfortStudy::compute()?;
    let comfort3d = crate::comfort3d_figures::Comfort3dStudy::compute()?;
    let joint = crate::joint_damping::JointDamping::compute()?;
    let stability = crate::stability_study::StabilityStudy::compute()?;
    let fe = crate::fe_comparison::FeComparison::compute()?;
    // Everything is rendered before the first file is written, so that an interruption
    // during the computation leaves the previous results as they were.
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut listed = Vec::new();
    let mut figures = crate::figures::figures(&study);
    figures.extend(comfort.figures());
    figures.push(joint.figure());
    figures.push(fe.figure());
    let mut rendered = figures
        .into_iter()
        .map(render)
        .collect::<Result<Vec<_>, _>>()?;
    rendered.extend(stability.figures().map_err(CliError::failure)?);
    for fig in comfort3d.figures() {
        rendered.push(render(fig)?);
    }
    for (name, title, svg, csv) in rendered {
        let svg_name = format!("{name}.svg");
        files.push((svg_name.clone(), svg.into_bytes()));
        files.push((format!("{name}.csv"), csv.into_bytes()));
        listed.push((svg_name, title));
    }
    let claims = crate::report::claims(&study);
    let agree = claims
        .iter()
        .filter(|c| c.status == crate::report::Status::Agrees)
        .count();
    let mut report =
        crate::report::markdown(&study, &claims, &listed, start.elapsed().as_secs_f64());
    report.push_str(&comfort.report_section());
    report.push_str(&joint.report_section());
    report.push_str(&stability.report_section());
    report.push_str(&comfort3d.report_section());
    report.push_str(&fe.report_section());
    files.push(("report.md".into(), report.into_bytes()));
    // All or none: a file that cannot be replaced leaves the previous set whole.
    write_set(out, &files)?;
    // The one line a newcomer running the README's first command sees.
    println!(
        "wrote {} files to {} ({} figures, report.md): {agree} of {} claims agree; {:.2} s",
        files.len(),
        out.display(),
        listed.len(),
        claims.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// `(file stem, title, SVG, CSV)` of a figure of panels.
fn render(fig: crate::figures::Figure) -> Result<(String, String, String, String), CliError> {
    let size = if fig.panels.len() == 1 {
        (900, 560)
    } else {
        (560, 480)
    };
    let svg = crate::plot::render(&fig.title, &fig.panels, size)
        .map_err(|e| CliError::failure(format!("figure {}: {e}", fig.name)))?;
    Ok((fig.name.to_string(), fig.title, svg, fig.csv))
}
