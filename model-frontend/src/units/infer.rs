//! Dimension inference: the dimensions of the quantities without a unit from equations
//! between expressions' dimensions, by propagation (an equation with one unknown left
//! determines it), in the equations' order, until nothing changes. An equation whose sides
//! are known and disagree is a conflict; one left with several unknowns is not decided.

use super::Dim;

/// An expression's dimension: `Any` for a constant (a number is in whatever SI unit its
/// place needs), else a known dimension times powers of unknown ones.
#[derive(Debug, Clone, PartialEq)]
pub enum Form {
    /// A constant's: no condition.
    Any,
    /// That of an expression with an error already reported (an unknown name): nothing is
    /// concluded from it.
    Failed,
    /// `known * prod X_i^c`, with `(i, c)` in `terms`.
    Of {
        /// The known part.
        known: Dim,
        /// The unknowns and their powers.
        terms: Vec<(usize, f64)>,
    },
}

impl Form {
    /// A known dimension.
    pub fn known(d: Dim) -> Form {
        Form::Of {
            known: d,
            terms: Vec::new(),
        }
    }

    /// Unknown number `i`.
    pub fn unknown(i: usize) -> Form {
        Form::Of {
            known: Dim::NONE,
            terms: vec![(i, 1.0)],
        }
    }

    /// The product's; a constant factor is dimensionless (`2 * k` is k's dimension).
    pub fn mul(&self, o: &Form) -> Form {
        self.combine(o, 1.0)
    }

    /// The quotient's.
    pub fn div(&self, o: &Form) -> Form {
        self.combine(o, -1.0)
    }

    fn combine(&self, o: &Form, sign: f64) -> Form {
        match (self, o) {
            (Form::Failed, _) | (_, Form::Failed) => Form::Failed,
            (Form::Any, Form::Any) => Form::Any,
            (Form::Any, b) => b.powf(sign),
            (a, Form::Any) => a.clone(),
            (
                Form::Of { known, terms },
                Form::Of {
                    known: k2,
                    terms: t2,
                },
            ) => {
                let mut terms = terms.clone();
                for &(i, c) in t2 {
                    match terms.iter_mut().find(|t| t.0 == i) {
                        Some(t) => t.1 += sign * c,
                        None => terms.push((i, sign * c)),
                    }
                }
                terms.retain(|t| t.1.abs() > 1e-12);
                Form::Of {
                    known: *known * k2.powf(sign),
                    terms,
                }
            }
        }
    }

    /// The power's.
    pub fn powf(&self, p: f64) -> Form {
        match self {
            Form::Any | Form::Failed => self.clone(),
            Form::Of { known, terms } => Form::Of {
                known: known.powf(p),
                terms: terms
                    .iter()
                    .map(|&(i, c)| (i, c * p))
                    .filter(|t| t.1.abs() > 1e-12)
                    .collect(),
            },
        }
    }

    /// The unknowns that `solved` knows replaced by their dimensions.
    pub fn substitute(&self, solved: &[Option<Dim>]) -> Form {
        match self {
            Form::Any | Form::Failed => self.clone(),
            Form::Of { known, terms } => {
                let mut known = *known;
                let mut left = Vec::new();
                for &(i, c) in terms {
                    match solved[i] {
                        Some(d) => known = known * d.powf(c),
                        None => left.push((i, c)),
                    }
                }
                Form::Of { known, terms: left }
            }
        }
    }

    /// The dimension, when nothing unknown is left.
    pub fn dim(&self) -> Option<Dim> {
        match self {
            Form::Of { known, terms } if terms.is_empty() => Some(*known),
            _ => None,
        }
    }

    /// The unknowns it involves.
    pub fn unknowns(&self) -> Vec<usize> {
        match self {
            Form::Any | Form::Failed => Vec::new(),
            Form::Of { terms, .. } => terms.iter().map(|t| t.0).collect(),
        }
    }
}

/// `left` and `right` have one dimension.
#[derive(Debug, Clone)]
pub struct Equation {
    /// One side (an expression's).
    pub left: Form,
    /// The other (what its place needs).
    pub right: Form,
}

/// The unknowns' dimensions and the equations that disagree.
#[derive(Debug, Clone)]
pub struct Solution {
    /// Each unknown's dimension, if decided.
    pub dims: Vec<Option<Dim>>,
    /// The equation that decided each unknown (`None`: given, or undecided).
    pub by: Vec<Option<usize>>,
    /// The equations whose sides disagree, by index, in order.
    pub conflicts: Vec<usize>,
}

/// Solves `equations` for the unknowns not `given`: each equation is looked at in order, and
/// again (after the others waiting) whenever an unknown it has is decided, so that the work
/// is linear in the equations' sizes.
pub fn solve(given: Vec<Option<Dim>>, equations: &[Equation]) -> Solution {
    let mut by = vec![None; given.len()];
    let mut dims = given;
    let mut uses: Vec<Vec<usize>> = vec![Vec::new(); dims.len()];
    for (n, eq) in equations.iter().enumerate() {
        for i in eq.left.unknowns().into_iter().chain(eq.right.unknowns()) {
            uses[i].push(n);
        }
    }
    let mut done = vec![false; equations.len()];
    let mut conflicts = Vec::new();
    let mut queue: std::collections::VecDeque<usize> = (0..equations.len()).collect();
    while let Some(n) = queue.pop_front() {
        if done[n] {
            continue;
        }
        let eq = &equations[n];
        let (left, right) = (eq.left.substitute(&dims), eq.right.substitute(&dims));
        if [&left, &right]
            .iter()
            .any(|f| matches!(f, Form::Any | Form::Failed))
        {
            done[n] = true;
            continue;
        }
        let Form::Of { known, terms } = left.div(&right) else {
            done[n] = true;
            continue;
        };
        match terms.as_slice() {
            [] => {
                done[n] = true;
                if !known.agrees(Dim::NONE) || !known.is_finite() {
                    conflicts.push(n);
                }
            }
            &[(i, c)] => {
                done[n] = true;
                let d = known.powf(-1.0 / c);
                if d.is_finite() {
                    dims[i] = Some(d);
                    by[i] = Some(n);
                    queue.extend(uses[i].iter().copied().filter(|&m| !done[m]));
                }
            }
            _ => {}
        }
    }
    conflicts.sort_unstable();
    Solution {
        dims,
        by,
        conflicts,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eq(left: Form, right: Form) -> Equation {
        Equation { left, right }
    }

    #[test]
    fn propagates_through_products_powers_and_definitions() {
        // cs = 2 zeta sqrt(ks ms) used as a damping, ks [N/m], ms [kg] given: zeta is
        // dimensionless and cs N s/m.
        let (cs, zeta, ks, ms) = (0, 1, 2, 3);
        let given = vec![None, None, Some(Dim::STIFFNESS), Some(Dim::MASS)];
        let definition = Form::Any
            .mul(&Form::unknown(zeta))
            .mul(&Form::unknown(ks).mul(&Form::unknown(ms)).powf(0.5));
        let eqs = [
            eq(Form::unknown(cs), definition),
            eq(Form::unknown(cs), Form::known(Dim::DAMPING)),
        ];
        let s = solve(given, &eqs);
        assert_eq!(s.dims[cs], Some(Dim::DAMPING));
        assert!(s.dims[zeta].unwrap().is_none(), "{:?}", s.dims[zeta]);
        assert_eq!((s.by[cs], s.by[zeta]), (Some(1), Some(0)));
        // A chain decided from its far end, one link per look in file order, is still
        // decided (and quickly: a worklist, not passes over every equation).
        let n = 100_000;
        let mut given = vec![None; n];
        given[0] = Some(Dim::MASS);
        let chain: Vec<Equation> = (1..n)
            .rev()
            .map(|i| eq(Form::unknown(i), Form::unknown(i - 1)))
            .collect();
        let s = solve(given, &chain);
        assert!(s.dims.iter().all(|d| *d == Some(Dim::MASS)));
        assert!(s.conflicts.is_empty());
    }

    #[test]
    fn a_second_use_that_disagrees_is_a_conflict() {
        let eqs = [
            eq(Form::unknown(0), Form::known(Dim::MASS)),
            eq(
                Form::Any.mul(&Form::unknown(0)),
                Form::known(Dim::STIFFNESS),
            ),
            eq(Form::unknown(0), Form::Any),
        ];
        let s = solve(vec![None], &eqs);
        assert_eq!((s.dims[0], s.conflicts.clone()), (Some(Dim::MASS), vec![1]));
        // Two unknowns in one equation only: undecided, no conflict.
        let s = solve(
            vec![None, None],
            &[eq(
                Form::unknown(0).mul(&Form::unknown(1)),
                Form::known(Dim::MASS),
            )],
        );
        assert_eq!((s.dims, s.conflicts.len()), (vec![None, None], 0));
        // x / x is dimensionless whatever x is.
        let s = solve(
            vec![None],
            &[eq(
                Form::unknown(0).div(&Form::unknown(0)),
                Form::known(Dim::MASS),
            )],
        );
        assert_eq!(s.conflicts, vec![0]);
    }
}
