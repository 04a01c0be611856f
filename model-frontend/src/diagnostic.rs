//! Diagnostics: source spans, error and warning messages with help, and their caret rendering.

use std::fmt;

use crate::codes::{Code, Severity};
use crate::source::SourceMap;

/// A byte range in a source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Span {
    /// First byte.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Self {
        Span { start, end }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }
}

/// A second place an error involves, with what it is (rendered `::: file:line:col`, `-`).
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// Where.
    pub span: Span,
    /// What is there.
    pub message: String,
}

/// One error or warning found in a DSL file.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// Its kind, explained by `railvib explain CODE`.
    pub code: Code,
    /// An error, or a warning (its code's severity unless denied: [`Diagnostic::denied`]).
    pub severity: Severity,
    /// What is wrong.
    pub message: String,
    /// Where.
    pub span: Span,
    /// What would be valid instead.
    pub help: Option<String>,
    /// Other places involved (a first declaration, an opening delimiter).
    pub labels: Vec<Label>,
    /// Further facts (`= note:` lines), such as the names that would be valid.
    pub notes: Vec<String>,
    /// The replacement most likely meant ("did you mean"), for editors.
    pub suggestion: Option<String>,
}

impl Diagnostic {
    /// An error of kind `code` at `span`.
    pub fn error(code: Code, span: Span, message: impl Into<String>) -> Self {
        Self::new(code, Severity::Error, span, message.into())
    }

    /// A warning of kind `code` (a `W` code) at `span`.
    pub fn warning(code: Code, span: Span, message: impl Into<String>) -> Self {
        Self::new(code, Severity::Warning, span, message.into())
    }

    fn new(code: Code, severity: Severity, span: Span, message: String) -> Self {
        Diagnostic {
            code,
            severity,
            message,
            span,
            help: None,
            labels: Vec::new(),
            notes: Vec::new(),
            suggestion: None,
        }
    }

    /// A warning made an error by `--deny warnings`, which a note says.
    pub fn denied(mut self) -> Self {
        if self.severity == Severity::Warning {
            self.severity = Severity::Error;
            self.notes
                .push("`--deny warnings` makes every warning an error".to_string());
        }
        self
    }

    /// Adds a secondary label: another place the error involves.
    pub fn with_label(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    /// Adds a help line saying what would be valid.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }

    /// Adds a note.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// For `name`, which is none of `candidates`: when one is close
    /// ([`crate::suggest::closest`]), the help "did you mean `X`?" with `listed` (the valid
    /// names, said in full) kept as a note if the list is short; otherwise `listed` is the
    /// help.
    pub fn suggesting(
        mut self,
        name: &str,
        candidates: &[&str],
        listed: impl Into<String>,
    ) -> Self {
        let listed = listed.into();
        match crate::suggest::closest(name, candidates.iter().copied()) {
            Some(best) => {
                self.help = Some(format!("did you mean `{best}`?"));
                self.suggestion = Some(best.to_string());
                if candidates.len() <= crate::suggest::SHORT_LIST {
                    self.notes.push(listed);
                }
            }
            None => self.help = Some(listed),
        }
        self
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = floor_char_boundary(text, offset.min(text.len()));
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = text[line_start..offset].chars().count() + 1;
    (line, col)
}

fn floor_char_boundary(text: &str, mut offset: usize) -> usize {
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    offset
}

/// All errors of one model (its file and every file it extends), or all its warnings,
/// rendered together.
#[derive(Debug, Clone)]
pub struct Diagnostics {
    /// The files read, to quote the offending lines.
    pub sources: SourceMap,
    /// The diagnostics, in source order: the errors of a model refused, or the warnings of
    /// one checked ([`crate::CheckedModel::warnings`]).
    pub errors: Vec<Diagnostic>,
}

impl Diagnostics {
    /// The errors of one file.
    pub fn single(file: &str, text: &str, errors: Vec<Diagnostic>) -> Self {
        Diagnostics {
            sources: SourceMap::single(file, text),
            errors,
        }
    }

    /// The name of the file checked.
    pub fn file(&self) -> &str {
        self.sources.files().first().map_or("", |f| f.name.as_str())
    }

    /// `file:line:col: error[E0015]: message` (rustc's short form), then the offending line
    /// with a caret, the labels, notes, help and the chain of instances: the form used inside
    /// `compile_error!`, which has no location of its own in the DSL file.
    pub fn render_short(&self, d: &Diagnostic) -> String {
        let full = self.render(d);
        let snippet: Vec<&str> = full.lines().skip(2).collect();
        format!(
            "{}: {}[{}]: {}\n{}",
            self.location(d),
            d.severity.as_str(),
            d.code,
            d.message,
            snippet.join("\n")
        )
    }

    /// Renders one diagnostic: message, `file:line:col`, the line with a caret, help, and for
    /// an item of an assembly the instances it was reached by, innermost first.
    pub fn render(&self, d: &Diagnostic) -> String {
        self.render_styled(d, Style::Plain)
    }

    /// [`Diagnostics::render`] in `style`: with [`Style::Colour`], the ANSI colours of
    /// rustc (an error and its carets red, a warning's yellow, the gutter and secondary
    /// labels blue, bold).
    pub fn render_styled(&self, d: &Diagnostic, style: Style) -> String {
        let paint = |code: &str, text: &str| style.paint(code, text);
        let (blue, bold) = ("1;34", "1");
        // Red for an error, yellow for a warning.
        let accent = match d.severity {
            Severity::Error => "1;31",
            Severity::Warning => "1;33",
        };
        let heading = format!("{}[{}]", d.severity.as_str(), d.code);
        let Some(main) = self.snippet(d.span) else {
            return format!("{}: {}\n", paint(accent, &heading), paint(bold, &d.message));
        };
        // Secondary labels widen the gutter to their own line numbers.
        let placed: Vec<(&Label, Snippet)> = d
            .labels
            .iter()
            .filter_map(|l| self.snippet(l.span).map(|s| (l, s)))
            .collect();
        let gutter = placed
            .iter()
            .map(|(_, s)| s.line)
            .fold(main.line, usize::max)
            .to_string()
            .len();
        let pad = " ".repeat(gutter);
        let bar = paint(blue, "|");
        let number = |line: usize| paint(blue, &format!("{line:>gutter$}"));
        let mut out = format!(
            "{}: {}\n{pad}{} {}:{}:{}\n{pad} {bar}\n{} {bar} {}\n{pad} {bar} {}{}\n",
            paint(accent, &heading),
            paint(bold, &d.message),
            paint(blue, "-->"),
            main.file,
            main.line,
            main.col,
            number(main.line),
            main.text,
            " ".repeat(main.caret - 1),
            paint(accent, &"^".repeat(main.width)),
        );
        for (label, s) in &placed {
            out.push_str(&format!(
                "{pad} {bar}\n{pad}{} {}:{}:{}\n{pad} {bar}\n{} {bar} {}\n{pad} {bar} {}{}\n",
                paint(blue, ":::"),
                s.file,
                s.line,
                s.col,
                number(s.line),
                s.text,
                " ".repeat(s.caret - 1),
                paint(blue, &format!("{} {}", "-".repeat(s.width), label.message)),
            ));
        }
        let eq = paint(blue, "=");
        for note in &d.notes {
            out.push_str(&format!("{pad} {eq} {}: {note}\n", paint(bold, "note")));
        }
        if let Some(help) = &d.help {
            out.push_str(&format!("{pad} {eq} {}: {help}\n", paint(bold, "help")));
        }
        for note in self.instance_notes(d) {
            out.push_str(&format!("{pad} {eq} {}: {note}\n", paint(bold, "note")));
        }
        out
    }

    /// For an item of an assembly, the instances it was reached by, innermost first:
    /// `in instance front of bogie, at FILE:LINE:COL`.
    pub fn instance_notes(&self, d: &Diagnostic) -> Vec<String> {
        let Some(at) = self.sources.locate(d.span.start) else {
            return Vec::new();
        };
        at.chain
            .iter()
            .rev()
            .map(|frame| {
                format!(
                    "in instance {} of {}, at {}",
                    frame.instance,
                    frame.assembly,
                    self.sources.position(frame.at.start)
                )
            })
            .collect()
    }

    /// Every diagnostic rendered in `style`, then the count and the codes that
    /// `railvib explain` describes: what `railvib check` prints.
    pub fn render_all(&self, style: Style) -> String {
        let mut out = String::new();
        for (i, d) in self.errors.iter().enumerate() {
            if i > 0 {
                out.push('\n');
            }
            out.push_str(&self.render_styled(d, style));
        }
        out.push_str(&format!("\n{} in {}", self.count(), self.file()));
        let mut codes: Vec<Code> = self.errors.iter().map(|d| d.code).collect();
        codes.sort();
        codes.dedup();
        let noun = match self.errors.iter().all(|d| d.severity == Severity::Warning) {
            true => "warning",
            false => "error",
        };
        if let Some(first) = codes.first() {
            let listed: Vec<&str> = codes.iter().map(|c| c.id()).collect();
            out.push_str(&format!(
                "\nFor more on {}, try `railvib explain {first}`.",
                if codes.len() == 1 {
                    format!("this {noun} ({first})")
                } else {
                    format!("these {noun}s ({})", listed.join(", "))
                }
            ));
        }
        out
    }

    /// `2 errors`, `1 warning`, or `1 error and 2 warnings`.
    pub fn count(&self) -> String {
        let count = |severity: Severity| {
            let n = self
                .errors
                .iter()
                .filter(|d| d.severity == severity)
                .count();
            let s = if n == 1 { "" } else { "s" };
            (n, format!("{n} {}{s}", severity.as_str()))
        };
        match (count(Severity::Error), count(Severity::Warning)) {
            ((_, errors), (0, _)) => errors,
            ((0, _), (_, warnings)) => warnings,
            ((_, errors), (_, warnings)) => format!("{errors} and {warnings}"),
        }
    }

    /// Every diagnostic made an error: the warnings of a model under `--deny warnings`.
    pub fn denied(self) -> Self {
        Diagnostics {
            sources: self.sources,
            errors: self.errors.into_iter().map(Diagnostic::denied).collect(),
        }
    }

    /// Where a span is: its file, the 1-based line and column (in characters) of its start,
    /// and its byte range within that file.
    pub fn place(&self, span: Span) -> Option<Place> {
        let at = self.sources.locate(span.start)?;
        let s = self.snippet(span)?;
        let start = at.offset;
        Some(Place {
            file: s.file,
            line: s.line,
            column: s.col,
            bytes: (start, start + span.end.saturating_sub(span.start)),
        })
    }

    /// The file, line, column, text and underline width of a span.
    fn snippet(&self, span: Span) -> Option<Snippet> {
        let at = self.sources.locate(span.start)?;
        let text = at.file.text.as_str();
        let (line, col) = line_col(text, at.offset);
        let len = span.end.saturating_sub(span.start);
        let width = text
            .get(at.offset..(at.offset + len).min(text.len()))
            .map_or(1, |s| s.lines().next().unwrap_or("").chars().count())
            .max(1);
        let (text, caret, width) = quoted(text.lines().nth(line - 1).unwrap_or(""), col, width);
        Some(Snippet {
            file: at.file.name.clone(),
            line,
            col,
            text,
            caret,
            width,
        })
    }

    /// `file:line:col` of a diagnostic.
    pub fn location(&self, d: &Diagnostic) -> String {
        self.sources.position(d.span.start)
    }
}

/// A span's place in its file (see [`Diagnostics::place`]).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Place {
    /// The file's name as given.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// Byte range within the file.
    pub bytes: (usize, usize),
}

/// The most characters of a line a diagnostic quotes.
pub const MAX_QUOTE: usize = 200;

/// A line of source quoted under a label.
struct Snippet {
    file: String,
    line: usize,
    col: usize,
    /// The line, cut to [`MAX_QUOTE`] characters around the column.
    text: String,
    /// The 1-based column of the caret in `text`.
    caret: usize,
    width: usize,
}

/// `line` cut to at most [`MAX_QUOTE`] characters around the 1-based column `col` (`...`
/// marks a cut), with the caret's column in the cut text and the underline's width in it.
fn quoted(line: &str, col: usize, width: usize) -> (String, usize, usize) {
    let len = line.chars().count();
    if len <= MAX_QUOTE {
        return (line.to_string(), col, width);
    }
    let start = (col - 1).saturating_sub(MAX_QUOTE / 2).min(len - MAX_QUOTE);
    let end = start + MAX_QUOTE;
    let mut text: String = line.chars().skip(start).take(MAX_QUOTE).collect();
    let mut caret = col - start;
    if start > 0 {
        text.insert_str(0, "...");
        caret += 3;
    }
    if end < len {
        text.push_str("...");
    }
    let width = width.min(end.saturating_sub(col - 1)).max(1);
    (text, caret, width)
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render_all(Style::Plain))
    }
}

/// How diagnostics are drawn: plain text, or with ANSI colours for a terminal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// No escape codes (files, pipes, `compile_error!`).
    Plain,
    /// ANSI colours.
    Colour,
}

impl Style {
    /// Colour on a terminal unless `NO_COLOR` is set to a non-empty value (no-color.org).
    pub fn for_terminal(is_terminal: bool) -> Style {
        let no_colour = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
        if is_terminal && !no_colour {
            Style::Colour
        } else {
            Style::Plain
        }
    }

    fn paint(self, code: &str, text: &str) -> String {
        match self {
            Style::Plain => text.to_string(),
            Style::Colour => format!("\x1b[{code}m{text}\x1b[0m"),
        }
    }
}

impl std::error::Error for Diagnostics {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        let t = "ab\ncd\n";
        assert_eq!(line_col(t, 0), (1, 1));
        assert_eq!(line_col(t, 4), (2, 2));
    }

    #[test]
    fn colour_adds_escapes_and_nothing_else() {
        let d = Diagnostics::single(
            "x.rv",
            "param a = 1\nparam a = 2\n",
            vec![Diagnostic::error(
                Code::DuplicateName,
                Span::new(18, 19),
                "duplicate parameter `a`",
            )
            .with_label(Span::new(6, 7), "first declared here")
            .with_note("a note")
            .with_help("choose another name")],
        );
        let plain = d.render_all(Style::Plain);
        let coloured = d.render_all(Style::Colour);
        assert!(!plain.contains('\x1b'));
        assert!(
            coloured.contains("\x1b[1;31merror[E0013]\x1b[0m"),
            "{coloured}"
        );
        assert!(
            coloured.contains("\x1b[1;34m- first declared here\x1b[0m"),
            "{coloured}"
        );
        // Without its escapes the coloured text is the plain one.
        let mut stripped = String::new();
        let mut rest = coloured.as_str();
        while let Some(i) = rest.find('\x1b') {
            stripped.push_str(&rest[..i]);
            rest = &rest[i + rest[i..].find('m').unwrap() + 1..];
        }
        stripped.push_str(rest);
        assert_eq!(stripped, plain);
        assert_eq!(Style::for_terminal(false), Style::Plain);
    }

    #[test]
    fn a_place_is_within_its_file() {
        let d = Diagnostics::single("x.rv", "param a = 1\nlet b = zz\n", vec![]);
        let p = d.place(Span::new(20, 22)).unwrap();
        assert_eq!(
            (p.file.as_str(), p.line, p.column, p.bytes),
            ("x.rv", 2, 9, (20, 22))
        );
    }

    #[test]
    fn a_long_line_is_quoted_cut_around_its_column() {
        let render = |line: &str, at: usize| {
            let e = Diagnostic::error(Code::LimitExceeded, Span::new(at, at + 1), "x");
            Diagnostics::single("l.rv", line, vec![]).render(&e)
        };
        // At the limit the line is quoted whole; one past it, cut to MAX_QUOTE characters.
        let at_limit = "a".repeat(MAX_QUOTE);
        assert!(render(&at_limit, 0).contains(&format!("| {at_limit}\n")));
        let past = format!("{}b{}", "a".repeat(150), "a".repeat(MAX_QUOTE - 150));
        let r = render(&past, 150);
        let quoted = r.lines().nth(3).unwrap();
        assert_eq!(
            quoted,
            format!("1 | ...{}b{}", "a".repeat(149), "a".repeat(50))
        );
        let caret = r.lines().nth(4).unwrap();
        assert_eq!(caret.find('^'), quoted.find('b'));
        assert!(r.contains("--> l.rv:1:151"), "{r}");
        let huge = "x".repeat(10_000_000);
        let r = render(&huge, 5_000_000);
        let quoted = r.lines().nth(3).unwrap();
        assert_eq!(quoted, format!("1 | ...{}...", "x".repeat(MAX_QUOTE)));
        assert_eq!(
            r.lines().nth(4).unwrap(),
            format!("  | {}^", " ".repeat(103))
        );
    }

    #[test]
    fn render_shows_caret_under_span() {
        let d = Diagnostics::single(
            "x.rv",
            "param a = 1\nlet b = zz\n",
            vec![Diagnostic::error(
                Code::UnknownParameter,
                Span::new(20, 22),
                "unknown parameter `zz`",
            )
            .with_help("known parameters: a")],
        );
        let r = d.render(&d.errors[0]);
        assert!(r.contains("--> x.rv:2:9"), "{r}");
        assert!(r.contains("2 | let b = zz\n  |         ^^\n"), "{r}");
        assert!(r.contains("= help: known parameters: a"), "{r}");
    }
}
