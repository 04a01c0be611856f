//! `railvib comfort`: comfort indices at the outputs and the worst point along the carbody.

use std::fmt::Write as _;

use crate::comfort_complete::{complete, complete_json, DEFAULT_SEAT};
use crate::comfort_map::{comfort_map, map_csv, map_json, MapRequest};
use crate::json::{comfort_indices, comfort_json, floor_vertical_weighting};
use crate::request;
use clap::{Args, ValueEnum};
use model_frontend::ast::Direction;
use model_runtime::complete_comfort::{CompleteComfort, SeatPoints};
use model_runtime::mean_comfort::{worst_by_body, MeanComfort};
use model_runtime::{kmh, Prepared};

use super::args::{Format, ModelArgs, PercentileArg, TrackArgs, WeightingArg};
use super::error::CliError;
use super::loaded::{print, Loaded};
use super::progress::Progress;
use super::spec;
use crate::output::sig;

/// Ride comfort at every output and along the carbody: RMS, weighted RMS, N_MV, Sperling Wz.
#[derive(Debug, Args)]
pub struct ComfortArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Speed in km/h; A:B:STEP for a comfort map (N_MV at the floor points and along the
    /// body over the speeds).
    #[arg(long, allow_negative_numbers = true)]
    pub speed: String,
    /// Frequency weighting of the comfort index.
    #[arg(long, value_enum, default_value_t = WeightingArg::WbEn12299)]
    pub weighting: WeightingArg,
    #[command(flatten)]
    pub track: TrackArgs,
    /// The body scanned for the worst point (default: the body of the first output).
    #[arg(long, visible_alias = "along")]
    pub body: Option<String>,
    /// Evenly spaced points along the body (the worst is then refined between them).
    #[arg(long, default_value_t = 53)]
    pub points: usize,
    /// Percentiles of 5-s RMS values at the outputs: exact (the law of the 5-s mean square,
    /// to 1e-6) or by the statistical bandwidth (fast; the profile along the body always).
    #[arg(long, value_enum, default_value_t = PercentileArg::Exact)]
    pub percentile: PercentileArg,
    /// EN 12299's mean comfort: standard (N_MV at the floor points) or complete (N_VA seated
    /// and N_VD standing, from the floor, seat pan and seat back points).
    #[arg(long, value_enum, default_value_t = ComfortMethod::Standard)]
    pub method: ComfortMethod,
    /// The complete method's floor point (P), observed in x, y and z.
    #[arg(long, default_value = DEFAULT_SEAT.floor)]
    pub floor: String,
    /// The complete method's seat pan point (A), observed in y and z.
    #[arg(long, default_value = DEFAULT_SEAT.seat_pan)]
    pub seat_pan: String,
    /// The complete method's seat back point (D), observed in x.
    #[arg(long, default_value = DEFAULT_SEAT.seat_back)]
    pub seat_back: String,
    /// Output format (csv: the profile along the body).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

impl ComfortArgs {
    /// Runs the command.
    pub fn run(&self) -> Result<(), CliError> {
        if self.speed.contains(':') {
            return self.run_map(spec::steps(&self.speed)?);
        }
        let speed = crate::request::number(&self.speed, "speed")?;
        if self.method == ComfortMethod::Complete {
            return self.run_complete(speed);
        }
        let (args, speed, weighting, track, body, points, format) = (
            &self.model,
            speed,
            self.weighting.weighting(),
            &self.track,
            self.body.as_deref(),
            self.points,
            self.format,
        );
        let speed = spec::speed_kmh(speed)?;
        request::comfort_points(points)?;
        let track = track.spectrum()?;
        let l = Loaded::new(args)?.at_speed(Some(speed))?;
        let p = l.prepared()?;
        let percentile = self.percentile.percentile();
        let result = comfort_indices(&p, speed, weighting, &track, body, points, percentile)?;
        let (at_outputs, along) = (&result.at_outputs, &result.along);
        let info = p.info();
        let (worst_x, worst) = along.worst;
        let text = match format {
            Format::Json => {
                let doc = comfort_json(&p, speed, weighting, &track, &result);
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => {
                let mut t = "position_m,rms_m_s2,weighted_rms_m_s2,n_mv,wz,\
                             a_xp95_m_s2,a_yp95_m_s2,a_zp95_m_s2,n_mv_floor\n"
                    .to_string();
                let f = &result.floor_profile;
                let rows = along.positions_m.iter().zip(&along.indices);
                for ((x, c), (a, n)) in rows.zip(f.a_p95.iter().zip(&f.n_mv)) {
                    let _ = writeln!(
                        t,
                        "{x},{},{},{},{},{},{},{},{}",
                        sig(c.rms),
                        sig(c.weighted_rms),
                        sig(c.n_mv),
                        sig(c.wz),
                        sig(a[0]),
                        sig(a[1]),
                        sig(a[2]),
                        sig(*n)
                    );
                }
                t
            }
            Format::Table => {
                let mut t = format!(
                    "Ride comfort of `{}` at {speed} km/h, weighting {weighting}, on {}\n",
                    info.name,
                    p.describe_track(&track)
                );
                // N_MV,z is 6 a_P95 of the Wb-weighted acceleration; by another weighting the
                // column is its 6 a_P95 only.
                let wb = matches!(
                    weighting,
                    model_runtime::Weighting::WbEn12299 | model_runtime::Weighting::WbIso8041
                );
                let index = if wb { "N_MV,z" } else { "6 a_P95" };
                let _ = writeln!(
                    t,
                    "{:<12} {:>12} {:>14} {:>8} {:>8}",
                    "point", "RMS [m/s^2]", "weighted RMS", index, "Wz"
                );
                for (name, c) in info.outputs.iter().zip(at_outputs) {
                    let _ = writeln!(
                        t,
                        "{name:<12} {:>12.5} {:>14.5} {:>8.3} {:>8.3}",
                        c.rms, c.weighted_rms, c.n_mv, c.wz
                    );
                }
                let _ = writeln!(
                    t,
                    "worst point of `{}`: {worst_x:+.3} m from its centre (positive to the front): \
                     weighted RMS {:.5} m/s^2, {index} {:.3}, Wz {:.3}",
                    along.body, worst.weighted_rms, worst.n_mv, worst.wz
                );
                if let Some(c) = at_outputs.first() {
                    let _ = writeln!(t, "weighted RMS by the {} method", c.method);
                }
                use model_runtime::comfort::Percentile;
                let got = at_outputs.first().map_or(percentile, |c| c.percentile);
                let how = match (percentile, got) {
                    (_, Percentile::Exact) => {
                        "at the outputs from the law of the 5-s mean square (exact to 1e-6), \
                         along the body from the statistical bandwidth"
                    }
                    (Percentile::Exact, Percentile::Bandwidth) => {
                        "from the weighted RMS and its statistical bandwidth (chi-square): the \
                         exact percentiles need a rational track spectrum"
                    }
                    (Percentile::Bandwidth, Percentile::Bandwidth) => {
                        "from the weighted RMS and its statistical bandwidth (chi-square)"
                    }
                };
                let _ = writeln!(
                    t,
                    "{index} = 6 a_P95, a_P95 the 95th percentile of 5-s RMS values of the \
                     stationary Gaussian weighted acceleration, {how}."
                );
                if info.directions.iter().any(|d| *d != Direction::Vertical) {
                    floor_table(&mut t, &result.floor, floor_vertical_weighting(weighting));
                    let f = &result.floor_profile;
                    let (x, [ax, ay, az], n) = f.worst;
                    let _ = writeln!(
                        t,
                        "worst point of `{}` in three directions: {x:+.3} m from its centre, \
                         a_P95 x {ax:.5}, y {ay:.5}, z {az:.5} m/s^2, N_MV {n:.3}, {} \
                         (along the body from the statistical bandwidth)",
                        f.body,
                        f.worst_class().name()
                    );
                }
                t
            }
        };
        print(&text)
    }
}

/// EN 12299's methods of mean comfort.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ComfortMethod {
    /// N_MV at the floor points (the outputs' indices too).
    Standard,
    /// N_VA and N_VD from a seat's points.
    Complete,
}

impl ComfortArgs {
    /// The complete method at `speed` (km/h).
    fn run_complete(&self, speed: f64) -> Result<(), CliError> {
        let speed = spec::speed_kmh(speed)?;
        let track = self.track.spectrum()?;
        let l = Loaded::new(&self.model)?.at_speed(Some(speed))?;
        let p = l.prepared()?;
        let seat = SeatPoints {
            floor: &self.floor,
            seat_pan: &self.seat_pan,
            seat_back: &self.seat_back,
        };
        let (weighting, percentile) = (self.weighting.weighting(), self.percentile.percentile());
        let c = complete(&p, speed, weighting, &track, percentile, seat)?;
        let text = match self.format {
            Format::Json => {
                let doc = complete_json(&p, speed, weighting, &track, seat, &c);
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => {
                let [x, y, z] = c.floor;
                let [ay, az] = c.seat_pan;
                format!(
                    "speed_kmh,n_va,n_vd,a_zp95_m_s2,a_ya95_m_s2,a_za95_m_s2,a_xd95_m_s2,\
                     a_xp50_m_s2,a_yp50_m_s2,a_zp50_m_s2,a_yp95_m_s2\n\
                     {speed},{},{},{},{},{},{},{},{},{},{}\n",
                    sig(c.n_va),
                    sig(c.n_vd),
                    sig(z.p95),
                    sig(ay.p95),
                    sig(az.p95),
                    sig(c.seat_back.p95),
                    sig(x.p50),
                    sig(y.p50),
                    sig(z.p50),
                    sig(y.p95)
                )
            }
            Format::Table => complete_table(&p, speed, &track, seat, &c),
        };
        print(&text)
    }

    /// A comfort map over `speeds` (km/h).
    fn run_map(&self, speeds: Vec<f64>) -> Result<(), CliError> {
        let track = self.track.spectrum()?;
        let l = Loaded::new(&self.model)?;
        let r = MapRequest {
            speeds_kmh: &speeds,
            weighting: self.weighting.weighting(),
            body: self.body.as_deref(),
            points: self.points,
            percentile: self.percentile.percentile(),
        };
        let progress = Progress::on_terminal();
        let rows = comfort_map(l.get(), &l.overrides(), &track, &r, &|f| {
            progress.show(f, "comfort map")
        })?;
        let info = l.get().info();
        let text = match self.format {
            Format::Json => {
                let first = Prepared::at_speed(l.get(), &l.overrides(), kmh(speeds[0]))?;
                let track_text = first.describe_track(&track);
                let doc = map_json(info, &track_text, &r, &rows);
                format!(
                    "{}\n",
                    serde_json::to_string_pretty(&doc).unwrap_or_default()
                )
            }
            Format::Csv => map_csv(&rows),
            Format::Table => {
                let mut t = format!(
                    "Mean comfort N_MV of `{}` (EN 12299, standard method: Wd on x and y, {} on z; \
                     floor points by the {} percentiles, along the body by the bandwidth)\n",
                    info.name,
                    floor_vertical_weighting(r.weighting),
                    r.percentile.name()
                );
                for row in &rows {
                    let points: Vec<String> = row
                        .floor
                        .iter()
                        .map(|m| format!("{} {:.3} ({})", m.point.name, m.n_mv, m.class.name()))
                        .collect();
                    let (x, _, n) = row.profile.worst;
                    let _ = writeln!(
                        t,
                        "{:>7.1} km/h: {}; worst along `{}` {x:+.2} m, {n:.3} ({})",
                        row.speed_kmh,
                        points.join(", "),
                        row.profile.body,
                        row.profile.worst_class().name()
                    );
                }
                t
            }
        };
        print(&text)
    }
}

/// EN 12299's mean comfort at the floor points, the worst of each body and what was not
/// observed.
fn floor_table(t: &mut String, floor: &[MeanComfort], vertical: model_runtime::Weighting) {
    let _ = writeln!(
        t,
        "\nMean comfort N_MV = 6 sqrt(a_XP95^2 + a_YP95^2 + a_ZP95^2) at the floor points \
         (EN 12299, standard method: Wd on x and y, {vertical} on z; a_P95 in m/s^2)"
    );
    let _ = writeln!(
        t,
        "{:<12} {:<10} {:>8} {:>9} {:>9} {:>9} {:>7}  class",
        "point", "body", "at [m]", "a_XP95", "a_YP95", "a_ZP95", "N_MV"
    );
    for m in floor {
        let [x, y, z] = m.a_p95;
        let _ = writeln!(
            t,
            "{:<12} {:<10} {:>+8.3} {x:>9.5} {y:>9.5} {z:>9.5} {:>7.3}  {}",
            m.point.name,
            m.point.body,
            m.point.position_m,
            m.n_mv,
            m.class.name()
        );
    }
    for w in worst_by_body(floor) {
        let _ = writeln!(
            t,
            "worst floor point of `{}`: {} ({:+.3} m), N_MV {:.3}, {}",
            w.point.body,
            w.point.name,
            w.point.position_m,
            w.n_mv,
            w.class.name()
        );
    }
    let missing: Vec<String> = floor
        .iter()
        .filter(|m| !m.missing.is_empty())
        .map(|m| format!("{} ({})", m.point.name, m.missing.join(", ")))
        .collect();
    if !missing.is_empty() {
        let _ = writeln!(t, "not observed, counted as zero: {}", missing.join("; "));
    }
}

/// The complete method's table: both indices, their classes and their terms.
fn complete_table(
    p: &Prepared,
    speed: f64,
    track: &dyn model_runtime::track::Track,
    seat: SeatPoints,
    c: &CompleteComfort,
) -> String {
    let [x, y, z] = c.floor;
    let [ay, az] = c.seat_pan;
    let d = c.seat_back;
    let mut t = format!(
        "Mean comfort of `{}` at {speed} km/h by EN 12299's complete method, on {}\n",
        p.info().name,
        p.describe_track(track)
    );
    let _ = writeln!(
        t,
        "N_VA (seated)  = 4 a_ZP95 + 2 sqrt(a_YA95^2 + a_ZA95^2) + 4 a_XD95 = {:.3}  {}",
        c.n_va,
        c.class_va().name()
    );
    let _ = writeln!(
        t,
        "N_VD (standing) = 3 sqrt(16 a_XP50^2 + 4 a_YP50^2 + a_ZP50^2) + 5 a_YP95 = {:.3}  {}",
        c.n_vd,
        c.class_vd().name()
    );
    let _ = writeln!(
        t,
        "floor `{}` (P): a_XP50 {:.5}, a_YP50 {:.5}, a_ZP50 {:.5}, a_YP95 {:.5}, a_ZP95 {:.5} m/s^2",
        seat.floor, x.p50, y.p50, z.p50, y.p95, z.p95
    );
    let _ = writeln!(
        t,
        "seat pan `{}` (A): a_YA95 {:.5}, a_ZA95 {:.5} m/s^2; seat back `{}` (D): a_XD95 {:.5} m/s^2",
        seat.seat_pan, ay.p95, az.p95, seat.seat_back, d.p95
    );
    let how = match c.percentile {
        model_runtime::comfort::Percentile::Exact => "exact (the law of the 5-s mean square)",
        model_runtime::comfort::Percentile::Bandwidth => "by the statistical bandwidth",
    };
    let _ = writeln!(
        t,
        "Wd on x and y, Wb on z, Wc on the seat back; percentiles of 5-s RMS values {how}."
    );
    t
}
