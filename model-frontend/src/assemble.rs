//! Symbolic assembly of M, C, K, Ku, Cu and the output matrix, and their printed form.

use std::fmt::Write;

use crate::ir::{DofKind, ModeShape, ParamValue, Vehicle};
use crate::matrices::{Axis, MatrixKind};
use crate::poly::{Env, Poly};

/// A dense matrix of expressions, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct SymMatrix {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Entries, row-major.
    pub data: Vec<Poly>,
}

impl SymMatrix {
    fn zeros(rows: usize, cols: usize) -> Self {
        SymMatrix {
            rows,
            cols,
            data: vec![Poly::zero(); rows * cols],
        }
    }

    /// Entry `(i, j)`.
    pub fn get(&self, i: usize, j: usize) -> &Poly {
        &self.data[i * self.cols + j]
    }

    fn add_to(&mut self, i: usize, j: usize, p: &Poly) {
        let e = &mut self.data[i * self.cols + j];
        *e = e.add(p);
    }

    /// Whether it is square and equals its transpose, expression by expression.
    pub fn is_symmetric(&self) -> bool {
        self.rows == self.cols
            && (0..self.rows).all(|i| (0..i).all(|j| self.get(i, j) == self.get(j, i)))
    }

    /// Numeric values, row-major.
    pub fn eval(&self, env: &dyn Env) -> Vec<f64> {
        self.data.iter().map(|p| p.eval(env)).collect()
    }
}

/// The symbolic equations of motion `M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u)`, `y = O q`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymbolicSystem {
    /// Mass matrix.
    pub m: SymMatrix,
    /// Damping matrix.
    pub c: SymMatrix,
    /// Stiffness matrix.
    pub k: SymMatrix,
    /// Stiffness coupling to the inputs.
    pub ku: SymMatrix,
    /// Damping coupling to the inputs.
    pub cu: SymMatrix,
    /// Inertance coupling to the inputs.
    pub mu: SymMatrix,
    /// Output rows: vertical displacement of each output point.
    pub out: SymMatrix,
    /// Longitudinal positions of the inputs.
    pub input_positions: Vec<Poly>,
}

impl SymbolicSystem {
    /// The matrices `matrix(kind)` with the input positions given: with [`SymbolicSystem::get`]
    /// and [`SymbolicSystem::get_mut`] the one place that names the fields.
    fn from_fn(
        mut matrix: impl FnMut(MatrixKind) -> SymMatrix,
        input_positions: Vec<Poly>,
    ) -> Self {
        SymbolicSystem {
            m: matrix(MatrixKind::M),
            c: matrix(MatrixKind::C),
            k: matrix(MatrixKind::K),
            ku: matrix(MatrixKind::Ku),
            cu: matrix(MatrixKind::Cu),
            mu: matrix(MatrixKind::Mu),
            out: matrix(MatrixKind::O),
            input_positions,
        }
    }

    /// Zero matrices for `n` coordinates, `ni` input columns and `no` outputs.
    fn zeros(n: usize, ni: usize, no: usize, input_positions: Vec<Poly>) -> Self {
        let size = |axis| match axis {
            Axis::Coordinates => n,
            Axis::Inputs => ni,
            Axis::Outputs => no,
        };
        let zeros = |kind: MatrixKind| {
            let (rows, cols) = kind.axes();
            SymMatrix::zeros(size(rows), size(cols))
        };
        SymbolicSystem::from_fn(zeros, input_positions)
    }

    /// Every entry and input position mapped by `f`.
    pub fn map(&self, f: impl Fn(&Poly) -> Poly) -> Self {
        let matrix = |kind| {
            let m = self.get(kind);
            SymMatrix {
                rows: m.rows,
                cols: m.cols,
                data: m.data.iter().map(&f).collect(),
            }
        };
        SymbolicSystem::from_fn(matrix, self.input_positions.iter().map(&f).collect())
    }

    /// The matrix of `kind`.
    pub fn get(&self, kind: MatrixKind) -> &SymMatrix {
        match kind {
            MatrixKind::M => &self.m,
            MatrixKind::C => &self.c,
            MatrixKind::K => &self.k,
            MatrixKind::Ku => &self.ku,
            MatrixKind::Cu => &self.cu,
            MatrixKind::Mu => &self.mu,
            MatrixKind::O => &self.out,
        }
    }

    /// The matrix of `kind`, mutable.
    pub fn get_mut(&mut self, kind: MatrixKind) -> &mut SymMatrix {
        match kind {
            MatrixKind::M => &mut self.m,
            MatrixKind::C => &mut self.c,
            MatrixKind::K => &mut self.k,
            MatrixKind::Ku => &mut self.ku,
            MatrixKind::Cu => &mut self.cu,
            MatrixKind::Mu => &mut self.mu,
            MatrixKind::O => &mut self.out,
        }
    }

    /// The matrices in the order of [`MatrixKind::ALL`].
    pub fn named(&self) -> [(MatrixKind, &SymMatrix); 7] {
        MatrixKind::ALL.map(|kind| (kind, self.get(kind)))
    }
}

/// Assembles the symbolic matrices: each element adds `k a a^T` to K, `k a b^T` to Ku, its
/// inertance `b a a^T` to M and `b a b^T` to Mu, and,
/// without a series stiffness, `c a a^T` to C and `c a b^T` to Cu; a damper in series with a
/// spring `ks` acts through its internal coordinate e instead: `ks [a; -1][a; -1]^T` to K,
/// `ks [a; -1] b^T` to Ku and `c` to `C_ee` (docs/model.md section 3); each coupling entry
/// adds its value to its matrix's row and column alone.
pub fn assemble(v: &Vehicle) -> SymbolicSystem {
    let positions = v.columns.iter().map(|c| v.inputs[c.input].at.clone());
    let mut s = SymbolicSystem::zeros(
        v.dofs.len(),
        v.columns.len(),
        v.outputs.len(),
        positions.collect(),
    );
    for (i, dof) in v.dofs.iter().enumerate() {
        let body = &v.bodies[dof.body];
        let mass = match dof.kind {
            DofKind::Bounce | DofKind::Lateral => body.mass.clone(),
            DofKind::Pitch => body.inertia.clone().unwrap_or_default(),
            DofKind::Roll => body.roll_inertia.clone().unwrap_or_default(),
            DofKind::Yaw => body.yaw_inertia.clone().unwrap_or_default(),
            DofKind::Mode(mi) => {
                let mode = &v.modes[mi];
                s.k.add_to(i, i, &Poly::param(&mode.modal_stiffness));
                s.c.add_to(i, i, &mode.damping);
                Poly::param(&mode.modal_mass)
            }
            DofKind::Internal(_) => continue,
        };
        s.m.add_to(i, i, &mass);
    }
    for e in &v.elements {
        add_rank_one(&mut s.k, &mut s.ku, &e.stiffness, &e.a, &e.b);
        add_rank_one(&mut s.m, &mut s.mu, &e.inertance, &e.a, &e.b);
        match &e.series {
            None => add_rank_one(&mut s.c, &mut s.cu, &e.damping, &e.a, &e.b),
            Some((ks, ie)) => {
                let mut a = e.a.clone();
                a[*ie] = a[*ie].sub(&Poly::constant(1.0));
                add_rank_one(&mut s.k, &mut s.ku, ks, &a, &e.b);
                s.c.add_to(*ie, *ie, &e.damping);
            }
        }
    }
    for cp in &v.couplings {
        s.get_mut(cp.matrix).add_to(cp.row, cp.col, &cp.value);
    }
    for (r, o) in v.outputs.iter().enumerate() {
        for (j, p) in o.row.iter().enumerate() {
            s.out.add_to(r, j, p);
        }
    }
    s
}

/// The symbolic form as text: coordinates, parameters (defaults in SI, with their units and
/// the default as written where it was not SI; derived ones' definitions), shape functions, then the
/// non-zero entries of each matrix (upper triangle for M, C, K when symmetric).
pub fn symbolic_text(v: &Vehicle, s: &SymbolicSystem) -> String {
    let mut t = String::new();
    let dofs: Vec<&str> = v.dofs.iter().map(|d| d.name.as_str()).collect();
    let inputs: Vec<&str> = v.columns.iter().map(|d| d.name.as_str()).collect();
    let outputs: Vec<&str> = v.outputs.iter().map(|d| d.name.as_str()).collect();
    let _ = writeln!(
        t,
        "vehicle {}: M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u), y = O q",
        v.name
    );
    let _ = writeln!(t, "q = [{}]", dofs.join(", "));
    let _ = writeln!(t, "u = [{}]", inputs.join(", "));
    let _ = writeln!(t, "y = [{}]", outputs.join(", "));
    for (col, p) in v.columns.iter().zip(&s.input_positions) {
        if col.channel == crate::ir::Channel::Vertical {
            let _ = writeln!(t, "position of {} = {p}", col.name);
        }
    }
    for p in &v.params {
        let unit = match p.unit.as_str() {
            "" => String::new(),
            u => format!(" [{u}]"),
        };
        match (&p.value, &p.written) {
            (ParamValue::Derived(e), _) => _ = writeln!(t, "let {} = {e}{unit}", p.name),
            (ParamValue::Primary(x), None) if x.is_nan() => {
                _ = writeln!(t, "param {}{unit} (the running speed: no default)", p.name)
            }
            (ParamValue::Primary(x), None) => _ = writeln!(t, "param {} = {x}{unit}", p.name),
            (ParamValue::Primary(x), Some((w, u))) => {
                _ = writeln!(t, "param {} = {x}{unit} (written {w} [{u}])", p.name)
            }
        }
    }
    for mode in &v.modes {
        let body = &v.bodies[mode.body];
        let _ = match &mode.shape {
            ModeShape::Beam(sh) => writeln!(
                t,
                "X_{}(xi) = sin u + sinh u - g (cos u + cosh u), u = {} (xi/L + 1/2), L = {}, g = {} (mode {} of free-free beam `{}`)",
                mode.dof, sh.lambda, mode.length, sh.g, sh.order, body.name
            ),
            ModeShape::File(f) => writeln!(
                t,
                "{}: mode {} of `{}` (modal body `{}`; its shapes at the points are numbers from the file's nodes)",
                mode.dof, f.number, f.file, body.name
            ),
        };
    }
    for (name, mat) in s.named() {
        let symmetric = name.is_symmetric() && mat.is_symmetric();
        let (rows, cols) = name.labels(&dofs, &inputs, &outputs);
        let _ = writeln!(
            t,
            "\n{name}{}:",
            match (symmetric, name.is_symmetric()) {
                (true, _) => " (symmetric, upper triangle)",
                (false, true) => " (not symmetric, every entry)",
                (false, false) => "",
            }
        );
        let mut any = false;
        for (i, row) in rows.iter().enumerate() {
            for (j, col) in cols.iter().enumerate() {
                if symmetric && j < i {
                    continue;
                }
                let e = mat.get(i, j);
                if !e.is_zero() {
                    any = true;
                    let _ = writeln!(t, "  {name}[{row}, {col}] = {e}");
                }
            }
        }
        if !any {
            let _ = writeln!(t, "  (all zero)");
        }
    }
    t
}

/// Numeric matrices as text, `{:.6e}` per entry, for snapshots and the CLI.
pub fn numeric_text(s: &SymbolicSystem, env: &dyn Env) -> String {
    let mut t = String::new();
    for (name, mat) in s.named() {
        let _ = writeln!(t, "{name} ({}x{}):", mat.rows, mat.cols);
        let values = mat.eval(env);
        for i in 0..mat.rows {
            let row: Vec<String> = (0..mat.cols)
                .map(|j| format!("{:>13.6e}", values[i * mat.cols + j]))
                .collect();
            let _ = writeln!(t, "  {}", row.join(" "));
        }
    }
    let pos: Vec<String> = s
        .input_positions
        .iter()
        .map(|p| format!("{:.6e}", p.eval(env)))
        .collect();
    let _ = writeln!(t, "input positions: {}", pos.join(" "));
    t
}

/// Adds `x a a^T` to `sq` and `x a b^T` to `inputs`, skipping the zeros of `a`.
fn add_rank_one(sq: &mut SymMatrix, inputs: &mut SymMatrix, x: &Poly, a: &[Poly], b: &[Poly]) {
    if x.is_zero() {
        return;
    }
    for (i, ai) in a.iter().enumerate() {
        if ai.is_zero() {
            continue;
        }
        for (j, aj) in a.iter().enumerate() {
            sq.add_to(i, j, &x.mul(&ai.mul(aj)));
        }
        for (j, bj) in b.iter().enumerate() {
            inputs.add_to(i, j, &x.mul(&ai.mul(bj)));
        }
    }
}
