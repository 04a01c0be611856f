//! The sparse elimination of a vehicle's dynamic stiffness `D(s) = K + s C + s^2 M` for the
//! output receptances `O D^-1 (-(Ku + s Cu + s^2 Mu))`: the order (minimum degree on the graph
//! of D, ties by coordinate), the fill-in, the right-hand side's pattern and the rows the
//! outputs need, found once from which entries may be non-zero (the symbolic zeros of a file,
//! or the numeric zeros of one parameter set).
//!
//! The code generator emits the plan as straight-line code or as the tables of a [`Program`];
//! the runtime runs a [`Program`] for files loaded at run time and for the solves at complex
//! frequencies of the pole-residue form. Both perform the same operations in the same order.

use std::borrow::Cow;
use std::collections::BTreeSet;

use crate::assemble::{SymMatrix, SymbolicSystem};

/// Which entries of a vehicle's matrices may be non-zero.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pattern {
    /// Coordinates, inputs, outputs.
    pub n: usize,
    pub ni: usize,
    pub no: usize,
    /// `[i * n + j]`: `[K, M, C]` non-zero at `(i, j)`.
    pub kmc: Vec<[bool; 3]>,
    /// `[i * ni + r]`: `[Ku, Cu, Mu]` non-zero at `(i, r)`.
    pub kucu: Vec<[bool; 3]>,
    /// `[o * n + i]`: O non-zero at `(o, i)`.
    pub out: Vec<bool>,
}

impl Pattern {
    /// The entries that are not identically zero in the symbolic matrices: valid at every
    /// parameter set.
    pub fn symbolic(s: &SymbolicSystem) -> Pattern {
        let nz = |m: &SymMatrix, i: usize, j: usize| !m.get(i, j).is_zero();
        Pattern::from_fn(
            (s.m.rows, s.ku.cols, s.out.rows),
            |i, j| [nz(&s.k, i, j), nz(&s.m, i, j), nz(&s.c, i, j)],
            |i, r| [nz(&s.ku, i, r), nz(&s.cu, i, r), nz(&s.mu, i, r)],
            |o, i| nz(&s.out, o, i),
        )
    }

    /// The pattern given by predicates on `(n, ni, no)` coordinates, inputs and outputs.
    pub fn from_fn(
        (n, ni, no): (usize, usize, usize),
        kmc: impl Fn(usize, usize) -> [bool; 3],
        kucu: impl Fn(usize, usize) -> [bool; 3],
        out: impl Fn(usize, usize) -> bool,
    ) -> Pattern {
        Pattern {
            n,
            ni,
            no,
            kmc: (0..n * n).map(|e| kmc(e / n, e % n)).collect(),
            kucu: (0..n * ni).map(|e| kucu(e / ni, e % ni)).collect(),
            out: (0..no * n).map(|e| out(e / n, e % n)).collect(),
        }
    }
}

/// The elimination plan: order, filled pattern, right-hand-side pattern, rows needed.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Coordinates, inputs, outputs.
    pub n: usize,
    pub ni: usize,
    pub no: usize,
    /// `order[s]`: coordinate eliminated at step `s`.
    pub order: Vec<usize>,
    /// Position of each coordinate in `order`.
    pub step: Vec<usize>,
    /// Filled pattern of D (symmetric), by coordinate.
    pub filled: Vec<Vec<bool>>,
    /// Pattern of the right-hand side after forward elimination.
    pub rhs: Vec<Vec<bool>>,
    /// Original pattern of D (symmetrised, with the diagonal).
    pub d0: Vec<Vec<bool>>,
    /// Which of K, M, C are non-zero at each entry.
    pub kmc: Vec<Vec<[bool; 3]>>,
    /// Which of Ku, Cu, Mu are non-zero at each entry.
    pub kucu: Vec<Vec<[bool; 3]>>,
    /// Original pattern of the right-hand side.
    pub b0: Vec<Vec<bool>>,
    /// Pattern of O.
    pub o: Vec<Vec<bool>>,
    /// Coordinates whose solution the outputs need.
    pub needed: BTreeSet<usize>,
    /// Pattern of the solution.
    pub solved: Vec<Vec<bool>>,
}

impl Plan {
    /// Plans the elimination of `p`.
    pub fn new(p: &Pattern) -> Plan {
        let (n, ni, no) = (p.n, p.ni, p.no);
        let kmc: Vec<Vec<[bool; 3]>> = (0..n).map(|i| p.kmc[i * n..(i + 1) * n].to_vec()).collect();
        let kucu: Vec<Vec<[bool; 3]>> = (0..n)
            .map(|i| p.kucu[i * ni..(i + 1) * ni].to_vec())
            .collect();
        let any = |e: &[bool; 3]| e.iter().any(|&b| b);
        let d0: Vec<Vec<bool>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| any(&kmc[i][j]) || any(&kmc[j][i]) || i == j)
                    .collect()
            })
            .collect();
        let b0: Vec<Vec<bool>> = kucu
            .iter()
            .map(|row| row.iter().map(any).collect())
            .collect();
        let o: Vec<Vec<bool>> = (0..no)
            .map(|r| p.out[r * n..(r + 1) * n].to_vec())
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

    /// The rows below pivot `k` in the filled pattern (eliminated after it), by coordinate.
    pub fn below(&self, k: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.n).filter(move |&i| self.step[i] > self.step[k] && self.filled[i][k])
    }

    /// The columns right of pivot `k` in the filled pattern (eliminated after it).
    pub fn later(&self, k: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.n).filter(move |&j| self.step[j] > self.step[k] && self.filled[k][j])
    }

    /// The tables that run this plan (see [`Program`]).
    pub fn program(&self) -> Program {
        ProgramBuilder::new(self).build()
    }
}

/// `dst |= src`, element-wise.
fn merge(dst: &mut [bool], src: &[bool]) {
    for (d, &s) in dst.iter_mut().zip(src) {
        *d |= s;
    }
}

/// A [`Plan`] as flat index tables over one complex workspace of `slots` entries (every filled
/// entry of D and every entry of the right-hand side and solution patterns), run by the
/// runtime's `sparse` module; the operations and their order are those of the straight-line
/// code the generator emits for small vehicles. Matrix indices are column-major, as nalgebra
/// stores matrices. Each table is flat with a fixed stride:
///
/// - `d_loads` (2): `slot, index` in the n x n matrices: `D = K + s C + s^2 M`;
/// - `b_loads` (2): `slot, index` in the n x ni matrices: `B = -(Ku + s Cu + s^2 Mu)`;
/// - `pivots` (2), in elimination order: `diagonal slot, end` of its rows in `below`;
/// - `below` (3): `d_ik slot, d_ii slot, end` of its updates in `updates`;
/// - `updates` (2): `destination, source`: `dst -= f_ik src` (D's row and the right-hand side);
/// - `back` (3), last eliminated first: `x slot, pivot step, end` in `back_terms`;
/// - `back_terms` (2): `u_kj slot, x_j slot`: `x_k = (x_k - sum u_kj x_j) / u_kk`;
/// - `outputs` (1), one per output receptance `o * ni + r`: `end` in `out_terms`;
/// - `out_terms` (2): `x slot, index` in the no x n output matrix.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Program {
    /// Coordinates, inputs, outputs.
    pub n: u32,
    pub ni: u32,
    pub no: u32,
    /// Workspace entries.
    pub slots: u32,
    pub d_loads: Cow<'static, [u32]>,
    pub b_loads: Cow<'static, [u32]>,
    pub pivots: Cow<'static, [u32]>,
    pub below: Cow<'static, [u32]>,
    pub updates: Cow<'static, [u32]>,
    pub back: Cow<'static, [u32]>,
    pub back_terms: Cow<'static, [u32]>,
    pub outputs: Cow<'static, [u32]>,
    pub out_terms: Cow<'static, [u32]>,
}

/// Slot numbering of a plan's workspace and the tables being filled.
struct ProgramBuilder<'p> {
    plan: &'p Plan,
    d_slot: Vec<Option<u32>>,
    x_slot: Vec<Option<u32>>,
    slots: u32,
}

impl<'p> ProgramBuilder<'p> {
    fn new(plan: &'p Plan) -> Self {
        let (n, ni) = (plan.n, plan.ni);
        let mut slots = 0u32;
        let mut next = || {
            slots += 1;
            Some(slots - 1)
        };
        let mut d_slot = vec![None; n * n];
        let mut x_slot = vec![None; n * ni];
        for i in 0..n {
            for j in 0..n {
                if plan.filled[i][j] {
                    d_slot[i * n + j] = next();
                }
            }
            for r in 0..ni {
                if plan.rhs[i][r] || plan.solved[i][r] {
                    x_slot[i * ni + r] = next();
                }
            }
        }
        ProgramBuilder {
            plan,
            d_slot,
            x_slot,
            slots,
        }
    }

    fn d(&self, i: usize, j: usize) -> u32 {
        self.d_slot[i * self.plan.n + j].expect("a filled entry has a slot")
    }

    fn x(&self, i: usize, r: usize) -> u32 {
        self.x_slot[i * self.plan.ni + r].expect("a right-hand side entry has a slot")
    }

    fn build(self) -> Program {
        let p = self.plan;
        let (n, ni, no) = (p.n, p.ni, p.no);
        let index = |i: usize, j: usize, rows: usize| (j * rows + i) as u32;
        let mut d_loads = Vec::new();
        let mut b_loads = Vec::new();
        for i in 0..n {
            for j in 0..n {
                if p.d0[i][j] && p.kmc[i][j].iter().any(|&b| b) {
                    d_loads.extend([self.d(i, j), index(i, j, n)]);
                }
            }
            for r in 0..ni {
                if p.b0[i][r] {
                    b_loads.extend([self.x(i, r), index(i, r, n)]);
                }
            }
        }
        let (mut pivots, mut below, mut updates) = (Vec::new(), Vec::new(), Vec::new());
        for &k in &p.order {
            for i in p.below(k) {
                for j in p.later(k) {
                    updates.extend([self.d(i, j), self.d(k, j)]);
                }
                for r in (0..ni).filter(|&r| p.rhs[k][r]) {
                    updates.extend([self.x(i, r), self.x(k, r)]);
                }
                below.extend([self.d(i, k), self.d(i, i), (updates.len() / 2) as u32]);
            }
            pivots.extend([self.d(k, k), (below.len() / 3) as u32]);
        }
        let (mut back, mut back_terms) = (Vec::new(), Vec::new());
        for &k in p.order.iter().rev() {
            if !p.needed.contains(&k) {
                continue;
            }
            for r in (0..ni).filter(|&r| p.solved[k][r]) {
                for j in p.later(k).filter(|&j| p.solved[j][r]) {
                    back_terms.extend([self.d(k, j), self.x(j, r)]);
                }
                back.extend([
                    self.x(k, r),
                    p.step[k] as u32,
                    (back_terms.len() / 2) as u32,
                ]);
            }
        }
        let (mut outputs, mut out_terms) = (Vec::new(), Vec::new());
        for o in 0..no {
            for r in 0..ni {
                for i in (0..n).filter(|&i| p.o[o][i] && p.solved[i][r]) {
                    out_terms.extend([self.x(i, r), index(o, i, no)]);
                }
                outputs.push((out_terms.len() / 2) as u32);
            }
        }
        Program {
            n: n as u32,
            ni: ni as u32,
            no: no as u32,
            slots: self.slots,
            d_loads: d_loads.into(),
            b_loads: b_loads.into(),
            pivots: pivots.into(),
            below: below.into(),
            updates: updates.into(),
            back: back.into(),
            back_terms: back_terms.into(),
            outputs: outputs.into(),
            out_terms: out_terms.into(),
        }
    }
}
