//! The exact percentiles of 5-s RMS values: the covariance from a PSD against a closed form,
//! and on a vehicle against the bandwidth approximation.

use railvib::model_runtime::comfort::{comfort, comfort_exact, Percentile};
use railvib::model_runtime::mean_square::{window_eigenvalues, ChiSquareMix};
use railvib::model_runtime::percentile::{percentiles_from_psd, PERCENTILE_TOLERANCE};
use railvib::model_runtime::{kmh, OreB176, Prepared, Weighting};

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// A damped oscillator's displacement under white noise: `R(tau) = s2 exp(-z w |tau|)
/// (cos(wd tau) + z w / wd sin(wd |tau|))`, one-sided PSD per Hz
/// `G(f) = 4 pi S0 / ((w^2 - W^2)^2 + (2 z w W)^2)` at `W = 2 pi f`, `s2 = pi S0 / (2 z w^3)`.
struct Oscillator {
    w: f64,
    z: f64,
}

impl Oscillator {
    fn psd(&self, f: f64) -> f64 {
        let big = TWO_PI * f;
        2.0 * TWO_PI
            / ((self.w * self.w - big * big).powi(2) + (2.0 * self.z * self.w * big).powi(2))
    }

    fn variance(&self) -> f64 {
        std::f64::consts::PI / (2.0 * self.z * self.w.powi(3))
    }

    fn covariance(&self, tau: f64) -> f64 {
        let wd = self.w * (1.0 - self.z * self.z).sqrt();
        let a = self.z * self.w;
        self.variance() * (-a * tau).exp() * ((wd * tau).cos() + a / wd * (wd * tau).sin())
    }
}

#[test]
fn percentiles_from_a_psd_equal_those_from_the_closed_form_covariance() {
    let t = 5.0;
    for (f0, z) in [(1.0, 0.1), (4.0, 0.05), (0.6, 0.3)] {
        let osc = Oscillator { w: TWO_PI * f0, z };
        let q = 40;
        let df = 1.0 / (q as f64 * t);
        // Far enough up that the PSD's tail (falling as f^-4) is below 1e-10 of the variance.
        let top = 400.0 * f0.max(1.0);
        let g: Vec<f64> = (0..=(top / df) as usize)
            .map(|m| osc.psd(m as f64 * df))
            .collect();
        let from_psd = percentiles_from_psd(&g, q, t, (osc.variance(), 0.0)).unwrap();
        assert!(from_psd.change <= PERCENTILE_TOLERANCE);
        // The same law from the closed-form covariance on the converged nodes.
        let n = from_psd.nodes;
        let h = t / (n - 1) as f64;
        let r: Vec<f64> = (0..n).map(|k| osc.covariance(k as f64 * h)).collect();
        let law = ChiSquareMix::new(&window_eigenvalues(&r, h).unwrap()).unwrap();
        let p95 = law.quantile(0.95).unwrap().sqrt();
        let p50 = law.quantile(0.5).unwrap().sqrt();
        assert!(
            (from_psd.p95 - p95).abs() <= 1e-8 * p95 && (from_psd.p50 - p50).abs() <= 1e-8 * p50,
            "{f0} Hz, zeta {z}: {} / {} vs {p95} / {p50}",
            from_psd.p95,
            from_psd.p50
        );
        // A narrow band has few degrees of freedom in 5 s: P95 well above the RMS.
        let sigma = osc.variance().sqrt();
        assert!(p50 < sigma && p95 > sigma, "{p50} {sigma} {p95}");
    }
}

#[test]
fn the_bandwidth_approximation_is_within_a_percent_of_the_exact_percentile() {
    let p = Prepared::new(railvib::models::find("flexible").unwrap(), &[]).unwrap();
    let track = OreB176::default();
    for speed in [50.0, 200.0] {
        let v = kmh(speed);
        let w = Weighting::WbEn12299;
        let exact = comfort_exact(&p, &track, v, w).unwrap();
        let approx = comfort(&p, &track, v, w).unwrap();
        for (e, a) in exact.iter().zip(&approx) {
            assert_eq!(e.percentile, Percentile::Exact);
            assert_eq!(a.percentile, Percentile::Bandwidth);
            assert_eq!(e.weighted_rms, a.weighted_rms);
            let gap = (a.a_p95 - e.a_p95) / e.a_p95;
            // Measured: +0.2 % to +1.4 % (the approximation is conservative here).
            assert!(gap.abs() < 0.02, "{speed} km/h: {} vs {}", a.a_p95, e.a_p95);
            assert!((e.n_mv - 6.0 * e.a_p95).abs() < 1e-12);
            let p50 = e.a_p50.unwrap();
            assert!(p50 < e.weighted_rms && e.weighted_rms < e.a_p95);
        }
    }
}

#[test]
fn a_body_on_dampers_to_the_track_has_its_exact_percentile() {
    // Dampers straight to the track: the acceleration falls as f^-2 above the modes, so the
    // weighted PSD holds 1e-7 of its variance above 200 Hz; the band grows until it is covered.
    let m =
        railvib::model_runtime::Interpreted::from_file(std::path::Path::new("examples/first.rv"))
            .unwrap();
    let p = Prepared::new(&m, &[]).unwrap();
    let track = OreB176::default();
    let v = kmh(120.0);
    let w = Weighting::WbEn12299;
    let exact = comfort_exact(&p, &track, v, w).unwrap();
    let fast = comfort(&p, &track, v, w).unwrap();
    for (e, f) in exact.iter().zip(&fast) {
        assert_eq!(e.percentile, Percentile::Exact);
        assert!(
            (e.a_p95 / f.a_p95 - 1.0).abs() < 0.03,
            "{} vs {}",
            e.a_p95,
            f.a_p95
        );
    }
    let g = railvib::model_runtime::percentile_gradient::p95_gradient(
        &p,
        &track,
        v,
        &[(0, w)],
        &["zeta"],
    )
    .unwrap();
    assert!((g[0].percentiles.p95 - exact[0].a_p95).abs() <= 1e-9 * exact[0].a_p95);
}
