//! The published claims (docs/model.md section 9) beside the computed values, and `report.md`.

use std::fmt::Write as _;

use crate::study::{Study, POINTS, VARIANTS};

/// Whether a computed value agrees with the paper.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// Within the paper's stated precision.
    Agrees,
    /// Outside it, by the amount given.
    Differs(String),
}

impl Status {
    fn text(&self) -> String {
        match self {
            Status::Agrees => "agrees".into(),
            Status::Differs(by) => format!("differs ({by})"),
        }
    }
}

/// One claim of the paper and what the model gives.
#[derive(Debug, Clone)]
pub struct Claim {
    /// Stable identifier, used by the tests.
    pub id: &'static str,
    /// The claim.
    pub claim: String,
    /// The paper's value.
    pub published: String,
    /// This model's value.
    pub computed: String,
    /// Agreement.
    pub status: Status,
    /// Explanation, for gaps especially.
    pub note: String,
}

fn check(agrees: bool, by: impl FnOnce() -> String) -> Status {
    if agrees {
        Status::Agrees
    } else {
        Status::Differs(by())
    }
}

fn mode(s: &Study, variant: usize, dof: &str) -> (f64, f64) {
    s.modes[variant]
        .iter()
        .find(|m| m.2 == dof)
        .map_or((f64::NAN, f64::NAN), |m| (m.0, m.1))
}

/// Two-decimal reading of the paper against a computed value.
fn reading(value: f64, published: f64) -> Status {
    let rounded = (value * 100.0).round() / 100.0;
    check((rounded - published).abs() <= 0.01 + 1e-9, || {
        format!("{:+.2}", rounded - published)
    })
}

/// Every claim of docs/model.md section 9, evaluated on the study.
pub fn claims(s: &Study) -> Vec<Claim> {
    let mut out = Vec::new();
    mode_claims(s, &mut out);
    flexibility_claims(s, &mut out);
    damping_claims(s, &mut out);
    primary_damping_claims(s, &mut out);
    out
}

/// The published optimal secondary damping ratios of the rigid carbody at the centre and
/// above the front and rear bogies.
const PUBLISHED_RIGID_OPTIMA: [f64; 3] = [0.20, 0.32, 0.43];

/// The natural frequencies of the carbody.
fn mode_claims(s: &Study, out: &mut Vec<Claim>) {
    let (fb, fbd) = mode(s, 2, "zc");
    out.push(Claim {
        id: "bounce",
        claim: "carbody bounce frequency".into(),
        published: "1.17 Hz".into(),
        computed: format!(
            "{fbd:.3} Hz damped, {fb:.3} Hz natural (flexible); rigid {:.3} Hz natural",
            mode(s, 0, "zc").0
        ),
        status: check(((fbd * 100.0).round() / 100.0 - 1.17).abs() < 1e-9, || {
            format!("{:+.3} Hz", fbd - 1.17)
        }),
        note: String::new(),
    });
    let (fp, fpd) = mode(s, 2, "thc");
    out.push(Claim {
        id: "pitch",
        claim: "carbody pitch frequency".into(),
        published: "1.46 Hz".into(),
        computed: format!("{fp:.3} Hz natural, {fpd:.3} Hz damped"),
        status: check((fp - 1.46).abs() < 0.005, || format!("{:+.3} Hz, {:+.1} %", fp - 1.46, 100.0 * (fp / 1.46 - 1.0))),
        note: format!(
            "The traction links (2kxc = 4 MN/m at hc = 1.3 m) stiffen pitch; without them the model gives {:.3} Hz damped ({:.3} Hz natural), close to the published value. The independent implementation of docs/model.md (python/tests/paper_vehicle.py) also gives 1.533 Hz. Not tuned.",
            s.pitch_without_link.1, s.pitch_without_link.0
        ),
    });
    let (fv, _) = mode(s, 2, "Tc");
    out.push(Claim {
        id: "bending",
        claim: "first vertical bending frequency (free carbody)".into(),
        published: "8 Hz".into(),
        computed: format!("fvb = 8 Hz by definition; coupled mode {fv:.2} Hz"),
        status: check((fv - 8.0).abs() < 0.15, || format!("{:+.2} Hz", fv - 8.0)),
        note: "The suspension adds stiffness to the free beam's mode, raising it by about 1 %."
            .into(),
    });
}

/// How the carbody's flexibility raises the RMS at the centre and above the bogies.
fn flexibility_claims(s: &Study, out: &mut Vec<Claim>) {
    let inc = s.increase();
    let at200 = s.speed_index(200.0);
    let i6 = inc[0][at200][0];
    out.push(Claim {
        id: "increase-6hz",
        claim: "RMS increase at the centre, fvb = 6 Hz, 200 km/h".into(),
        published: "+93.6 %".into(),
        computed: format!("{i6:+.1} %"),
        status: check((i6 - 93.6).abs() < 1.0, || format!("{:+.1} percentage points", i6 - 93.6)),
        note: "The independent implementation of docs/model.md (python/tests/paper_vehicle.py) gives about +108 % as well. The paper's value cannot be reached without changing the model; it is reported, not tuned.".into(),
    });
    for (k, fvb) in [(1usize, 8.0), (2, 10.0), (3, 12.0)] {
        let i = inc[k][at200][0];
        out.push(Claim {
            id: ["increase-8hz", "increase-10hz", "increase-12hz"][k - 1],
            claim: format!("RMS increase at the centre, fvb = {fvb} Hz, 200 km/h"),
            published: "does not exceed 20 %".into(),
            computed: format!("{i:+.1} %"),
            status: check(i <= 20.0, || {
                format!("{:+.1} percentage points above 20 %", i - 20.0)
            }),
            note: if i > 20.0 {
                "Marginally above the stated bound; the independent implementation's (python/tests/paper_vehicle.py) is +20.3 % too."
                    .into()
            } else {
                String::new()
            },
        });
    }
    let worst_6 = (1..3).map(|p| inc[0][at200][p].abs()).fold(0.0, f64::max);
    let worst_rest = (1..4)
        .flat_map(|k| (1..3).map(move |p| (k, p)))
        .map(|(k, p)| inc[k][at200][p].abs())
        .fold(0.0, f64::max);
    out.push(Claim {
        id: "bogies-unaffected",
        claim: "bending barely changes the RMS above the bogies (200 km/h)".into(),
        published: "qualitative".into(),
        computed: format!("largest change {worst_6:.1} % at 6 Hz, {worst_rest:.1} % at 8-12 Hz"),
        status: check(worst_6 < 6.0 && worst_rest < 1.0, || {
            format!("{worst_6:.1} %")
        }),
        note: String::new(),
    });
}

/// The critical point and the optimal secondary damping.
fn damping_claims(s: &Study, out: &mut Vec<Claim>) {
    for (v, label) in [(0usize, "rigid"), (1, "fvb = 6 Hz")] {
        let crit = s.critical(v);
        let never_centre = crit.iter().all(|c| *c != 0);
        let below: Vec<usize> = crit
            .iter()
            .zip(&s.speeds)
            .filter(|(_, sp)| **sp < 92.0)
            .map(|(c, _)| *c)
            .collect();
        let alternates = below.contains(&1) && below.contains(&2);
        let (a, b) = s.front_band(v);
        out.push(Claim {
            id: if v == 0 { "critical-rigid" } else { "critical-6hz" },
            claim: format!("critical point, {label}: above a bogie, never the centre; alternates below 92 km/h; front bogie from 92 to 190 km/h"),
            published: "92 and 190 km/h".into(),
            computed: format!(
                "never the centre: {}; alternates below 92: {}; front critical from {a} to {b} km/h",
                if never_centre { "yes" } else { "no" },
                if alternates { "yes" } else { "no" }
            ),
            status: check(never_centre && alternates && (a - 92.0).abs() <= 2.0 && (b - 190.0).abs() <= 3.0, || format!("band {a}-{b} km/h")),
            note: "Sweep in 1 km/h steps; the independent implementation (python/tests/paper_vehicle.py) finds 93-190 km/h (rigid) and 92-193 km/h (6 Hz).".into(),
        });
    }
    let optima_claims: [(usize, &str, [&'static str; 3], [f64; 3]); 2] = [
        (
            0,
            "rigid",
            [
                "zeta-c-rigid-centre",
                "zeta-c-rigid-front",
                "zeta-c-rigid-rear",
            ],
            PUBLISHED_RIGID_OPTIMA,
        ),
        (
            1,
            "fvb = 6 Hz",
            ["zeta-c-6hz-centre", "zeta-c-6hz-front", "zeta-c-6hz-rear"],
            [0.10, 0.30, 0.40],
        ),
    ];
    for (v, label, ids, published) in optima_claims {
        for p in 0..3 {
            out.push(Claim {
                id: ids[p],
                claim: format!(
                    "zeta_c minimising the RMS at 200 km/h, {label}, {}",
                    POINTS[p]
                ),
                published: format!("{:.2}", published[p]),
                computed: format!("{:.3}", s.optima[v][p]),
                status: reading(s.optima[v][p], published[p]),
                note: String::new(),
            });
        }
    }
    let centre: Vec<f64> = (1..5).map(|v| s.optima[v][0]).collect();
    let rising = centre.windows(2).all(|w| w[1] > w[0]);
    out.push(Claim {
        id: "zeta-c-centre-rising",
        claim: "centre's minimising zeta_c rises with fvb, to 0.18 at 12 Hz".into(),
        published: "0.10 (6 Hz) to 0.18 (12 Hz)".into(),
        computed: centre
            .iter()
            .zip([6, 8, 10, 12])
            .map(|(c, f)| format!("{c:.3} ({f} Hz)"))
            .collect::<Vec<_>>()
            .join(", "),
        status: match reading(centre[3], 0.18) {
            Status::Agrees if rising => Status::Agrees,
            Status::Agrees => Status::Differs("not monotone".into()),
            d => d,
        },
        note: String::new(),
    });
}

/// Flexibility against the secondary optimum, and the primary damping.
fn primary_damping_claims(s: &Study, out: &mut Vec<Claim>) {
    let as_rigid = (2..5).all(|v| {
        (1..3).all(|p| reading(s.optima[v][p], PUBLISHED_RIGID_OPTIMA[p]) == Status::Agrees)
    });
    out.push(Claim {
        id: "zeta-c-bogies-as-rigid",
        claim: "above the bogies the minimising zeta_c is as for the rigid carbody, fvb = 8-12 Hz"
            .into(),
        published: "0.32 / 0.43".into(),
        computed: (2..5)
            .map(|v| {
                format!(
                    "{:.3} / {:.3} ({})",
                    s.optima[v][1], s.optima[v][2], VARIANTS[v].label
                )
            })
            .collect::<Vec<_>>()
            .join("; "),
        status: check(as_rigid, || "see values".into()),
        note: String::new(),
    });
    let monotone = s
        .by_zeta_b
        .iter()
        .all(|r| r.windows(2).all(|w| (0..3).all(|p| w[1][p] < w[0][p])));
    out.push(Claim {
        id: "zeta-b-monotone",
        claim:
            "RMS decreases monotonically with zeta_b (0.1 to 0.5, 200 km/h), every point and model"
                .into(),
        published: "qualitative".into(),
        computed: if monotone {
            "decreasing everywhere".into()
        } else {
            "not monotone somewhere".into()
        },
        status: check(monotone, || "not monotone".into()),
        note: String::new(),
    });
    let drop = s.zeta_b_drop();
    let fmt_drop = |v: usize| {
        format!(
            "{:.1} / {:.1} / {:.1} %",
            drop[v][0], drop[v][1], drop[v][2]
        )
    };
    out.push(Claim {
        id: "zeta-b-rigid-bogies-faster",
        claim: "rigid: RMS falls faster with zeta_b above the bogies than at the centre".into(),
        published: "qualitative".into(),
        computed: format!(
            "drop from 0.1 to 0.5 (centre / front / rear): {}",
            fmt_drop(0)
        ),
        status: check(drop[0][0] < drop[0][1] && drop[0][0] < drop[0][2], || {
            "centre falls faster".into()
        }),
        note: String::new(),
    });
    let faster: Vec<bool> = (1..5)
        .map(|v| drop[v][0] > drop[v][1] && drop[v][0] > drop[v][2])
        .collect();
    let failing: Vec<&str> = (1..5)
        .filter(|v| !faster[v - 1])
        .map(|v| VARIANTS[v].label)
        .collect();
    out.push(Claim {
        id: "zeta-b-flexible-centre-faster",
        claim: "flexible: RMS falls faster with zeta_b at the centre, for any of the four flexibilities".into(),
        published: "qualitative".into(),
        computed: (1..5).map(|v| format!("{}: {}", VARIANTS[v].label, fmt_drop(v))).collect::<Vec<_>>().join("; "),
        status: check(failing.is_empty(), || format!("does not hold at {}", failing.join(", "))),
        note: "The independent implementation of docs/model.md (python/tests/paper_vehicle.py) also finds the centre falling slower than the bogie points at 12 Hz.".into(),
    });
}

/// The claims as markdown: how many agree, then one table row per claim (`| id | claim |
/// published | computed | status |`), as `report.md` and docs/reproduction.md show them.
pub fn claims_table(claims: &[Claim]) -> String {
    let mut t = String::new();
    let agree = claims.iter().filter(|c| c.status == Status::Agrees).count();
    let _ = writeln!(
        t,
        "{agree} of {} claims agree; the others are listed with the size of the gap.\n",
        claims.len()
    );
    let _ = writeln!(
        t,
        "| id | claim | published | computed | status |\n|---|---|---|---|---|"
    );
    for c in claims {
        let _ = writeln!(
            t,
            "| {} | {} | {} | {} | {} |",
            c.id,
            c.claim,
            c.published,
            c.computed,
            c.status.text()
        );
    }
    t
}

/// The claims' notes as a markdown list, one item per claim with a note: its id, its status
/// and the note.
pub fn claims_notes(claims: &[Claim]) -> String {
    let mut t = String::new();
    for c in claims.iter().filter(|c| !c.note.is_empty()) {
        let _ = writeln!(t, "- **{}** ({}): {}", c.id, c.status.text(), c.note);
    }
    t
}

/// `report.md`: the claims table, the known gaps, and the figures.
pub fn markdown(s: &Study, claims: &[Claim], figures: &[(String, String)], seconds: f64) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "# railvib reproduction of Dumitriu & Dihoru (2021)\n");
    let _ = writeln!(
        t,
        "Models `models/rigid.rv` and `models/flexible.rv` (docs/model.md), ORE B176 vertical level with A = 1.080e-6 m rad, \
         RMS by the exact residue method (`RmsMethod::Auto`; it agrees with the adaptive quadrature \
         to better than 1e-8, see `tests/exact_rms.rs`): {} RMS evaluations in {seconds:.2} s.\n",
        s.rms_evaluations
    );
    t.push_str(&claims_table(claims));
    let _ = writeln!(t, "\n## Notes and known gaps\n");
    t.push_str(&claims_notes(claims));
    let _ = writeln!(t, "\n## Figures\n");
    // Each figure shown where the report is read, its data beside it.
    for (file, title) in figures {
        let _ = writeln!(
            t,
            "![{title}]({file})\n\n*{title}* (data: [{csv}]({csv}))\n",
            csv = file.replace(".svg", ".csv")
        );
    }
    let _ = writeln!(
        t,
        "\nPSDs are one-sided per Hz, so that their integral over frequency is the variance."
    );
    t
}
