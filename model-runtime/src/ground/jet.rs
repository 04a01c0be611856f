//! Truncated Taylor series `sum_d c_d e^d` of analytic functions around a point: what a
//! matrix function `f(mu I + E) = sum_d f_d E^d` of a cluster's block needs.

use num_complex::Complex64;

const ZERO: Complex64 = Complex64 { re: 0.0, im: 0.0 };

/// Taylor coefficients `c_0 .. c_D` of a function of `mu + e`.
#[derive(Debug, Clone, PartialEq)]
pub struct Jet(pub Vec<Complex64>);

impl Jet {
    /// The constant `c` to degree `degree`.
    pub fn constant(c: Complex64, degree: usize) -> Self {
        let mut v = vec![ZERO; degree + 1];
        v[0] = c;
        Jet(v)
    }

    /// The variable `mu + e` itself.
    pub fn variable(mu: Complex64, degree: usize) -> Self {
        let mut j = Jet::constant(mu, degree);
        if degree > 0 {
            j.0[1] = Complex64::new(1.0, 0.0);
        }
        j
    }

    /// `exp(t (mu + e))`: `exp(t mu) t^d / d!`.
    pub fn exp_scaled(mu: Complex64, t: f64, degree: usize) -> Self {
        let mut v = Vec::with_capacity(degree + 1);
        let mut c = (mu * t).exp();
        for d in 0..=degree {
            v.push(c);
            c *= t / (d + 1) as f64;
        }
        Jet(v)
    }

    /// `1 / (z0 - e)` expanded: `z0^-(d+1)`.
    pub fn pole(z0: Complex64, degree: usize) -> Self {
        let inv = z0.inv();
        let mut v = Vec::with_capacity(degree + 1);
        let mut c = inv;
        for _ in 0..=degree {
            v.push(c);
            c *= inv;
        }
        Jet(v)
    }

    /// The degree `D`.
    pub fn degree(&self) -> usize {
        self.0.len() - 1
    }

    /// The truncated product.
    pub fn mul(&self, other: &Jet) -> Jet {
        let n = self.0.len().min(other.0.len());
        let mut v = vec![ZERO; n];
        for (i, a) in self.0.iter().take(n).enumerate() {
            for (j, b) in other.0.iter().take(n - i).enumerate() {
                v[i + j] += a * b;
            }
        }
        Jet(v)
    }

    /// The reciprocal; `None` when the constant term is zero.
    pub fn recip(&self) -> Option<Jet> {
        let c0 = self.0[0];
        if c0.norm_sqr() == 0.0 {
            return None;
        }
        let inv = c0.inv();
        let mut v: Vec<Complex64> = Vec::with_capacity(self.0.len());
        v.push(inv);
        for d in 1..self.0.len() {
            let acc: Complex64 = (1..=d).map(|k| self.0[k] * v[d - k]).sum();
            v.push(-acc * inv);
        }
        Some(Jet(v))
    }

    /// Each coefficient times `c`.
    pub fn scale(&self, c: Complex64) -> Jet {
        Jet(self.0.iter().map(|x| x * c).collect())
    }

    /// The sum.
    pub fn add(&self, other: &Jet) -> Jet {
        Jet(self.0.iter().zip(&other.0).map(|(a, b)| a + b).collect())
    }

    /// The value at `e` (Horner).
    pub fn eval(&self, e: Complex64) -> Complex64 {
        self.0.iter().rev().fold(ZERO, |acc, c| acc * e + c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn series_match_the_functions_near_the_point() {
        let mu = c(-0.7, 2.1);
        let e = c(1e-2, -2e-2);
        let d = 14;
        let s = Jet::variable(mu, d);
        // 1 / ((a^2 - s^2)(b^2 - s^2)) * exp(0.3 s) * s^4
        let (a, b) = (c(3.0, 0.0), c(0.5, 0.0));
        let s2 = s.mul(&s);
        let f = Jet::constant(a * a, d)
            .add(&s2.scale(c(-1.0, 0.0)))
            .mul(&Jet::constant(b * b, d).add(&s2.scale(c(-1.0, 0.0))))
            .recip()
            .unwrap()
            .mul(&Jet::exp_scaled(mu, 0.3, d))
            .mul(&s2)
            .mul(&s2);
        let x = mu + e;
        let exact = (0.3 * x).exp() * x.powi(4) / ((a * a - x * x) * (b * b - x * x));
        assert!((f.eval(e) - exact).norm() <= 1e-14 * exact.norm());
        let p = Jet::pole(c(2.0, 1.0), d);
        let exact = (c(2.0, 1.0) - e).inv();
        assert!((p.eval(e) - exact).norm() <= 1e-15 * exact.norm());
    }
}
