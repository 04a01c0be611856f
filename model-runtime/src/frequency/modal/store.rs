//! How a pole-residue sum keeps its residues: a simple pole's `R_r` is rank one, `a_r b_r^T`
//! (`a_r = -O phi_r` or `-phi_r`, `b_r` the modal force over the inputs), so it is kept as its
//! two vectors, with a scalar factor per pole for a weighted form; other poles (a weighting
//! filter's) keep their residue matrices in full. Storage grows like `poles x (rows + inputs)`
//! rather than `poles x rows x inputs`, and [`Nonzero`] says which rows and columns a pole
//! reaches, so that the sums skip the rest (a part of an uncoupled system reaches only its own).

use num_complex::Complex64;

use super::ZERO;

/// Where a pole's residue matrix can be non-zero: the rows and the columns that are not
/// entirely zero (a non-finite factor counts as reaching everything).
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Nonzero {
    Everywhere,
    Only { rows: Vec<u32>, cols: Vec<u32> },
}

impl Nonzero {
    fn from_flags(rows: &[bool], cols: &[bool]) -> Nonzero {
        if rows.iter().all(|&u| u) && cols.iter().all(|&u| u) {
            return Nonzero::Everywhere;
        }
        let used = |flags: &[bool]| {
            (0..flags.len() as u32)
                .filter(|&i| flags[i as usize])
                .collect()
        };
        Nonzero::Only {
            rows: used(rows),
            cols: used(cols),
        }
    }

    /// The rows reached, of `count`.
    pub(super) fn rows(&self, count: usize) -> Vec<usize> {
        match self {
            Nonzero::Everywhere => (0..count).collect(),
            Nonzero::Only { rows, .. } => rows.iter().map(|&o| o as usize).collect(),
        }
    }
}

/// The residues `R_r` (`rows x ni`, row-major) of a pole-residue sum: the first `ranked`
/// poles' `scale_r a_r b_r^T`, then the others' matrices in `full`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Store<'a> {
    pub rows: usize,
    pub ni: usize,
    /// `[r][row]`.
    pub a: &'a [Complex64],
    /// `[r][input]`.
    pub b: &'a [Complex64],
    /// `[r]`: a factor of each ranked pole (none: 1).
    pub scale: Option<&'a [Complex64]>,
    /// `[r - ranked][row][input]`.
    pub full: &'a [Complex64],
    pub ranked: usize,
}

impl<'a> Store<'a> {
    /// The residues of `poles` simple poles (`rows` x `ni` each): in full when `full` holds
    /// them, otherwise as the factors `a` and `b`.
    pub(super) fn of(
        rows: usize,
        ni: usize,
        poles: usize,
        a: &'a [Complex64],
        b: &'a [Complex64],
        full: &'a [Complex64],
    ) -> Self {
        let materialized = full.len() == poles * rows * ni;
        Store {
            rows,
            ni,
            a,
            b,
            scale: None,
            full: if materialized { full } else { &[] },
            ranked: if materialized { 0 } else { poles },
        }
    }

    /// `a_r[row] scale_r` for a ranked pole.
    fn row_factor(&self, r: usize, row: usize) -> Complex64 {
        let a = self.a[r * self.rows + row];
        self.scale.map_or(a, |s| a * s[r])
    }

    /// Entry `(row, j)` of `R_r`.
    pub(super) fn entry(&self, r: usize, row: usize, j: usize) -> Complex64 {
        if r < self.ranked {
            let v = self.a[r * self.rows + row] * self.b[r * self.ni + j];
            self.scale.map_or(v, |s| v * s[r])
        } else {
            self.full[((r - self.ranked) * self.rows + row) * self.ni + j]
        }
    }

    /// Row `row` of `R_r` as `factor * v`, with the factor's modulus: for a ranked pole `b_r`
    /// and `a_r[row] scale_r`, otherwise the stored row and 1.
    #[inline]
    pub(super) fn row(&self, r: usize, row: usize) -> (Complex64, f64, &[Complex64]) {
        let ni = self.ni;
        if r < self.ranked {
            let c = self.row_factor(r, row);
            (c, c.norm(), &self.b[r * ni..(r + 1) * ni])
        } else {
            let at = ((r - self.ranked) * self.rows + row) * ni;
            (Complex64::new(1.0, 0.0), 1.0, &self.full[at..at + ni])
        }
    }

    /// Adds `f R_r` to `out` (`rows x ni`) on the rows and columns `support` reaches.
    pub(super) fn add_scaled(
        &self,
        r: usize,
        f: Complex64,
        support: &Nonzero,
        out: &mut [Complex64],
    ) {
        let (rows, ni) = (self.rows, self.ni);
        if r >= self.ranked {
            let at = (r - self.ranked) * rows * ni;
            let full = &self.full[at..at + rows * ni];
            match support {
                Nonzero::Everywhere => {
                    for (slot, x) in out.iter_mut().zip(full) {
                        *slot += x * f;
                    }
                }
                Nonzero::Only { rows, cols } if cols.len() == ni => {
                    for &row in rows {
                        let at = row as usize * ni..(row as usize + 1) * ni;
                        for (slot, x) in out[at.clone()].iter_mut().zip(&full[at]) {
                            *slot += x * f;
                        }
                    }
                }
                Nonzero::Only { rows, cols } => {
                    for &row in rows {
                        for &j in cols {
                            let e = row as usize * ni + j as usize;
                            out[e] += full[e] * f;
                        }
                    }
                }
            }
            return;
        }
        let f = self.scale.map_or(f, |s| f * s[r]);
        let a = &self.a[r * rows..(r + 1) * rows];
        let b = &self.b[r * ni..(r + 1) * ni];
        match support {
            Nonzero::Everywhere => {
                for (dst, &a) in out.chunks_exact_mut(ni.max(1)).zip(a) {
                    let c = a * f;
                    for (slot, x) in dst.iter_mut().zip(b) {
                        *slot += c * x;
                    }
                }
            }
            Nonzero::Only { rows, cols } => {
                for &row in rows {
                    let row = row as usize;
                    let c = a[row] * f;
                    let dst = &mut out[row * ni..(row + 1) * ni];
                    for &j in cols {
                        dst[j as usize] += c * b[j as usize];
                    }
                }
            }
        }
    }

    /// The ranked poles' residues in full (`[r][row][input]`, each entry `a b` then times the
    /// scale), for a store small enough that contiguous sums beat the factored ones.
    pub(super) fn materialized(&self) -> Vec<Complex64> {
        let (rows, ni) = (self.rows, self.ni);
        let mut full = Vec::with_capacity(self.ranked * rows * ni);
        for r in 0..self.ranked {
            let b = &self.b[r * ni..(r + 1) * ni];
            for &a in &self.a[r * rows..(r + 1) * rows] {
                match self.scale {
                    None => full.extend(b.iter().map(|x| a * x)),
                    Some(s) => full.extend(b.iter().map(|x| a * x * s[r])),
                }
            }
        }
        full
    }

    /// Where each pole reaches.
    pub(super) fn supports(&self) -> Vec<Nonzero> {
        let poles = self.ranked + self.full.len() / (self.rows * self.ni).max(1);
        (0..poles).map(|r| self.support(r)).collect()
    }

    fn support(&self, r: usize) -> Nonzero {
        let (rows, ni) = (self.rows, self.ni);
        let finite = |z: &Complex64| z.re.is_finite() && z.im.is_finite();
        if r < self.ranked {
            let a = &self.a[r * rows..(r + 1) * rows];
            let b = &self.b[r * ni..(r + 1) * ni];
            let s = self.scale.map_or(Complex64::new(1.0, 0.0), |s| s[r]);
            if !(a.iter().all(finite) && b.iter().all(finite) && finite(&s)) {
                return Nonzero::Everywhere;
            }
            if s == ZERO {
                return Nonzero::from_flags(&vec![false; rows], &vec![false; ni]);
            }
            if a.iter().chain(b).all(|x| *x != ZERO) {
                return Nonzero::Everywhere;
            }
            let flags = |v: &[Complex64]| v.iter().map(|x| *x != ZERO).collect::<Vec<_>>();
            Nonzero::from_flags(&flags(a), &flags(b))
        } else {
            let at = (r - self.ranked) * rows * ni;
            let mut row_used = vec![false; rows];
            let mut col_used = vec![false; ni];
            for (e, x) in self.full[at..at + rows * ni].iter().enumerate() {
                if *x != ZERO {
                    row_used[e / ni] = true;
                    col_used[e % ni] = true;
                }
            }
            Nonzero::from_flags(&row_used, &col_used)
        }
    }
}
