//! A modal body's keys: `file`, `modes`, `zeta`, `frame { .. }` and `pick`.

use super::*;

impl Parser<'_> {
    /// The value of a modal body's key `key` (already read), into `m`.
    pub(super) fn modal_key(&mut self, m: &mut ModalDecl, key: BodyKey, span: Span) -> PResult<()> {
        let word = key.keyword();
        match key {
            BodyKey::File => {
                self.expect_punct('=')?;
                let t = self.peek().clone();
                let Tok::Str(path) = t.tok else {
                    return self.fail("the file's path as a string (`\"carbody.unv\"`)");
                };
                self.bump();
                self.set_once(&mut m.file, word, span, (path, t.span));
            }
            BodyKey::Modes => {
                self.expect_punct('=')?;
                let selection = self.mode_selection()?;
                self.set_once(&mut m.modes, word, span, selection);
            }
            BodyKey::Zeta => {
                self.expect_punct('=')?;
                let mut values = vec![self.expr()?];
                while self.is_punct(',') && !self.next_is_key() {
                    self.bump();
                    values.push(self.expr()?);
                }
                self.set_once(&mut m.zeta, word, span, values);
            }
            BodyKey::Frame => {
                let frame = self.frame()?;
                self.set_once(&mut m.frame, word, span, frame);
            }
            BodyKey::Pick => {
                self.expect_punct('=')?;
                let t = self.peek().clone();
                let pick = match self.peek_ident() {
                    Some("nearest") => {
                        self.bump();
                        let (d, _) = self.number("the tolerance in m (`nearest 0.01`)")?;
                        if d < 0.0 {
                            return self.fail_at(t.span, "a tolerance of at least 0 m");
                        }
                        PickDecl::Nearest(d)
                    }
                    Some("fit") => {
                        self.bump();
                        let (k, _) = self.number("the number of nodes (`fit 4`)")?;
                        if k.fract() != 0.0 || !(2.0..=64.0).contains(&k) {
                            return self.fail_at(t.span, "a fit over 2 to 64 nodes");
                        }
                        PickDecl::Fit(k as usize)
                    }
                    _ => return self.fail("`nearest TOLERANCE` (m) or `fit COUNT` (nodes)"),
                };
                self.set_once(&mut m.pick, word, span, (pick, t.span));
            }
            _ => unreachable!("only a modal body's keys are read here"),
        }
        Ok(())
    }

    /// Whether the token after a `,` is a body key (the list before it has ended).
    fn next_is_key(&self) -> bool {
        matches!(
            self.toks.get(self.pos + 1).map(|t| &t.tok),
            Some(Tok::Ident(w)) if BodyKey::from_keyword(w).is_some()
        )
    }

    /// `7, 8 as Tc, ..` or `frequency < 25 Hz`.
    fn mode_selection(&mut self) -> PResult<ModeSelection> {
        if self.peek_ident() == Some("frequency") {
            self.bump();
            self.expect_punct('<')?;
            let (hz, span) = self.number("a frequency in Hz (`frequency < 25 Hz`)")?;
            match self.peek().tok.clone() {
                Tok::Ident(u) if u == "Hz" => _ = self.bump(),
                Tok::Unit(u) if u.trim() == "Hz" => _ = self.bump(),
                _ => return self.fail("the unit `Hz`"),
            }
            return Ok(ModeSelection::Below(hz, span));
        }
        let mut listed = Vec::new();
        loop {
            let (n, span) = self.number("a mode number of the file (`modes = 7, 8, 9`)")?;
            if n.fract() != 0.0 || n.abs() > 1e15 {
                return self.fail_at(span, "a whole mode number");
            }
            let name = if self.peek_ident() == Some("as") {
                self.bump();
                Some(self.name("the mode's coordinate name", "a coordinate")?)
            } else {
                None
            };
            listed.push(ModeChoice {
                number: n as i64,
                span,
                name,
            });
            let more = self.is_punct(',')
                && matches!(
                    self.toks.get(self.pos + 1).map(|t| &t.tok),
                    Some(Tok::Number(_) | Tok::Punct('-'))
                );
            if !more {
                return Ok(ModeSelection::Listed(listed));
            }
            self.bump();
        }
    }

    /// `{ origin = (X, Y, Z)  axes = "x y z"  scale = S }`.
    fn frame(&mut self) -> PResult<FrameDecl> {
        let mut f = FrameDecl::default();
        self.block("frame", |p, key: FrameKey, span| {
            p.expect_punct('=')?;
            let word = key.keyword();
            match key {
                FrameKey::Origin => {
                    p.expect_punct('(')?;
                    let mut xyz = [0.0; 3];
                    for (k, slot) in xyz.iter_mut().enumerate() {
                        if k > 0 {
                            p.expect_punct(',')?;
                        }
                        *slot = p.number("a coordinate in the file's unit")?.0;
                    }
                    p.expect_punct(')')?;
                    p.set_once(&mut f.origin, word, span, xyz);
                }
                FrameKey::Axes => {
                    let t = p.peek().clone();
                    let Tok::Str(axes) = t.tok else {
                        return p.fail("the file's axes as a string (`\"x y z\"`, `\"-x y -z\"`)");
                    };
                    p.bump();
                    p.set_once(&mut f.axes, word, span, (axes, t.span));
                }
                FrameKey::Scale => {
                    let (s, at) = p.number("metres per unit of the file (`0.001` for mm)")?;
                    if s.is_nan() || s <= 0.0 {
                        return p.fail_at(at, "a positive scale");
                    }
                    p.set_once(&mut f.scale, word, span, (s, at));
                }
            }
            Ok(())
        })?;
        Ok(f)
    }

    /// A number literal, with an optional sign, and its span.
    pub(super) fn number(&mut self, what: &str) -> PResult<(f64, Span)> {
        let start = self.peek().span;
        let sign = if self.eat_punct('-') { -1.0 } else { 1.0 };
        match self.peek().tok {
            Tok::Number(v) => {
                let end = self.bump().span;
                Ok((sign * v, Span::new(start.start, end.end)))
            }
            _ => self.fail(what),
        }
    }

    /// An error at `span`: `expected` is what a valid value is.
    fn fail_at<T>(&mut self, span: Span, expected: &str) -> PResult<T> {
        self.errors.push(
            Diagnostic::error(Code::UnexpectedToken, span, format!("expected {expected}"))
                .with_help(format!("write {expected} here")),
        );
        Err(Failed)
    }
}
