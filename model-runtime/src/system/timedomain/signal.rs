//! Post-processing of time histories: RMS, running RMS and Welch's PSD estimate.

use num_complex::Complex64;
use rustfft::FftPlanner;

/// Root mean square of `x` (0 for an empty signal).
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return 0.0;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// RMS over consecutive, non-overlapping windows of `window` samples (a last partial window
/// is dropped): the 5-s values of EN 12299 with `window = 5 s / dt`.
pub fn running_rms(x: &[f64], window: usize) -> Vec<f64> {
    if window == 0 {
        return Vec::new();
    }
    x.chunks_exact(window).map(rms).collect()
}

/// The 95th percentile of `values` by nearest rank (`None` when empty): with 5-s running RMS
/// values of the Wb-weighted acceleration, EN 12299's `a_P95`.
pub fn percentile_95(values: &[f64]) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let rank = ((0.95 * v.len() as f64).ceil() as usize).clamp(1, v.len());
    Some(v[rank - 1])
}

/// Welch's estimate of the one-sided PSD per Hz of `x` sampled every `dt` seconds: Hann
/// segments of `segment` samples with half overlap, mean removed per segment. Returns
/// `(frequencies_hz, psd)`; its integral over frequency is the variance.
pub fn welch_psd(x: &[f64], dt: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    if segment < 8 || x.len() < segment {
        return (Vec::new(), Vec::new());
    }
    let window: Vec<f64> = (0..segment)
        .map(|i| {
            let s = (std::f64::consts::PI * i as f64 / segment as f64).sin();
            s * s
        })
        .collect();
    let energy: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(segment);
    let half = segment / 2;
    let mut psd = vec![0.0; half + 1];
    let mut buf = vec![Complex64::new(0.0, 0.0); segment];
    let mut count = 0usize;
    let mut start = 0;
    while start + segment <= x.len() {
        let seg = &x[start..start + segment];
        let mean = seg.iter().sum::<f64>() / segment as f64;
        for ((b, s), w) in buf.iter_mut().zip(seg).zip(&window) {
            *b = Complex64::new((s - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (k, p) in psd.iter_mut().enumerate() {
            *p += buf[k].norm_sqr();
        }
        count += 1;
        start += half;
    }
    // One-sided: double every bin but DC and Nyquist; scale by dt / (sum w^2) per segment.
    let scale = dt / (energy * count as f64);
    for (k, p) in psd.iter_mut().enumerate() {
        *p *= if k == 0 || k == half {
            scale
        } else {
            2.0 * scale
        };
    }
    let df = 1.0 / (segment as f64 * dt);
    ((0..=half).map(|k| k as f64 * df).collect(), psd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_has_its_rms_and_its_power_at_its_frequency() {
        let dt = 1e-3;
        let x: Vec<f64> = (0..200_000)
            .map(|i| 2.0 * (2.0 * std::f64::consts::PI * 10.0 * i as f64 * dt).sin())
            .collect();
        assert!((rms(&x) - 2f64.sqrt()).abs() < 1e-6);
        let (f, p) = welch_psd(&x, dt, 4096);
        let df = f[1] - f[0];
        let total: f64 = p.iter().sum::<f64>() * df;
        assert!((total - 2.0).abs() < 1e-2, "{total}");
        let peak = (0..p.len()).max_by(|a, b| p[*a].total_cmp(&p[*b])).unwrap();
        assert!((f[peak] - 10.0).abs() <= df);
        assert_eq!(running_rms(&x, 50_000).len(), 4);
    }
}
