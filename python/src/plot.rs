//! Figures of the model, as `railvib plot KIND` draws them (`railvib::model_plots`): written
//! as SVG or PNG, or handed to Python as their data for matplotlib.

use std::path::Path;

use model_runtime::{kmh, RmsOptions, Weighting};
use pyo3::exceptions::PyOSError;
use pyo3::prelude::*;
use railvib::figures::Figure;
use railvib::model_plots::{
    comfort_figure, frf_figure, modes_figure, psd_figure, rms_speed_figure,
};
use railvib::plot::{Panel, Style, PALETTE};
use railvib::request::{self, ComfortWeighting};

use crate::args::{overrides, speed, NativeTrack, Set};
use crate::errors::{analysis_err, choice, py_err, usage, AnalysisError};
use crate::model::NativeModel;

/// A series: `(label, x, y, colour as #rrggbb, style)`, the style `line`, `dashed`,
/// `markers` or `line-markers`.
type SeriesData = (String, Vec<f64>, Vec<f64>, String, &'static str);

/// A panel: `(title, x_label, y_label, log_y, y_range, marks (x, label), bands (low, high,
/// label, colour), series)`.
type PanelData = (
    String,
    String,
    String,
    bool,
    Option<(f64, f64)>,
    Vec<(f64, String)>,
    Vec<(f64, f64, String, String)>,
    Vec<SeriesData>,
);

/// The image formats, by extension.
enum Image {
    Svg,
    Png,
}

/// The format `out` names, as `plot --out` takes it.
fn image(out: &Path) -> PyResult<Image> {
    if out.is_dir() {
        return Err(usage(format!(
            "out `{}`: a directory; give the figure's file, e.g. {}/figure.svg",
            out.display(),
            out.display()
        )));
    }
    match out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "svg" => Ok(Image::Svg),
        Some(e) if e == "png" => Ok(Image::Png),
        _ => Err(usage(format!(
            "out `{}`: name the figure .svg or .png",
            out.display()
        ))),
    }
}

fn colour(index: usize) -> String {
    let c = PALETTE[index % PALETTE.len()];
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

fn panel_data(p: &Panel) -> PanelData {
    let tints = railvib::plot::BAND_TINTS;
    let bands = p.bands.iter().enumerate().map(|(k, (lo, hi, label))| {
        let c = tints[k % tints.len()];
        let hex = format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2);
        (*lo, *hi, label.clone(), hex)
    });
    let series = p.series.iter().map(|s| {
        let style = match s.style {
            Style::Line => "line",
            Style::Dashed => "dashed",
            Style::Markers => "markers",
            Style::LineMarkers => "line-markers",
        };
        let (x, y) = s.points.iter().copied().unzip();
        (s.label.clone(), x, y, colour(s.color), style)
    });
    (
        p.title.clone(),
        p.x_label.clone(),
        p.y_label.clone(),
        p.log_y,
        p.y_range,
        p.marks.clone(),
        bands.collect(),
        series.collect(),
    )
}

#[pymethods]
impl NativeModel {
    /// The figure `kind` (`frf`, `psd`, `rms-speed`, `modes`, `comfort`) as `railvib plot`
    /// draws it: written to `out` (`.svg` or `.png`, atomically) and `None` returned, or
    /// without `out` its data, `(title, panels)`.
    #[pyo3(signature = (kind, out, speed_kmh, speeds_kmh, fmax, df, set, track, weighting, count, along))]
    #[allow(clippy::too_many_arguments)]
    fn plot(
        &self,
        py: Python<'_>,
        kind: &str,
        out: Option<String>,
        speed_kmh: Option<f64>,
        speeds_kmh: Option<Vec<f64>>,
        fmax: f64,
        df: f64,
        set: Set,
        track: &NativeTrack,
        weighting: Option<&str>,
        count: usize,
        along: Option<String>,
    ) -> PyResult<Option<(String, Vec<PanelData>)>> {
        let format = out.as_deref().map(|o| image(Path::new(o))).transpose()?;
        let weighting = weighting
            .map(|w| choice::<ComfortWeighting>("weighting", w))
            .transpose()?
            .map(ComfortWeighting::weighting);
        let one_speed = || -> PyResult<f64> {
            speed(speed_kmh.ok_or_else(|| usage(format!("plot {kind} needs speed_kmh")))?)
        };
        let (name, spectrum) = (track.name.as_str(), &track.inner);
        let figure: Figure = py.detach(|| -> PyResult<Figure> {
            Ok(match kind {
                "frf" => {
                    let speed = speed_kmh.map(speed).transpose()?;
                    let p = self.prepared_maybe_at(&set, speed)?;
                    let freqs = request::frequencies(fmax, df).map_err(py_err)?;
                    frf_figure(&p, &freqs, speed.map(kmh)).map_err(analysis_err)?
                }
                "psd" => {
                    let speed = one_speed()?;
                    let p = self.prepared_at(&set, speed)?;
                    let freqs = request::frequencies(fmax, df).map_err(py_err)?;
                    psd_figure(&p, (spectrum, name), kmh(speed), &freqs, weighting)
                        .map_err(analysis_err)?
                }
                "rms-speed" => {
                    let speeds = speeds_kmh
                        .as_deref()
                        .filter(|s| !s.is_empty())
                        .ok_or_else(|| usage("plot rms-speed needs speeds_kmh"))?;
                    let speeds: Vec<f64> = speeds
                        .iter()
                        .map(|&v| speed(v).map(kmh))
                        .collect::<PyResult<_>>()?;
                    let opts = RmsOptions {
                        weighting,
                        ..Default::default()
                    };
                    let (model, o) = (self.model(), overrides(&set));
                    rms_speed_figure(model, &o, &speeds, spectrum, &opts).map_err(analysis_err)?
                }
                "modes" => {
                    let speed = speed_kmh.map(speed).transpose()?;
                    let p = self.prepared_maybe_at(&set, speed)?;
                    modes_figure(&p, count).map_err(analysis_err)?
                }
                "comfort" => {
                    let speed = one_speed()?;
                    let p = self.prepared_at(&set, speed)?;
                    let vertical = railvib::json::floor_vertical_weighting(
                        weighting.unwrap_or(Weighting::WbEn12299),
                    );
                    let body = along.as_deref();
                    comfort_figure(&p, body, (spectrum, name), kmh(speed), vertical)
                        .map_err(analysis_err)?
                }
                k => {
                    return Err(usage(format!(
                        "invalid value '{k}' for 'kind': possible values: frf, psd, \
                             rms-speed, modes, comfort"
                    )))
                }
            })
        })?;
        let (Some(out), Some(format)) = (out, format) else {
            let panels = figure.panels.iter().map(panel_data).collect();
            return Ok(Some((figure.title, panels)));
        };
        let svg = railvib::model_plots::svg(&figure)
            .map_err(|e| AnalysisError::new_err(format!("the figure: {e}")))?;
        let bytes = match format {
            Image::Svg => svg.into_bytes(),
            Image::Png => railvib::png::rasterise(&svg)
                .map_err(|e| PyOSError::new_err(format!("the PNG: {e}")))?,
        };
        railvib::output::write_file(Path::new(&out), &bytes)
            .map_err(|e| PyOSError::new_err(e.to_string()))?;
        Ok(None)
    }
}
