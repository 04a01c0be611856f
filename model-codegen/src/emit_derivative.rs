//! Emission of the matrices' derivatives with respect to each primary parameter: one match
//! arm per parameter assigning the non-zero entries of `dM/dp`, `dC/dp`, .. and of the input
//! positions' derivatives (symbolic, simplified, chained through the derived parameters by
//! `model_frontend::derivative`), and the same derivatives as text.
//!
//! Derived parameters' definitions never contain mode shapes (the shapes enter the matrices
//! directly), so the prologue binds them without shape locals.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use std::collections::BTreeSet;

use model_frontend::derivative::{derivative_text, primaries};
use model_frontend::ir::{ParamValue, Vehicle};
use model_frontend::poly::Atom;
use model_frontend::tape::Tape;
use model_frontend::{CheckedModel, SymbolicSystem};

use crate::tokens::{ident, literal_signed, poly_tokens, rust_name, usize_lit, ShapeNames};

/// `derivative_at` and `symbolic_derivative_text` for the model's `impl` block: straight-line
/// functions, one per primary parameter, or above [`STRAIGHT_LINE_LIMIT`] entries tapes.
pub(crate) fn derivative_fns(
    model: &CheckedModel,
    params_ty: &Ident,
    sizes: (usize, usize, usize),
) -> TokenStream {
    let v = &model.vehicle;
    let (n, ni, no) = (usize_lit(sizes.0), usize_lit(sizes.1), usize_lit(sizes.2));
    // A pinned parameter has no derivative: its points' nodes were picked at its default.
    let names: Vec<String> = primaries(v)
        .into_iter()
        .filter(|p| v.pinned(p).is_none())
        .collect();
    let systems: Vec<SymbolicSystem> = names
        .iter()
        .map(|p| {
            model
                .symbolic
                .derivative(v, p)
                .expect("a primary parameter can be differentiated by")
        })
        .collect();
    let entries: usize = systems.iter().map(nonzeros).sum();
    if entries > STRAIGHT_LINE_LIMIT {
        return tapes(model, params_ty, sizes, &names, &systems);
    }
    // One function per parameter, binding only the parameters and shapes its entries use:
    // a train's derivatives are thousands of assignments, each touching a few of them.
    let fns: Vec<Ident> = names
        .iter()
        .map(|p| format_ident!("derivative_wrt_{}", rust_name(p)))
        .collect();
    let bodies = fns.iter().zip(&systems).map(|(f, d)| {
        let shapes = ShapeNames::new(v, &[d]);
        let bind = prologue(v, d);
        let shape_lets = &shapes.lets;
        let assigns = assignments(d, &shapes);
        quote! {
            #[allow(non_snake_case, unused_variables, unused_mut, clippy::all)]
            fn #f(params: &#params_ty) -> ::model_runtime::DynSystem {
                #(#bind)*
                #(#shape_lets)*
                let mut sys = ::model_runtime::DynSystem::zeros(#n, #ni, #no);
                #(#assigns)*
                sys
            }
        }
    });
    let arms = names
        .iter()
        .zip(&fns)
        .map(|(name, f)| quote! { #name => Self::#f(params) });
    let texts = names.iter().zip(&systems).map(|(name, d)| {
        let text = derivative_text(v, name, d);
        quote! { #name => Some(#text) }
    });
    quote! {
        #(#bodies)*

        /// The derivatives of the matrices and input positions at `params` with respect to the
        /// primary parameter `wrt`, in straight-line code; `None` for another name.
        pub fn derivative_at(params: &#params_ty, wrt: &str) -> Option<::model_runtime::DynSystem> {
            Some(match wrt {
                #(#arms,)*
                _ => return None,
            })
        }

        /// The symbolic derivatives with respect to the primary parameter `wrt`, as text.
        pub fn symbolic_derivative_text(wrt: &str) -> Option<&'static str> {
            match wrt {
                #(#texts,)*
                _ => None,
            }
        }
    }
}

/// Above this many non-zero derivative entries over all primary parameters, the derivatives
/// are emitted as tapes (`model_frontend::tape`, evaluated by `model_runtime::tape`) rather
/// than straight-line code. Measured (release, a crate with one `vehicle!` call on the
/// 20-vehicle benchmark file, 64 primary parameters, about 5 000 entries): 10.5 s with
/// straight-line derivatives, against 5.9 s without any.
pub const STRAIGHT_LINE_LIMIT: usize = 1500;

/// The non-zero entries of `d` (matrices and input positions).
fn nonzeros(d: &SymbolicSystem) -> usize {
    let matrices: usize = d
        .named()
        .iter()
        .map(|(_, m)| m.data.iter().filter(|p| !p.is_zero()).count())
        .sum();
    matrices + d.input_positions.iter().filter(|p| !p.is_zero()).count()
}

/// The derivatives as one static tape per primary parameter, evaluated at the parameters'
/// values (primary and derived, in the file's order).
fn tapes(
    model: &CheckedModel,
    params_ty: &Ident,
    sizes: (usize, usize, usize),
    names: &[String],
    systems: &[SymbolicSystem],
) -> TokenStream {
    let v = &model.vehicle;
    let (n, ni, no) = (usize_lit(sizes.0), usize_lit(sizes.1), usize_lit(sizes.2));
    let table = |t: &[u32]| {
        let items = t.iter().map(|&x| Literal::u32_unsuffixed(x));
        quote! { ::std::borrow::Cow::Borrowed(&[#(#items),*]) }
    };
    let tapes = systems.iter().map(|d| {
        let t = Tape::of(v, d);
        let (ops, entries) = (table(&t.ops), table(&t.entries));
        let consts = t.consts.iter().map(|&c| literal_signed(c));
        quote! {
            ::model_runtime::tape::Tape {
                ops: #ops,
                consts: ::std::borrow::Cow::Borrowed(&[#(#consts),*]),
                entries: #entries,
            }
        }
    });
    let count = usize_lit(names.len());
    let arms = names.iter().enumerate().map(|(k, name)| {
        let k = usize_lit(k);
        quote! { #name => #k }
    });
    let texts = names.iter().zip(systems).map(|(name, d)| {
        let text = derivative_text(v, name, d);
        quote! { #name => Some(#text) }
    });
    let bind = bindings(v, |_| true);
    let all = v.params.iter().map(|p| ident(&p.name));
    let orders = v
        .modes
        .iter()
        .map(|m| Literal::u32_unsuffixed(m.shape.beam().map_or(0, |b| b.order)));
    quote! {
        /// The derivatives of the matrices and input positions at `params` with respect to the
        /// primary parameter `wrt`, from one tape per parameter; `None` for another name.
        #[allow(non_snake_case, clippy::all)]
        pub fn derivative_at(params: &#params_ty, wrt: &str) -> Option<::model_runtime::DynSystem> {
            static TAPES: [::model_runtime::tape::Tape; #count] = [#(#tapes),*];
            let index = match wrt {
                #(#arms,)*
                _ => return None,
            };
            #(#bind)*
            let values = [#(#all),*];
            Some(::model_runtime::tape::evaluate(&TAPES[index], &values, &[#(#orders),*], (#n, #ni, #no)))
        }

        /// The symbolic derivatives with respect to the primary parameter `wrt`, as text.
        pub fn symbolic_derivative_text(wrt: &str) -> Option<&'static str> {
            match wrt {
                #(#texts,)*
                _ => None,
            }
        }
    }
}

/// The [`bindings`] of the parameters `d` uses, through the derived parameters' definitions
/// and the beams' lengths.
fn prologue(v: &Vehicle, d: &SymbolicSystem) -> Vec<TokenStream> {
    let mut atoms = Vec::new();
    let mut used: BTreeSet<String> = BTreeSet::new();
    for (_, mat) in d.named() {
        for p in &mat.data {
            used.extend(p.params());
            p.atoms(&mut atoms);
        }
    }
    for p in &d.input_positions {
        used.extend(p.params());
        p.atoms(&mut atoms);
    }
    for a in &atoms {
        if let Atom::Shape { mode, .. } = a {
            if let Some(m) = v.mode(mode) {
                used.extend(m.length.params());
            }
        }
    }
    // Derived parameters in reverse order close the set over their definitions.
    for p in v.params.iter().rev() {
        if let ParamValue::Derived(e) = &p.value {
            if used.contains(&p.name) {
                used.extend(e.params());
            }
        }
    }
    bindings(v, |name| used.contains(name))
}

/// `let NAME = params.NAME;` for the primary parameters `keep` accepts, then `let NAME = EXPR;`
/// for the derived ones (in the file's dependency order).
fn bindings(v: &Vehicle, keep: impl Fn(&str) -> bool) -> Vec<TokenStream> {
    let mut unpack = Vec::new();
    let mut derive = Vec::new();
    let no_shapes = ShapeNames::new(v, &[]);
    for p in v.params.iter().filter(|p| keep(&p.name)) {
        let id = ident(&p.name);
        match &p.value {
            ParamValue::Primary(_) => unpack.push(quote! { let #id = params.#id; }),
            ParamValue::Derived(e) => {
                let code = poly_tokens(e, &no_shapes);
                derive.push(quote! { let #id = #code; });
            }
        }
    }
    unpack.extend(derive);
    unpack
}

/// `sys.FIELD[(i, j)] = EXPR;` for each non-zero entry of `d`, and the input positions.
pub(crate) fn assignments(d: &SymbolicSystem, shapes: &ShapeNames) -> Vec<TokenStream> {
    let mut out = Vec::new();
    for (kind, mat) in d.named() {
        let f = format_ident!("{}", kind.field());
        for i in 0..mat.rows {
            for j in 0..mat.cols {
                let e = mat.get(i, j);
                if !e.is_zero() {
                    let code = poly_tokens(e, shapes);
                    let (i, j) = (usize_lit(i), usize_lit(j));
                    out.push(quote! { sys.#f[(#i, #j)] = #code; });
                }
            }
        }
    }
    for (i, p) in d.input_positions.iter().enumerate() {
        if !p.is_zero() {
            let code = poly_tokens(p, shapes);
            let i = usize_lit(i);
            out.push(quote! { sys.input_positions[#i] = #code; });
        }
    }
    out
}
