//! The Universal File reader: nodes (15, 2411) and normal modes (55) as pyuff writes them,
//! and every malformed case a located error.

use std::fmt::Write as _;

use model_frontend::modal::uff::parse;

/// Nodes `1..=n` on a line along x, as data set 2411 (double precision, `D` exponents).
fn nodes_2411(n: usize) -> String {
    let mut t = "    -1\n  2411\n".to_string();
    for i in 1..=n {
        let _ = writeln!(t, "{i:10}{:10}{:10}{:10}", 1, 1, 11);
        let x = format!("{:25.16E}", 0.5 * i as f64).replace('E', "D");
        let _ = writeln!(t, "{x}{:25.16E}{:25.16E}", 0.0, 1.2);
    }
    t + "    -1\n"
}

/// A normal mode at `f` Hz with modal mass `m` and shape `shape(node)`, as data set 55.
fn mode_55(
    number: usize,
    f: f64,
    m: f64,
    nodes: &[usize],
    shape: impl Fn(usize) -> [f64; 3],
) -> String {
    let mut t = "    -1\n    55\n".to_string();
    for id in ["NONE"; 5] {
        let _ = writeln!(t, "{id:<80}");
    }
    let _ = writeln!(t, "{:10}{:10}{:10}{:10}{:10}{:10}", 1, 2, 2, 8, 2, 3);
    let _ = writeln!(t, "{:10}{:10}{:10}{:10}", 2, 4, 1, number);
    let _ = writeln!(t, "{f:13.5e}{m:13.5e}{:13.5e}{:13.5e}", 0.02, 0.0);
    for &n in nodes {
        let s = shape(n);
        let _ = writeln!(t, "{n:10}\n{:13.5e}{:13.5e}{:13.5e}", s[0], s[1], s[2]);
    }
    t + "    -1\n"
}

fn file() -> String {
    let nodes: Vec<usize> = (1..=4).collect();
    // A header data set (151) is skipped.
    let mut t = "    -1\n   151\nbeam\nrailvib test\n    -1\n".to_string();
    t += &nodes_2411(4);
    t += &mode_55(7, 8.0, 0.0, &nodes, |n| {
        [0.0, 0.0, (n as f64 - 2.5).powi(2) - 1.25]
    });
    t += &mode_55(9, 21.5, 1250.0, &nodes, |n| {
        [0.0, 0.1 * n as f64, -(n as f64)]
    });
    t
}

#[test]
fn nodes_and_modes_are_read() {
    let m = parse(&file()).unwrap();
    assert_eq!(m.nodes.len(), 4);
    assert_eq!(m.nodes[2].label, 3);
    assert_eq!(m.nodes[2].position, [1.5, 0.0, 1.2]);
    assert!(!m.rotations);
    assert_eq!(m.modes.len(), 2);
    let (a, b) = (&m.modes[0], &m.modes[1]);
    assert_eq!((a.number, a.frequency_hz, a.modal_mass), (7, 8.0, None));
    assert_eq!(
        (b.number, b.frequency_hz, b.modal_mass),
        (9, 21.5, Some(1250.0))
    );
    assert_eq!(a.damping_ratio, 0.02);
    assert_eq!(a.shape[0][2], 1.0);
    assert_eq!(b.shape[3][..3], [0.0, 0.4, -4.0]);
}

#[test]
fn data_set_15_and_six_values_a_node() {
    let mut t = "    -1\n    15\n".to_string();
    for i in 1..=2 {
        let _ = writeln!(
            t,
            "{i:10}{:10}{:10}{:10}{:13.5E}{:13.5E}{:13.5E}",
            0, 0, 8, i as f64, -0.5, 0.25
        );
    }
    t += "    -1\n    -1\n    55\n";
    for _ in 0..5 {
        t += "NONE\n";
    }
    t += "         1         2         3         8         2         6\n";
    t += "         2         4         1         1\n";
    t += "  1.00000e+01  0.00000e+00  0.00000e+00  0.00000e+00\n";
    for i in 1..=2 {
        let _ = writeln!(t, "{i:10}\n  0.0 0.0 1.0 0.0 {:.3} 0.0", 0.1 * i as f64);
    }
    t += "    -1\n";
    let m = parse(&t).unwrap();
    assert_eq!(m.nodes[1].position, [2.0, -0.5, 0.25]);
    assert!(m.rotations);
    assert_eq!(m.modes[0].shape[1][4], 0.2);
}

/// The error of `text` and the line it names.
fn located(text: &str) -> (usize, String) {
    let e = parse(text).unwrap_err();
    (e.line, e.to_string())
}

#[test]
fn malformed_files_are_located_errors() {
    let good = file();
    let lines: Vec<&str> = good.lines().collect();
    let join = |ls: &[&str]| ls.join("\n") + "\n";
    // Truncated inside the second mode: not closed.
    let (_, e) = located(&join(&lines[..lines.len() - 3]));
    assert!(e.contains("not closed"), "{e}");
    // A non-numeric field in a node's coordinates (line 9 of the file: node 1's).
    let mut bad = lines.clone();
    let broken = bad[8].replacen("5.0000000000000000D-1", "5.0000000000000000X-1", 1);
    assert_ne!(broken, bad[8]);
    bad[8] = &broken;
    let (l, e) = located(&join(&bad));
    assert_eq!(l, 9, "{e}");
    assert!(e.contains("not a finite number"), "{e}");
    // A mode of another analysis type (a complex mode, 3).
    let complex = good.replace(
        "         1         2         2         8         2         3",
        "         1         3         2         8         2         3",
    );
    let (l, e) = located(&complex);
    assert!(e.contains("normal modes (2)") && l > 0, "{e}");
    // A shape at a node the file does not define.
    let missing = good.replacen("         4\n", "        44\n", 1);
    let (l, e) = located(&missing);
    assert!(e.contains("node 44") && l > 0, "{e}");
    // A shape missing at a node.
    let nodes: Vec<usize> = (1..=3).collect();
    let short = nodes_2411(4) + &mode_55(1, 5.0, 0.0, &nodes, |_| [0.0, 0.0, 1.0]);
    let (_, e) = located(&short);
    assert!(e.contains("no shape at node 4"), "{e}");
    // No modes, no nodes, garbage, a wrong record count.
    assert!(located(&nodes_2411(2)).1.contains("no normal modes"));
    assert!(located("").1.contains("no nodes"));
    let (l, e) = located("hello\n");
    assert!(l == 1 && e.contains("expected `-1`"), "{e}");
    let (_, e) = located("    -1\n  2411\n         1         1         1        11\n    -1\n");
    assert!(e.contains("no coordinates"), "{e}");
    let (_, e) = located(&(nodes_2411(2) + &nodes_2411(2)));
    assert!(e.contains("defined twice"), "{e}");
    let twice = nodes_2411(1)
        + &mode_55(3, 5.0, 0.0, &[1], |_| [1.0; 3])
        + &mode_55(3, 6.0, 0.0, &[1], |_| [1.0; 3]);
    assert!(located(&twice).1.contains("mode 3 is given twice"));
}

/// The table of the same nodes and modes as [`file`].
fn table() -> String {
    let mut t =
        "# the same beam\nnode, x, y, z, mode, frequency_hz, modal_mass, zeta, ux, uy, uz\n"
            .to_string();
    for (mode, f, m) in [(7, 8.0, 0.0), (9, 21.5, 1250.0)] {
        for n in 1..=4 {
            let s = if mode == 7 {
                [0.0, 0.0, (n as f64 - 2.5).powi(2) - 1.25]
            } else {
                [0.0, 0.1 * n as f64, -(n as f64)]
            };
            let _ = writeln!(
                t,
                "{n}, {}, 0, 1.2, {mode}, {f}, {m}, 0.02, {}, {}, {}",
                0.5 * n as f64,
                s[0],
                s[1],
                s[2]
            );
        }
    }
    t
}

#[test]
fn a_table_reads_as_the_universal_file() {
    let from_table = model_frontend::modal::table::parse(&table()).unwrap();
    let from_uff = parse(&file()).unwrap();
    assert_eq!(from_table.nodes, from_uff.nodes);
    for (a, b) in from_table.modes.iter().zip(&from_uff.modes) {
        assert_eq!(
            (a.number, a.frequency_hz, a.modal_mass),
            (b.number, b.frequency_hz, b.modal_mass)
        );
        for (x, y) in a.shape.iter().zip(&b.shape) {
            for (p, q) in x.iter().zip(y) {
                // The Universal File keeps 6 significant digits (E13.5).
                assert!((p - q).abs() <= 1e-5 * q.abs().max(1e-12), "{p} vs {q}");
            }
        }
    }
    let bad = |t: &str| model_frontend::modal::table::parse(t).unwrap_err();
    let good = table();
    let e = bad(&good.replace("node, x,", "nodes, x,"));
    assert!(e.line == 2 && e.message.contains("no column"), "{e}");
    let e = bad(&good.replacen("1, 0.5, 0, 1.2, 7", "1, 0.5, 0, 1.3, 7", 1));
    assert!(e.message.contains("another position"), "{e}");
    let e = bad(&good.replacen(", 8, 0,", ", 8.5, 0,", 1));
    assert!(e.message.contains("another frequency"), "{e}");
    let e = bad(&good.replacen("0.02, 0, 0, 1", "0.02, 0, x, 1", 1));
    assert!(
        e.line == 3 && e.message.contains("not a finite number"),
        "{e}"
    );
    let lines: Vec<&str> = good.lines().collect();
    let e = bad(&(lines[..lines.len() - 1].join("\n") + "\n"));
    assert!(e.message.contains("mode 9 has no row at node 4"), "{e}");
    let e = bad(&(good.clone() + lines[2] + "\n"));
    assert!(e.message.contains("given twice"), "{e}");
}

/// The table of [`table`] as JSON, one object a row.
fn json_table() -> String {
    let text = table();
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let rows: Vec<String> = lines
        .map(|l| {
            let cells = l.split(',').map(str::trim);
            let pairs: Vec<String> = names
                .iter()
                .zip(cells)
                .map(|(n, c)| format!("\"{n}\": {c}"))
                .collect();
            format!("  {{{}}}", pairs.join(", "))
        })
        .collect();
    format!("[\n{}\n]\n", rows.join(",\n"))
}

#[test]
fn a_json_table_reads_as_the_csv_one_and_its_mistakes_are_located() {
    use model_frontend::modal::{json, table};
    let csv = table::parse(&table()).unwrap();
    assert_eq!(json::parse(&json_table()).unwrap(), csv);
    let text = json_table();
    // Line 3 is the second row: a key missing, a value not a number, a bad separator.
    let lines: Vec<&str> = text.lines().collect();
    for (broken, words) in [
        (
            lines[2].replacen("\"uz\"", "\"vz\"", 1),
            "has no `uz`, as the first row has",
        ),
        (lines[2].replacen(": 0", ": x", 1), "expected a number"),
        (lines[2].replacen(", \"x\"", "; \"x\"", 1), "`,` or `}`"),
    ] {
        let mut bad = lines.clone();
        bad[2] = &broken;
        let e = json::parse(&(bad.join("\n") + "\n")).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
        assert!(e.to_string().contains(words), "{e}");
    }
    assert!(json::parse("[]").unwrap_err().to_string().contains("empty"));
    assert!(json::parse("{}").is_err());
}
