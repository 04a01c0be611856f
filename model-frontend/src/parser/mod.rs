//! Parser: tokens to the syntax tree, recovering after errors so that all are reported.

use crate::ast::*;
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};
use crate::lexer::{lex, Tok, Token};

/// Words that start a declaration; they cannot appear in expressions.
pub const ITEMS: &[&str] = &[
    "vehicle",
    "param",
    "let",
    "body",
    "input",
    "output",
    "vertical",
    "longitudinal",
    "rotational",
    "extends",
    "without",
    "assembly",
    "use",
];
/// The declarations of [`ITEMS`] an assembly may not hold.
const TOP_LEVEL_ONLY: &[&str] = &["vehicle", "param", "let", "extends", "without", "assembly"];

/// The declarations allowed at the top level, or in an assembly.
fn allowed(in_assembly: bool) -> Vec<&'static str> {
    ITEMS
        .iter()
        .copied()
        .filter(|k| !in_assembly || !TOP_LEVEL_ONLY.contains(k))
        .collect()
}
const BODY_KEYS: &[&str] = &["mass", "inertia", "at", "length", "bounce", "pitch", "mode"];
const MODE_KEYS: &[&str] = &[
    "order",
    "frequency",
    "ei",
    "damping",
    "zeta",
    "modal_mass",
    "modal_stiffness",
];
const ELEMENT_KEYS: &[&str] = &[
    "between",
    "at",
    "stiffness",
    "damping",
    "series_stiffness",
    "inertance",
];

/// Parses a vehicle file whose first byte is at offset `base` of the model's
/// [`crate::source::SourceMap`]; syntax errors are appended to `errors`.
pub fn parse(text: &str, base: usize, errors: &mut Vec<Diagnostic>) -> File {
    let toks = lex(text, base, errors);
    let mut p = Parser {
        toks,
        pos: 0,
        errors,
        depth: 0,
        nodes: 0,
    };
    p.file()
}

struct Parser<'e> {
    toks: Vec<Token>,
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

mod expr;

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

    fn name(&mut self, what: &str) -> PResult<Name> {
        match self.peek().tok.clone() {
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
                Tok::Ident(s) if depth == 0 && ITEMS.contains(&s.as_str()) => return,
                _ => {}
            }
            self.bump();
        }
    }

    fn item(&mut self, file: &mut File) -> PResult<()> {
        if self.peek_ident() != Some("vehicle") {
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
        let name = self.name("the vehicle's name")?;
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
        let Some(kw) = self.peek_ident().map(str::to_string) else {
            return self.fail_item(&allowed);
        };
        if !allowed.contains(&kw.as_str()) {
            if ITEMS.contains(&kw.as_str()) {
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
            return self.fail_item(&allowed);
        }
        let kw_span = self.bump().span;
        Ok(match kw.as_str() {
            "param" | "let" => {
                let name = self.name("a parameter name")?;
                self.expect_punct('=')?;
                let value = self.expr()?;
                let unit = self.opt_unit();
                let doc = self.opt_str();
                Item::Param(ParamDecl {
                    name,
                    value,
                    derived: kw == "let",
                    unit,
                    doc,
                })
            }
            "body" => Item::Body(Box::new(self.body()?)),
            "input" => {
                let name = self.name("an input name")?;
                self.expect_keyword("at")?;
                let at = self.expr()?;
                let doc = self.opt_str();
                Item::Input(InputDecl { name, at, doc })
            }
            "output" => {
                let name = self.name("an output name")?;
                self.expect_keyword("on")?;
                let body = self.name("a body name")?;
                self.expect_keyword("at")?;
                let at = self.expr()?;
                let doc = self.opt_str();
                Item::Output(OutputDecl {
                    name,
                    body,
                    at,
                    doc,
                })
            }
            "extends" => match self.peek().tok.clone() {
                Tok::Str(path) => {
                    let end = self.bump().span;
                    Item::Extends(Extends {
                        path,
                        span: kw_span.to(end),
                    })
                }
                _ => return self.fail("the base file's path in quotes (`\"rigid.rv\"`)"),
            },
            "without" => {
                let mut names = vec![self.name("the name of an item of the base")?];
                while self.eat_punct(',') {
                    names.push(self.name("the name of an item of the base")?);
                }
                Item::Without(names)
            }
            "assembly" => Item::Assembly(Box::new(self.assembly(kw_span)?)),
            "use" => Item::Use(self.use_decl(kw_span)?),
            _ => {
                let kind = match kw.as_str() {
                    "vertical" => ElementKind::Vertical,
                    "longitudinal" => ElementKind::Longitudinal,
                    _ => ElementKind::Rotational,
                };
                Item::Element(Box::new(self.element(kind)?))
            }
        })
    }

    /// `assembly NAME(ARG, ..) { ITEMS }` after its keyword.
    fn assembly(&mut self, kw_span: Span) -> PResult<AssemblyDecl> {
        let name = self.name("the assembly's name")?;
        let open = self.expect_punct('(')?;
        let mut args = Vec::new();
        if !self.is_punct(')') {
            args.push(self.name("an argument's name")?);
            while self.eat_punct(',') {
                args.push(self.name("an argument's name")?);
            }
        }
        self.expect_close(open, ')', "assembly's arguments")?;
        let open = self.expect_punct('{')?;
        let mut items = Vec::new();
        loop {
            let t = self.peek().clone();
            match &t.tok {
                Tok::Punct('}') => break,
                Tok::Eof => {
                    self.unclosed(open, "assembly", &t);
                    return Err(Failed);
                }
                _ => {}
            }
            let start = self.pos;
            match self.declaration(true) {
                Ok(item) => items.push(item),
                Err(Failed) => self.recover(start, true),
            }
        }
        let end = self.bump().span;
        Ok(AssemblyDecl {
            name,
            args,
            items,
            span: kw_span.to(end),
        })
    }

    /// `use ASSEMBLY INSTANCE(ARG = EXPR, ..)` after its keyword.
    fn use_decl(&mut self, kw_span: Span) -> PResult<UseDecl> {
        let assembly = self.name("the assembly's name")?;
        let instance = self.name("the instance's name")?;
        let open = self.expect_punct('(')?;
        let mut args = Vec::new();
        if !self.is_punct(')') {
            loop {
                let name = self.name("an argument's name")?;
                self.expect_punct('=')?;
                let value = self.expr()?;
                args.push((name, value));
                if !self.eat_punct(',') {
                    break;
                }
            }
        }
        let end = self.expect_close(open, ')', "instance's arguments")?;
        Ok(UseDecl {
            assembly,
            instance,
            args,
            span: kw_span.to(end),
        })
    }

    fn fail_item<T>(&mut self, allowed: &[&str]) -> PResult<T> {
        let t = self.peek().clone();
        let message = format!("expected a declaration, found {}", describe(&t.tok));
        let listed = format!("a line starts with one of: {}", allowed.join(", "));
        self.misplaced(Code::ExpectedDeclaration, &t, message, allowed, listed);
        Err(Failed)
    }

    /// Runs `f` for each key of a `{ .. }` block, recovering at the next key after an error.
    fn block(
        &mut self,
        keys: &[&str],
        what: &str,
        mut f: impl FnMut(&mut Self, &str, Span) -> PResult<()>,
    ) -> PResult<()> {
        let open = self.expect_punct('{')?;
        loop {
            while self.eat_punct(',') || self.eat_punct(';') {}
            if self.eat_punct('}') {
                return Ok(());
            }
            let t = self.peek().clone();
            let ok = match &t.tok {
                Tok::Ident(k) if keys.contains(&k.as_str()) => {
                    self.bump();
                    f(self, k, t.span)
                }
                // A declaration's keyword (or the end) where the block should go on: its
                // `}` is missing. Said once, at the `{`; the block ends here and the next
                // declaration is read as such, so nothing cascades.
                Tok::Ident(k) if ITEMS.contains(&k.as_str()) => {
                    self.unclosed(open, what, &t);
                    return Ok(());
                }
                Tok::Eof => {
                    self.unclosed(open, what, &t);
                    return Err(Failed);
                }
                _ => {
                    let message = format!("unexpected {} in {what}", describe(&t.tok));
                    let listed = format!("valid here: {}", keys.join(", "));
                    self.misplaced(Code::UnknownProperty, &t, message, keys, listed);
                    self.bump();
                    Err(Failed)
                }
            };
            if ok.is_err() {
                self.recover_in_block(keys);
            }
        }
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

    fn recover_in_block(&mut self, keys: &[&str]) {
        let mut depth = 0usize;
        loop {
            match &self.peek().tok {
                Tok::Eof => return,
                Tok::Punct('{') => depth += 1,
                Tok::Punct('}') if depth == 0 => return,
                Tok::Punct('}') => depth -= 1,
                Tok::Ident(s) if depth == 0 && keys.contains(&s.as_str()) => return,
                // The next declaration: the block's loop reports its missing `}` there.
                Tok::Ident(s) if depth == 0 && ITEMS.contains(&s.as_str()) => return,
                _ => {}
            }
            self.bump();
        }
    }

    fn keyed_expr(&mut self, slot: &mut Option<Keyed<Expr>>, key: &str, span: Span) -> PResult<()> {
        self.expect_punct('=')?;
        let value = self.expr()?;
        self.set_once(slot, key, span, value);
        Ok(())
    }

    fn set_once<T>(&mut self, slot: &mut Option<Keyed<T>>, key: &str, span: Span, value: T) {
        if slot.is_some() {
            self.errors.push(
                Diagnostic::error(Code::PropertyTwice, span, format!("`{key}` given twice"))
                    .with_help(format!("give `{key}` once per block")),
            );
        } else {
            *slot = Some(Keyed { key: span, value });
        }
    }

    fn set_name_once(&mut self, slot: &mut Option<Name>, key: &str, span: Span, name: Name) {
        if slot.is_some() {
            self.errors.push(
                Diagnostic::error(Code::PropertyTwice, span, format!("`{key}` given twice"))
                    .with_help(format!("give `{key}` once per block")),
            );
        } else {
            *slot = Some(name);
        }
    }

    fn body(&mut self) -> PResult<BodyDecl> {
        let name = self.name("a body name")?;
        self.expect_punct(':')?;
        let kind = match self.peek_ident() {
            Some("rigid") => BodyKind::Rigid,
            Some("beam") => BodyKind::Beam,
            _ => return self.fail("a body kind (`rigid` or `beam`)"),
        };
        self.bump();
        let mut b = BodyDecl {
            name,
            kind,
            mass: None,
            inertia: None,
            at: None,
            length: None,
            bounce: None,
            pitch: None,
            modes: Vec::new(),
        };
        self.block(BODY_KEYS, "body", |p, key, span| match key {
            "mass" => p.keyed_expr(&mut b.mass, key, span),
            "inertia" => p.keyed_expr(&mut b.inertia, key, span),
            "at" => p.keyed_expr(&mut b.at, key, span),
            "length" => p.keyed_expr(&mut b.length, key, span),
            "bounce" => {
                let n = p.name("the bounce coordinate's name")?;
                p.set_name_once(&mut b.bounce, key, span, n);
                Ok(())
            }
            "pitch" => {
                let n = p.name("the pitch coordinate's name")?;
                p.set_name_once(&mut b.pitch, key, span, n);
                Ok(())
            }
            _ => {
                let m = p.mode()?;
                b.modes.push(m);
                Ok(())
            }
        })?;
        Ok(b)
    }

    fn mode(&mut self) -> PResult<ModeDecl> {
        let dof = self.name("the modal coordinate's name")?;
        let mut m = ModeDecl {
            dof,
            order: None,
            frequency: None,
            ei: None,
            damping: None,
            zeta: None,
            modal_mass: None,
            modal_stiffness: None,
        };
        self.block(MODE_KEYS, "mode", |p, key, span| match key {
            "order" => {
                p.expect_punct('=')?;
                let t = p.peek().clone();
                match t.tok {
                    Tok::Number(v) if v >= 1.0 && v.fract() == 0.0 && v < 100.0 => {
                        p.bump();
                        p.set_once(&mut m.order, key, span, (v as u32, t.span));
                        Ok(())
                    }
                    _ => p.fail("a mode order (1 for the first bending mode, 2, 3, ..)"),
                }
            }
            "frequency" => p.keyed_expr(&mut m.frequency, key, span),
            "ei" => p.keyed_expr(&mut m.ei, key, span),
            "damping" => p.keyed_expr(&mut m.damping, key, span),
            "zeta" => p.keyed_expr(&mut m.zeta, key, span),
            _ => {
                p.expect_keyword("as")?;
                let n = p.name("a name for the derived parameter")?;
                if key == "modal_mass" {
                    p.set_name_once(&mut m.modal_mass, key, span, n);
                } else {
                    p.set_name_once(&mut m.modal_stiffness, key, span, n);
                }
                Ok(())
            }
        })?;
        Ok(m)
    }

    fn element(&mut self, kind: ElementKind) -> PResult<ElementDecl> {
        let name = self.name("an element name")?;
        let mut e = ElementDecl {
            kind,
            name,
            between: None,
            at: None,
            stiffness: None,
            damping: None,
            series_stiffness: None,
            inertance: None,
        };
        self.block(ELEMENT_KEYS, "element", |p, key, span| match key {
            "between" => {
                let a = p.end()?;
                p.expect_keyword("and")?;
                let b = p.end()?;
                p.set_once(&mut e.between, key, span, (a, b));
                Ok(())
            }
            "at" => p.keyed_expr(&mut e.at, key, span),
            "stiffness" => p.keyed_expr(&mut e.stiffness, key, span),
            "series_stiffness" => p.keyed_expr(&mut e.series_stiffness, key, span),
            "inertance" => p.keyed_expr(&mut e.inertance, key, span),
            _ => p.keyed_expr(&mut e.damping, key, span),
        })?;
        Ok(e)
    }

    /// `NAME [at EXPR] [height EXPR]`, the two in either order, each at most once.
    fn end(&mut self) -> PResult<End> {
        let name = self.name("a body or input name")?;
        let mut end = End {
            name,
            at: None,
            height: None,
        };
        // `at = EXPR` after the last end is the element's own key, not the end's.
        while let Some(key) = self
            .peek_ident()
            .filter(|k| matches!(*k, "at" | "height"))
            .filter(|_| !self.next_is_punct('='))
        {
            let key = key.to_string();
            let span = self.bump().span;
            let value = self.expr()?;
            let slot = if key == "at" {
                &mut end.at
            } else {
                &mut end.height
            };
            if slot.is_some() {
                self.errors.push(
                    Diagnostic::error(
                        Code::PropertyTwice,
                        span,
                        format!("`{key}` given twice for `{}`", end.name.text),
                    )
                    .with_help("give each end one `at` and one `height` at most"),
                );
            }
            *slot = Some(value);
        }
        Ok(end)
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
mod tests {
    use super::*;

    fn ok(text: &str) -> File {
        let mut e = Vec::new();
        let f = parse(text, 0, &mut e);
        assert!(e.is_empty(), "{e:?}");
        f
    }

    fn errs(text: &str) -> Vec<Diagnostic> {
        let mut e = Vec::new();
        parse(text, 0, &mut e);
        e
    }

    #[test]
    fn parses_precedence_and_power_right_assoc() {
        let f = ok("let x = -a + b*c^2^d / 2");
        let Item::Param(p) = &f.items[0] else {
            panic!()
        };
        let ExprKind::Bin(BinOp::Add, l, r) = &p.value.kind else {
            panic!("{:?}", p.value)
        };
        assert!(matches!(l.kind, ExprKind::Neg(_)));
        let ExprKind::Bin(BinOp::Div, m, _) = &r.kind else {
            panic!()
        };
        let ExprKind::Bin(BinOp::Mul, _, pw) = &m.kind else {
            panic!()
        };
        let ExprKind::Bin(BinOp::Pow, _, e) = &pw.kind else {
            panic!()
        };
        assert!(matches!(e.kind, ExprKind::Bin(BinOp::Pow, _, _)));
    }

    #[test]
    fn parses_bodies_elements_inputs_outputs() {
        let f = ok(r#"
            vehicle v "doc"
            param m = 1 [kg] "mass"
            body car: beam { mass = m inertia = 2*m length = 20 at = 0 bounce z pitch th
                mode T { order = 1 frequency = 8 damping = 10 modal_mass as mm } }
            input w1 at 5
            output c on car at 0 "centre"
            longitudinal l1 { between car height -1.3 and w1 at = 5 stiffness = 1 damping = 2 }
        "#);
        assert_eq!(f.vehicle.as_ref().unwrap().0.text, "v");
        assert_eq!(f.items.len(), 5);
        let Item::Body(b) = &f.items[1] else { panic!() };
        assert_eq!(b.modes[0].modal_mass.as_ref().unwrap().text, "mm");
        let Item::Element(e) = &f.items[4] else {
            panic!()
        };
        assert!(e.between.as_ref().unwrap().value.0.height.is_some());
    }

    #[test]
    fn reports_every_syntax_error_and_recovers() {
        let e = errs(
            "param a = \nparam b = 2\nbogus line\nbody x: rigid { mass = 1 colour = red at = 0 }\nbody y: squishy {}\n",
        );
        let msgs: Vec<_> = e.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(e.len(), 4, "{msgs:?}");
        assert!(msgs[0].starts_with("expected an expression"));
        assert!(msgs[1].contains("expected a declaration, found `bogus`"));
        assert!(msgs[2].contains("unexpected `colour` in body"));
        assert!(e[2].help.as_ref().unwrap().contains("mass, inertia"));
        assert!(msgs[3].contains("body kind"));
    }

    #[test]
    fn parses_composition_and_recovers_inside_an_assembly() {
        let f = ok(r#"
            vehicle v "doc"
            extends "base.rv"
            without a, b.c
            assembly bogie(x, car) { body frame: rigid { mass = 1 bounce z } use inner i(y = x) }
            use bogie front(x = 2 * a, car = carbody)
        "#);
        assert_eq!(f.items.len(), 4);
        let Item::Assembly(a) = &f.items[2] else {
            panic!()
        };
        assert_eq!((a.args.len(), a.items.len()), (2, 2));
        let Item::Use(u) = &f.items[3] else { panic!() };
        assert_eq!((u.instance.text.as_str(), u.args.len()), ("front", 2));
        // A mistake inside an assembly: one error, the assembly's other items and the next
        // declaration still read.
        let e = errs("assembly q(x) { body b: squishy {} input w at x }\nparam p = 1\n");
        assert_eq!(e.len(), 1, "{e:?}");
        let mut errors = Vec::new();
        let f = parse(
            "assembly q(x) { body b: squishy {} input w at x }\nparam p = 1\n",
            0,
            &mut errors,
        );
        let Item::Assembly(a) = &f.items[0] else {
            panic!()
        };
        assert_eq!((a.items.len(), f.items.len()), (1, 2));
    }

    #[test]
    fn duplicate_keys_are_errors() {
        let e = errs("body x: rigid { mass = 1 mass = 2 }");
        assert_eq!(e.len(), 1);
        assert!(e[0].message.contains("`mass` given twice"));
    }
}
