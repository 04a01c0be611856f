//! The token helpers every emitter shares: the mode-shape locals ([`ShapeNames`]),
//! identifiers, literals and polynomials as Rust tokens.

use std::collections::{BTreeMap, HashMap};

use proc_macro2::{Ident, Literal, Span as PmSpan, TokenStream};
use quote::{format_ident, quote};

use model_frontend::ir::Vehicle;
use model_frontend::poly::{Atom, Monomial, Poly};

/// The mode-shape values used by the matrices, bound once to local variables.
pub(crate) struct ShapeNames<'v> {
    vehicle: &'v Vehicle,
    locals: BTreeMap<Atom, Ident>,
    pub(crate) lets: Vec<TokenStream>,
}

impl<'v> ShapeNames<'v> {
    pub(crate) fn new(v: &'v Vehicle, systems: &[&model_frontend::SymbolicSystem]) -> Self {
        let mut atoms = Vec::new();
        for s in systems {
            for (_, mat) in s.named() {
                for p in &mat.data {
                    p.atoms(&mut atoms);
                }
            }
        }
        let mut me = ShapeNames {
            vehicle: v,
            locals: BTreeMap::new(),
            lets: Vec::new(),
        };
        let mut count: HashMap<(String, u8), usize> = HashMap::new();
        for a in atoms {
            if let Atom::Shape { mode, deriv, xi } = &a {
                let k = count.entry((mode.clone(), *deriv)).or_insert(0);
                let prefix = match deriv {
                    0 => "x".to_string(),
                    1 => "dx".to_string(),
                    k => format!("d{k}x"),
                };
                let local = format_ident!("{}_{}_{}", prefix, rust_name(&mode.to_lowercase()), *k);
                *k += 1;
                let call = shape_call(&me, mode, *deriv, xi);
                me.lets.push(quote! { let #local = #call; });
                me.locals.insert(a.clone(), local);
            }
        }
        me
    }

    /// `shape_<dof>` and `slope_<dof>` for each mode: the eigenfunction with its constants.
    pub(crate) fn functions(&self) -> Vec<TokenStream> {
        let mut out = Vec::new();
        for m in &self.vehicle.modes {
            // A file's modes enter the rows as numbers: no function.
            let Some(sh) = m.shape.beam() else {
                continue;
            };
            let lambda = literal(sh.lambda);
            let g = literal_signed(sh.g);
            let omg = literal_signed(sh.one_minus_g);
            let opg = literal_signed(sh.one_plus_g);
            let x = shape_fn(&m.dof, 0);
            let dx = shape_fn(&m.dof, 1);
            let doc_x = format!(
                "Mode shape X of `{}` (free-free beam mode {}) at `xi` from the beam centre: \
                 sin u + sinh u - g (cos u + cosh u), u = bL (xi/L + 1/2), written without the \
                 cancellation of sinh u - g cosh u.",
                m.dof, sh.order
            );
            let doc_dx = format!("Slope dX/dxi (1/m) of the mode shape of `{}`.", m.dof);
            let dk = shape_fn(&m.dof, 2);
            let doc_dk = format!(
                "The k-th derivative d^k X/dxi^k (1/m^k) of the mode shape of `{}` (in the \
                 derivatives of the matrices with respect to positions and lengths).",
                m.dof
            );
            out.push(quote! {
                #[doc = #doc_x]
                #[allow(dead_code)]
                fn #x(xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    u.sin() - #g * u.cos() + 0.5 * (#omg * u.exp() - #opg * (-u).exp())
                }
                #[doc = #doc_dx]
                #[allow(dead_code)]
                fn #dx(xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    #lambda / length * (u.cos() + #g * u.sin() + 0.5 * (#omg * u.exp() + #opg * (-u).exp()))
                }
                #[doc = #doc_dk]
                #[allow(dead_code)]
                fn #dk(k: i32, xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    let shift = f64::from(k) * ::std::f64::consts::FRAC_PI_2;
                    let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                    (#lambda / length).powi(k)
                        * ((u + shift).sin() - #g * (u + shift).cos()
                            + 0.5 * (#omg * u.exp() - sign * #opg * (-u).exp()))
                }
            });
        }
        out
    }
}

fn shape_fn(mode: &str, deriv: u8) -> Ident {
    let m = rust_name(&mode.to_lowercase());
    match deriv {
        0 => format_ident!("shape_{}", m),
        1 => format_ident!("slope_{}", m),
        _ => format_ident!("shape_derivative_{}", m),
    }
}

/// The call that computes mode `mode`'s shape derivative of order `deriv` at `xi`.
fn shape_call(locals: &ShapeNames, mode: &str, deriv: u8, xi: &Poly) -> TokenStream {
    let f = shape_fn(mode, deriv);
    let inner = poly_tokens(xi, locals);
    let length = locals
        .vehicle
        .mode(mode)
        .map_or_else(Poly::zero, |m| m.length.clone());
    let l = poly_tokens(&length, locals);
    if deriv <= 1 {
        quote! { Self::#f(#inner, #l) }
    } else {
        let k = proc_macro2::Literal::i32_unsuffixed(i32::from(deriv));
        quote! { Self::#f(#k, #inner, #l) }
    }
}

pub(crate) fn field_doc(doc: &str, unit: &str) -> String {
    if unit.is_empty() {
        doc.to_string()
    } else {
        format!("{doc} [{unit}]")
    }
}

/// The Rust identifier of a DSL name: an instance's dotted name (`front.m_T`) with `__` for
/// each dot.
pub(crate) fn ident(name: &str) -> Ident {
    Ident::new(&rust_name(name), PmSpan::call_site())
}

/// A DSL name as a Rust identifier's text: dots become `__`.
pub(crate) fn rust_name(name: &str) -> String {
    name.replace('.', "__")
}

pub(crate) fn usize_lit(x: usize) -> Literal {
    Literal::usize_unsuffixed(x)
}

pub(crate) fn literal(x: f64) -> Literal {
    Literal::f64_unsuffixed(x)
}

pub(crate) fn literal_signed(x: f64) -> TokenStream {
    if x.is_nan() {
        quote! { f64::NAN }
    } else if x < 0.0 {
        let l = literal(-x);
        quote! { -#l }
    } else {
        let l = literal(x);
        quote! { #l }
    }
}

/// Rust code computing a polynomial from local variables named after the parameters.
pub(crate) fn poly_tokens(p: &Poly, locals: &ShapeNames) -> TokenStream {
    let mut out = TokenStream::new();
    let terms: Vec<(&Monomial, f64)> = p.terms().collect();
    if terms.is_empty() {
        return quote! { 0.0 };
    }
    for (i, (m, c)) in terms.into_iter().enumerate() {
        let mag = term_tokens(m, c.abs(), locals);
        out.extend(match (i, c < 0.0) {
            (0, true) => quote! { -#mag },
            (0, false) => mag,
            (_, true) => quote! { - #mag },
            (_, false) => quote! { + #mag },
        });
    }
    out
}

fn term_tokens(m: &Monomial, c: f64, locals: &ShapeNames) -> TokenStream {
    let num: Vec<TokenStream> =
        m.0.iter()
            .filter(|(_, e)| *e > 0)
            .map(|(a, e)| factor_tokens(a, *e, locals))
            .collect();
    let den: Vec<TokenStream> =
        m.0.iter()
            .filter(|(_, e)| *e < 0)
            .map(|(a, e)| factor_tokens(a, -e, locals))
            .collect();
    let mut t = if num.is_empty() || c != 1.0 {
        let l = literal(c);
        quote! { #l }
    } else {
        TokenStream::new()
    };
    for (k, f) in num.iter().enumerate() {
        if k == 0 && t.is_empty() {
            t = f.clone();
        } else {
            t.extend(quote! { * #f });
        }
    }
    for f in den {
        t.extend(quote! { / #f });
    }
    t
}

fn factor_tokens(a: &Atom, e: i32, locals: &ShapeNames) -> TokenStream {
    let base = atom_tokens(a, locals);
    if e == 1 {
        base
    } else {
        let e = Literal::i32_unsuffixed(e);
        quote! { #base.powi(#e) }
    }
}

fn atom_tokens(a: &Atom, locals: &ShapeNames) -> TokenStream {
    if let Some(local) = locals.locals.get(a) {
        return quote! { #local };
    }
    match a {
        Atom::Param(n) => {
            let id = ident(n);
            quote! { #id }
        }
        Atom::Func(f, arg) => {
            let inner = poly_tokens(arg, locals);
            let method = format_ident!("{}", f.name());
            quote! { (#inner).#method() }
        }
        // A shape not bound to a local is computed in place.
        Atom::Shape { mode, deriv, xi } => shape_call(locals, mode, *deriv, xi),
        Atom::Pow(b, e) => {
            let b = poly_tokens(b, locals);
            let e = poly_tokens(e, locals);
            quote! { (#b).powf(#e) }
        }
        Atom::Gravity => {
            let g = Literal::f64_suffixed(model_frontend::poly::GRAVITY);
            quote! { #g }
        }
    }
}
