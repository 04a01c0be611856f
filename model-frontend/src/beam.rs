//! Free-free Euler-Bernoulli beam: bending eigenvalues, eigenfunctions and modal integrals.
//!
//! `X(x) = sin bx + sinh bx - g (cos bx + cosh bx)`, `g = (sin bL - sinh bL) / (cos bL - cosh bL)`,
//! `cos bL cosh bL = 1` (docs/model.md section 4). Evaluated in a form without the cancellation of
//! `sinh - g cosh` for large arguments: `sinh u - g cosh u = ((1-g) e^u - (1+g) e^-u) / 2`.

/// One bending mode of a free-free uniform beam, in the dimensionless variable `u = b x`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFreeMode {
    /// Mode order: 1 for the first bending mode.
    pub order: u32,
    /// Root `bL` of `cos bL cosh bL = 1`.
    pub lambda: f64,
    /// The eigenfunction constant `g`.
    pub g: f64,
    /// `1 - g`, computed without cancellation.
    pub one_minus_g: f64,
    /// `1 + g`, computed without cancellation.
    pub one_plus_g: f64,
    /// +1 when symmetric about the centre (odd orders), -1 when antisymmetric.
    pub parity: f64,
    /// `(1/L) int_0^L X^2 dx`: modal mass over total mass for a uniform beam.
    pub mass_ratio: f64,
}

impl FreeFreeMode {
    /// The mode of the given order (1-based); `None` beyond order 30 (roots then lose accuracy).
    pub fn new(order: u32) -> Option<FreeFreeMode> {
        if !(1..=30).contains(&order) {
            return None;
        }
        let lambda = root(order);
        let (s, c) = lambda.sin_cos();
        let denom = c - lambda.cosh();
        let g = (s - lambda.sinh()) / denom;
        let one_minus_g = (c - s - (-lambda).exp()) / denom;
        let one_plus_g = (c + s - lambda.exp()) / denom;
        let mut mode = FreeFreeMode {
            order,
            lambda,
            g,
            one_minus_g,
            one_plus_g,
            parity: if order % 2 == 1 { 1.0 } else { -1.0 },
            mass_ratio: 0.0,
        };
        mode.mass_ratio = integrate(|u| mode.x_of_u(u).powi(2), lambda) / lambda;
        Some(mode)
    }

    /// `X` at `u = b x`, `0 <= u <= bL`.
    pub fn x_of_u(&self, u: f64) -> f64 {
        let (s, c) = u.sin_cos();
        s - self.g * c + 0.5 * (self.one_minus_g * u.exp() - self.one_plus_g * (-u).exp())
    }

    /// `dX/du` at `u`.
    pub fn dx_of_u(&self, u: f64) -> f64 {
        let (s, c) = u.sin_cos();
        c + self.g * s + 0.5 * (self.one_minus_g * u.exp() + self.one_plus_g * (-u).exp())
    }

    /// `X` at `xi` from the centre of a beam of length `length`.
    pub fn shape(&self, xi: f64, length: f64) -> f64 {
        self.x_of_u(self.lambda * (xi / length + 0.5))
    }

    /// `dX/dxi` (1/m) at `xi` from the centre of a beam of length `length`.
    pub fn slope(&self, xi: f64, length: f64) -> f64 {
        self.lambda / length * self.dx_of_u(self.lambda * (xi / length + 0.5))
    }

    /// `d^k X / du^k` at `u` (`k = 0` is `X`).
    pub fn dk_x_of_u(&self, k: u8, u: f64) -> f64 {
        let shift = f64::from(k) * std::f64::consts::FRAC_PI_2;
        let (s, c) = (u + shift).sin_cos();
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        s - self.g * c + 0.5 * (self.one_minus_g * u.exp() - sign * self.one_plus_g * (-u).exp())
    }

    /// `d^k X / dxi^k` (1/m^k) at `xi` from the centre of a beam of length `length`: the shape
    /// (`k = 0`, [`FreeFreeMode::shape`]), the slope (1, [`FreeFreeMode::slope`]) and beyond.
    pub fn derivative(&self, k: u8, xi: f64, length: f64) -> f64 {
        match k {
            0 => self.shape(xi, length),
            1 => self.slope(xi, length),
            _ => {
                let u = self.lambda * (xi / length + 0.5);
                (self.lambda / length).powi(i32::from(k)) * self.dk_x_of_u(k, u)
            }
        }
    }

    /// `(1/L) int X dx` and `(1/L^2) int xi X dx`: both vanish (orthogonality to rigid modes).
    pub fn rigid_couplings(&self) -> (f64, f64) {
        let l = self.lambda;
        let a = integrate(|u| self.x_of_u(u), l) / l;
        let b = integrate(|u| (u / l - 0.5) * self.x_of_u(u), l) / l;
        (a, b)
    }
}

/// Root of `cos x cosh x = 1` near `(n + 1/2) pi`, by Newton on `cos x - 1/cosh x`.
fn root(order: u32) -> f64 {
    let mut x = (order as f64 + 0.5) * std::f64::consts::PI;
    for _ in 0..50 {
        let f = x.cos() - 1.0 / x.cosh();
        let df = -x.sin() + x.tanh() / x.cosh();
        let step = f / df;
        x -= step;
        if step.abs() < 1e-15 * x {
            break;
        }
    }
    x
}

/// Composite 8-point Gauss-Legendre on `[0, b]` with 64 panels.
fn integrate(f: impl Fn(f64) -> f64, b: f64) -> f64 {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let panels = 64;
    let h = b / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for (x, w) in X.iter().zip(W) {
            sum += w * (f(mid - 0.5 * h * x) + f(mid + 0.5 * h * x));
        }
    }
    sum * 0.5 * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_root_and_values_of_model_md() {
        let m = FreeFreeMode::new(1).unwrap();
        assert!((m.lambda - 4.730_040_744_862_704).abs() < 1e-12);
        assert!((m.mass_ratio - 1.035_936).abs() < 5e-7, "{}", m.mass_ratio);
        assert!((m.shape(0.0, 26.4) - 1.2373).abs() < 5e-5);
        assert!((m.shape(-9.5, 26.4) - -0.7240).abs() < 5e-5);
        assert!((m.slope(-9.5, 26.4).abs() - 0.3435).abs() < 5e-5);
    }

    #[test]
    fn roots_satisfy_the_frequency_equation_and_parity() {
        for n in 1..=8 {
            let m = FreeFreeMode::new(n).unwrap();
            let l = m.lambda;
            assert!((l.cos() - 1.0 / l.cosh()).abs() < 1e-14, "order {n}");
            assert!((m.g + m.one_minus_g - 1.0).abs() < 1e-12);
            for xi in [0.1, 0.3, 0.45] {
                assert!((m.shape(-xi, 1.0) - m.parity * m.shape(xi, 1.0)).abs() < 1e-9);
                assert!((m.slope(-xi, 1.0) + m.parity * m.slope(xi, 1.0)).abs() < 1e-8);
            }
            let (a, b) = m.rigid_couplings();
            assert!(a.abs() < 1e-12 && b.abs() < 1e-12, "order {n}: {a} {b}");
        }
    }

    #[test]
    fn free_ends_have_zero_moment_and_shear() {
        let m = FreeFreeMode::new(2).unwrap();
        // X'' and X''' vanish at the ends; check X'' by central differences at u = 0.
        let h = 1e-4;
        let d2 = (m.x_of_u(2.0 * h) - 2.0 * m.x_of_u(h) + m.x_of_u(0.0)) / (h * h);
        assert!(d2.abs() < 1e-2, "{d2}");
    }

    #[test]
    fn slope_is_derivative_of_shape() {
        let m = FreeFreeMode::new(3).unwrap();
        let h = 1e-6;
        let fd = (m.shape(2.0 + h, 20.0) - m.shape(2.0 - h, 20.0)) / (2.0 * h);
        assert!((fd - m.slope(2.0, 20.0)).abs() < 1e-7);
    }

    #[test]
    fn higher_derivatives_differentiate_the_lower_ones() {
        let h = 1e-6;
        for order in 1..=4 {
            let m = FreeFreeMode::new(order).unwrap();
            for xi in [-9.0, -2.5, 0.0, 4.0, 10.0] {
                for k in 0..4u8 {
                    let fd =
                        (m.derivative(k, xi + h, 20.0) - m.derivative(k, xi - h, 20.0)) / (2.0 * h);
                    let exact = m.derivative(k + 1, xi, 20.0);
                    assert!(
                        (fd - exact).abs() < 1e-7,
                        "order {order}, k {k}: {fd} vs {exact}"
                    );
                }
                // The free ends carry no moment and no shear.
                for k in [2, 3] {
                    assert!(m.derivative(k, 10.0, 20.0).abs() < 1e-9);
                }
            }
        }
    }
}
