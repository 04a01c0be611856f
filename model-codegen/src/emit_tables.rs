//! Emission of the sparse solver as tables: the front end's [`Program`] (flat index arrays)
//! in a `static`, run by `model_runtime::sparse`. The operations and their order are those of
//! the straight-line code (`emit_solver`), so the results are the same bit for bit; what
//! changes is what rustc compiles: a few arrays of integers instead of one statement per
//! operation, so that the compile time of a large vehicle (a train) stays small.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use model_frontend::elimination::Program;

/// A table as a borrowed static slice.
fn table(v: &[u32]) -> TokenStream {
    let items = v.iter().map(|&x| Literal::u32_unsuffixed(x));
    quote! { ::std::borrow::Cow::Borrowed(&[#(#items),*]) }
}

/// The body of `output_receptance` for `program`: reads `sys`, `w`, writes `out`; the dense
/// solve where a static pivot fails its check.
pub fn output_receptance_body(program: &Program) -> TokenStream {
    let Program {
        n, ni, no, slots, ..
    } = *program;
    let [d_loads, b_loads, pivots, below, updates, back, back_terms, outputs, out_terms] = [
        &program.d_loads,
        &program.b_loads,
        &program.pivots,
        &program.below,
        &program.updates,
        &program.back,
        &program.back_terms,
        &program.outputs,
        &program.out_terms,
    ]
    .map(|t| table(t));
    quote! {
        static PROGRAM: ::model_runtime::sparse::Program = ::model_runtime::sparse::Program {
            n: #n,
            ni: #ni,
            no: #no,
            slots: #slots,
            d_loads: #d_loads,
            b_loads: #b_loads,
            pivots: #pivots,
            below: #below,
            updates: #updates,
            back: #back,
            back_terms: #back_terms,
            outputs: #outputs,
            out_terms: #out_terms,
        };
        ::model_runtime::sparse::output_receptance(
            &PROGRAM,
            &::model_runtime::sparse::Matrices::of(sys),
            w,
            out,
        ) || ::model_runtime::LinearSystem::output_receptance(sys, w, out)
    }
}
