//! Expressions: `+ -` over `* /` over unary minus over `^` (right-associative) over numbers,
//! names, calls and parentheses.

use super::*;

impl Parser<'_> {
    /// A sum of terms; resets the node budget at the outermost level.
    pub(super) fn expr(&mut self) -> PResult<Expr> {
        if self.depth == 0 {
            self.nodes = 0;
        }
        let mut lhs = self.term()?;
        loop {
            let op = if self.is_punct('+') {
                BinOp::Add
            } else if self.is_punct('-') {
                BinOp::Sub
            } else {
                return Ok(lhs);
            };
            self.bump();
            self.node()?;
            let rhs = self.term()?;
            lhs = bin(op, lhs, rhs);
        }
    }

    fn term(&mut self) -> PResult<Expr> {
        let mut lhs = self.unary()?;
        loop {
            let op = if self.is_punct('*') {
                BinOp::Mul
            } else if self.is_punct('/') {
                BinOp::Div
            } else {
                return Ok(lhs);
            };
            self.bump();
            self.node()?;
            let rhs = self.unary()?;
            lhs = bin(op, lhs, rhs);
        }
    }

    fn unary(&mut self) -> PResult<Expr> {
        self.node()?;
        if self.depth >= MAX_DEPTH {
            let span = self.peek().span;
            self.errors.push(
                Diagnostic::error(
                    Code::LimitExceeded,
                    span,
                    format!("expression nested deeper than {MAX_DEPTH} levels"),
                )
                .with_help("split it into `let` parameters"),
            );
            return Err(Failed);
        }
        self.depth += 1;
        let result = self.unary_inner();
        self.depth -= 1;
        result
    }

    fn unary_inner(&mut self) -> PResult<Expr> {
        if self.is_punct('-') {
            let start = self.bump().span;
            let inner = self.unary()?;
            let span = start.to(inner.span);
            return Ok(Expr {
                kind: ExprKind::Neg(Box::new(inner)),
                span,
            });
        }
        let base = self.primary()?;
        if self.eat_punct('^') {
            let exp = self.unary()?;
            return Ok(bin(BinOp::Pow, base, exp));
        }
        Ok(base)
    }

    fn primary(&mut self) -> PResult<Expr> {
        let t = self.peek().clone();
        match t.tok {
            Tok::Number(v) => {
                self.bump();
                Ok(Expr {
                    kind: ExprKind::Num(v),
                    span: t.span,
                })
            }
            Tok::Ident(name) if !is_keyword(&name) => {
                self.bump();
                if self.is_punct('(') {
                    let open = self.bump().span;
                    let mut args = Vec::new();
                    if !self.is_punct(')') {
                        args.push(self.expr()?);
                        while self.eat_punct(',') {
                            args.push(self.expr()?);
                        }
                    }
                    let close = self.expect_close(open, ')', "function's argument")?;
                    let callee = Name {
                        text: name,
                        span: t.span,
                    };
                    Ok(Expr {
                        kind: ExprKind::Call(callee, args),
                        span: t.span.to(close),
                    })
                } else {
                    Ok(Expr {
                        kind: ExprKind::Name(name),
                        span: t.span,
                    })
                }
            }
            // A keyword on the line of its expression, stood in for by its name.
            Tok::Ident(name) if !self.starts_line() => {
                self.bump();
                self.keyword_in_expression(&name, t.span);
                Ok(Expr {
                    kind: ExprKind::Name(name),
                    span: t.span,
                })
            }
            Tok::Punct('(') => {
                let open = self.bump().span;
                let inner = self.expr()?;
                let close = self.expect_close(open, ')', "parenthesis")?;
                Ok(Expr {
                    kind: inner.kind,
                    span: t.span.to(close),
                })
            }
            _ => self.fail("an expression (number, parameter, function call or `(`)"),
        }
    }
}

fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
    let span = a.span.to(b.span);
    Expr {
        kind: ExprKind::Bin(op, Box::new(a), Box::new(b)),
        span,
    }
}
