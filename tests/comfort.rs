//! Comfort: weightings against the standards' tables, pure tones, Sperling's classic formula,
//! the N_MV percentile relation, and the profile along the carbody against the outputs.

use railvib::model_runtime::comfort::{comfort, comfort_along, p95_ratio, profile, sperling_wz};

use railvib::model_runtime::{kmh, OreB176, Prepared, RmsMethod, RmsOptions, TrackSpectrum};
use railvib::model_runtime::{AnalysisError, Weighting};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// Third-octave centre frequency, exact (10^(n/10)), as the standards compute their tables.
fn third_octave(n: i32) -> f64 {
    10f64.powf(f64::from(n) / 10.0)
}

#[test]
fn wb_magnitudes_match_the_collected_values() {
    // docs/model.md section 8 (PyRidy comfort.py, comfpy filters.py, Larson Davis HVM200 manual).
    let en = [(1.0, 0.391), (4.0, 0.822), (8.0, 1.056), (16.0, 0.918)];
    let iso = [(1.0, 0.385), (4.0, 0.889), (8.0, 1.025), (16.0, 0.810)];
    for (f, m) in en {
        let got = Weighting::WbEn12299.magnitude(f);
        assert!(close(got, m, 0.002), "EN 12299 Wb at {f} Hz: {got} vs {m}");
    }
    for (f, m) in iso {
        let got = Weighting::WbIso8041.magnitude(f);
        assert!(close(got, m, 0.002), "ISO 8041 Wb at {f} Hz: {got} vs {m}");
    }
}

#[test]
fn wk_and_wd_match_iso_2631_table_3() {
    // ISO 2631-1:1997 Table 3 (factors x 1000 at the third-octave bands n = 0 .. 18).
    let wk = [
        (0, 482),
        (2, 494),
        (3, 531),
        (4, 631),
        (5, 804),
        (6, 967),
        (7, 1039),
        (8, 1054),
        (9, 1036),
        (10, 988),
        (11, 902),
        (12, 768),
        (13, 636),
        (14, 513),
        (15, 405),
        (16, 314),
        (17, 246),
        (18, 186),
    ];
    let wd = [
        (0, 1011),
        (1, 1008),
        (2, 968),
        (3, 890),
        (4, 776),
        (5, 642),
        (6, 512),
        (7, 409),
    ];
    for (n, m) in wk {
        let (f, m) = (third_octave(n), f64::from(m) / 1000.0);
        let got = Weighting::Wk.magnitude(f);
        assert!(close(got, m, 0.01), "Wk at {f:.2} Hz: {got} vs {m}");
    }
    for (n, m) in wd {
        let (f, m) = (third_octave(n), f64::from(m) / 1000.0);
        let got = Weighting::Wd.magnitude(f);
        assert!(close(got, m, 0.01), "Wd at {f:.2} Hz: {got} vs {m}");
    }
}

#[test]
fn the_two_wb_variants_differ_by_about_ten_percent_where_the_bending_mode_sits() {
    for f in [10.0, 12.5, 16.0] {
        let ratio = Weighting::WbEn12299.magnitude(f) / Weighting::WbIso8041.magnitude(f);
        assert!(ratio > 1.07 && ratio < 1.16, "{f} Hz: {ratio}");
    }
    // and agree within 2 % at 1 Hz, near the bounce mode (0.391 vs 0.385 in the tables).
    let ratio = Weighting::WbEn12299.magnitude(1.0) / Weighting::WbIso8041.magnitude(1.0);
    assert!((ratio - 1.0).abs() < 0.02, "1 Hz: {ratio}");
}

/// A track whose whole variance sits in a narrow band around one wavenumber: at speed V it
/// excites the vehicle at nearly a single frequency, a pure tone.
struct Tone {
    omega: f64,
    width: f64,
}

impl TrackSpectrum for Tone {
    fn wavenumber_psd(&self, omega: f64) -> f64 {
        if (omega - self.omega).abs() <= 0.5 * self.width {
            1e-6
        } else {
            0.0
        }
    }
    fn band(&self) -> Option<(f64, f64)> {
        Some((self.omega - 0.5 * self.width, self.omega + 0.5 * self.width))
    }
    fn describe(&self) -> String {
        "narrow band".into()
    }
}

#[test]
fn a_pure_tone_is_weighted_by_the_magnitude_at_its_frequency() {
    let model = railvib::models::find("flexible").unwrap();
    let p = Prepared::new(model, &[]).unwrap();
    let v = kmh(200.0);
    for f0 in [1.0, 2.0, 4.0, 8.0, 12.0] {
        let tone = Tone {
            omega: 2.0 * std::f64::consts::PI * f0 / v,
            width: 1e-5,
        };
        let quad = RmsOptions {
            method: RmsMethod::Quadrature,
            ..Default::default()
        };
        let plain = p.rms(&tone, v, &quad).unwrap();
        for w in [Weighting::WbEn12299, Weighting::Wk] {
            let weighted = p
                .rms(
                    &tone,
                    v,
                    &RmsOptions {
                        weighting: Some(w),
                        ..quad.clone()
                    },
                )
                .unwrap();
            for o in 0..3 {
                let ratio = weighted.rms[o] / plain.rms[o];
                assert!(close(ratio, w.magnitude(f0), 1e-4), "{w} {f0} Hz: {ratio}");
            }
        }
        // Sperling: a tone of amplitude b (cm/s^2) has Wz = 0.896 (b^3 F(f) / f)^(1/10) with
        // the vertical F(f) = 0.325 f^2 (0.5-5.9 Hz), 400/f^2 (5.9-20 Hz) (Sperling 1941, as
        // in Garg & Dukkipati). B(f) is a smooth fit of that piecewise curve: measured gaps on
        // Wz 0.8 % at 1 Hz to 2.3 % at 12 Hz, asserted within 3 %.
        let s = p
            .rms(
                &tone,
                v,
                &RmsOptions {
                    weighting: Some(Weighting::Sperling),
                    ..quad.clone()
                },
            )
            .unwrap();
        let amplitude_cm = plain.rms[0] * std::f64::consts::SQRT_2 * 100.0;
        let f_curve = if f0 < 5.9 {
            0.325 * f0 * f0
        } else {
            400.0 / (f0 * f0)
        };
        let classic = 0.896 * (amplitude_cm.powi(3) * f_curve / f0).powf(0.1);
        let spectral = sperling_wz(s.rms[0].powi(2));
        assert!(
            close(spectral, classic, 0.03),
            "{f0} Hz: {spectral} vs {classic}"
        );
    }
}

#[test]
fn the_p95_ratio_follows_the_chi_square_quantiles() {
    // chi^2 95th percentiles (Abramowitz & Stegun Table 26.8): nu = 10: 18.307, 30: 43.773,
    // 100: 124.342.
    for (nu, q) in [(10.0f64, 18.307f64), (30.0, 43.773), (100.0, 124.342)] {
        let expected: f64 = (q / nu).sqrt();
        assert!(close(p95_ratio(nu), expected, 1e-3), "nu {nu}");
    }
    assert!(close(p95_ratio(1e9), 1.0, 1e-4));
}

#[test]
fn the_profile_equals_the_three_point_values_at_the_three_points() {
    let track = OreB176::default();
    for name in ["rigid", "flexible"] {
        let model = railvib::models::find(name).unwrap();
        let p = Prepared::new(model, &[("zeta_c", 0.2)]).unwrap();
        let v = kmh(160.0);
        let at_outputs = comfort(&p, &track, v, Weighting::WbEn12299).unwrap();
        let ac = p
            .info()
            .params
            .iter()
            .find(|q| q.name == "ac")
            .unwrap()
            .default;
        let along =
            comfort_along(&p, None, &[0.0, ac, -ac], &track, v, Weighting::WbEn12299).unwrap();
        for (a, b) in at_outputs.iter().zip(&along) {
            assert!(close(b.rms, a.rms, 1e-9), "{name}: {} vs {}", b.rms, a.rms);
            assert!(close(b.weighted_rms, a.weighted_rms, 1e-6));
            assert!(close(b.n_mv, a.n_mv, 1e-5));
            assert!(close(b.wz, a.wz, 1e-6));
        }
    }
}

#[test]
fn the_worst_point_of_the_flexible_carbody_is_at_an_end_and_beats_every_grid_point() {
    let model = railvib::models::find("flexible").unwrap();
    let p = Prepared::new(model, &[]).unwrap();
    let pr = profile(
        &p,
        None,
        27,
        &OreB176::default(),
        kmh(200.0),
        Weighting::WbEn12299,
    )
    .unwrap();
    assert_eq!(pr.body, "carbody");
    assert_eq!(pr.positions_m.first(), Some(&-13.2));
    let (x, worst) = pr.worst;
    assert!(pr
        .indices
        .iter()
        .all(|c| c.weighted_rms <= worst.weighted_rms + 1e-12));
    assert!(x.abs() > 12.0, "worst at {x} m");
    // The centre is not the worst, and the bending mode makes the centre's weighted RMS
    // exceed the rigid carbody's (the paper's point, now weighted).
    let rigid = Prepared::new(railvib::models::find("rigid").unwrap(), &[]).unwrap();
    let centre = |p: &Prepared| {
        comfort(p, &OreB176::default(), kmh(200.0), Weighting::WbEn12299).unwrap()[0].weighted_rms
    };
    assert!(centre(&p) > 1.3 * centre(&rigid));
}

#[test]
fn the_comfort_index_needs_a_filter_weighting() {
    let p = Prepared::new(railvib::models::find("rigid").unwrap(), &[]).unwrap();
    let e = comfort(&p, &OreB176::default(), 30.0, Weighting::Sperling).unwrap_err();
    assert_eq!(e, AnalysisError::NeedsFilterWeighting("sperling".into()));
}

#[test]
fn an_unknown_body_is_named_with_the_valid_ones() {
    let p = Prepared::new(railvib::models::find("rigid").unwrap(), &[]).unwrap();
    let e = profile(
        &p,
        Some("roof"),
        11,
        &OreB176::default(),
        30.0,
        Weighting::Wk,
    )
    .unwrap_err();
    match &e {
        AnalysisError::UnknownBody { name, valid } => {
            assert_eq!(name, "roof");
            assert!(valid.iter().any(|b| b == "carbody"), "{e}");
        }
        _ => panic!("{e}"),
    }
}

#[test]
fn the_exact_weighted_rms_equals_the_quadrature_on_random_parameters() {
    // Residues over the vehicle's and the filter's poles against adaptive quadrature at 1e-10,
    // on seeded random parameter sets and speeds, both models, every filter weighting.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut worst: f64 = 0.0;
    for case in 0..12 {
        let name = if case % 2 == 0 { "rigid" } else { "flexible" };
        let mut set = vec![
            ("zeta_c", 0.05 + 0.4 * next()),
            ("zeta_b", 0.05 + 0.4 * next()),
            ("kzc", 3e5 + 9e5 * next()),
        ];
        if name == "flexible" {
            set.push(("fvb", 6.0 + 8.0 * next()));
        }
        let p = Prepared::new(railvib::models::find(name).unwrap(), &set).unwrap();
        let v = kmh(40.0 + 180.0 * next());
        for w in [
            Weighting::WbEn12299,
            Weighting::WbIso8041,
            Weighting::Wk,
            Weighting::Wd,
        ] {
            let exact = RmsOptions {
                method: RmsMethod::Exact,
                weighting: Some(w),
                ..Default::default()
            };
            let quad = RmsOptions {
                method: RmsMethod::Quadrature,
                rel_tol: 1e-10,
                ..exact.clone()
            };
            let (a, b) = (
                p.rms(&OreB176::default(), v, &exact).unwrap(),
                p.rms(&OreB176::default(), v, &quad).unwrap(),
            );
            for (x, y) in a.rms.iter().zip(&b.rms) {
                worst = worst.max((x / y - 1.0).abs());
            }
        }
    }
    // Seen: 2e-12.
    assert!(worst < 1e-8, "largest relative difference {worst}");
}
