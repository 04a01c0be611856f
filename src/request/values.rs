//! The values of a request, checked: numbers, speeds, track spectra, the PSD grid, the
//! simulated length and the comfort scan.

use model_runtime::track::WhiteAcceleration;
use model_runtime::{OreB176, TrackChannels, TrackSpectrum};

use super::{Arg, Error};

/// A finite number, or a usage error naming `what`.
pub fn number(text: &str, what: &str) -> Result<f64, Error> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::usage(format!(
            "{what}: `{text}` is not a finite number"
        ))),
    }
}

/// The slowest speed accepted (km/h): the runtime's limit.
pub const MIN_KMH: f64 = model_runtime::error::MIN_SPEED * 3.6;
/// The fastest speed accepted (km/h): the runtime's limit.
pub const MAX_KMH: f64 = model_runtime::error::MAX_SPEED * 3.6;

/// A speed in km/h, which must be positive.
pub fn speed_kmh(v: f64) -> Result<f64, Error> {
    // The bounds as shown (0.036 and 1080 km/h) are allowed, whatever their rounding in m/s.
    let (lo, hi) = ((MIN_KMH * 1e9).round() / 1e9, (MAX_KMH * 1e9).round() / 1e9);
    if v >= lo && v <= hi {
        Ok(v.clamp(MIN_KMH, MAX_KMH))
    } else if v > 0.0 {
        Err(Error::usage(format!(
            "speed {} km/h: outside the railway speeds railvib analyses, {lo} to {hi} km/h",
            show(v)
        )))
    } else {
        Err(Error::usage(format!(
            "speed {} km/h: the speed must be positive, from {lo} to {hi} km/h",
            show(v)
        )))
    }
}

/// A stability margin, `critical_speed >= KMH`: the least critical speed in km/h.
pub fn stability_margin(text: &str) -> Result<f64, Error> {
    let bad = || {
        Error::usage(format!(
            "constraint `{text}`: expected \"critical_speed >= KMH\", e.g. \"critical_speed >= 250\""
        ))
    };
    let (name, value) = text.split_once(">=").ok_or_else(bad)?;
    if name.trim() != "critical_speed" {
        return Err(bad());
    }
    speed_kmh(number(value, "constraint")?)
}

/// A number for a message: plain when moderate, scientific when tiny or huge.
pub fn show(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A track by name: a preset (ORE B176's with its three channels, the others vertical
/// only), or the vertical level alone as `A=<value>` for an explicit ORE B176 roughness
/// (m rad) or `white-acceleration:A=<value>` (rad^3/m).
pub fn track(text: &str) -> Result<TrackChannels, Error> {
    if let Ok(t) = TrackChannels::preset(text) {
        return Ok(t);
    }
    vertical_track(text).map(TrackChannels::vertical_only)
}

/// The vertical level of [`track`]'s forms.
fn vertical_track(text: &str) -> Result<Box<dyn TrackSpectrum>, Error> {
    if let Some(t) = model_runtime::track::preset(text) {
        return Ok(t);
    }
    if let Some(a) = text.strip_prefix("A=") {
        let a = number(a, "track roughness A")?;
        if a > 0.0 {
            return Ok(Box::new(OreB176::new(a)));
        }
    }
    let white = text
        .strip_prefix(WhiteAcceleration::NAME)
        .and_then(|rest| rest.strip_prefix(":A="));
    if let Some(a) = white {
        let a = number(a, "white-acceleration level A")?;
        if a > 0.0 && a.is_finite() {
            return Ok(Box::new(WhiteAcceleration { a }));
        }
        return Err(Error::usage(format!(
            "white-acceleration level A = {a}: must be positive (rad^3/m)"
        )));
    }
    let names = model_runtime::track::preset_names();
    let hint =
        did_you_mean(text, &names).map_or(String::new(), |n| format!(" (did you mean `{n}`?)"));
    Err(Error::usage(format!(
        "unknown track `{text}`{hint}: use {}, A=<roughness in m rad> (ORE B176 form) or \
         {}:A=<level in rad^3/m>",
        names.join(", "),
        WhiteAcceleration::NAME
    )))
}

/// The one of `candidates` close to `name` (a slip of the keyboard), if one is.
pub fn did_you_mean<S: AsRef<str>>(name: &str, candidates: &[S]) -> Option<String> {
    let close = model_frontend::suggest::closest(name, candidates.iter().map(AsRef::as_ref));
    close.map(str::to_string)
}

/// The PSD's frequency grid `0, df, .., fmax` (Hz), checked.
pub fn frequencies(fmax: f64, df: f64) -> Result<Vec<f64>, Error> {
    let top = model_runtime::rms::MAX_BAND_HZ;
    if !(fmax > 0.0 && fmax <= top && df >= 1e-6 && df <= fmax && fmax / df <= 1e6) {
        return Err(Error::OutOfRange {
            values: vec![(Arg::Fmax, show(fmax)), (Arg::Df, show(df))],
            need: format!("need 0 < fmax <= {top} Hz, 1e-6 Hz <= df <= fmax, at most 1e6 points"),
        });
    }
    let n = (fmax / df + 1e-9).floor() as usize;
    Ok((0..=n).map(|i| i as f64 * df).collect())
}

/// The recorded track length of a simulation (m): positive and at most 1e7.
pub fn track_length(length: f64) -> Result<(), Error> {
    if length.is_finite() && length > 0.0 && length <= 1e7 {
        return Ok(());
    }
    Err(Error::OutOfRange {
        values: vec![(Arg::Length, format!("{length}"))],
        need: "a positive track length in metres, at most 1e7".into(),
    })
}

/// The points of a comfort scan along a body: 3 to 10000.
pub fn comfort_points(points: usize) -> Result<(), Error> {
    if (3..=10_000).contains(&points) {
        return Ok(());
    }
    Err(Error::OutOfRange {
        values: vec![(Arg::Points, points.to_string())],
        need: "between 3 and 10000 points along the body".into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tracks_and_limits() {
        assert!(track("A=1e-6").is_ok());
        assert!(track("fra-4").is_ok() && track("china-hsr").is_ok());
        assert!(track("white-acceleration:A=1e-7").is_ok());
        assert!(track("white-acceleration:A=-1").is_err_and(|e| e.is_usage()));
        assert!(track("white-acceleration").is_err_and(|e| e.is_usage()));
        assert!(track("bumpy").is_err_and(|e| e.is_usage() && e.to_string().contains("fra-6")));
        let e = track_length(-3.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "length_m -3: a positive track length in metres, at most 1e7"
        );
        let e = frequencies(-1.0, 0.01).unwrap_err();
        assert!(
            e.to_string().starts_with("fmax -1, df 0.01: need 0 < fmax"),
            "{e}"
        );
        assert!(comfort_points(2).is_err_and(|e| e.is_usage()));
        assert_eq!(frequencies(1.0, 0.5).unwrap(), [0.0, 0.5, 1.0]);
    }
}
