//! Parser: tokens to the syntax tree, recovering after errors so that all are reported.

use crate::ast::*;
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};
use crate::lexer::{lex, Tok, Token};

/// Whether `word` starts a declaration ([`Decl`]); such words cannot appear in expressions.
pub fn is_keyword(word: &str) -> bool {
    Decl::from_keyword(word).is_some()
}

/// The keywords of the declarations allowed at the top level, or in an assembly.
fn allowed(in_assembly: bool) -> Vec<&'static str> {
    Decl::all()
        .filter(|d| !in_assembly || !d.top_level_only())
        .map(Decl::keyword)
        .collect()
}

/// Parses a vehicle file whose first byte is at offset `base` of the model's
/// [`crate::source::SourceMap`]; syntax errors are appended to `errors`.
pub fn parse(text: &str, base: usize, errors: &mut Vec<Diagnostic>) -> File {
    let toks = lex(text, base, errors);
    let mut p = Parser {
        toks,
        text,
        base,
        pos: 0,
        errors,
        depth: 0,
        nodes: 0,
    };
    p.file()
}

struct Parser<'e> {
    toks: Vec<Token>,
    /// The file's text, and the offset of its first byte in the spans.
    text: &'e str,
    base: usize,
    pos: usize,
    errors: &'e mut Vec<Diagnostic>,
    /// Nesting depth of the expression being parsed.
    depth: usize,
    /// Nodes of the top-level expression being parsed.
    nodes: usize,
}

/// The deepest an expression may nest (parentheses, unary minus, powers, calls).
pub const MAX_DEPTH: usize = 64;
/// The most operands and operators one expression may have.
pub const MAX_NODES: usize = 1024;

/// Marker: an error was recorded and the caller should recover.
struct Failed;
type PResult<T> = Result<T, Failed>;

mod assembly;
mod blocks;
mod expr;
mod modal;
mod slips;

impl Parser<'_> {
    fn peek(&self) -> &Token {
        &self.toks[self.pos]
    }

    fn bump(&mut self) -> Token {
        let t = self.toks[self.pos].clone();
        if t.tok != Tok::Eof {
            self.pos += 1;
        }
        t
    }

    fn peek_ident(&self) -> Option<&str> {
        match &self.peek().tok {
            Tok::Ident(s) => Some(s),
            _ => None,
        }
    }

    /// Whether the token after the next one is the punctuation `c`.
    fn next_is_punct(&self, c: char) -> bool {
        self.toks
            .get(self.pos + 1)
            .is_some_and(|t| t.tok == Tok::Punct(c))
    }

    fn is_punct(&self, c: char) -> bool {
        self.peek().tok == Tok::Punct(c)
    }

    fn eat_punct(&mut self, c: char) -> bool {
        let yes = self.is_punct(c);
        if yes {
            self.bump();
        }
        yes
    }

    fn fail<T>(&mut self, expected: &str) -> PResult<T> {
        let t = self.peek().clone();
        self.errors.push(
            Diagnostic::error(
                Code::UnexpectedToken,
                t.span,
                format!("expected {expected}, found {}", describe(&t.tok)),
            )
            .with_help(format!("write {expected} here")),
        );
        Err(Failed)
    }

    fn expect_punct(&mut self, c: char) -> PResult<Span> {
        if self.is_punct(c) {
            Ok(self.bump().span)
        } else {
            self.fail(&format!("`{c}`"))
        }
    }

    fn expect_keyword(&mut self, kw: &str) -> PResult<Span> {
        if self.peek_ident() == Some(kw) {
            Ok(self.bump().span)
        } else {
            self.fail(&format!("`{kw}`"))
        }
    }

    /// A name, `what` in "expected ..", naming `noun` ("a body"). A keyword on the line
    /// of the declaration is an error but stands as the name, so nothing cascades; one that
    /// starts a line starts the next declaration.
    fn name(&mut self, what: &str, noun: &str) -> PResult<Name> {
        match self.peek().tok.clone() {
            Tok::Ident(text) if is_keyword(&text) => {
                if self.starts_line() {
                    return self.fail(what);
                }
                let span = self.bump().span;
                self.keyword_as_name(&text, span, noun);
                Ok(Name { text, span })
            }
            Tok::Ident(text) => {
                let span = self.bump().span;
                Ok(Name { text, span })
            }
            _ => self.fail(what),
        }
    }

    fn opt_str(&mut self) -> Option<String> {
        match self.peek().tok.clone() {
            Tok::Str(s) => {
                self.bump();
                Some(s)
            }
            _ => None,
        }
    }

    fn opt_unit(&mut self) -> Option<Name> {
        match self.peek().tok.clone() {
            Tok::Unit(text) => {
                let span = self.bump().span;
                Some(Name { text, span })
            }
            _ => None,
        }
    }

    fn file(&mut self) -> File {
        let mut file = File::default();
        while self.peek().tok != Tok::Eof {
            let start = self.pos;
            if self.item(&mut file).is_err() {
                self.recover(start, false);
            }
        }
        file
    }

    /// Skips to the next declaration's keyword outside braces. An unmatched `}` is skipped
    /// at the top level and ends the skip in an assembly (it closes the assembly).
    fn recover(&mut self, start: usize, in_assembly: bool) {
        if self.pos == start {
            self.bump();
        }
        let mut depth = 0usize;
        loop {
            match &self.peek().tok {
                Tok::Eof => return,
                Tok::Punct('{') => depth += 1,
                Tok::Punct('}') if depth == 0 && in_assembly => return,
                Tok::Punct('}') if depth == 0 => {
                    self.bump();
                    continue;
                }
                Tok::Punct('}') => {
                    depth -= 1;
                    if depth == 0 {
                        self.bump();
                        return;
                    }
                }
                Tok::Ident(s) if depth == 0 && is_keyword(s) => return,
                _ => {}
            }
            self.bump();
        }
    }

    fn item(&mut self, file: &mut File) -> PResult<()> {
        if self.peek_ident() != Some(Decl::Vehicle.keyword()) {
            let item = self.declaration(false)?;
            if let Item::Extends(x) = &item {
                if file.vehicle.is_none() {
                    self.errors.push(
                        Diagnostic::error(
                            Code::FileHeader,
                            x.span,
                            "`extends` before the `vehicle` line",
                        )
                        .with_help("write `extends \"PATH\"` after `vehicle NAME \"doc\"`"),
                    );
                }
                if file.items.iter().any(|i| matches!(i, Item::Extends(_))) {
                    self.errors.push(
                        Diagnostic::error(Code::FileHeader, x.span, "a second `extends`")
                            .with_help("a file extends one base; the base may extend another"),
                    );
                }
            }
            file.items.push(item);
            return Ok(());
        }
        let kw_span = self.bump().span;
        let name = self.name("the vehicle's name", "a vehicle")?;
        let doc = self.opt_str();
        if file.vehicle.is_some() {
            self.errors.push(
                Diagnostic::error(Code::FileHeader, kw_span, "a second `vehicle` line")
                    .with_help("one file declares one vehicle"),
            );
        } else {
            file.vehicle = Some((name, doc));
        }
        Ok(())
    }

    /// One declaration of the kinds allowed at the top level or in an assembly.
    fn declaration(&mut self, in_assembly: bool) -> PResult<Item> {
        let allowed = allowed(in_assembly);
        let Some(decl) = self.peek_ident().and_then(Decl::from_keyword) else {
            return self.fail_item(&allowed);
        };
        let kw = decl.keyword();
        if in_assembly && decl.top_level_only() {
            let span = self.bump().span;
            self.errors.push(
                Diagnostic::error(
                    Code::NotInAssembly,
                    span,
                    format!("`{kw}` cannot appear in an assembly"),
                )
                .with_help(format!(
                    "an assembly holds {}; it uses the vehicle's parameters and takes values as arguments",
                    allowed.join(", ")
                )),
            );
            return Err(Failed);
        }
        let kw_span = self.bump().span;
        Ok(match decl {
            Decl::Param | Decl::Let => {
                let name = self.name("a parameter name", "a parameter")?;
                let value = self.eq_value(&name.text, &format!("{kw} {}", name.text))?;
                let unit = self.opt_unit();
                let doc = self.opt_str();
                Item::Param(ParamDecl {
                    name,
                    value,
                    derived: decl == Decl::Let,
                    unit,
                    doc,
                })
            }
            Decl::Body => Item::Body(Box::new(self.body()?)),
            Decl::Input => {
                let name = self.name("an input name", "an input")?;
                self.expect_keyword("at")?;
                let at = self.expr()?;
                self.after_value(at.span);
                let doc = self.opt_str();
                Item::Input(InputDecl { name, at, doc })
            }
            Decl::Output => {
                let name = self.name("an output name", "an output")?;
                let direction = self
                    .peek_ident()
                    .and_then(Direction::from_keyword)
                    .map(|d| (d, self.bump().span));
                self.expect_keyword("on")?;
                let body = self.name("a body name", "a body")?;
                self.expect_keyword("at")?;
                let at = self.expr()?;
                let (mut side, mut height, mut node) = (None, None, None);
                self.placement(&name.text, None, &mut side, &mut height, &mut node)?;
                let last = [&height, &side].into_iter().flatten().map(|e| e.span);
                let last = last.chain(node.map(|(_, s)| s));
                self.after_value(last.fold(at.span, |a, b| if b.end > a.end { b } else { a }));
                let doc = self.opt_str();
                Item::Output(Box::new(OutputDecl {
                    name,
                    direction,
                    body,
                    at,
                    side,
                    height,
                    node,
                    doc,
                }))
            }
            Decl::Extends => match self.peek().tok.clone() {
                Tok::Str(path) => {
                    let end = self.bump().span;
                    Item::Extends(Extends {
                        path,
                        span: kw_span.to(end),
                    })
                }
                _ => return self.fail("the base file's path in quotes (`\"rigid.rv\"`)"),
            },
            Decl::Without => {
                let mut names = vec![self.name("the name of an item of the base", "an item")?];
                while self.eat_punct(',') {
                    names.push(self.name("the name of an item of the base", "an item")?);
                }
                Item::Without(names)
            }
            Decl::Assembly => Item::Assembly(Box::new(self.assembly(kw_span)?)),
            Decl::Use => Item::Use(self.use_decl(kw_span)?),
            Decl::Element(kind) => Item::Element(Box::new(self.element(kind)?)),
            Decl::Coupling => Item::Coupling(Box::new(self.coupling()?)),
            // `item` reads the `vehicle` line before a declaration is looked for.
            Decl::Vehicle => return self.fail_item(&allowed),
        })
    }

    fn fail_item<T>(&mut self, allowed: &[&str]) -> PResult<T> {
        let t = self.peek().clone();
        let message = format!("expected a declaration, found {}", describe(&t.tok));
        let listed = format!("a line starts with one of: {}", allowed.join(", "));
        self.misplaced(Code::ExpectedDeclaration, &t, message, allowed, listed);
        Err(Failed)
    }

    /// A token where one of `allowed` should be: "did you mean" for a near-miss word, else
    /// the `listed` valid ones.
    fn misplaced(
        &mut self,
        code: Code,
        t: &Token,
        message: String,
        allowed: &[&str],
        listed: String,
    ) {
        let d = Diagnostic::error(code, t.span, message);
        self.errors.push(match &t.tok {
            Tok::Ident(word) => d.suggesting(word, allowed, listed),
            _ => d.with_help(listed),
        });
    }

    /// The closing `close` of the delimiter opened at `open`; when it is missing, an error
    /// there with the opening labelled.
    fn expect_close(&mut self, open: Span, close: char, what: &str) -> PResult<Span> {
        if self.is_punct(close) {
            return Ok(self.bump().span);
        }
        let t = self.peek().clone();
        let opening = if close == ')' { '(' } else { '{' };
        self.errors.push(
            Diagnostic::error(
                Code::UnclosedDelimiter,
                t.span,
                format!(
                    "expected `{close}` closing the {what}, found {}",
                    describe(&t.tok)
                ),
            )
            .with_label(open, format!("this `{opening}` is never closed")),
        );
        Err(Failed)
    }

    fn unclosed(&mut self, open: Span, what: &str, found: &Token) {
        self.errors.push(
            Diagnostic::error(
                Code::UnclosedDelimiter,
                found.span,
                format!(
                    "expected `}}` closing the {what}, found {}",
                    describe(&found.tok)
                ),
            )
            .with_label(open, "this `{` is never closed")
            .with_help(format!(
                "close the {what} with `}}` where its properties end"
            )),
        );
    }
    /// Counts a node of the current expression; too many is an error.
    fn node(&mut self) -> PResult<()> {
        self.nodes += 1;
        if self.nodes > MAX_NODES {
            let span = self.peek().span;
            self.errors.push(
                Diagnostic::error(
                    Code::LimitExceeded,
                    span,
                    format!("expression too large: more than {MAX_NODES} operands and operators"),
                )
                .with_help("split it into `let` parameters"),
            );
            return Err(Failed);
        }
        Ok(())
    }
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Ident(s) => format!("`{s}`"),
        Tok::Number(v) => format!("number `{v}`"),
        Tok::Str(_) => "a doc string".into(),
        Tok::Unit(u) => format!("unit `[{u}]`"),
        Tok::Punct(c) => format!("`{c}`"),
        Tok::Eof => "end of file".into(),
    }
}

#[cfg(test)]
mod tests;
