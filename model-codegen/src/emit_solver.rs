//! Emission of a vehicle-specific sparse solver for the output receptances: the elimination
//! order (minimum degree) and the fill-in are found at compile time from the symbolic zeros
//! of M, C, K (`model_frontend::elimination`), and the solve is emitted as straight-line code
//! over the non-zeros only, or above [`STRAIGHT_LINE_LIMIT`] operations as tables.
//!
//! Pivots are static, so each one is checked at run time against the entries below it
//! (threshold partial pivoting, tau = 0.1: growth stays bounded); if one fails, the emitted
//! code falls back to the dense solve with partial pivoting.

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use model_frontend::assemble::SymbolicSystem;
use model_frontend::elimination::{Pattern, Plan, Program};

fn d(i: usize, j: usize) -> Ident {
    format_ident!("d{}_{}", i, j)
}

fn x(i: usize, r: usize) -> Ident {
    format_ident!("x{}_{}", i, r)
}

fn lit(i: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(i)
}

/// Above this many operations of the planned solve ([`operations`]) the solver is emitted as
/// tables (`emit_tables`) rather than straight-line code. Measured (release, a crate with one
/// `vehicle!` call): straight-line code compiles in 0.9, 1.8, 6.3 and 45.9 s for 182, 728, 1820
/// and 3640 operations (1, 4, 10 and 20 flexible vehicles), tables in 1.1, 1.6, 3.2 and 6.4 s;
/// at run time the straight-line solve of one vehicle takes 0.26 us and the tables 0.51 us.
/// Every single vehicle of the registry stays below the limit.
pub const STRAIGHT_LINE_LIMIT: usize = 1000;

/// The operations of a planned solve: loads, eliminations, back-substitution and output terms
/// (each a statement of the straight-line code).
pub fn operations(program: &Program) -> usize {
    (program.d_loads.len()
        + program.b_loads.len()
        + program.updates.len()
        + program.back_terms.len()
        + program.out_terms.len())
        / 2
        + program.pivots.len()
}

/// The body of `Model::output_receptance` for this vehicle: reads `sys`, `w`, writes `out`;
/// straight-line code up to [`STRAIGHT_LINE_LIMIT`] operations, tables beyond.
pub fn output_receptance_body(s: &SymbolicSystem) -> TokenStream {
    let p = Plan::new(&Pattern::symbolic(s));
    let program = p.program();
    if operations(&program) > STRAIGHT_LINE_LIMIT {
        return crate::emit_tables::output_receptance_body(&program);
    }
    straight_line(&p)
}

/// The solve as straight-line code over the plan's non-zeros.
fn straight_line(p: &Plan) -> TokenStream {
    let (n, ni, no) = (p.n, p.ni, p.no);
    let mut code = TokenStream::new();
    // Entries of D on the filled pattern; fill starts at zero.
    for i in 0..n {
        for j in 0..n {
            if p.filled[i][j] {
                let id = d(i, j);
                let (li, lj) = (lit(i), lit(j));
                code.extend(if p.d0[i][j] {
                    // Only the matrices that are non-zero here are read.
                    let [k, m, c] = p.kmc[i][j];
                    let re = match (k, m) {
                        (true, true) => quote! { sys.k[(#li, #lj)] - w2 * sys.m[(#li, #lj)] },
                        (true, false) => quote! { sys.k[(#li, #lj)] },
                        (false, true) => quote! { -w2 * sys.m[(#li, #lj)] },
                        (false, false) => quote! { 0.0 },
                    };
                    let im = if c {
                        quote! { w * sys.c[(#li, #lj)] }
                    } else {
                        quote! { 0.0 }
                    };
                    quote! { let mut #id = Complex64::new(#re, #im); }
                } else {
                    quote! { let mut #id = zero; }
                });
            }
        }
        for r in 0..ni {
            if p.rhs[i][r] {
                let id = x(i, r);
                let (li, lr) = (lit(i), lit(r));
                code.extend(if p.b0[i][r] {
                    let [k, c, m] = p.kucu[i][r];
                    let re = match (k, m) {
                        (true, true) => quote! { w2 * sys.mu[(#li, #lr)] - sys.ku[(#li, #lr)] },
                        (true, false) => quote! { -sys.ku[(#li, #lr)] },
                        (false, true) => quote! { w2 * sys.mu[(#li, #lr)] },
                        (false, false) => quote! { 0.0 },
                    };
                    let im = if c {
                        quote! { -w * sys.cu[(#li, #lr)] }
                    } else {
                        quote! { 0.0 }
                    };
                    quote! { let mut #id = Complex64::new(#re, #im); }
                } else {
                    quote! { let mut #id = zero; }
                });
            }
        }
    }
    // Forward elimination in the planned order, each pivot checked.
    for &k in &p.order {
        let below: Vec<usize> = p.below(k).collect();
        let dkk = d(k, k);
        let inv = format_ident!("inv{}", k);
        // Threshold pivoting on the symmetrically scaled matrix (|d_ik| / sqrt|d_ii d_kk| at
        // most 10), so that the check does not depend on the coordinates' units: the growth of
        // any entry stays within 100 times the geometric mean of its row's and column's
        // diagonals.
        let checks = below.iter().map(|&i| {
            let (dik, dii) = (d(i, k), d(i, i));
            quote! { || pivot * #dii.norm_sqr() < 1e-4 * #dik.norm_sqr() * #dik.norm_sqr() }
        });
        code.extend(quote! {
            let pivot = #dkk.norm_sqr();
            if !(pivot > 0.0 && pivot.is_finite()) #(#checks)* {
                return ::model_runtime::LinearSystem::output_receptance(sys, w, out);
            }
            let #inv = #dkk.inv();
        });
        for &i in &below {
            let f = format_ident!("f{}_{}", i, k);
            let dik = d(i, k);
            code.extend(quote! { let #f = #dik * #inv; });
            for j in p.later(k) {
                let (dij, dkj) = (d(i, j), d(k, j));
                code.extend(quote! { #dij -= #f * #dkj; });
            }
            for r in 0..ni {
                if p.rhs[k][r] {
                    let (xir, xkr) = (x(i, r), x(k, r));
                    code.extend(quote! { #xir -= #f * #xkr; });
                }
            }
        }
    }
    // Back substitution of the needed rows, last eliminated first.
    for &k in p.order.iter().rev() {
        if !p.needed.contains(&k) {
            continue;
        }
        let inv = format_ident!("inv{}", k);
        for r in 0..ni {
            if !p.solved[k][r] {
                continue;
            }
            let later: Vec<usize> = p.later(k).filter(|&j| p.solved[j][r]).collect();
            let xkr = x(k, r);
            let start = if p.rhs[k][r] {
                quote! { #xkr }
            } else {
                quote! { zero }
            };
            let terms = later.iter().map(|&j| {
                let (dkj, xjr) = (d(k, j), x(j, r));
                quote! { - #dkj * #xjr }
            });
            let decl = if p.rhs[k][r] {
                quote! {}
            } else {
                quote! { let }
            };
            code.extend(quote! { #decl #xkr = (#start #(#terms)*) * #inv; });
        }
    }
    // Outputs: O times the needed solution rows.
    for o in 0..no {
        for r in 0..ni {
            let terms: Vec<TokenStream> = (0..n)
                .filter(|&i| p.o[o][i] && p.solved[i][r])
                .map(|i| {
                    let xir = x(i, r);
                    let (lo, li) = (lit(o), lit(i));
                    quote! { + #xir * sys.out[(#lo, #li)] }
                })
                .collect();
            let slot = lit(o * ni + r);
            code.extend(quote! { out[#slot] = zero #(#terms)*; });
        }
    }
    quote! {
        use ::model_runtime::num_complex::Complex64;
        let zero = Complex64::new(0.0, 0.0);
        let w2 = w * w;
        #code
        true
    }
}
