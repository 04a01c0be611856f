//! Emission of a vehicle-specific sparse solver for the output receptances: the elimination
//! order (minimum degree) and the fill-in are found at compile time from the symbolic zeros
//! of M, C, K, and the solve is emitted as straight-line code over the non-zeros only.
//!
//! Pivots are static, so each one is checked at run time against the entries below it
//! (threshold partial pivoting, tau = 0.1: growth stays bounded); if one fails, the emitted
//! code falls back to the dense solve with partial pivoting.

use std::collections::BTreeSet;

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use model_frontend::assemble::SymbolicSystem;

/// The elimination plan: order, filled pattern, right-hand-side pattern, rows needed.
struct Plan {
    n: usize,
    ni: usize,
    no: usize,
    /// `order[s]`: coordinate eliminated at step `s`.
    order: Vec<usize>,
    /// Position of each coordinate in `order`.
    step: Vec<usize>,
    /// Filled pattern of D (symmetric), by coordinate.
    filled: Vec<Vec<bool>>,
    /// Pattern of the right-hand side after forward elimination.
    rhs: Vec<Vec<bool>>,
    /// Original pattern of D and of the right-hand side.
    d0: Vec<Vec<bool>>,
    /// Which of K, M, C are non-zero at each entry.
    kmc: Vec<Vec<[bool; 3]>>,
    /// Which of Ku, Cu, Mu are non-zero at each entry.
    kucu: Vec<Vec<[bool; 3]>>,
    b0: Vec<Vec<bool>>,
    /// Pattern of O.
    o: Vec<Vec<bool>>,
    /// Coordinates whose solution the outputs need.
    needed: BTreeSet<usize>,
    /// Pattern of the solution.
    solved: Vec<Vec<bool>>,
}

impl Plan {
    fn new(s: &SymbolicSystem) -> Plan {
        let n = s.m.rows;
        let ni = s.ku.cols;
        let no = s.out.rows;
        let nz = |i: usize, j: usize| {
            !(s.k.get(i, j).is_zero() && s.m.get(i, j).is_zero() && s.c.get(i, j).is_zero())
        };
        let d0: Vec<Vec<bool>> = (0..n)
            .map(|i| (0..n).map(|j| nz(i, j) || nz(j, i) || i == j).collect())
            .collect();
        let b0: Vec<Vec<bool>> = (0..n)
            .map(|i| {
                (0..ni)
                    .map(|j| {
                        !(s.ku.get(i, j).is_zero()
                            && s.cu.get(i, j).is_zero()
                            && s.mu.get(i, j).is_zero())
                    })
                    .collect()
            })
            .collect();
        let o: Vec<Vec<bool>> = (0..no)
            .map(|r| (0..n).map(|i| !s.out.get(r, i).is_zero()).collect())
            .collect();
        let kmc = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        [
                            !s.k.get(i, j).is_zero(),
                            !s.m.get(i, j).is_zero(),
                            !s.c.get(i, j).is_zero(),
                        ]
                    })
                    .collect()
            })
            .collect();
        let kucu = (0..n)
            .map(|i| {
                (0..ni)
                    .map(|j| {
                        [
                            !s.ku.get(i, j).is_zero(),
                            !s.cu.get(i, j).is_zero(),
                            !s.mu.get(i, j).is_zero(),
                        ]
                    })
                    .collect()
            })
            .collect();
        // Minimum degree on the elimination graph; ties by coordinate order.
        let mut adj: Vec<BTreeSet<usize>> = (0..n)
            .map(|i| (0..n).filter(|&j| j != i && d0[i][j]).collect())
            .collect();
        let mut filled = d0.clone();
        let mut done = vec![false; n];
        let mut order = Vec::with_capacity(n);
        for _ in 0..n {
            let k = (0..n)
                .filter(|&i| !done[i])
                .min_by_key(|&i| (adj[i].len(), i))
                .unwrap_or(0);
            let nb: Vec<usize> = adj[k].iter().copied().collect();
            for &a in &nb {
                for &b in &nb {
                    if a != b {
                        adj[a].insert(b);
                        filled[a][b] = true;
                    }
                }
                adj[a].remove(&k);
            }
            done[k] = true;
            order.push(k);
        }
        let mut step = vec![0; n];
        for (s, &k) in order.iter().enumerate() {
            step[k] = s;
        }
        // Right-hand side fill: x_i -= l_ik x_k for later i.
        let mut rhs = b0.clone();
        for &k in &order {
            for i in 0..n {
                if step[i] > step[k] && filled[i][k] {
                    let src = rhs[k].clone();
                    merge(&mut rhs[i], &src);
                }
            }
        }
        // Rows needed by O, closed under back substitution (x_k needs every later x_j with u_kj).
        let mut needed: BTreeSet<usize> = (0..n).filter(|&i| o.iter().any(|row| row[i])).collect();
        loop {
            let mut more = Vec::new();
            for &k in &needed {
                for j in 0..n {
                    if step[j] > step[k] && filled[k][j] && !needed.contains(&j) {
                        more.push(j);
                    }
                }
            }
            if more.is_empty() {
                break;
            }
            needed.extend(more);
        }
        // Solution pattern: x_k = (b_k - sum_j u_kj x_j) / u_kk, last eliminated first.
        let mut solved = rhs.clone();
        for &k in order.iter().rev() {
            for j in 0..n {
                if step[j] > step[k] && filled[k][j] {
                    let src = solved[j].clone();
                    merge(&mut solved[k], &src);
                }
            }
        }
        Plan {
            n,
            ni,
            no,
            order,
            step,
            filled,
            rhs,
            d0,
            kmc,
            kucu,
            b0,
            o,
            needed,
            solved,
        }
    }
}

/// `dst |= src`, element-wise.
fn merge(dst: &mut [bool], src: &[bool]) {
    for (d, &s) in dst.iter_mut().zip(src) {
        *d |= s;
    }
}

fn d(i: usize, j: usize) -> Ident {
    format_ident!("d{}_{}", i, j)
}

fn x(i: usize, r: usize) -> Ident {
    format_ident!("x{}_{}", i, r)
}

fn lit(i: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(i)
}

/// The body of `Model::output_receptance` for this vehicle: reads `sys`, `w`, writes `out`.
pub fn output_receptance_body(s: &SymbolicSystem) -> TokenStream {
    let p = Plan::new(s);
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
        let below: Vec<usize> = (0..n)
            .filter(|&i| p.step[i] > p.step[k] && p.filled[i][k])
            .collect();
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
            for j in 0..n {
                if p.step[j] > p.step[k] && p.filled[k][j] {
                    let (dij, dkj) = (d(i, j), d(k, j));
                    code.extend(quote! { #dij -= #f * #dkj; });
                }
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
            let later: Vec<usize> = (0..n)
                .filter(|&j| p.step[j] > p.step[k] && p.filled[k][j] && p.solved[j][r])
                .collect();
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
