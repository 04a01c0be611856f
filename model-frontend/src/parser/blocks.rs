//! Blocks: a body's, a mode's and an element's `{ KEY = VALUE .. }`, with recovery at the next key.

use super::*;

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

impl Parser<'_> {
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
                Tok::Ident(k) if is_keyword(k) => {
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
                Tok::Ident(s) if depth == 0 && is_keyword(s) => return,
                _ => {}
            }
            self.bump();
        }
    }

    fn keyed_expr(&mut self, slot: &mut Option<Keyed<Expr>>, key: &str, span: Span) -> PResult<()> {
        let value = self.eq_value(key, key)?;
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

    pub(super) fn body(&mut self) -> PResult<BodyDecl> {
        let name = self.name("a body name", "a body")?;
        self.expect_punct(':')?;
        let Some(kind) = self.peek_ident().and_then(BodyKind::from_keyword) else {
            let kinds = either(BodyKind::ALL.map(BodyKind::keyword), true);
            return self.fail(&format!("a body kind ({kinds})"));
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
                let n = p.name("the bounce coordinate's name", "a coordinate")?;
                p.set_name_once(&mut b.bounce, key, span, n);
                Ok(())
            }
            "pitch" => {
                let n = p.name("the pitch coordinate's name", "a coordinate")?;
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
        let dof = self.name("the modal coordinate's name", "a coordinate")?;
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
                    // Any order that fits reaches the resolver's check of the supported ones.
                    Tok::Number(v) if v >= 1.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX) => {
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
                let n = p.name("a name for the derived parameter", "a parameter")?;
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

    pub(super) fn element(&mut self, kind: ElementKind) -> PResult<ElementDecl> {
        let name = self.name("an element name", "an element")?;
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
        let name = self.name("a body or input name", "a body or input")?;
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
}
