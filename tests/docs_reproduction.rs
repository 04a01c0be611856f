//! docs/reproduction.md against the program: the block between its `generated` markers is the
//! claims table and notes that `railvib reproduce` writes into `report.md`, computed here on
//! the study as `reproduce` computes it, and the hand-written prose about the claims states no
//! number of its own. `RAILVIB_UPDATE_DOCS=1 cargo test --release --test docs_reproduction`
//! rewrites the block. The paragraphs after "Beyond the paper", on Figures 11 to 17, are
//! hand-written: every number in them is checked against the study `reproduce` computes it
//! from (each well under a second in release), and a corrected study fails the test until the
//! prose is corrected by hand.

use std::path::PathBuf;

use railvib::report::{claims, claims_notes, claims_table, Claim, Status};
use railvib::study::Study;

const BEGIN: &str = "<!-- generated: railvib reproduce's claims; regenerate with \
                     RAILVIB_UPDATE_DOCS=1 cargo test --release --test docs_reproduction -->";
const END: &str = "<!-- end generated -->";

fn path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/reproduction.md")
}

/// The generated block, markers included: the report's claims table, then its notes.
fn block(study: &Study) -> String {
    let claims = claims(study);
    format!(
        "{BEGIN}\n{}\nThe report's notes and known gaps:\n\n{}{END}",
        claims_table(&claims),
        claims_notes(&claims)
    )
}

/// `text` split around its generated block: before it, the block (markers included), after it.
fn split(text: &str) -> (&str, &str, &str) {
    let start = text
        .find(BEGIN)
        .unwrap_or_else(|| panic!("docs/reproduction.md has no line `{BEGIN}`"));
    let end = start
        + text[start..]
            .find(END)
            .unwrap_or_else(|| panic!("docs/reproduction.md has no `{END}` after `{BEGIN}`"))
        + END.len();
    (&text[..start], &text[start..end], &text[end..])
}

/// The hand-written prose about the claims: from the title to the paragraph on the figures
/// beyond the paper, without the generated block, code spans and `section N` references.
fn claims_prose(before: &str, after: &str) -> String {
    let after = &after[..after.find("Beyond the paper").unwrap_or(after.len())];
    let prose = format!("{before}{after}");
    let mut out = String::new();
    for (k, piece) in prose.split('`').enumerate() {
        if k % 2 == 0 {
            out.push_str(piece);
        }
    }
    out.replace("section 9", "section")
}

/// The note of claim `id`.
fn note<'a>(claims: &'a [Claim], id: &str) -> &'a str {
    &claims.iter().find(|c| c.id == id).unwrap().note
}

/// Asserts that `text` contains `want`.
fn quotes(text: &str, want: &str) {
    assert!(text.contains(want), "`{want}` not in: {text}");
}

/// The numbers the notes write by hand (src/report.rs) are the computed ones, formatted as
/// the notes give them: the independent implementation's values they quote are railvib's
/// (`python/tests/test_independent_model.py` asserts the two agree to 1e-9), and the model's
/// parameters are the defaults of `models/flexible.rv`.
fn check_notes(study: &Study, claims: &[Claim]) {
    let mode = |v: usize, dof: &str| {
        study.modes[v]
            .iter()
            .find(|m| m.2 == dof)
            .map(|m| (m.0, m.1))
            .unwrap()
    };
    let flexible = railvib::models::find("flexible").unwrap();
    let param = |name: &str| {
        flexible
            .info()
            .params
            .iter()
            .find(|p| p.name == name)
            .unwrap()
            .default
    };
    let pitch = note(claims, "pitch");
    quotes(
        pitch,
        &format!(
            "(2kxc = {} MN/m at hc = {} m)",
            2.0 * param("kxc") / 1e6,
            param("hc")
        ),
    );
    quotes(pitch, &format!("also gives {:.3} Hz", mode(2, "thc").0));
    let bending = 100.0 * (mode(2, "Tc").0 / 8.0 - 1.0);
    quotes(
        note(claims, "bending"),
        &format!("raising it by about {bending:.0} %"),
    );
    let increase = study.increase();
    let at200 = study.speed_index(200.0);
    quotes(
        note(claims, "increase-6hz"),
        &format!("gives about {:+.0} % as well", increase[0][at200][0]),
    );
    quotes(
        note(claims, "increase-8hz"),
        &format!("is {:+.1} % too", increase[1][at200][0]),
    );
    let ((a, b), (a6, b6)) = (study.front_band(0), study.front_band(1));
    let bands = format!("finds {a}-{b} km/h (rigid) and {a6}-{b6} km/h (6 Hz)");
    quotes(note(claims, "critical-rigid"), &bands);
    quotes(note(claims, "critical-6hz"), &bands);
    let faster = claims
        .iter()
        .find(|c| c.id == "zeta-b-flexible-centre-faster")
        .unwrap();
    assert_eq!(
        faster.status,
        Status::Differs("does not hold at fvb = 12 Hz".into())
    );
    quotes(&faster.note, "slower than the bogie points at 12 Hz");
}

#[test]
fn the_reproduction_s_claims_are_the_program_s() {
    let study = Study::compute(&mut |_| {}).unwrap();
    check_notes(&study, &claims(&study));
    let want = block(&study);
    let path = path();
    let text = std::fs::read_to_string(&path).unwrap();
    if std::env::var_os("RAILVIB_UPDATE_DOCS").is_some() {
        let (before, _, after) = split(&text);
        std::fs::write(&path, format!("{before}{want}{after}")).unwrap();
    }
    let text = std::fs::read_to_string(&path).unwrap();
    let (before, have, after) = split(&text);
    assert!(
        have == want,
        "docs/reproduction.md's claims are not the program's: RAILVIB_UPDATE_DOCS=1 cargo test \
         --release --test docs_reproduction\n--- docs:\n{have}\n--- program:\n{want}"
    );
    // Every published and computed number about the claims is in the block: the prose around
    // it, the table's explanation, states none.
    let prose = claims_prose(before, after);
    assert!(
        !prose.chars().any(|c| c.is_ascii_digit()),
        "a number in docs/reproduction.md's prose about the claims, outside the generated \
         block: move it into the block (src/report.rs) or check it here\n{prose}"
    );
    assert!(text.lines().count() < 700, "docs/reproduction.md is long");
}

// The paragraphs after "Beyond the paper", on Figures 11 to 17: each number they state is
// computed here by the study `reproduce` draws the figure from, formatted as the prose writes
// it, and none is left unchecked.

/// A paragraph of docs/reproduction.md after "Beyond the paper", whitespace collapsed, and
/// what of it has been checked.
struct Paragraph {
    text: String,
    checked: Vec<String>,
}

impl Paragraph {
    /// The paragraph after "Beyond the paper" that starts with `start`.
    fn starting(start: &str) -> Self {
        let text = std::fs::read_to_string(path()).unwrap();
        let beyond = &text[text.find("Beyond the paper").expect("a `Beyond the paper`")..];
        let found = beyond
            .split("\n\n")
            .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
            .find(|p| p.starts_with(start));
        Paragraph {
            text: found
                .unwrap_or_else(|| panic!("no paragraph `{start}..` in docs/reproduction.md")),
            checked: Vec::new(),
        }
    }

    /// Asserts that the paragraph says `want`, a computed number with its context.
    fn says(&mut self, want: impl Into<String>) {
        let want = want.into();
        assert!(
            self.text.contains(&want),
            "docs/reproduction.md should say `{want}` (the computed value) in: {}",
            self.text
        );
        self.checked.push(want);
    }

    /// Names with digits in them (files, figures, standards), which are no numbers to check.
    fn names(&mut self, names: &[&str]) {
        for n in names {
            self.says(*n);
        }
    }

    /// Asserts that no number is left unchecked: without what was checked, no digit remains.
    fn done(mut self) {
        self.checked.sort_by_key(|s| std::cmp::Reverse(s.len()));
        let mut rest = self.text.clone();
        for c in &self.checked {
            rest = rest.replace(c.as_str(), "");
        }
        assert!(
            !self.text.to_lowercase().contains("as last run"),
            "checked numbers need no `as last run`: {}",
            self.text
        );
        let unchecked: Vec<&str> = rest
            .split_whitespace()
            .filter(|w| w.chars().any(|c| c.is_ascii_digit()))
            .collect();
        assert!(
            unchecked.is_empty(),
            "numbers in docs/reproduction.md that no test checks: {unchecked:?}; check them in \
             tests/docs_reproduction.rs\n{}",
            self.text
        );
    }
}

/// `{lo}-{hi}` of `values` formatted with `digits` decimals.
fn range(values: impl IntoIterator<Item = f64>, digits: usize) -> String {
    let (lo, hi) = values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    format!("{lo:.digits$}-{hi:.digits$}")
}

/// The default of parameter `name` of model `model`.
fn default_of(model: &str, name: &str) -> f64 {
    let m = railvib::models::find(model).unwrap();
    let found = m
        .info()
        .params
        .iter()
        .find(|p| p.name == name)
        .map(|p| p.default);
    found.unwrap_or_else(|| panic!("{model} has no parameter {name}"))
}

#[test]
fn figures_11_and_12_comfort_are_the_program_s() {
    use railvib::comfort_figures::{ComfortStudy, PROFILE_SPEED_KMH};
    use railvib::study::{POINTS, VARIANTS};
    let study = ComfortStudy::compute().unwrap();
    let mut p = Paragraph::starting("Beyond the paper");
    p.names(&[
        "`fig11_comfort_vs_speed`",
        "EN 12299",
        "`fig12_comfort_along_carbody`",
    ]);
    assert_eq!(
        (POINTS.len(), VARIANTS.len()),
        (3, 5),
        "the three points, the five vehicles"
    );
    let speeds = &study.speeds;
    p.says(format!("{}-{} km/h", speeds[0], speeds[speeds.len() - 1]));
    p.says(format!("carbody at {PROFILE_SPEED_KMH} km/h"));
    // The worst point is an end of the carbody: the profile's extent, to its 1e-4.
    let mut worst = Vec::new();
    for (v, pr) in study.profiles.iter().enumerate() {
        let end = pr.positions_m.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        assert!(
            pr.worst.0.abs() >= end * (1.0 - 1e-4),
            "{}: {}",
            VARIANTS[v].label,
            pr.worst.0
        );
        let c = pr.worst.1;
        worst.push(match VARIANTS[v].fvb {
            None => format!("rigid {:.3} m/s^2 (N_MV {:.2})", c.weighted_rms, c.n_mv),
            Some(f) => format!("{f} Hz {:.3} ({:.2})", c.weighted_rms, c.n_mv),
        });
    }
    p.says(format!("for all five: {}", worst.join(", ")));
    let k200 = speeds.iter().position(|s| *s == PROFILE_SPEED_KMH).unwrap();
    let centre = |v: usize| study.by_speed[v][k200][0].n_mv;
    assert_eq!(VARIANTS[2].fvb, Some(8.0));
    p.says(format!(
        "at the centre N_MV is {:.2} rigid and {:.2} at 8 Hz",
        centre(0),
        centre(2)
    ));
    p.done();
}

#[test]
fn figure_13_joint_damping_is_the_program_s() {
    use railvib::joint_damping::{Compared, JointDamping, BOUNDS, SPEED_KMH};
    let study = JointDamping::compute().unwrap();
    let mut p = Paragraph::starting("`fig13_joint_damping`");
    p.names(&[
        "`fig13_joint_damping`",
        "Figure 7's",
        "Figure 9's",
        "(Figure 9)",
    ]);
    p.says(format!("flexible carbody at {SPEED_KMH} km/h"));
    let fvb = &study.fvb;
    p.says(format!("fvb = {}-{} Hz", fvb[0], fvb[fvb.len() - 1]));
    p.says(format!("range {}-{}", BOUNDS[0].1, BOUNDS[0].2));
    p.says(format!("9's {}-{}", BOUNDS[1].1, BOUNDS[1].2));
    let all = || study.fvb.iter().zip(&study.compared);
    // Both designs put zeta_b at its upper bound.
    for (f, row) in all() {
        for c in row {
            for d in [c.one_at_a_time, c.joint] {
                assert_eq!(d.zeta_b, BOUNDS[1].2, "fvb = {f} Hz: {c:?}");
            }
        }
    }
    p.says(format!("bound {}", BOUNDS[1].2));
    // How far zeta_c moves: most at the centre for 8 Hz.
    let moved = |c: &Compared| (c.joint.zeta_c - c.one_at_a_time.zeta_c).abs();
    let (f, c) = all()
        .flat_map(|(f, row)| row.iter().map(move |c| (*f, c)))
        .max_by(|a, b| moved(a.1).total_cmp(&moved(b.1)))
        .unwrap();
    let k = all().position(|(g, _)| *g == f).unwrap();
    assert!(
        *c == study.compared[k][0],
        "the largest move is at the centre"
    );
    p.says(format!(
        "at most {:.3} (centre, {f} Hz: {:.3} one at a time, {:.3} jointly, RMS {:.4} to {:.4} \
         m/s^2, {:.2} %;",
        moved(c),
        c.one_at_a_time.zeta_c,
        c.joint.zeta_c,
        c.one_at_a_time.rms,
        c.joint.rms,
        -c.gain_percent()
    ));
    // Elsewhere: the largest gain at each objective, rounded up to 0.01 %.
    let bound = |t: usize| {
        let rows = all().filter(|(g, _)| t == 1 || **g != f);
        let most = rows.map(|(_, r)| r[t].gain_percent()).fold(0.0, f64::max);
        format!("{:.2} %", (most * 100.0).ceil() / 100.0)
    };
    p.says(format!(
        "elsewhere below {} at the centre and {} at the worst point",
        bound(0),
        bound(1)
    ));
    let flexible = "flexible";
    p.says(format!(
        "(zeta_c {}, zeta_b {})",
        default_of(flexible, "zeta_c"),
        default_of(flexible, "zeta_b")
    ));
    let lowered = |t: usize| {
        let rows = all().flat_map(|(_, r)| {
            [r[t].one_at_a_time.rms, r[t].joint.rms].map(|rms| (rms, r[t].default_rms))
        });
        format!(
            "{} %",
            range(rows.map(|(rms, d)| 100.0 * (1.0 - rms / d)), 0)
        )
    };
    p.says(format!(
        "worst point's RMS by {} and the centre's by {}",
        lowered(1),
        lowered(0)
    ));
    p.done();
}

#[test]
fn figures_14_and_15_stability_are_the_program_s() {
    use model_runtime::stability::Critical;
    use railvib::stability_study::StabilityStudy;
    let study = StabilityStudy::compute().unwrap();
    let mut p = Paragraph::starting("`fig14_rigid3d_stability`");
    p.names(&[
        "`fig14_rigid3d_stability`",
        "`fig15_rigid3d_critical_speed`",
        "`models/rigid3d.rv`",
        "`2 kxp bp^2`",
    ]);
    let model = railvib::models::find("rigid3d").unwrap();
    assert_eq!(model.info().wheelsets.len(), 4, "its four wheelsets");
    let scan: Vec<f64> = study.points().iter().map(|q| q.speed * 3.6).collect();
    p.says(format!(
        "over {:.0}-{:.0} km/h",
        scan[0],
        scan[scan.len() - 1]
    ));
    let Critical::Crossing(c) = study.critical() else {
        panic!("no critical speed: {:?}", study.critical())
    };
    // bogie1 is the front bogie (models/rigid3d.rv: at x = ac, positive to the front).
    assert_eq!(c.root.dominant, "bogie1.y");
    p.says(format!(
        "is {:.1} km/h (front bogie lateral hunting, {:.2} Hz)",
        c.speed * 3.6,
        c.root.frequency_hz
    ));
    // Against the primary yaw stiffness, as a factor on the default's: it rises to a peak
    // between two neighbouring factors and falls after it.
    let yaw = 2.0 * default_of("rigid3d", "kxp") * default_of("rigid3d", "bp").powi(2);
    let curve: Vec<(f64, f64)> = study
        .yaw()
        .iter()
        .map(|(k, v)| (k / yaw, v.expect("a critical speed at every stiffness")))
        .collect();
    let top = (0..curve.len())
        .max_by(|a, b| curve[*a].1.total_cmp(&curve[*b].1))
        .unwrap();
    assert!(
        curve[..=top].windows(2).all(|w| w[0].1 < w[1].1),
        "{curve:?}"
    );
    assert!(
        curve[top..].windows(2).all(|w| w[0].1 > w[1].1),
        "{curve:?}"
    );
    let next = if curve[top - 1].1 > curve[top + 1].1 {
        top - 1
    } else {
        top + 1
    };
    let (a, b) = (curve[top.min(next)].0, curve[top.max(next)].0);
    p.says(format!(
        "peaks near {:.0} km/h at {a:.1}-{b:.1} times the primary yaw stiffness",
        curve[top].1
    ));
    assert_eq!(format!("{:.2}", curve[0].0), "0.10", "a tenth");
    p.says(format!("({:.0} km/h at a tenth)", curve[0].1));
    // The elasticities: the three largest raising it, the three largest lowering it.
    let e = study.elasticities();
    assert!(e.len() >= 10, "the ten parameters");
    let raise: Vec<_> = e.iter().filter(|x| x.1 > 0.0).take(3).collect();
    let lower: Vec<_> = e.iter().filter(|x| x.1 < 0.0).take(3).collect();
    let named = |x: &(String, f64, f64)| format!("`{}` ({:+.2})", x.0, x.1);
    assert_eq!(
        [&raise[0].0, &raise[1].0, &raise[2].0, &lower[2].0],
        ["byd", "F22", "ab", "lambda"],
        "the prose names these; lambda is the conicity"
    );
    p.says(format!("spacing {}", named(raise[0])));
    p.says(format!("coefficient {}", named(raise[1])));
    p.says(format!("semi-wheelbase {} raise it most", named(raise[2])));
    p.says(format!(
        "{}, {} and the conicity ({:+.2}) lower it",
        named(lower[0]),
        named(lower[1]),
        lower[2].1
    ));
    p.done();
}

#[test]
fn figures_16_and_17_three_plane_comfort_are_the_program_s() {
    use model_runtime::mean_comfort::ComfortClass;
    use railvib::comfort3d_figures::{n_mv_z, Comfort3dStudy, MODELS, PSD_SPEED_KMH};
    use railvib::study::POINTS;
    let study = Comfort3dStudy::compute().unwrap();
    let mut p = Paragraph::starting("`fig16_mean_comfort_vs_speed`");
    p.names(&[
        "`fig16_mean_comfort_vs_speed`",
        "`fig17_lateral_psd_floor`",
        "Figure 16",
        "EN 12299's",
        "EN 12299 classes",
        "the three a_P95",
        "N_MV = 6 sqrt(a_XP95^2 + a_YP95^2 + a_ZP95^2)",
        "`rigid3d`",
        "`flexible3d`",
        "ORE B176",
        "N_MV,z = 6 a_ZP95",
        "Figure 17",
        "Figures 2 and 3",
        "`tests/comfort3d_figures.rs`",
    ]);
    assert_eq!(MODELS.map(|m| m.0), ["rigid3d", "flexible3d"]);
    let speeds = &study.speeds;
    p.says(format!(
        "against speed, {}-{} km/h",
        speeds[0],
        speeds[speeds.len() - 1]
    ));
    p.says(format!(
        "(vertical bending at {} Hz)",
        default_of("flexible3d", "fvb")
    ));
    let all = || study.by_speed.iter().flatten().flatten().map(|c| c.n_mv);
    let class = |n: f64| ComfortClass::of(n).name();
    let lo = all().fold(f64::INFINITY, f64::min);
    let hi = all().fold(0.0, f64::max);
    p.says(format!(
        "stay \"{}\" or \"{}\" (N_MV {})",
        class(lo),
        class(hi),
        range(all(), 2)
    ));
    // At 200 km/h the front is the worst point of both, the same to the digits written.
    let k = speeds.iter().position(|s| *s == PSD_SPEED_KMH).unwrap();
    let front = POINTS.iter().position(|n| *n == "front").unwrap();
    let at = |m: usize, q: usize| &study.by_speed[m][k][q];
    let added =
        |m: usize, q: usize| format!("{:.0} %", 100.0 * (at(m, q).n_mv / n_mv_z(at(m, q)) - 1.0));
    for (m, (name, _)) in MODELS.iter().enumerate() {
        let worst = (0..POINTS.len()).max_by(|a, b| at(m, *a).n_mv.total_cmp(&at(m, *b).n_mv));
        assert_eq!(worst, Some(front), "{name}");
        assert_eq!(
            format!("{:.2}", at(m, front).n_mv),
            format!("{:.2}", at(0, front).n_mv),
            "{name}"
        );
        assert_eq!(added(m, front), added(0, front), "{name}");
    }
    p.says(format!(
        "N_MV {:.2} at {PSD_SPEED_KMH} km/h, where the lateral and longitudinal directions add {} \
         to N_MV,z ({} at the rigid carbody's centre)",
        at(0, front).n_mv,
        added(0, front),
        added(0, 0)
    ));
    p.says(format!("PSD at {PSD_SPEED_KMH} km/h"));
    // The PSD's peaks, and the bogies' lateral modes they are, at the writing's precision.
    let peaks = (0..MODELS.len()).flat_map(|m| (0..POINTS.len()).map(move |q| (m, q)));
    let peaks = range(peaks.map(|(m, q)| study.psd_peak(m, q).0), 1);
    let rigid = railvib::models::find("rigid3d").unwrap();
    let v = model_runtime::kmh(PSD_SPEED_KMH);
    let rigid = model_runtime::Prepared::at_speed(rigid, &[], v).unwrap();
    let dofs = &rigid.info().dofs;
    let modes: Vec<(&str, f64, f64)> = rigid
        .modes()
        .iter()
        .map(|m| (dofs[m.dominant].as_str(), m.frequency_hz, m.damped_hz))
        .collect();
    // The two bogies' lowest lateral modes (the modes come by natural frequency).
    let bogies = modes
        .iter()
        .filter(|m| m.0.starts_with("bogie") && m.0.ends_with(".y"));
    let bogies = range(bogies.take(2).map(|m| m.1), 1);
    assert_eq!(
        bogies, peaks,
        "the PSD's peaks are the bogies' lateral modes"
    );
    p.says(format!("peaks at {peaks} Hz"));
    // The carbody's lateral mode, and a local maximum of the centre's PSD there.
    let carbody: Vec<f64> = modes.iter().filter(|m| m.0 == "yc").map(|m| m.2).collect();
    assert_eq!(carbody.len(), 1, "one carbody lateral mode");
    let (f, g) = (&study.freqs, &study.psd[0][0]);
    let local = (1..f.len() - 1)
        .find(|&i| g[i] > g[i - 1] && g[i] > g[i + 1])
        .unwrap();
    assert_eq!(format!("{:.2}", f[local]), format!("{:.2}", carbody[0]));
    p.says(format!("lateral mode at {:.2} Hz", carbody[0]));
    assert!(
        study.psd_difference() < 1e-9,
        "the two vehicles' curves coincide"
    );
    // The tolerances of tests/comfort3d_figures.rs.
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let test = std::fs::read_to_string(dir.join("tests/comfort3d_figures.rs")).unwrap();
    for (code, prose) in [
        ("6.0 * sum.sqrt(), 1e-12", "a_P95 columns (1e-12)"),
        ("c[o].n_mv, 1e-9", "vertical vehicles' index (1e-9)"),
        (
            "(0.999..1.001).contains(&share)",
            "lateral variance (0.1 %)",
        ),
    ] {
        assert!(
            test.contains(code),
            "tests/comfort3d_figures.rs has no `{code}`"
        );
        p.says(prose);
    }
    p.done();
}

#[test]
fn figure_18_fe_carbody_is_the_program_s() {
    use railvib::fe_comparison::{FeComparison, SPEED_KMH};
    let study = FeComparison::compute().unwrap();
    let mut p = Paragraph::starting("`fig18_fe_carbody`");
    p.names(&["`fig18_fe_carbody`"]);
    p.says(format!("at {SPEED_KMH} km/h"));
    let fvb = &study.fvb;
    p.says(format!("fvb = {}-{} Hz", fvb[0], fvb[fvb.len() - 1]));
    p.says("60 Hermite elements");
    p.says("the analytic 8 Hz");
    p.says(format!("is {:.9} Hz", study.file_hz));
    p.says(format!("within {:.1e}", study.largest_gap()));
    p.done();
}
