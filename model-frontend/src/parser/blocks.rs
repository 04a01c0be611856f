//! Blocks: a body's, a mode's and an element's `{ KEY = VALUE .. }`, with recovery at the next key.

use super::*;

impl Parser<'_> {
    /// Runs `f` for each key of a `{ .. }` block, recovering at the next key after an error.
    pub(super) fn block<K: Key>(
        &mut self,
        what: &str,
        mut f: impl FnMut(&mut Self, K, Span) -> PResult<()>,
    ) -> PResult<()> {
        let keys: Vec<&str> = K::ALL.iter().map(|k| k.keyword()).collect();
        let open = self.expect_punct('{')?;
        loop {
            while self.eat_punct(',') || self.eat_punct(';') {}
            if self.eat_punct('}') {
                return Ok(());
            }
            let t = self.peek().clone();
            let ok = match (&t.tok, self.peek_ident().and_then(K::from_keyword)) {
                (_, Some(key)) => {
                    self.bump();
                    f(self, key, t.span)
                }
                // A declaration's keyword (or the end) where the block should go on: its
                // `}` is missing. Said once, at the `{`; the block ends here and the next
                // declaration is read as such, so nothing cascades.
                (Tok::Ident(k), None) if is_keyword(k) => {
                    self.unclosed(open, what, &t);
                    return Ok(());
                }
                (Tok::Eof, None) => {
                    self.unclosed(open, what, &t);
                    return Err(Failed);
                }
                _ => {
                    let message = format!("unexpected {} in {what}", describe(&t.tok));
                    let listed = format!("valid here: {}", keys.join(", "));
                    self.misplaced(Code::UnknownProperty, &t, message, &keys, listed);
                    self.bump();
                    Err(Failed)
                }
            };
            if ok.is_err() {
                self.recover_in_block(&keys);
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

    fn keyed_expr(
        &mut self,
        slot: &mut Option<Keyed<Expr>>,
        key: impl Key,
        span: Span,
    ) -> PResult<()> {
        let key = key.keyword();
        let value = self.eq_value(key, key)?;
        self.set_once(slot, key, span, value);
        Ok(())
    }

    pub(super) fn set_once<T>(
        &mut self,
        slot: &mut Option<Keyed<T>>,
        key: &str,
        span: Span,
        value: T,
    ) {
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
            lateral: None,
            roll: None,
            yaw: None,
            roll_inertia: None,
            yaw_inertia: None,
            modes: Vec::new(),
            on: None,
            contact: ContactDecl::default(),
            modal: ModalDecl::default(),
        };
        self.block("body", |p, key: BodyKey, span| match key {
            BodyKey::Mass => p.keyed_expr(&mut b.mass, key, span),
            BodyKey::Inertia => p.keyed_expr(&mut b.inertia, key, span),
            BodyKey::At => p.keyed_expr(&mut b.at, key, span),
            BodyKey::Length => p.keyed_expr(&mut b.length, key, span),
            BodyKey::RollInertia => p.keyed_expr(&mut b.roll_inertia, key, span),
            BodyKey::YawInertia => p.keyed_expr(&mut b.yaw_inertia, key, span),
            BodyKey::Bounce | BodyKey::Pitch | BodyKey::Lateral | BodyKey::Roll | BodyKey::Yaw => {
                let what = format!("the {} coordinate's name", key.keyword());
                let n = p.name(&what, "a coordinate")?;
                let slot = match key {
                    BodyKey::Bounce => &mut b.bounce,
                    BodyKey::Pitch => &mut b.pitch,
                    BodyKey::Lateral => &mut b.lateral,
                    BodyKey::Roll => &mut b.roll,
                    _ => &mut b.yaw,
                };
                p.set_name_once(slot, key.keyword(), span, n);
                Ok(())
            }
            BodyKey::Mode => {
                let m = p.mode()?;
                b.modes.push(m);
                Ok(())
            }
            BodyKey::On => {
                let n = p.name("the input's name", "an input")?;
                p.set_name_once(&mut b.on, key.keyword(), span, n);
                Ok(())
            }
            BodyKey::Radius
            | BodyKey::ContactHalfWidth
            | BodyKey::Conicity
            | BodyKey::F11
            | BodyKey::F22
            | BodyKey::LateralGravity
            | BodyKey::YawGravity => {
                let slot = b
                    .contact
                    .slots_mut()
                    .into_iter()
                    .find(|(k, _)| *k == key)
                    .map(|(_, slot)| slot)
                    .expect("every contact key has a slot");
                p.keyed_expr(slot, key, span)
            }
            BodyKey::File | BodyKey::Modes | BodyKey::Zeta | BodyKey::Frame | BodyKey::Pick => {
                p.modal_key(&mut b.modal, key, span)
            }
        })?;
        Ok(b)
    }

    fn mode(&mut self) -> PResult<ModeDecl> {
        let dof = self.name("the modal coordinate's name", "a coordinate")?;
        let mut m = ModeDecl {
            dof,
            direction: None,
            order: None,
            frequency: None,
            ei: None,
            damping: None,
            zeta: None,
            modal_mass: None,
            modal_stiffness: None,
        };
        self.block("mode", |p, key: ModeKey, span| match key {
            ModeKey::Order => {
                p.expect_punct('=')?;
                let t = p.peek().clone();
                match t.tok {
                    // Any order that fits reaches the resolver's check of the supported ones.
                    Tok::Number(v) if v >= 1.0 && v.fract() == 0.0 && v <= f64::from(u32::MAX) => {
                        p.bump();
                        p.set_once(&mut m.order, key.keyword(), span, (v as u32, t.span));
                        Ok(())
                    }
                    _ => p.fail("a mode order (1 for the first bending mode, 2, 3, ..)"),
                }
            }
            ModeKey::Direction => {
                p.expect_punct('=')?;
                let t = p.peek().clone();
                match p.peek_ident().and_then(Direction::from_keyword) {
                    Some(d @ (Direction::Vertical | Direction::Lateral)) => {
                        p.bump();
                        p.set_once(&mut m.direction, key.keyword(), span, (d, t.span));
                        Ok(())
                    }
                    _ => p.fail("a bending direction (`vertical` or `lateral`)"),
                }
            }
            ModeKey::Frequency => p.keyed_expr(&mut m.frequency, key, span),
            ModeKey::Ei => p.keyed_expr(&mut m.ei, key, span),
            ModeKey::Damping => p.keyed_expr(&mut m.damping, key, span),
            ModeKey::Zeta => p.keyed_expr(&mut m.zeta, key, span),
            ModeKey::ModalMass | ModeKey::ModalStiffness => {
                p.expect_keyword("as")?;
                let n = p.name("a name for the derived parameter", "a parameter")?;
                let slot = if key == ModeKey::ModalMass {
                    &mut m.modal_mass
                } else {
                    &mut m.modal_stiffness
                };
                p.set_name_once(slot, key.keyword(), span, n);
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
            about: None,
            sides: None,
        };
        self.block("element", |p, key: ElementKey, span| match key {
            ElementKey::Between => {
                let a = p.end()?;
                p.expect_keyword("and")?;
                let b = p.end()?;
                p.set_once(&mut e.between, key.keyword(), span, (a, b));
                Ok(())
            }
            ElementKey::At => p.keyed_expr(&mut e.at, key, span),
            ElementKey::Stiffness => p.keyed_expr(&mut e.stiffness, key, span),
            ElementKey::Damping => p.keyed_expr(&mut e.damping, key, span),
            ElementKey::SeriesStiffness => p.keyed_expr(&mut e.series_stiffness, key, span),
            ElementKey::Inertance => p.keyed_expr(&mut e.inertance, key, span),
            ElementKey::Sides => p.keyed_expr(&mut e.sides, key, span),
            ElementKey::About => {
                p.expect_punct('=')?;
                let t = p.peek().clone();
                match p.peek_ident().and_then(Axis::from_keyword) {
                    Some(axis) => {
                        p.bump();
                        p.set_once(&mut e.about, key.keyword(), span, (axis, t.span));
                        Ok(())
                    }
                    None => p.fail("an axis (`pitch`, `roll` or `yaw`)"),
                }
            }
        })?;
        Ok(e)
    }

    /// `NAME [at EXPR] [side EXPR] [height EXPR]`, in any order, each at most once.
    fn end(&mut self) -> PResult<End> {
        let name = self.name("a body or input name", "a body or input")?;
        let mut end = End {
            name,
            at: None,
            height: None,
            side: None,
            node: None,
        };
        let owner = end.name.text.clone();
        self.placement(
            &owner,
            Some(&mut end.at),
            &mut end.side,
            &mut end.height,
            &mut end.node,
        )?;
        Ok(end)
    }

    /// A point's `at EXPR` (when `at` is given a slot), `side EXPR`, `height EXPR` and
    /// `node N` (or `node = N`), in any order, each at most once. `at = EXPR` (with `=`) is an
    /// element's own key, not the point's.
    pub(super) fn placement(
        &mut self,
        owner: &str,
        mut at: Option<&mut Option<Expr>>,
        side: &mut Option<Expr>,
        height: &mut Option<Expr>,
        node: &mut Option<(i64, Span)>,
    ) -> PResult<()> {
        let words: &[&str] = if at.is_some() {
            &["at", "side", "height", "node"]
        } else {
            &["side", "height", "node"]
        };
        while let Some(key) = self
            .peek_ident()
            .filter(|k| words.contains(k))
            .filter(|k| *k == "node" || !self.next_is_punct('='))
        {
            let key = key.to_string();
            let span = self.bump().span;
            if key == "node" {
                self.eat_punct('=');
                let (label, at) = self.number("a node label of the body's file (`node 1234`)")?;
                if label.fract() != 0.0 || label.abs() > 1e15 {
                    return self.fail("a whole node label");
                }
                if node.is_some() {
                    self.errors.push(
                        Diagnostic::error(
                            Code::PropertyTwice,
                            span,
                            format!("`node` given twice for `{owner}`"),
                        )
                        .with_help("give each point one `node` at most"),
                    );
                }
                *node = Some((label as i64, span.to(at)));
                continue;
            }
            let value = self.expr()?;
            let slot = match key.as_str() {
                "at" => at
                    .as_deref_mut()
                    .expect("`at` is a word only with its slot"),
                "side" => &mut *side,
                _ => &mut *height,
            };
            if slot.is_some() {
                let each = words
                    .iter()
                    .map(|w| format!("one `{w}`"))
                    .collect::<Vec<_>>();
                self.errors.push(
                    Diagnostic::error(
                        Code::PropertyTwice,
                        span,
                        format!("`{key}` given twice for `{owner}`"),
                    )
                    .with_help(format!(
                        "give each point {} at most",
                        either(each.iter().map(String::as_str), false).replace(" or ", " and ")
                    )),
                );
            }
            *slot = Some(value);
        }
        Ok(())
    }
}

impl Parser<'_> {
    /// `NAME { K[ROW, COLUMN] = EXPR .. }` (or `C`, `M`), after `coupling`.
    pub(super) fn coupling(&mut self) -> PResult<CouplingDecl> {
        let name = self.name("a coupling name", "a coupling")?;
        let mut entries = Vec::new();
        self.block("coupling", |p, key: CouplingKey, span| {
            let matrix = match key {
                CouplingKey::K => crate::matrices::MatrixKind::K,
                CouplingKey::C => crate::matrices::MatrixKind::C,
                CouplingKey::M => crate::matrices::MatrixKind::M,
            };
            let (row, col) = p.entry_coordinates(key.keyword())?;
            let shown = format!("{}[{}, {}]", key.keyword(), row.text, col.text);
            let value = p.eq_value(key.keyword(), &shown)?;
            entries.push(CouplingEntry {
                matrix: Keyed {
                    key: span,
                    value: matrix,
                },
                row,
                col,
                value,
            });
            Ok(())
        })?;
        Ok(CouplingDecl { name, entries })
    }

    /// `[ROW, COLUMN]` after an entry's matrix: two coordinate names (the lexer reads the
    /// brackets as one token).
    fn entry_coordinates(&mut self, matrix: &str) -> PResult<(Name, Name)> {
        let Tok::Unit(_) = self.peek().tok else {
            return self.fail(&format!("`[ROW, COLUMN]` after `{matrix}`"));
        };
        let span = self.bump().span;
        let inside = span.start + 1 - self.base..span.end - 1 - self.base;
        let mut names = Vec::new();
        let mut at = inside.start;
        for part in self.text[inside.clone()].split(',') {
            let lead = part.len() - part.trim_start().len();
            let text = part.trim();
            let start = self.base + at + lead;
            names.push(Name {
                text: text.to_string(),
                span: Span::new(start, start + text.len()),
            });
            at += part.len() + 1;
        }
        let is_name = |n: &Name| {
            n.text
                .starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
                && n.text.split('.').all(|s| {
                    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                })
        };
        match names.as_slice() {
            [row, col] if is_name(row) && is_name(col) => Ok((row.clone(), col.clone())),
            _ => {
                self.errors.push(
                    Diagnostic::error(
                        Code::UnexpectedToken,
                        span,
                        format!("expected two coordinate names in `{matrix}[..]`"),
                    )
                    .with_help(format!(
                        "write `{matrix}[ROW, COLUMN] = EXPR`: the coordinate whose equation the \
                         entry adds to, then the one it multiplies"
                    )),
                );
                Err(Failed)
            }
        }
    }
}
