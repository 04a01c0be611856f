//! Composition's declarations: `assembly NAME(ARG, ..) { .. }` and `use ASSEMBLY INSTANCE(..)`.

use super::*;

impl Parser<'_> {
    /// `assembly NAME(ARG, ARG = DEFAULT, ..) { ITEMS }` after its keyword.
    pub(super) fn assembly(&mut self, kw_span: Span) -> PResult<AssemblyDecl> {
        let name = self.name("the assembly's name", "an assembly")?;
        let open = self.expect_punct('(')?;
        let mut args = Vec::new();
        if !self.is_punct(')') {
            loop {
                let name = self.name("an argument's name", "an argument")?;
                let default = if self.eat_punct('=') {
                    Some(self.expr()?)
                } else {
                    None
                };
                args.push((name, default));
                if !self.eat_punct(',') {
                    break;
                }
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

    /// `use ASSEMBLY INSTANCE(EXPR, .., ARG = EXPR, ..)` after its keyword.
    pub(super) fn use_decl(&mut self, kw_span: Span) -> PResult<UseDecl> {
        let assembly = self.name("the assembly's name", "an assembly")?;
        let instance = self.name("the instance's name", "an instance")?;
        let open = self.expect_punct('(')?;
        let mut args = Vec::new();
        if !self.is_punct(')') {
            loop {
                // `NAME = EXPR` by name, else an expression by position.
                let name = match self.peek_ident() {
                    Some(_) if self.next_is_punct('=') => {
                        let name = self.name("an argument's name", "an argument")?;
                        self.bump();
                        Some(name)
                    }
                    _ => None,
                };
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
}
