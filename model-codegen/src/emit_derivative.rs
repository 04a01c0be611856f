//! Emission of the matrices' derivatives with respect to each primary parameter: one match
//! arm per parameter assigning the non-zero entries of `dM/dp`, `dC/dp`, .. and of the input
//! positions' derivatives (symbolic, simplified, chained through the derived parameters by
//! `model_frontend::derivative`), and the same derivatives as text.

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use model_frontend::derivative::{derivative_text, primaries};
use model_frontend::{CheckedModel, SymbolicSystem};

use crate::emit::{poly_tokens, usize_lit, ShapeNames};

/// `derivative_at` and `symbolic_derivative_text` for the model's `impl` block: reads the
/// parameter struct through `unpack` and `derive` (the `assemble` function's prologue).
pub(crate) fn derivative_fns(
    model: &CheckedModel,
    params_ty: &Ident,
    sizes: (usize, usize, usize),
    unpack: &[TokenStream],
    derive: &[TokenStream],
) -> TokenStream {
    let v = &model.vehicle;
    let names = primaries(v);
    let systems: Vec<SymbolicSystem> = names
        .iter()
        .map(|p| {
            model
                .symbolic
                .derivative(v, p)
                .expect("a primary parameter can be differentiated by")
        })
        .collect();
    let refs: Vec<&SymbolicSystem> = systems.iter().collect();
    let shapes = ShapeNames::new(v, &refs);
    let shape_lets = &shapes.lets;
    let arms = names.iter().zip(&systems).map(|(name, d)| {
        let assigns = assignments(d, &shapes);
        quote! { #name => { #(#assigns)* } }
    });
    let texts = names.iter().zip(&systems).map(|(name, d)| {
        let text = derivative_text(v, name, d);
        quote! { #name => Some(#text) }
    });
    let (n, ni, no) = (usize_lit(sizes.0), usize_lit(sizes.1), usize_lit(sizes.2));
    quote! {
        /// The derivatives of the matrices and input positions at `params` with respect to the
        /// primary parameter `wrt`, in straight-line code; `None` for another name.
        #[allow(non_snake_case, unused_variables, unused_mut, clippy::all)]
        pub fn derivative_at(
            params: &#params_ty,
            wrt: &str,
        ) -> Option<::model_runtime::FixedSystem<#n, #ni, #no>> {
            #(#unpack)*
            #(#derive)*
            #(#shape_lets)*
            let mut sys = ::model_runtime::FixedSystem::<#n, #ni, #no>::zeros();
            match wrt {
                #(#arms)*
                _ => return None,
            }
            Some(sys)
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
