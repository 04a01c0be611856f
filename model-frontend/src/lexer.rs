//! Lexer: DSL text to tokens with spans; comments and whitespace dropped.

use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};

/// Kinds of token.
#[derive(Debug, Clone, PartialEq)]
pub enum Tok {
    /// A name or keyword (the declaration keywords, `ast::Decl`, are reserved).
    Ident(String),
    /// A number literal.
    Number(f64),
    /// A `"..."` string (doc text).
    Str(String),
    /// A `[...]` unit annotation, raw text inside the brackets.
    Unit(String),
    /// One of `= + - * / ^ ( ) { } : , ; '`.
    Punct(char),
    /// End of input.
    Eof,
}

/// A token and where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    /// The token.
    pub tok: Tok,
    /// Its bytes in the source.
    pub span: Span,
}

/// Splits `text` into tokens; unlexable characters become diagnostics and are skipped. Spans
/// start at `base` (the file's place in the [`crate::source::SourceMap`]).
pub fn lex(text: &str, base: usize, errors: &mut Vec<Diagnostic>) -> Vec<Token> {
    let first_error = errors.len();
    let mut out = lex_from_zero(text, errors);
    for t in &mut out {
        t.span = Span::new(t.span.start + base, t.span.end + base);
    }
    for d in &mut errors[first_error..] {
        d.span = Span::new(d.span.start + base, d.span.end + base);
    }
    out
}

fn lex_from_zero(text: &str, errors: &mut Vec<Diagnostic>) -> Vec<Token> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = text[i..].chars().next().expect("in bounds");
        let start = i;
        if c.is_whitespace() {
            i += c.len_utf8();
        } else if c == '#' || text[i..].starts_with("//") {
            i = text[i..].find('\n').map_or(text.len(), |n| i + n);
        } else if c.is_ascii_alphabetic() || c == '_' {
            // A dotted name (`front.frame`) names an item of an instance.
            loop {
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                let dotted = bytes.get(i) == Some(&b'.')
                    && bytes
                        .get(i + 1)
                        .is_some_and(|b| b.is_ascii_alphabetic() || *b == b'_');
                if !dotted {
                    break;
                }
                i += 1;
            }
            out.push(tok(Tok::Ident(text[start..i].to_string()), start, i));
        } else if c.is_ascii_digit() || (c == '.' && next_is_digit(bytes, i + 1)) {
            i = scan_number(bytes, i);
            match text[start..i].parse::<f64>() {
                Ok(v) => out.push(tok(Tok::Number(v), start, i)),
                Err(_) => {
                    errors.push(
                        Diagnostic::error(
                            Code::MalformedNumber,
                            Span::new(start, i),
                            format!("malformed number `{}`", &text[start..i]),
                        )
                        .with_help("numbers look like 34000, 0.6e6 or 1.28"),
                    );
                    // A number stands in, so that the expression parses and nothing after
                    // it is reported for this one mistake.
                    out.push(tok(Tok::Number(1.0), start, i));
                }
            }
        } else if c == '"' {
            match text[i + 1..].find(['"', '\n']) {
                Some(n) if bytes[i + 1 + n] == b'"' => {
                    i = i + 2 + n;
                    out.push(tok(Tok::Str(text[start + 1..i - 1].to_string()), start, i));
                }
                _ => {
                    i = text[i..].find('\n').map_or(text.len(), |n| i + n);
                    errors.push(
                        Diagnostic::error(
                            Code::Unterminated,
                            Span::new(start, i),
                            "unterminated string",
                        )
                        .with_help("close the doc text with `\"` on the same line"),
                    );
                }
            }
        } else if c == '[' {
            match text[i + 1..].find([']', '\n']) {
                Some(n) if bytes[i + 1 + n] == b']' => {
                    i = i + 2 + n;
                    let unit = text[start + 1..i - 1].trim().to_string();
                    out.push(tok(Tok::Unit(unit), start, i));
                }
                _ => {
                    i = text[i..].find('\n').map_or(text.len(), |n| i + n);
                    errors.push(
                        Diagnostic::error(
                            Code::Unterminated,
                            Span::new(start, i),
                            "unterminated unit",
                        )
                        .with_help("write units in brackets on one line, e.g. [N s/m]"),
                    );
                }
            }
        } else if "=+-*/^(){}:,;'<".contains(c) {
            i += 1;
            out.push(tok(Tok::Punct(c), start, i));
        } else {
            i += c.len_utf8();
            errors.push(
                Diagnostic::error(
                    Code::UnexpectedCharacter,
                    Span::new(start, i),
                    format!("unexpected character `{c}`"),
                )
                .with_help("expected a name, a number, an operator (+ - * / ^), `\"doc\"`, `[unit]` or `#` comment"),
            );
        }
    }
    out.push(tok(Tok::Eof, text.len(), text.len()));
    out
}

fn tok(tok: Tok, start: usize, end: usize) -> Token {
    Token {
        tok,
        span: Span::new(start, end),
    }
}

fn next_is_digit(bytes: &[u8], i: usize) -> bool {
    bytes.get(i).is_some_and(u8::is_ascii_digit)
}

fn scan_number(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
        i += 1;
    }
    if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        let mut j = i + 1;
        if j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-') {
            j += 1;
        }
        if next_is_digit(bytes, j) {
            i = j;
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        let mut e = Vec::new();
        let t = lex(s, 0, &mut e);
        assert!(e.is_empty(), "{e:?}");
        t.into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn lexes_params_units_docs_and_comments() {
        assert_eq!(
            toks("param kzc = 0.6e6 [N/m] \"secondary\" # comment\n"),
            vec![
                Tok::Ident("param".into()),
                Tok::Ident("kzc".into()),
                Tok::Punct('='),
                Tok::Number(0.6e6),
                Tok::Unit("N/m".into()),
                Tok::Str("secondary".into()),
                Tok::Eof
            ]
        );
    }

    #[test]
    fn dotted_names_are_one_token_and_numbers_stay_numbers() {
        assert_eq!(
            toks("train.car3.front.z 1.5 a.5"),
            vec![
                Tok::Ident("train.car3.front.z".into()),
                Tok::Number(1.5),
                Tok::Ident("a".into()),
                Tok::Number(0.5),
                Tok::Eof
            ]
        );
    }

    #[test]
    fn reports_bad_characters_and_unterminated_strings() {
        let mut e = Vec::new();
        lex("param a = 1 $\nparam b = 2 \"oops\n", 0, &mut e);
        assert_eq!(e.len(), 2);
        assert!(e[0].message.contains('$'));
        assert!(e[1].message.contains("unterminated string"));
    }
}
