//! Every figure `reproduce` and `stability --plot` draw, as a journal takes it: 16 cm wide,
//! its paths on a 0.1 px grid (never whole pixels only), a numbered title, every text of
//! 8 pt or more (subscripts at 80 % of it), and the one notation (no raw `zeta_c`, `N_MV`
//! or `_{..}` markup left in the text).

mod common;

use common::railvib;

/// The value of attribute `name` in `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    Some(&tag[start..start + tag[start..].find('"')?])
}

/// The texts of the SVG: each `<text ..>` with its content (tags inside kept).
fn texts(svg: &str) -> Vec<(&str, &str)> {
    svg.match_indices("<text ")
        .filter_map(|(at, _)| {
            let tag_end = at + svg[at..].find('>')?;
            let close = tag_end + svg[tag_end..].find("</text>")?;
            Some((&svg[at..tag_end], svg[tag_end + 1..close].trim()))
        })
        .collect()
}

/// Checks one figure; `number` is the figure's number its title must begin with, if any.
fn check(name: &str, svg: &str, number: Option<u32>) {
    let root = &svg[..svg.find('>').unwrap()];
    let width: f64 = attribute(root, "width").unwrap().parse().unwrap();
    let view: Vec<f64> = attribute(root, "viewBox")
        .unwrap()
        .split(' ')
        .map(|v| v.parse().unwrap())
        .collect();
    // 16 cm at 96 px per inch, drawn on a canvas ten times finer.
    assert!((width - 604.7).abs() < 0.1, "{name}: width {width}");
    assert!(
        (view[2] / width - 10.0).abs() < 1e-3,
        "{name}: viewBox {view:?}"
    );
    let texts = texts(svg);
    assert!(!texts.is_empty(), "{name}: no text");
    // 8 pt = 8 * 96 / 72 px, ten canvas units each.
    let least = 8.0 * 96.0 / 72.0 * 10.0;
    for (tag, content) in &texts {
        let size: f64 = attribute(tag, "font-size").unwrap().parse().unwrap();
        assert!(size >= least - 0.5, "{name}: `{content}` at {size}");
        for raw in ["_{", "zeta_", "N_MV", "a_P95", "fvb"] {
            assert!(!content.contains(raw), "{name}: `{content}` has `{raw}`");
        }
    }
    assert!(
        !svg.contains("font-size=\"72%\""),
        "{name}: small subscripts"
    );
    if let Some(n) = number {
        let title = texts[0].1;
        assert!(
            title.starts_with(&format!("Figure {n}")),
            "{name}: title `{title}`"
        );
    }
    // Curves are polylines of several points, at least one off the whole-pixel grid.
    let lines: Vec<&str> = svg
        .match_indices("<polyline ")
        .map(|(at, _)| attribute(&svg[at..at + svg[at..].find('>').unwrap()], "points").unwrap())
        .collect();
    let fine = lines
        .iter()
        .flat_map(|p| p.split([' ', ',']))
        .filter(|v| !v.is_empty())
        .any(|v| {
            let x: f64 = v.parse().unwrap();
            (x / 10.0).fract() != 0.0
        });
    assert!(fine, "{name}: every point on a whole pixel");
}

#[test]
fn every_reproduced_figure_is_fit_for_a_journal() {
    let dir = std::env::temp_dir().join(format!("railvib-figure-style-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (code, _, err) = railvib(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if !name.ends_with(".svg") {
            continue;
        }
        let number: u32 = name[3..5].parse().unwrap();
        check(
            &name,
            &std::fs::read_to_string(&path).unwrap(),
            Some(number),
        );
        seen += 1;
    }
    assert_eq!(seen, 17);
    // The report shows them where it is read.
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert_eq!(report.matches("![Figure ").count(), 17, "{report}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_stability_plot_of_ones_own_model_has_the_same_style() {
    let dir = std::env::temp_dir().join(format!("railvib-figure-plot-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let fig = dir.join("bogie.svg");
    let (code, _, err) = railvib(&[
        "stability",
        "--model",
        "examples/bogie.rv",
        "--speed",
        "100:400:50",
        "--plot",
        fig.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    check("bogie.svg", &std::fs::read_to_string(&fig).unwrap(), None);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plots_of_any_model_have_the_same_style_as_svg_and_png() {
    let dir = std::env::temp_dir().join(format!("railvib-figure-any-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let runs: [(&str, &[&str]); 5] = [
        ("frf", &["--model", "models/flexible.rv", "--speed", "160"]),
        (
            "psd",
            &["--model", "models/flexible3d.rv", "--speed", "200"],
        ),
        ("rms-speed", &["--model", "rigid", "--speed", "40:220:20"]),
        (
            "modes",
            &["--model", "models/flexible3d.rv", "--speed", "200"],
        ),
        (
            "comfort",
            &["--model", "models/flexible3d.rv", "--speed", "200"],
        ),
    ];
    for (kind, args) in runs {
        let svg = dir.join(format!("{kind}.svg"));
        let png = dir.join(format!("{kind}.png"));
        for out in [&svg, &png] {
            let mut all = vec!["plot", kind];
            all.extend_from_slice(args);
            all.extend_from_slice(&["--out", out.to_str().unwrap()]);
            let (code, _, err) = railvib(&all);
            assert_eq!(code, 0, "{kind}: {err}");
            assert!(err.contains("wrote "), "{kind}: {err}");
        }
        check(
            &format!("plot {kind}"),
            &std::fs::read_to_string(&svg).unwrap(),
            None,
        );
        // A PNG 16 cm wide at 300 dpi: 1890 px (its IHDR's width).
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{kind}");
        assert_eq!(
            u32::from_be_bytes(bytes[16..20].try_into().unwrap()),
            1890,
            "{kind}"
        );
    }
    // Another extension, a directory and a missing speed are usage errors.
    for (args, needle) in [
        (
            vec![
                "plot", "psd", "--model", "rigid", "--speed", "100", "--out", "x.pdf",
            ],
            ".svg or .png",
        ),
        (
            vec![
                "plot",
                "psd",
                "--model",
                "rigid",
                "--out",
                dir.to_str().unwrap(),
            ],
            "a directory",
        ),
        (
            vec!["plot", "psd", "--model", "rigid", "--out", "x.svg"],
            "needs --speed",
        ),
    ] {
        let (code, _, err) = railvib(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
