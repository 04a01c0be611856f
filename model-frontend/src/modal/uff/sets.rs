//! A Universal File's data sets: each between two lines reading `-1`, its number on the line
//! after the first. Lines are found by offset; a line's number is counted only for an error.

use crate::modal::{fields, ModalError};

/// Where a line starts: the file and the line's offset in it.
#[derive(Debug, Clone, Copy)]
pub(super) struct At<'a> {
    text: &'a str,
    offset: usize,
}

impl At<'_> {
    /// The line's number, 1-based.
    pub fn line(self) -> usize {
        1 + self.text.as_bytes()[..self.offset]
            .iter()
            .filter(|&&c| c == b'\n')
            .count()
    }

    /// An error on this line.
    pub fn err(self, message: impl Into<String>) -> ModalError {
        ModalError {
            line: self.line(),
            message: message.into(),
        }
    }
}

/// The first `N` numbers of the line at `at`.
pub(super) fn numbers<const N: usize>(
    at: At,
    text: &str,
    what: &str,
) -> Result<[f64; N], ModalError> {
    let mut out = [0.0; N];
    let mut split = fields::split(text);
    for (k, slot) in out.iter_mut().enumerate() {
        let Some(f) = split.next() else {
            return Err(at.err(format!("{what}: expected {N} numbers, found {k}")));
        };
        *slot = fields::number(f)
            .ok_or_else(|| at.err(format!("{what}: `{f}` is not a finite number")))?;
    }
    Ok(out)
}

/// A whole number field.
pub(super) fn integer(at: At, x: f64, what: &str) -> Result<i64, ModalError> {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        Ok(x as i64)
    } else {
        Err(at.err(format!("{what}: `{x}` is not a whole number")))
    }
}

/// The line's first field as a whole number (a label).
pub(super) fn label(at: At, text: &str, what: &str) -> Result<i64, ModalError> {
    match fields::split(text).next().map(str::parse::<i64>) {
        Some(Ok(l)) => Ok(l),
        _ => integer(at, numbers::<1>(at, text, what)?[0], "the node label"),
    }
}

/// One data set: its number, where its number's line is, and its lines after that up to its
/// closing `-1`.
pub(super) struct DataSet<'a> {
    pub number: i64,
    pub at: At<'a>,
    text: &'a str,
    body: (usize, usize),
}

impl<'a> DataSet<'a> {
    /// The body's lines, each with where it is.
    pub fn lines(&self) -> impl Iterator<Item = (At<'a>, &'a str)> {
        let text = self.text;
        let (start, end) = self.body;
        text[start..end].split_terminator('\n').map(move |l| {
            let offset = l.as_ptr() as usize - text.as_ptr() as usize;
            (At { text, offset }, l.strip_suffix('\r').unwrap_or(l))
        })
    }
}

/// Whether a line is a data set's delimiter, `-1` in columns 1-6.
fn is_delimiter(line: &str) -> bool {
    // Most short lines are node labels: no `-`.
    line.len() <= 12 && line.as_bytes().contains(&b'-') && line.trim() == "-1"
}

/// The line that starts at `pos`, and where the next starts.
fn line_at(text: &str, pos: usize) -> (&str, usize) {
    match text[pos..].find('\n') {
        Some(k) => (&text[pos..pos + k], pos + k + 1),
        None => (&text[pos..], text.len()),
    }
}

/// The data sets of `text`.
pub(super) fn data_sets(text: &str) -> Result<Vec<DataSet<'_>>, ModalError> {
    let at = |offset| At { text, offset };
    let mut out = Vec::new();
    let mut pos = 0;
    loop {
        // Blank lines between data sets are allowed.
        let (mut first, mut next) = line_at(text, pos);
        while first.trim().is_empty() {
            if next >= text.len() {
                return Ok(out);
            }
            pos = next;
            (first, next) = line_at(text, pos);
        }
        if !is_delimiter(first) {
            return Err(at(pos).err(format!(
                "expected `-1`, a data set's start, found `{}`",
                first.trim()
            )));
        }
        if next >= text.len() {
            return Err(at(0).err("the file ends after a data set's `-1`"));
        }
        let (ntext, body_start) = line_at(text, next);
        let number = ntext
            .split_whitespace()
            .next()
            .and_then(|f| f.parse::<i64>().ok())
            .ok_or_else(|| {
                at(next).err(format!(
                    "expected a data set's number, found `{}`",
                    ntext.trim()
                ))
            })?;
        let mut p = body_start;
        let close = loop {
            if p >= text.len() {
                let line = at(next).line();
                return Err(ModalError {
                    line: 0,
                    message: format!(
                        "data set {number} (line {line}) is not closed by a `-1` line"
                    ),
                });
            }
            let (l, after) = line_at(text, p);
            if is_delimiter(l) {
                break (p, after);
            }
            p = after;
        };
        out.push(DataSet {
            number,
            at: at(next),
            text,
            body: (body_start.min(text.len()), close.0),
        });
        pos = close.1;
        if pos >= text.len() {
            return Ok(out);
        }
    }
}
