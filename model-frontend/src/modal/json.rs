//! A modal table as JSON: an array of flat objects, one a mode and node, with the table's
//! columns as keys and numbers as values ([`super::table`]):
//!
//! ```text
//! [{"mode": 7, "frequency_hz": 8.0, "modal_mass": 0, "node": 1,
//!   "x": 0.5, "y": 0.0, "z": 1.2, "ux": 0.0, "uy": 0.0, "uz": 1.0}, ..]
//! ```
//!
//! Every object has the first one's keys (in any order). Only this shape of JSON is read.

use super::table::from_rows;
use super::{ModalError, Modes};

/// Reads a modal table written as JSON.
pub fn parse(text: &str) -> Result<Modes, ModalError> {
    let mut p = Reader {
        text: text.as_bytes(),
        pos: 0,
        line: 1,
    };
    p.space();
    p.expect(b'[', "`[`, the array of rows")?;
    let mut rows: Vec<(usize, Vec<(String, String)>)> = Vec::new();
    p.space();
    if p.peek() == Some(b']') {
        return Err(p.err("an empty array: expected the rows, one object a mode and node"));
    }
    loop {
        p.space();
        let line = p.line;
        rows.push((line, p.object()?));
        if rows.len() > super::table::MAX_ROWS {
            return Err(p.err(format!("more than {} rows", super::table::MAX_ROWS)));
        }
        p.space();
        match p.next() {
            Some(b',') => continue,
            Some(b']') => break,
            _ => return Err(p.err("`,` or `]` after a row")),
        }
    }
    p.space();
    if p.pos < p.text.len() {
        return Err(p.err("nothing after the array"));
    }
    let (hline, first) = &rows[0];
    let names: Vec<String> = first.iter().map(|(k, _)| k.clone()).collect();
    let ordered = rows.iter().map(|(line, row)| {
        let mut cells = Vec::with_capacity(names.len());
        for n in &names {
            match row.iter().find(|(k, _)| k == n) {
                Some((_, v)) => cells.push(v.clone()),
                None => {
                    return Err(ModalError {
                        line: *line,
                        message: format!("this row has no `{n}`, as the first row has"),
                    })
                }
            }
        }
        if row.len() != names.len() {
            return Err(ModalError {
                line: *line,
                message: format!("this row has {} keys, the first {}", row.len(), names.len()),
            });
        }
        Ok((*line, cells))
    });
    from_rows(*hline, &names, ordered)
}

struct Reader<'a> {
    text: &'a [u8],
    pos: usize,
    line: usize,
}

impl Reader<'_> {
    fn err(&self, message: impl Into<String>) -> ModalError {
        ModalError {
            line: self.line,
            message: message.into(),
        }
    }

    fn peek(&self) -> Option<u8> {
        self.text.get(self.pos).copied()
    }

    fn next(&mut self) -> Option<u8> {
        let c = self.peek()?;
        self.pos += 1;
        if c == b'\n' {
            self.line += 1;
        }
        Some(c)
    }

    fn space(&mut self) {
        while self.peek().is_some_and(|c| c.is_ascii_whitespace()) {
            self.next();
        }
    }

    fn expect(&mut self, c: u8, what: &str) -> Result<(), ModalError> {
        self.space();
        if self.next() == Some(c) {
            Ok(())
        } else {
            Err(self.err(format!("expected {what}")))
        }
    }

    /// `{"key": number, ..}`.
    fn object(&mut self) -> Result<Vec<(String, String)>, ModalError> {
        self.expect(b'{', "`{`, a row")?;
        let mut out = Vec::new();
        loop {
            self.space();
            let key = self.key()?;
            self.expect(b':', "`:` after a key")?;
            self.space();
            let start = self.pos;
            while self
                .peek()
                .is_some_and(|c| c.is_ascii_digit() || b"+-.eE".contains(&c))
            {
                self.next();
            }
            if start == self.pos {
                return Err(self.err(format!("`{key}`: expected a number")));
            }
            let number = String::from_utf8_lossy(&self.text[start..self.pos]).into_owned();
            out.push((key, number));
            self.space();
            match self.next() {
                Some(b',') => continue,
                Some(b'}') => return Ok(out),
                _ => return Err(self.err("`,` or `}` after a value")),
            }
        }
    }

    /// A key: a string without escapes.
    fn key(&mut self) -> Result<String, ModalError> {
        if self.next() != Some(b'"') {
            return Err(self.err("expected a key in double quotes"));
        }
        let start = self.pos;
        while let Some(c) = self.next() {
            match c {
                b'"' => {
                    return Ok(String::from_utf8_lossy(&self.text[start..self.pos - 1]).into_owned())
                }
                b'\\' | b'\n' => break,
                _ => {}
            }
        }
        Err(self.err("a key not closed on its line, or with an escape"))
    }
}
