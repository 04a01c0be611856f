//! A measured track profile: distance against the track's channels, read from a text file,
//! for a time-domain run on the track as it is (`railvib simulate --track-profile`) and for
//! the spectrum of its irregularities (`railvib psd --from-profile`).
//!
//! Format: `#` starts a comment; the first other line is the header, every column named with
//! its unit in brackets; then one row per line, values separated by commas, semicolons or
//! white space:
//!
//! ```text
//! # line 4, km 12.0-13.2, irregularities (wavelengths 1-70 m)
//! distance [m], left [mm], right [mm], alignment [mm]
//! 12000.00, 0.52, 0.31, -0.8
//! 12000.25, 0.49, 0.35, -0.7
//! ```
//!
//! Columns: `distance [m|km]` first, strictly increasing (any spacing); then the vertical
//! level as `level [m|cm|mm]`, or the two rails' heights as `left` and `right` (the level is
//! their mean, the cross-level angle their difference over [`RAIL_BASE`]); the cross-level
//! angle as `cross-level [rad|mrad]` (beside `level`); the alignment as `alignment [m|cm|mm]`
//! (positive left). Between rows the profile is linear.

use model_frontend::Channel;

/// The distance between the rails' centres (m) over which a cross-level is measured for
/// standard gauge (1500 mm, EN 13848-1): the cross-level angle of `left` and `right` heights
/// is `(left - right) / RAIL_BASE`.
pub const RAIL_BASE: f64 = 1.5;
/// The most rows a profile file may have: 4 million (1000 km at 25 cm).
pub const MAX_PROFILE_ROWS: usize = 4_000_000;
/// The largest profile file read (bytes): 256 MiB.
pub const MAX_PROFILE_FILE_BYTES: usize = 256 << 20;

/// A measured profile: distance (m) and each channel it has (m, or rad for the cross-level).
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    name: String,
    distance: Vec<f64>,
    /// One series per channel, in [`Channel::ALL`] order, when the file has it.
    series: [Option<Vec<f64>>; 3],
}

/// Why a profile could not be read: where and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.render())]
pub struct ProfileError {
    /// Line number, 1-based (0 for the file as a whole).
    pub line: usize,
    /// Column (1-based character) of the offending field, 0 for the whole line.
    pub column: usize,
    /// The offending line.
    pub text: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl ProfileError {
    fn render(&self) -> String {
        match (self.line, self.column) {
            (0, _) => self.message.clone(),
            (l, 0) => format!("line {l}: {}\n  | {}", self.message, self.text),
            (l, c) => format!("line {l}, column {c}: {}\n  | {}", self.message, self.text),
        }
    }
}

/// What a header column holds.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Column {
    Distance,
    Level,
    Left,
    Right,
    CrossLevel,
    Alignment,
}

const COLUMNS: &str = "`distance [m|km]`, then `level [m|cm|mm]` or `left` and `right` \
    [m|cm|mm], `cross-level [rad|mrad]`, `alignment [m|cm|mm]`";

/// The column `name [unit]` and the factor to SI, or what is wrong with it.
fn column(name: &str, unit: &str) -> Result<(Column, f64), String> {
    let column = match name {
        "distance" => Column::Distance,
        "level" => Column::Level,
        "left" => Column::Left,
        "right" => Column::Right,
        "cross-level" => Column::CrossLevel,
        "alignment" => Column::Alignment,
        _ => return Err(format!("`{name}` is no column: expected {COLUMNS}")),
    };
    let scale = match (column, unit) {
        (Column::Distance, "m") => 1.0,
        (Column::Distance, "km") => 1e3,
        (Column::CrossLevel, "rad") => 1.0,
        (Column::CrossLevel, "mrad") => 1e-3,
        (Column::Distance | Column::CrossLevel, _) => {
            let allowed = if column == Column::Distance {
                "m or km"
            } else {
                "rad or mrad"
            };
            return Err(format!("`{name} [{unit}]`: the unit is {allowed}"));
        }
        (_, "m") => 1.0,
        (_, "cm") => 1e-2,
        (_, "mm") => 1e-3,
        _ => return Err(format!("`{name} [{unit}]`: the unit is m, cm or mm")),
    };
    Ok((column, scale))
}

/// A header column: where it starts (1-based), what it holds, its factor to SI.
type HeaderColumn = (usize, Column, f64);

/// The header's columns, `name [unit]` each; an error is where and what.
fn header(text: &str) -> Result<Vec<HeaderColumn>, (usize, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    let mut at = 1;
    loop {
        let skip = rest.len() - rest.trim_start_matches([',', ';', ' ', '\t']).len();
        rest = &rest[skip..];
        at += skip;
        if rest.is_empty() {
            return Ok(out);
        }
        let Some(open) = rest.find('[') else {
            return Err((at, format!("`{rest}` has no unit: expected {COLUMNS}")));
        };
        let Some(close) = rest[open..].find(']').map(|c| open + c) else {
            return Err((at, format!("`{rest}`: the unit's `]` is missing")));
        };
        let (name, unit) = (rest[..open].trim(), rest[open + 1..close].trim());
        let (c, scale) = column(name, unit).map_err(|m| (at, m))?;
        if out.iter().any(|(_, d, _)| *d == c) {
            return Err((at, format!("the column `{name}` is given twice")));
        }
        out.push((at, c, scale));
        rest = &rest[close + 1..];
        at += close + 1;
    }
}

/// The cells of a row with the 1-based column where each starts.
fn cells(line: &str) -> impl Iterator<Item = (usize, &str)> {
    let mut start = None;
    let mut out = Vec::new();
    for (i, ch) in line
        .char_indices()
        .chain(std::iter::once((line.len(), ' ')))
    {
        let separator = ch == ',' || ch == ';' || ch.is_whitespace();
        match (separator, start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                out.push((line[..s].chars().count() + 1, &line[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    out.into_iter()
}

impl MeasuredProfile {
    /// Reads a profile from `text`; `name` (its file) describes it in reports.
    pub fn parse(name: &str, text: &str) -> Result<Self, ProfileError> {
        let err = |line: usize, column: usize, text: &str, message: String| ProfileError {
            line,
            column,
            text: text.to_string(),
            message,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l, l.split('#').next().unwrap_or("")))
            .filter(|(_, _, content)| !content.trim().is_empty());
        let Some((hline, htext, hcontent)) = lines.next() else {
            return Err(err(
                0,
                0,
                "",
                format!("the profile is empty: expected {COLUMNS}"),
            ));
        };
        let cols = header(hcontent).map_err(|(c, m)| err(hline, c, htext, m))?;
        let kinds: Vec<Column> = cols.iter().map(|c| c.1).collect();
        let has = |c: Column| kinds.contains(&c);
        let whole = |m: &str| err(hline, 0, htext, m.to_string());
        if kinds.first() != Some(&Column::Distance) {
            return Err(whole("the first column is `distance [m]` (or [km])"));
        }
        if has(Column::Left) != has(Column::Right) {
            return Err(whole("`left` and `right` come together"));
        }
        if has(Column::Left) && (has(Column::Level) || has(Column::CrossLevel)) {
            return Err(whole(
                "`left` and `right` give the level and the cross-level: no `level` or \
                 `cross-level` beside them",
            ));
        }
        if kinds.len() < 2 {
            return Err(whole(&format!("no channel beside the distance: {COLUMNS}")));
        }
        let mut values: Vec<Vec<f64>> = vec![Vec::new(); cols.len()];
        for (line, text, content) in lines {
            if values[0].len() == MAX_PROFILE_ROWS {
                return Err(err(
                    line,
                    0,
                    text,
                    format!("the profile has more than {MAX_PROFILE_ROWS} rows"),
                ));
            }
            let mut n = 0;
            for (k, (at, cell)) in cells(content).enumerate() {
                let Some(&(_, _, scale)) = cols.get(k) else {
                    return Err(err(
                        line,
                        at,
                        text,
                        format!("a row has {} values, as the header", cols.len()),
                    ));
                };
                let x: f64 = cell
                    .parse()
                    .ok()
                    .filter(|x: &f64| x.is_finite())
                    .ok_or_else(|| {
                        err(line, at, text, format!("`{cell}` is not a finite number"))
                    })?;
                let x = x * scale;
                if k == 0 && values[0].last().is_some_and(|&prev| x <= prev) {
                    return Err(err(
                        line,
                        at,
                        text,
                        "the distance must increase from row to row".into(),
                    ));
                }
                values[k].push(x);
                n += 1;
            }
            if n != cols.len() {
                return Err(err(
                    line,
                    0,
                    text,
                    format!(
                        "a row has {} values, as the header; this one has {n}",
                        cols.len()
                    ),
                ));
            }
        }
        if values[0].len() < 2 {
            return Err(err(0, 0, "", "the profile needs at least two rows".into()));
        }
        let take = |c: Column| {
            kinds
                .iter()
                .position(|&k| k == c)
                .map(|i| values[i].clone())
        };
        let (level, cross) = match (take(Column::Left), take(Column::Right)) {
            (Some(l), Some(r)) => (
                Some(l.iter().zip(&r).map(|(a, b)| 0.5 * (a + b)).collect()),
                Some(l.iter().zip(&r).map(|(a, b)| (a - b) / RAIL_BASE).collect()),
            ),
            _ => (take(Column::Level), take(Column::CrossLevel)),
        };
        let alignment = take(Column::Alignment);
        Ok(MeasuredProfile {
            name: name.to_string(),
            distance: values.swap_remove(0),
            series: [level, cross, alignment],
        })
    }

    /// The file it was read from.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Distance of the first and last rows (m).
    pub fn extent(&self) -> (f64, f64) {
        (self.distance[0], self.distance[self.distance.len() - 1])
    }

    /// The rows.
    pub fn rows(&self) -> usize {
        self.distance.len()
    }

    /// Whether the file has `channel`.
    pub fn has(&self, channel: Channel) -> bool {
        self.series(channel).is_some()
    }

    fn series(&self, channel: Channel) -> Option<&[f64]> {
        let k = Channel::ALL.iter().position(|&c| c == channel)?;
        self.series[k].as_deref()
    }

    /// The header column that would give `channel` (for messages).
    pub fn column_for(channel: Channel) -> &'static str {
        match channel {
            Channel::Vertical => "`level [mm]` (or `left` and `right`)",
            Channel::CrossLevel => "`cross-level [mrad]` (or `left` and `right`)",
            Channel::Alignment => "`alignment [mm]`",
        }
    }

    /// `channel`'s value and slope (per m) at distance `x`, linear between rows; before the
    /// first row the first value, level, and after the last the last (`None` when the file
    /// has no such channel).
    pub fn at(&self, channel: Channel, x: f64) -> Option<(f64, f64)> {
        let z = self.series(channel)?;
        let d = &self.distance;
        let i = d.partition_point(|&p| p <= x);
        Some(if i == 0 {
            (z[0], 0.0)
        } else if i == d.len() {
            (z[i - 1], 0.0)
        } else {
            let slope = (z[i] - z[i - 1]) / (d[i] - d[i - 1]);
            (z[i - 1] + slope * (x - d[i - 1]), slope)
        })
    }

    /// A short description: `measured profile FILE (N rows, X0-X1 m)`.
    pub fn describe(&self) -> String {
        let (a, b) = self.extent();
        format!(
            "measured profile `{}` ({} rows, {a}-{b} m)",
            self.name,
            self.rows()
        )
    }

    /// `channel` resampled at `dx` (m) from the first row on, for a spectrum.
    pub fn resampled(&self, channel: Channel, dx: f64) -> Option<Vec<f64>> {
        let (a, b) = self.extent();
        let n = ((b - a) / dx).floor() as usize + 1;
        (0..n)
            .map(|i| self.at(channel, a + i as f64 * dx).map(|p| p.0))
            .collect()
    }

    /// The mean spacing of the rows (m).
    pub fn mean_spacing(&self) -> f64 {
        let (a, b) = self.extent();
        (b - a) / (self.rows() - 1) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn located(text: &str) -> (usize, usize, String) {
        let e = MeasuredProfile::parse("p.csv", text).unwrap_err();
        (e.line, e.column, e.message)
    }

    #[test]
    fn units_rails_and_interpolation() {
        let p = MeasuredProfile::parse(
            "p",
            "# a comment\ndistance [km]; left [mm]; right [mm]\n0.0 1 -1\n0.001 3 1\n",
        )
        .unwrap();
        assert_eq!(p.extent(), (0.0, 1.0));
        // Level: the rails' mean; cross-level: their difference over 1.5 m.
        let (z, s) = p.at(Channel::Vertical, 0.25).unwrap();
        assert!((z - 0.5e-3).abs() < 1e-15 && (s - 2e-3).abs() < 1e-15);
        let (c, _) = p.at(Channel::CrossLevel, 0.0).unwrap();
        assert!((c - 2e-3 / 1.5).abs() < 1e-15);
        // Level before and after the rows.
        assert_eq!(p.at(Channel::Vertical, -5.0), Some((0.0, 0.0)));
        assert_eq!(p.at(Channel::Vertical, 9.0), Some((2e-3, 0.0)));
        assert!(!p.has(Channel::Alignment));
    }

    #[test]
    fn malformed_files_are_located() {
        assert_eq!(located("").0, 0);
        let (l, c, m) = located("distance [m], level [in]\n");
        assert_eq!((l, c), (1, 15), "{m}");
        assert!(m.contains("m, cm or mm"), "{m}");
        let (l, c, m) = located("distance [m], height [mm]\n");
        assert_eq!((l, c), (1, 15));
        assert!(m.contains("no column"), "{m}");
        let (l, c, m) = located("distance [m], level [mm]\n0, 1\n1, x1\n");
        assert_eq!((l, c), (3, 4), "{m}");
        let (l, _, m) = located("distance [m], level [mm]\n0, 1\n0, 2\n");
        assert_eq!(l, 3);
        assert!(m.contains("increase"), "{m}");
        let (l, c, _) = located("distance [m], level [mm]\n0, 1\n1, 2, 3\n");
        assert_eq!((l, c), (3, 7));
        let (l, _, m) = located("distance [m], level [mm]\n0, 1\n1\n");
        assert!(l == 3 && m.contains("this one has 1"), "{m}");
        assert!(located("distance [m], left [mm]\n0 1\n1 2\n")
            .2
            .contains("together"));
        assert!(located("level [mm], distance [m]\n")
            .2
            .contains("first column"));
        assert!(located("distance [m], level [mm]\n0 1\n")
            .2
            .contains("two rows"));
        assert!(located("distance [m], level [mm]\n0 nan\n")
            .2
            .contains("finite"));
        assert!(located("distance [m] level [mm] level [m]\n")
            .2
            .contains("twice"));
        assert!(located("distance [m], level [mm\n").2.contains("`]`"));
    }
}
