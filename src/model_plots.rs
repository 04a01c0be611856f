//! Figures of any vehicle, in the style of the reproduction's ([`crate::plot`]): its frequency
//! responses, acceleration PSDs, RMS against speed, mode shapes along its bodies, and mean
//! comfort N_MV along a body with EN 12299's classes. `railvib plot` draws them.

use model_frontend::ast::Direction;
use model_runtime::mean_profile::mean_profile;
use model_runtime::modes::Mode;
use model_runtime::sweep::speed_sweep;
use model_runtime::track::Track;
use model_runtime::transmissibility::frequency_response;
use model_runtime::{AnalysisError, Model, Prepared, Quantity, RmsOptions, Weighting};

use crate::comfort3d_figures::class_bands;
use crate::figures::Figure;
use crate::plot::{key, share_y, Panel, Series, Style};

/// The most mode shapes a figure draws.
pub const MAX_MODES: usize = 12;

/// A body drawn without a length in the file: this wide (m), centred on it.
pub const BLOCK_M: f64 = 2.0;

fn figure(name: &'static str, title: String, panels: Vec<Panel>) -> Figure {
    Figure {
        name,
        title,
        panels,
        csv: String::new(),
    }
}

/// Each output's frequency response magnitude (displacement per input): to the whole track
/// at `v` (m/s) for each channel, or per input without a speed.
pub fn frf_figure(p: &Prepared, freqs: &[f64], v: Option<f64>) -> Result<Figure, AnalysisError> {
    let r = frequency_response(p, freqs, Quantity::Displacement, v)?;
    let info = p.info();
    let rotations = info.channels.contains(&model_frontend::Channel::CrossLevel);
    let unit = if rotations {
        "|H| [m/m; m/rad]"
    } else {
        "|H| [m/m]"
    };
    let panels = (0..info.outputs.len())
        .map(|o| {
            let curve = |label: String, values: &[nalgebra::Complex<f64>], color| Series {
                label,
                points: freqs
                    .iter()
                    .zip(values)
                    .map(|(f, z)| (*f, z.norm()))
                    .collect(),
                color,
                style: Style::Line,
            };
            let series = if r.total.is_empty() {
                let inputs = info.inputs.iter().enumerate();
                inputs
                    .map(|(j, name)| curve(name.clone(), &r.per_input[o][j], j + 1))
                    .collect()
            } else {
                let totals = r.total.iter().enumerate();
                totals
                    .map(|(k, (c, t))| curve(format!("whole track, {}", c.name()), &t[o], k))
                    .collect()
            };
            let title = format!("({}) {}", letter(o), info.output_label(o));
            Panel::new(title, "frequency [Hz]", unit, series).log_y()
        })
        .collect();
    let at = v.map_or("per input".to_string(), |v| {
        format!("at {:.0} km/h, the wheels' delays included", v * 3.6)
    });
    let title = format!(
        "Frequency response of `{}`: displacement per track input, {at}",
        info.name
    );
    Ok(figure("frf", title, panels))
}

/// Each output's acceleration PSD at `v` (m/s) on the track (and its name for the title),
/// weighted by `weighting` when given.
pub fn psd_figure(
    p: &Prepared,
    (track, track_name): (&dyn Track, &str),
    v: f64,
    freqs: &[f64],
    weighting: Option<Weighting>,
) -> Result<Figure, AnalysisError> {
    let mut q = p.psd(track, v, freqs, Quantity::Acceleration)?;
    if let Some(w) = weighting {
        w.weigh(freqs, &mut q);
    }
    let info = p.info();
    let panels: Vec<Panel> = (0..info.outputs.len())
        .map(|o| {
            let series = vec![Series {
                label: String::new(),
                points: freqs.iter().copied().zip(q[o].iter().copied()).collect(),
                color: 2,
                style: Style::Line,
            }];
            let title = format!("({}) {}", letter(o), info.output_label(o));
            Panel::new(title, "frequency [Hz]", "PSD [(m/s²)²/Hz]", series).log_y()
        })
        .collect();
    let mut panels = panels;
    share_y(&mut panels);
    let weighted = weighting.map_or(String::new(), |w| format!(" ({}-weighted)", w.name()));
    let title = format!(
        "Acceleration PSD{weighted} of `{}` at {:.0} km/h, track {track_name}",
        info.name,
        v * 3.6,
    );
    Ok(figure("psd", title, panels))
}

/// The RMS of every output against speed (m/s), one curve per output.
pub fn rms_speed_figure(
    model: &dyn Model,
    base: &[(&str, f64)],
    speeds: &[f64],
    track: &dyn Track,
    opts: &RmsOptions,
) -> Result<Figure, AnalysisError> {
    let results = speed_sweep(model, base, speeds, track, opts)?;
    let info = model.info();
    let series = (0..info.outputs.len())
        .map(|o| Series {
            label: info.output_label(o),
            points: speeds
                .iter()
                .zip(&results)
                .map(|(v, r)| (v * 3.6, r.rms[o]))
                .collect(),
            color: o + 1,
            style: Style::LineMarkers,
        })
        .collect();
    let what = opts.weighting.map_or("RMS acceleration".to_string(), |w| {
        format!("{}-weighted RMS", w.name())
    });
    let panel = Panel::new(
        format!("{what} at every output"),
        "speed [km/h]",
        "RMS acceleration [m/s²]",
        series,
    );
    let title = format!("{what} of `{}` against speed", info.name);
    Ok(figure("rms_speed", title, vec![panel]))
}

/// The direction a mode moves in most: lateral when its dominant coordinate is a body's
/// lateral, roll or yaw one, else vertical.
fn mode_direction(p: &Prepared, m: &Mode) -> Result<Direction, AnalysisError> {
    let layout = p.layout()?;
    let lateral = layout.bodies.iter().any(|b| {
        [b.lateral, b.roll, b.yaw].contains(&Some(m.dominant))
            || b.modes
                .iter()
                .any(|x| x.coordinate == m.dominant && x.direction == Direction::Lateral)
    });
    Ok(if lateral {
        Direction::Lateral
    } else {
        Direction::Vertical
    })
}

/// The first `count` modes' shapes along the vehicle: each body's displacement in the mode's
/// main direction (the shape turned so that its dominant coordinate is real, its real part),
/// a beam's deformed centre line, a body without a length a block [`BLOCK_M`] wide.
pub fn modes_figure(p: &Prepared, count: usize) -> Result<Figure, AnalysisError> {
    let layout = p.layout()?;
    let info = p.info();
    let dofs = &info.dofs;
    let modes: Vec<&Mode> = p.modes().iter().take(count.clamp(1, MAX_MODES)).collect();
    let mut panels = Vec::new();
    for (k, m) in modes.iter().enumerate() {
        let direction = mode_direction(p, m)?;
        let turn = m.shape[m.dominant].conj() / m.shape[m.dominant].norm();
        let real: Vec<f64> = m.shape.iter().map(|z| (z * turn).re).collect();
        let mut series = Vec::new();
        let mut drawn: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
        for (b, body) in layout.bodies.iter().enumerate() {
            let (rear, front, sampled) = match layout.extent(b) {
                Some(e) => (
                    e.rear,
                    e.front,
                    body.modes.iter().any(|x| x.direction == direction),
                ),
                None => (
                    body.centre - 0.5 * BLOCK_M,
                    body.centre + 0.5 * BLOCK_M,
                    false,
                ),
            };
            let n = if sampled { 41 } else { 2 };
            let points: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    let x = rear + (front - rear) * i as f64 / (n - 1) as f64;
                    let row = layout.row_in(b, x, direction, 0.0);
                    (x, row.iter().zip(&real).map(|(r, q)| r * q).sum())
                })
                .collect();
            let rigid_short = layout.extent(b).is_none();
            drawn.push((rigid_short, points));
        }
        // Displacements, the largest drawn 1.
        let top = drawn
            .iter()
            .flat_map(|(_, pts)| pts.iter().map(|p: &(f64, f64)| p.1.abs()))
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        for (rigid_short, points) in drawn {
            let points = points.into_iter().map(|(x, y)| (x, y / top)).collect();
            series.push(Series {
                label: String::new(),
                points,
                color: if rigid_short { 2 } else { 0 },
                style: if rigid_short {
                    Style::LineMarkers
                } else {
                    Style::Line
                },
            });
        }
        let which = match direction {
            Direction::Lateral => "lateral",
            _ => "vertical",
        };
        let title = format!(
            "({}) {:.2} Hz, ζ {:.3}: {}",
            letter(k),
            m.frequency_hz,
            m.damping_ratio,
            model_runtime::label::label(m, dofs)
        );
        let y = format!("{which} displacement [-]");
        panels.push(Panel::new(title, "position x [m]", y, series).y_range(-1.1, 1.1));
    }
    if let Some(first) = panels.first_mut() {
        first
            .series
            .push(key("body (deformed centre line)", Style::Line));
        let mut block = key(
            &format!("body without a length ({BLOCK_M} m block)"),
            Style::LineMarkers,
        );
        block.color = 2;
        first.series.push(block);
    }
    let title = format!(
        "Mode shapes of `{}`: each body's displacement in the mode's main direction, the \
         largest 1",
        info.name
    );
    Ok(figure("modes", title, panels))
}

/// N_MV along `body` (the first output's when `None`) in three directions at `v` (m/s), the
/// classes shaded (the percentiles by the statistical bandwidth, as `comfort`'s profile).
pub fn comfort_figure(
    p: &Prepared,
    body: Option<&str>,
    (track, track_name): (&dyn Track, &str),
    v: f64,
    vertical: Weighting,
) -> Result<Figure, AnalysisError> {
    let profile = mean_profile(p, body, 41, track, v, vertical)?;
    let xs = &profile.positions_m;
    let mut series = vec![Series {
        label: "N_MV (x, y, z)".to_string(),
        points: xs
            .iter()
            .copied()
            .zip(profile.n_mv.iter().copied())
            .collect(),
        color: 0,
        style: Style::Line,
    }];
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        if profile.missing.contains(axis) {
            continue;
        }
        series.push(Series {
            label: format!("6 a_{}P95 alone", axis),
            points: xs
                .iter()
                .zip(&profile.a_p95)
                .map(|(x, a)| (*x, 6.0 * a[k]))
                .collect(),
            color: k + 1,
            style: Style::Dashed,
        });
    }
    let top = profile.n_mv.iter().copied().fold(0.0, f64::max);
    let (wx, _, wn) = profile.worst;
    let panel = Panel::new(
        format!(
            "worst at {wx:+.2} m: N_MV {wn:.2} ({})",
            profile.worst_class().name()
        ),
        format!("position along `{}` from its centre [m]", profile.body),
        "mean comfort N_MV [-]",
        series,
    )
    .bands(class_bands())
    .y_range(0.0, (1.3 * top).max(1.0));
    let title = format!(
        "EN 12299 mean comfort along `{}` of `{}` at {:.0} km/h, track {track_name}",
        profile.body,
        p.info().name,
        v * 3.6,
    );
    Ok(figure("comfort", title, vec![panel]))
}

/// `a`, `b`, .. for the panel `k`.
fn letter(k: usize) -> char {
    (b'a' + (k % 26) as u8) as char
}

/// The SVG document of `figure` as `railvib plot` and Python's `Model.plot` draw it: one
/// panel 900 x 520, several 560 x 480 each.
pub fn svg(figure: &Figure) -> Result<String, String> {
    let size = if figure.panels.len() == 1 {
        (900, 520)
    } else {
        (560, 480)
    };
    crate::plot::render(&figure.title, &figure.panels, size)
}
