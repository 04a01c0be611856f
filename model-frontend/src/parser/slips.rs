//! Specific messages for common slips, each recovered where it is so that nothing cascades: a
//! keyword written as a name, a space before a number's exponent (`3.5 e6`), a unit without
//! brackets (`3.5e6 N/m`), a missing `=` (`mass 36000`).

use super::*;

/// Unit symbols recognised after a value written without brackets (a symbol that is also a
/// common parameter name, such as `ks`, is left out).
const UNIT_SYMBOLS: &[&str] = &[
    "kg", "g", "t", "m", "mm", "cm", "km", "s", "ms", "N", "kN", "MN", "Pa", "kPa", "MPa", "GPa",
    "Hz", "kHz", "rad", "mrad", "deg", "J", "W",
];

impl Parser<'_> {
    /// Whether the next token is the first of its line.
    pub(super) fn starts_line(&self) -> bool {
        let Some(prev) = self.pos.checked_sub(1).map(|i| &self.toks[i]) else {
            return true;
        };
        self.source(Span::new(prev.span.end, self.peek().span.start))
            .contains('\n')
    }

    /// The text of a span of this file.
    fn source(&self, span: Span) -> &str {
        let (start, end) = (
            span.start.saturating_sub(self.base),
            span.end.saturating_sub(self.base),
        );
        self.text.get(start..end).unwrap_or("")
    }

    /// Reports the keyword `kw` written as the name of `noun`.
    pub(super) fn keyword_as_name(&mut self, kw: &str, span: Span, noun: &str) {
        self.errors.push(
            Diagnostic::error(
                Code::ReservedName,
                span,
                format!("`{kw}` is a keyword and cannot name {noun}"),
            )
            .with_help(format!("choose another name, such as `{}`", instead_of(kw))),
        );
    }

    /// Reports the keyword `kw` written in an expression.
    pub(super) fn keyword_in_expression(&mut self, kw: &str, span: Span) {
        self.errors.push(
            Diagnostic::error(
                Code::ReservedName,
                span,
                format!("`{kw}` is a keyword and cannot appear in an expression"),
            )
            .with_help(format!(
                "no name may be a keyword: rename what is called `{kw}` (say `{}`) and write that name here",
                instead_of(kw)
            )),
        );
    }

    /// `= EXPR` after `key`; `shown` starts the fixed text (`mass`, `param k`). A missing `=`
    /// before a value on the same line is an error showing the fixed text, and the value is
    /// read as if the `=` were there.
    pub(super) fn eq_value(&mut self, key: &str, shown: &str) -> PResult<Expr> {
        if self.eat_punct('=') {
            let value = self.expr()?;
            self.after_value(value.span);
            return Ok(value);
        }
        if !self.value_follows() {
            return self.fail(&format!("`=` after `{key}`"));
        }
        let at = self.peek().span;
        let value = self.expr()?;
        let fixed = format!("{shown} = {}", self.source(value.span));
        self.errors.push(
            Diagnostic::error(
                Code::UnexpectedToken,
                at,
                format!("expected `=` after `{key}`"),
            )
            .with_help(format!("write `{fixed}`")),
        );
        self.after_value(value.span);
        Ok(value)
    }

    /// Whether a value starts at the next token, on the line of what precedes it.
    fn value_follows(&self) -> bool {
        if self.starts_line() {
            return false;
        }
        match &self.peek().tok {
            Tok::Number(_) | Tok::Punct('(') | Tok::Punct('-') => true,
            Tok::Ident(w) => !is_keyword(w) && !self.next_is_punct('='),
            _ => false,
        }
    }

    /// After the complete value at `value`: an exponent after a space (`3.5 e6`, `2 E+6`) or
    /// a unit without brackets (`N/m`) on its line is reported and skipped.
    pub(super) fn after_value(&mut self, value: Span) {
        if self.starts_line() {
            return;
        }
        let Tok::Ident(word) = self.peek().tok.clone() else {
            return;
        };
        let value = self.source(value).to_string();
        let after_number = matches!(self.toks[self.pos - 1].tok, Tok::Number(_));
        if after_number && self.exponent_follows(&word) {
            let number = self.source(self.toks[self.pos - 1].span).to_string();
            let first = self.bump().span;
            let mut end = first;
            if word.len() == 1 {
                // `E` `+` `6`: the sign and the digits are tokens of their own.
                self.bump();
                end = self.bump().span;
            }
            let exponent: String = self
                .source(first.to(end))
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            self.errors.push(
                Diagnostic::error(
                    Code::UnexpectedToken,
                    first.to(end),
                    format!("a space between the number `{number}` and its exponent `{exponent}`"),
                )
                .with_help(format!(
                    "write the exponent without a space: `{number}{exponent}`"
                )),
            );
        } else if UNIT_SYMBOLS.contains(&word.as_str()) {
            let first = self.bump().span;
            let mut end = first;
            while !self.starts_line() && self.unit_goes_on() {
                end = self.bump().span;
            }
            let unit = self.source(first.to(end)).to_string();
            self.errors.push(
                Diagnostic::error(
                    Code::UnexpectedToken,
                    first.to(end),
                    format!("a unit without brackets: `{unit}`"),
                )
                .with_help(format!("write units in brackets: `{value} [{unit}]`")),
            );
        }
    }

    /// Whether `word`, after a number, is an exponent written apart from it: `e6`, `E12`, or
    /// `e`/`E` before a sign and digits.
    fn exponent_follows(&self, word: &str) -> bool {
        let Some(rest) = word.strip_prefix(['e', 'E']) else {
            return false;
        };
        if !rest.is_empty() {
            return rest.bytes().all(|b| b.is_ascii_digit());
        }
        let at = |i: usize| self.toks.get(self.pos + i).map(|t| &t.tok);
        matches!(at(1), Some(Tok::Punct('+' | '-')))
            && matches!(at(2), Some(Tok::Number(v)) if v.fract() == 0.0)
    }

    /// Whether the next token continues a unit written without brackets (`N s/m`, `kg m^2`).
    fn unit_goes_on(&self) -> bool {
        let prev = &self.toks[self.pos - 1].tok;
        match &self.peek().tok {
            Tok::Ident(w) => UNIT_SYMBOLS.contains(&w.as_str()),
            Tok::Punct('/' | '*' | '^') => true,
            Tok::Punct('-') => *prev == Tok::Punct('^'),
            Tok::Number(_) => matches!(prev, Tok::Punct('^' | '-')),
            _ => false,
        }
    }
}

/// A name to suggest instead of the keyword `kw`.
fn instead_of(kw: &str) -> String {
    match kw {
        "body" => "carbody".to_string(),
        "input" => "wheelset".to_string(),
        "output" => "response".to_string(),
        _ => format!("{kw}1"),
    }
}
