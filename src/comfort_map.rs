//! Comfort maps: EN 12299's mean comfort N_MV over speed, at the floor points and along a
//! body, in three directions (`comfort --speed A:B:STEP`, Python's `Model.comfort_map`).

use model_runtime::comfort::Percentile;
use model_runtime::mean_comfort::{axis, mean_comfort, ComfortClass, MeanComfort, DIRECTIONS};
use model_runtime::mean_profile::{mean_profile, MeanProfile};
use model_runtime::{kmh, track::Track, Model, Prepared, Weighting};
use rayon::prelude::*;
use serde_json::json;

use crate::json::floor_vertical_weighting;
use crate::request::{self, Error};

/// N_MV at one speed.
#[derive(Debug, Clone)]
pub struct MapRow {
    /// The speed (km/h).
    pub speed_kmh: f64,
    /// At the floor points (their percentiles as asked).
    pub floor: Vec<MeanComfort>,
    /// Along the body (the bandwidth's percentiles).
    pub profile: MeanProfile,
}

/// What a map is made of besides the model and its parameters.
#[derive(Debug, Clone, Copy)]
pub struct MapRequest<'a> {
    /// The speeds (km/h), each checked.
    pub speeds_kmh: &'a [f64],
    /// The Wb variant on z is this when it is a Wb, else EN 12299's.
    pub weighting: Weighting,
    /// The body scanned (the first output's when `None`).
    pub body: Option<&'a str>,
    /// Evenly spaced points along it.
    pub points: usize,
    /// How the floor points' percentiles are obtained.
    pub percentile: Percentile,
}

/// N_MV of `model` at `overrides` over the speeds of `r` on `track`, the speeds in parallel;
/// `progress` hears the fraction done.
pub fn comfort_map(
    model: &dyn Model,
    overrides: &[(&str, f64)],
    track: &dyn Track,
    r: &MapRequest,
    progress: &(dyn Fn(f64) + Sync),
) -> Result<Vec<MapRow>, Error> {
    for &s in r.speeds_kmh {
        request::speed_kmh(s)?;
    }
    request::comfort_points(r.points)?;
    let vertical = floor_vertical_weighting(r.weighting);
    let done = std::sync::atomic::AtomicUsize::new(0);
    r.speeds_kmh
        .par_iter()
        .map(|&speed| {
            let v = kmh(speed);
            let p = Prepared::at_speed(model, overrides, v)?;
            let floor = mean_comfort(&p, track, v, vertical, r.percentile)?;
            let profile = mean_profile(&p, r.body, r.points, track, v, vertical)?;
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n as f64 / r.speeds_kmh.len() as f64);
            Ok(MapRow {
                speed_kmh: speed,
                floor,
                profile,
            })
        })
        .collect()
}

/// The map as `comfort --speed A:B:STEP --format json` gives it.
pub fn map_json(
    p_info: &model_runtime::ModelInfo,
    track_text: &str,
    r: &MapRequest,
    rows: &[MapRow],
) -> serde_json::Value {
    let body = rows.first().map(|row| row.profile.body.clone());
    let positions = rows.first().map(|row| row.profile.positions_m.clone());
    let json_rows: Vec<serde_json::Value> = rows
        .iter()
        .map(|row| {
            let mut floor = serde_json::Map::new();
            for m in &row.floor {
                let mut f = json!({"n_mv": m.n_mv, "class": m.class.name(),
                    "position_m": m.point.position_m, "missing": m.missing});
                for (k, d) in DIRECTIONS.iter().enumerate() {
                    f[format!("a_{}p95", axis(*d))] = json!(m.a_p95[k]);
                }
                floor.insert(m.point.name.clone(), f);
            }
            let (x, a, n) = row.profile.worst;
            json!({"speed_kmh": row.speed_kmh, "floor": floor,
                "n_mv_along": row.profile.n_mv,
                "worst": {"position_m": x, "n_mv": n, "class": ComfortClass::of(n).name(),
                          "a_xp95": a[0], "a_yp95": a[1], "a_zp95": a[2]}})
        })
        .collect();
    json!({
        "model": p_info.name,
        "track": track_text,
        "floor_weightings": {"x": "wd", "y": "wd",
                             "z": floor_vertical_weighting(r.weighting).name()},
        "percentile": r.percentile.name(),
        "profile_percentile": "bandwidth",
        "body": body,
        "positions_m": positions,
        "speeds_kmh": r.speeds_kmh,
        "rows": json_rows,
    })
}

/// The map's profile as CSV: one line per speed and position.
pub fn map_csv(rows: &[MapRow]) -> String {
    use crate::output::sig;
    use std::fmt::Write as _;
    let mut t = "speed_kmh,position_m,n_mv,a_xp95_m_s2,a_yp95_m_s2,a_zp95_m_s2\n".to_string();
    for row in rows {
        let f = &row.profile;
        for (x, (a, n)) in f.positions_m.iter().zip(f.a_p95.iter().zip(&f.n_mv)) {
            let _ = writeln!(
                t,
                "{},{x},{},{},{},{}",
                row.speed_kmh,
                sig(*n),
                sig(a[0]),
                sig(a[1]),
                sig(a[2])
            );
        }
    }
    t
}
