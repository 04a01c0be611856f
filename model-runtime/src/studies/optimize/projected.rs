//! A projected quasi-Newton method on the unit box `[0, 1]^n`: BFGS on the free variables,
//! the variables at a bound whose gradient pushes outwards held there, a projected Armijo
//! backtracking line search. Small problems (a few to tens of variables) with exact
//! gradients, as a design optimisation has.

/// How a local search ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Local {
    /// The point reached (in the unit box).
    pub u: Vec<f64>,
    /// The objective there.
    pub f: f64,
    /// Objective and gradient evaluations.
    pub evaluations: usize,
    /// Whether the projected gradient fell below the tolerance.
    pub converged: bool,
}

/// Stopping rules.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Largest component of the projected gradient step `P(u - g) - u` at a solution,
    /// relative to `|f|`.
    pub gradient: f64,
    /// Iterations at most.
    pub iterations: usize,
}

/// The projection onto the unit box.
fn clamp(u: &mut [f64]) {
    for x in u {
        *x = x.clamp(0.0, 1.0);
    }
}

/// `max_i |P(u - g)_i - u_i|`: zero exactly at a point satisfying the bound-constrained
/// first-order conditions.
pub fn projected_gradient(u: &[f64], g: &[f64]) -> f64 {
    u.iter()
        .zip(g)
        .map(|(x, gi)| ((x - gi).clamp(0.0, 1.0) - x).abs())
        .fold(0.0, f64::max)
}

/// An objective: its value and gradient at a point of the box, or why it failed.
pub type Objective<'a, E> = dyn FnMut(&[f64]) -> Result<(f64, Vec<f64>), E> + 'a;

/// Minimises `f` from `u0` (projected into the box); `eval(u)` gives the objective and its
/// gradient. An error from `eval` stops the search and is returned.
pub fn minimise<E>(eval: &mut Objective<'_, E>, u0: &[f64], tol: Tolerances) -> Result<Local, E> {
    let n = u0.len();
    let mut u = u0.to_vec();
    clamp(&mut u);
    let (mut f, mut g) = eval(&u)?;
    let mut evaluations = 1;
    // The inverse Hessian approximation, row-major, reset to a scaled identity when it stops
    // giving descent.
    let mut h = identity(n, 1.0);
    let mut converged = false;
    for _ in 0..tol.iterations {
        let scale = f.abs().max(f64::MIN_POSITIVE);
        if projected_gradient(&u, &g) <= tol.gradient * scale {
            converged = true;
            break;
        }
        let free: Vec<bool> = (0..n)
            .map(|i| !((u[i] <= 0.0 && g[i] > 0.0) || (u[i] >= 1.0 && g[i] < 0.0)))
            .collect();
        let mut d = direction(&h, &g, &free);
        let mut slope: f64 = d.iter().zip(&g).map(|(a, b)| a * b).sum();
        // Not a descent direction (or not a number): back to the projected gradient.
        if slope.is_nan() || slope >= 0.0 {
            h = identity(n, 1.0);
            d = direction(&h, &g, &free);
            slope = d.iter().zip(&g).map(|(a, b)| a * b).sum();
            if slope.is_nan() || slope >= 0.0 {
                converged = true;
                break;
            }
        }
        // Backtracking along the projected path u(a) = P(u + a d).
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            let mut trial: Vec<f64> = u.iter().zip(&d).map(|(x, di)| x + alpha * di).collect();
            clamp(&mut trial);
            let step: f64 = trial
                .iter()
                .zip(&u)
                .zip(&g)
                .map(|((t, x), gi)| (t - x) * gi)
                .sum();
            if trial == u {
                break;
            }
            let (ft, gt) = eval(&trial)?;
            evaluations += 1;
            if ft <= f + 1e-4 * step.min(0.0) && ft.is_finite() {
                accepted = Some((trial, ft, gt));
                break;
            }
            alpha *= 0.5;
        }
        let Some((next, fn_, gn)) = accepted else {
            // No decrease along the direction: at the precision of f, this is a minimum.
            converged = projected_gradient(&u, &g) <= 1e3 * tol.gradient * scale;
            break;
        };
        let s: Vec<f64> = next.iter().zip(&u).map(|(a, b)| a - b).collect();
        let y: Vec<f64> = gn.iter().zip(&g).map(|(a, b)| a - b).collect();
        update(&mut h, &s, &y);
        u = next;
        f = fn_;
        g = gn;
    }
    Ok(Local {
        u,
        f,
        evaluations,
        converged,
    })
}

fn identity(n: usize, d: f64) -> Vec<f64> {
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        h[i * n + i] = d;
    }
    h
}

/// `-H g` over the free variables (the held ones do not move).
fn direction(h: &[f64], g: &[f64], free: &[bool]) -> Vec<f64> {
    let n = g.len();
    (0..n)
        .map(|i| {
            if !free[i] {
                return 0.0;
            }
            -(0..n)
                .filter(|&j| free[j])
                .map(|j| h[i * n + j] * g[j])
                .sum::<f64>()
        })
        .collect()
}

/// The BFGS update of the inverse Hessian, skipped when the curvature `s . y` is not
/// positive enough to keep it positive definite; the first update also rescales the identity
/// by `s . y / y . y`.
fn update(h: &mut [f64], s: &[f64], y: &[f64]) {
    let n = s.len();
    let sy: f64 = s.iter().zip(y).map(|(a, b)| a * b).sum();
    let yy: f64 = y.iter().map(|a| a * a).sum();
    let ss: f64 = s.iter().map(|a| a * a).sum();
    if sy.is_nan() || sy <= 1e-12 * (ss * yy).sqrt() {
        return;
    }
    let rho = 1.0 / sy;
    let hy: Vec<f64> = (0..n)
        .map(|i| (0..n).map(|j| h[i * n + j] * y[j]).sum())
        .collect();
    let yhy: f64 = y.iter().zip(&hy).map(|(a, b)| a * b).sum();
    for i in 0..n {
        for j in 0..n {
            h[i * n + j] +=
                -rho * (hy[i] * s[j] + s[i] * hy[j]) + (rho * rho * yhy + rho) * s[i] * s[j];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerances {
        Tolerances {
            gradient: 1e-12,
            iterations: 500,
        }
    }

    #[test]
    fn finds_an_interior_minimum_of_a_curved_valley() {
        // Rosenbrock scaled into the box: minimum at (0.6, 0.36) in x = 2u - 0.6 ... kept simple:
        // f = (1 - a)^2 + 100 (b - a^2)^2 with a = 2u0 - 0.8, b = 2u1 - 0.8, minimum a = b = 1.
        let mut eval = |u: &[f64]| -> Result<(f64, Vec<f64>), ()> {
            let (a, b) = (2.0 * u[0] - 0.8, 2.0 * u[1] - 0.8);
            let f = (1.0 - a).powi(2) + 100.0 * (b - a * a).powi(2) + 1.0;
            let da = -2.0 * (1.0 - a) - 400.0 * a * (b - a * a);
            let db = 200.0 * (b - a * a);
            Ok((f, vec![2.0 * da, 2.0 * db]))
        };
        let r = minimise(&mut eval, &[0.1, 0.8], tol()).unwrap();
        assert!(r.converged, "{r:?}");
        assert!(
            (r.u[0] - 0.9).abs() < 1e-7 && (r.u[1] - 0.9).abs() < 1e-7,
            "{r:?}"
        );
    }

    #[test]
    fn holds_a_variable_at_the_bound_its_gradient_pushes_against() {
        // Minimum of (u0 - 1.5)^2 + (u1 - 0.3)^2 over the box: u0 = 1, u1 = 0.3.
        let mut eval = |u: &[f64]| -> Result<(f64, Vec<f64>), ()> {
            let f = (u[0] - 1.5).powi(2) + (u[1] - 0.3).powi(2) + 1.0;
            Ok((f, vec![2.0 * (u[0] - 1.5), 2.0 * (u[1] - 0.3)]))
        };
        let r = minimise(&mut eval, &[0.2, 0.9], tol()).unwrap();
        assert!(r.converged);
        assert_eq!(r.u[0], 1.0);
        assert!((r.u[1] - 0.3).abs() < 1e-9, "{r:?}");
        // The gradient there, (-1, 0), pushes out of the box: no projected step is left.
        let g = [2.0 * (r.u[0] - 1.5), 2.0 * (r.u[1] - 0.3)];
        assert!(projected_gradient(&r.u, &g) < 1e-9, "{g:?}");
        assert_eq!(projected_gradient(&[0.5, 0.3], &g), 0.5);
    }

    #[test]
    fn an_evaluation_error_stops_the_search() {
        let mut calls = 0;
        let mut eval = |_: &[f64]| -> Result<(f64, Vec<f64>), &str> {
            calls += 1;
            if calls > 2 {
                Err("failed")
            } else {
                Ok((1.0 + calls as f64, vec![1.0]))
            }
        };
        assert_eq!(minimise(&mut eval, &[0.5], tol()), Err("failed"));
    }
}
