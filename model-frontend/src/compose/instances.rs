//! Instances of assemblies: `use ASSEMBLY INSTANCE(ARG = EXPR, ..)` becomes the assembly's
//! items, each placed in the instance's region of the source map (so that a diagnostic shows
//! the chain of instances), its names prefixed with the instance's (`front.frame`), its
//! arguments replaced by their values.

use std::collections::{HashMap, HashSet};
use std::rc::Rc;

use super::visit::{declared_names, walk_expr, walk_item, Shift, VisitMut};
use super::Composer;
use crate::ast::*;
use crate::diagnostic::Diagnostic;
use crate::source::Frame;

/// The most declarations one model may expand to.
pub const MAX_ITEMS: usize = 100_000;

/// The names inside one instance: its prefix, its arguments' values, its own items.
struct Scope<'a> {
    assembly: &'a str,
    prefix: String,
    args: &'a HashMap<String, Expr>,
    locals: HashSet<String>,
    errors: Vec<Diagnostic>,
}

impl Scope<'_> {
    fn is_local(&self, name: &str) -> bool {
        let first = name.split('.').next().unwrap_or(name);
        self.locals.contains(first)
    }
}

impl VisitMut for Scope<'_> {
    fn declared(&mut self, name: &mut Name) {
        name.text = format!("{}{}", self.prefix, name.text);
    }

    fn body_ref(&mut self, name: &mut Name) {
        if let Some(value) = self.args.get(&name.text) {
            match &value.kind {
                ExprKind::Name(body) => {
                    name.text = body.clone();
                    name.span = value.span;
                }
                _ => self.errors.push(
                    Diagnostic::error(
                        value.span,
                        format!(
                            "argument `{}` of assembly `{}` names a body or input, but is given an expression",
                            name.text, self.assembly
                        ),
                    )
                    .with_help(format!("write `{} = BODY` with a body's or input's name", name.text)),
                ),
            }
        } else if self.is_local(&name.text) {
            self.declared(name);
        }
    }

    fn expr(&mut self, e: &mut Expr) {
        if let ExprKind::Name(n) = &e.kind {
            if let Some(value) = self.args.get(n) {
                *e = value.clone();
                return;
            }
            if self.is_local(n) {
                e.kind = ExprKind::Name(format!("{}{n}", self.prefix));
            }
        }
        walk_expr(self, e);
    }
}

impl Composer<'_> {
    /// The items of one instance, nested instances expanded; `prefix` is the enclosing
    /// instance's (`train.` inside `train`), `stack` the assemblies being expanded.
    pub(super) fn instantiate(
        &mut self,
        assemblies: &[Rc<AssemblyDecl>],
        u: &UseDecl,
        prefix: &str,
        stack: &[String],
    ) -> Vec<Item> {
        let Some(a) = assemblies
            .iter()
            .find(|a| a.name.text == u.assembly.text)
            .cloned()
        else {
            let known: Vec<&str> = assemblies.iter().map(|a| a.name.text.as_str()).collect();
            let help = if known.is_empty() {
                "declare it with `assembly NAME(ARG, ..) { .. }`".to_string()
            } else {
                format!("assemblies: {}", known.join(", "))
            };
            self.errors.push(
                Diagnostic::error(
                    u.assembly.span,
                    format!("unknown assembly `{}`", u.assembly.text),
                )
                .with_help(help),
            );
            return Vec::new();
        };
        if stack.contains(&a.name.text) {
            let mut cycle = stack.to_vec();
            cycle.push(a.name.text.clone());
            self.errors.push(
                Diagnostic::error(
                    u.assembly.span,
                    format!(
                        "assembly `{}` uses itself: {}",
                        a.name.text,
                        cycle.join(" -> ")
                    ),
                )
                .with_help("an assembly may use other assemblies, never itself"),
            );
            return Vec::new();
        }
        let Some(args) = self.arguments(&a, u) else {
            return Vec::new();
        };
        if self.expanded > MAX_ITEMS {
            // Reported once, where the limit was passed.
            return Vec::new();
        }
        self.expanded += a.items.len();
        if self.expanded > MAX_ITEMS {
            self.errors.push(
                Diagnostic::error(
                    u.span,
                    format!("the model expands to more than {MAX_ITEMS} declarations"),
                )
                .with_help("is an assembly used far more often than meant?"),
            );
            return Vec::new();
        }
        let full = format!("{prefix}{}", u.instance.text);
        let shift = self.sources.instantiate(
            a.span,
            Frame {
                instance: full.clone(),
                assembly: a.name.text.clone(),
                at: u.span,
            },
        );
        let mut locals = HashSet::new();
        for item in &a.items {
            let names = match item {
                Item::Use(inner) => vec![inner.instance.text.clone()],
                other => declared_names(other),
            };
            for n in names {
                locals.insert(n.split('.').next().unwrap_or(&n).to_string());
            }
        }
        let mut scope = Scope {
            assembly: &a.name.text,
            prefix: format!("{full}."),
            args: &args,
            locals,
            errors: Vec::new(),
        };
        let mut inner_stack = stack.to_vec();
        inner_stack.push(a.name.text.clone());
        let mut instances = HashMap::new();
        let mut out = Vec::new();
        for item in &a.items {
            let mut item = item.clone();
            walk_item(&mut Shift(shift), &mut item);
            if let Item::Use(inner) = &mut item {
                for (_, value) in &mut inner.args {
                    scope.expr(value);
                }
                self.errors.append(&mut scope.errors);
                if self.unique_instance(&mut instances, &inner.instance) {
                    out.extend(self.instantiate(assemblies, inner, &scope.prefix, &inner_stack));
                }
            } else {
                walk_item(&mut scope, &mut item);
                out.push(item);
            }
        }
        self.errors.append(&mut scope.errors);
        out
    }

    /// The arguments of a `use` by name, or `None` after reporting unknown, repeated and
    /// missing ones.
    fn arguments(&mut self, a: &AssemblyDecl, u: &UseDecl) -> Option<HashMap<String, Expr>> {
        let before = self.errors.len();
        let expected: Vec<&str> = a.args.iter().map(|n| n.text.as_str()).collect();
        let mut args = HashMap::new();
        for (name, value) in &u.args {
            if !expected.contains(&name.text.as_str()) {
                let help = if expected.is_empty() {
                    format!("`{}` takes no arguments", a.name.text)
                } else {
                    format!("its arguments: {}", expected.join(", "))
                };
                self.errors.push(
                    Diagnostic::error(
                        name.span,
                        format!("assembly `{}` has no argument `{}`", a.name.text, name.text),
                    )
                    .with_help(help),
                );
            } else if args.insert(name.text.clone(), value.clone()).is_some() {
                self.errors.push(
                    Diagnostic::error(name.span, format!("argument `{}` given twice", name.text))
                        .with_help("give each argument once"),
                );
            }
        }
        let missing: Vec<&str> = expected
            .iter()
            .copied()
            .filter(|n| !args.contains_key(*n))
            .collect();
        if !missing.is_empty() {
            self.errors.push(
                Diagnostic::error(
                    u.instance.span,
                    format!(
                        "instance `{}` of `{}` is missing argument{} {}",
                        u.instance.text,
                        a.name.text,
                        if missing.len() == 1 { "" } else { "s" },
                        missing
                            .iter()
                            .map(|m| format!("`{m}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
                .with_help(format!(
                    "write `use {} {}({})`",
                    a.name.text,
                    u.instance.text,
                    expected
                        .iter()
                        .map(|n| format!("{n} = .."))
                        .collect::<Vec<_>>()
                        .join(", ")
                )),
            );
        }
        (self.errors.len() == before).then_some(args)
    }

    /// Registers an instance's name in its scope, reporting a second instance of that name.
    pub(super) fn unique_instance(
        &mut self,
        seen: &mut HashMap<String, usize>,
        name: &Name,
    ) -> bool {
        if let Some(&first) = seen.get(&name.text) {
            let place = self.sources.position(first);
            self.errors.push(
                Diagnostic::error(name.span, format!("a second instance named `{}`", name.text))
                    .with_help(format!(
                        "`{}` is already an instance (at {place}); their items would clash: choose another name",
                        name.text
                    )),
            );
            false
        } else {
            seen.insert(name.text.clone(), name.span.start);
            true
        }
    }
}
