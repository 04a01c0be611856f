//! The Universal File Format's nodes and normal modes, ASCII: data sets 15 (nodes, single
//! precision), 2411 (nodes, double precision) and 55 (data at nodes, normal modes); every
//! other data set is skipped.
//!
//! A data set lies between two lines reading `-1` (in columns 1-6), its number on the line
//! after the first. Data set 15: one line a node, `label, definition system, displacement
//! system, colour, x, y, z`. Data set 2411: two lines a node, `label, export system,
//! displacement system, colour`, then `x, y, z` (Fortran `D` exponents allowed). Data set
//! 55: five ID lines; record 6, `model type, analysis type (2: normal modes), data
//! characteristic, specific data type, data type (2: real, 4: real in double precision), values per node (3 or 6)`;
//! record 7, `2, 4, load case, mode number`; record 8, `frequency (Hz), modal mass, viscous
//! damping ratio, hysteretic damping ratio`; then per node its label on one line and its
//! values on the next. Fields are read as numbers separated by white space (the fixed
//! widths leave a space between them).

use std::collections::HashMap;

use super::{ModalError, Mode, Modes, Node};

/// The most nodes or values a file may hold (a node's shape in one mode is one value).
pub const MAX_VALUES: usize = 50_000_000;

fn err(line: usize, message: impl Into<String>) -> ModalError {
    ModalError {
        line,
        message: message.into(),
    }
}

/// A line's numbers, `D` exponents read as `E`.
fn numbers(line: usize, text: &str, count: usize, what: &str) -> Result<Vec<f64>, ModalError> {
    let fields: Vec<&str> = text.split_whitespace().collect();
    if fields.len() < count {
        return Err(err(
            line,
            format!("{what}: expected {count} numbers, found {}", fields.len()),
        ));
    }
    fields[..count]
        .iter()
        .map(|f| {
            f.parse::<f64>()
                .ok()
                .or_else(|| f.replace(['D', 'd'], "E").parse().ok())
                .filter(|x| x.is_finite())
                .ok_or_else(|| err(line, format!("{what}: `{f}` is not a finite number")))
        })
        .collect()
}

/// A whole number field.
fn integer(line: usize, x: f64, what: &str) -> Result<i64, ModalError> {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        Ok(x as i64)
    } else {
        Err(err(line, format!("{what}: `{x}` is not a whole number")))
    }
}

/// The lines of one data set: (1-based line number, text).
type Block<'a> = Vec<(usize, &'a str)>;

/// The data sets of `text`: (line of its number, its number, its lines after the number).
fn blocks(text: &str) -> Result<Vec<(usize, i64, Block<'_>)>, ModalError> {
    let mut out = Vec::new();
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    loop {
        // Up to the next delimiter (blank lines between data sets are allowed).
        let Some((_, first)) = lines.find(|(_, l)| !l.trim().is_empty()) else {
            return Ok(out);
        };
        let opened = out.last().map_or(1, |(l, _, b): &(usize, i64, Block)| {
            b.last().map_or(*l, |(n, _)| n + 1)
        });
        if first.trim() != "-1" {
            return Err(err(
                opened,
                format!(
                    "expected `-1`, a data set's start, found `{}`",
                    first.trim()
                ),
            ));
        }
        let Some((nline, ntext)) = lines.next() else {
            return Err(err(0, "the file ends after a data set's `-1`"));
        };
        let number = ntext
            .split_whitespace()
            .next()
            .and_then(|f| f.parse::<i64>().ok())
            .ok_or_else(|| {
                err(
                    nline,
                    format!("expected a data set's number, found `{}`", ntext.trim()),
                )
            })?;
        let mut body = Vec::new();
        let mut closed = false;
        for (n, l) in lines.by_ref() {
            if l.trim() == "-1" {
                closed = true;
                break;
            }
            body.push((n, l));
        }
        if !closed {
            return Err(err(
                0,
                format!("data set {number} (line {nline}) is not closed by a `-1` line"),
            ));
        }
        out.push((nline, number, body));
    }
}

/// A node's values in one mode: (line, node label, values).
type NodeValues = (usize, i64, [f64; 6]);

/// Reads the nodes (15, 2411) and the normal modes (55) of a Universal File.
pub fn parse(text: &str) -> Result<Modes, ModalError> {
    let mut nodes: Vec<Node> = Vec::new();
    let mut raw_modes: Vec<(usize, Mode, Vec<NodeValues>)> = Vec::new();
    let mut rotations: Option<(usize, bool)> = None;
    let mut values = 0usize;
    for (nline, number, body) in blocks(text)? {
        match number {
            15 => {
                for (n, l) in body {
                    let v = numbers(n, l, 7, "a node (data set 15)")?;
                    nodes.push(Node {
                        label: integer(n, v[0], "the node's label")?,
                        position: [v[4], v[5], v[6]],
                    });
                }
            }
            2411 => {
                if body.len() % 2 != 0 {
                    let (n, _) = body[body.len() - 1];
                    return Err(err(
                        n,
                        "a node (data set 2411) has its label line but no coordinates",
                    ));
                }
                for pair in body.chunks_exact(2) {
                    let (n, l) = pair[0];
                    let head = numbers(n, l, 4, "a node's record 1 (data set 2411)")?;
                    let (m, c) = pair[1];
                    let x = numbers(m, c, 3, "a node's coordinates (data set 2411)")?;
                    nodes.push(Node {
                        label: integer(n, head[0], "the node's label")?,
                        position: [x[0], x[1], x[2]],
                    });
                }
            }
            55 => {
                let (mode, shapes, six) = data_at_nodes(nline, &body)?;
                match rotations {
                    Some((first, r)) if r != six => {
                        return Err(err(
                            nline,
                            format!(
                                "this mode has {} values a node, the mode of line {first} {}",
                                if six { 6 } else { 3 },
                                if r { 6 } else { 3 }
                            ),
                        ))
                    }
                    None => rotations = Some((nline, six)),
                    _ => {}
                }
                values += shapes.len();
                raw_modes.push((nline, mode, shapes));
            }
            _ => {}
        }
        if nodes.len() + values > MAX_VALUES {
            return Err(err(
                nline,
                format!("more than {MAX_VALUES} nodes and shape values"),
            ));
        }
    }
    if nodes.is_empty() {
        return Err(err(0, "the file has no nodes (data set 15 or 2411)"));
    }
    let mut index: HashMap<i64, usize> = HashMap::with_capacity(nodes.len());
    for (i, node) in nodes.iter().enumerate() {
        if index.insert(node.label, i).is_some() {
            return Err(err(0, format!("node {} is defined twice", node.label)));
        }
    }
    if raw_modes.is_empty() {
        return Err(err(0, "the file has no normal modes (data set 55)"));
    }
    let mut modes = Vec::with_capacity(raw_modes.len());
    for (nline, mut mode, shapes) in raw_modes {
        if modes.iter().any(|m: &Mode| m.number == mode.number) {
            return Err(err(nline, format!("mode {} is given twice", mode.number)));
        }
        let mut shape = vec![[f64::NAN; 6]; nodes.len()];
        for (n, label, v) in shapes {
            let i = *index
                .get(&label)
                .ok_or_else(|| err(n, format!("node {label} has a shape but no coordinates")))?;
            shape[i] = v;
        }
        if let Some(i) = shape.iter().position(|v| v[0].is_nan()) {
            return Err(err(
                nline,
                format!(
                    "mode {} has no shape at node {}",
                    mode.number, nodes[i].label
                ),
            ));
        }
        mode.shape = shape;
        modes.push(mode);
    }
    Ok(Modes {
        nodes,
        modes,
        rotations: rotations.is_some_and(|r| r.1),
    })
}

/// Data set 55 whose number is on line `nline`: the mode, each node's values (line, label,
/// values) and whether they are six a node.
fn data_at_nodes(
    nline: usize,
    body: &[(usize, &str)],
) -> Result<(Mode, Vec<NodeValues>, bool), ModalError> {
    if body.len() < 8 {
        let at = body.last().map_or(nline, |b| b.0);
        return Err(err(
            at,
            "data set 55 ends before its record 8 (the mode's frequency)",
        ));
    }
    let (n6, r6) = body[5];
    let r = numbers(n6, r6, 6, "record 6 of data set 55")?;
    let (analysis, data_type, per_node) = (r[1], r[4], r[5]);
    if analysis != 2.0 {
        return Err(err(
            n6,
            format!("analysis type {analysis}: a modal body reads normal modes (2)"),
        ));
    }
    if data_type != 2.0 && data_type != 4.0 {
        return Err(err(
            n6,
            format!("data type {data_type}: normal modes are real (2, or 4 in double precision)"),
        ));
    }
    if per_node != 3.0 && per_node != 6.0 {
        return Err(err(
            n6,
            format!("{per_node} values per node: 3 (translations) or 6 (and rotations)"),
        ));
    }
    let (n7, r7) = body[6];
    let number = integer(
        n7,
        numbers(n7, r7, 4, "record 7 of data set 55")?[3],
        "the mode number",
    )?;
    let (n8, r8) = body[7];
    let r = numbers(n8, r8, 4, "record 8 of data set 55")?;
    if r[0] < 0.0 {
        return Err(err(n8, format!("frequency {} Hz: not negative", r[0])));
    }
    if r[1] < 0.0 {
        return Err(err(n8, format!("modal mass {}: not negative", r[1])));
    }
    let mode = Mode {
        number,
        frequency_hz: r[0],
        modal_mass: (r[1] > 0.0).then_some(r[1]),
        damping_ratio: r[2],
        shape: Vec::new(),
    };
    let k = per_node as usize;
    let rest = &body[8..];
    if rest.len() % 2 != 0 {
        let (n, _) = rest[rest.len() - 1];
        return Err(err(
            n,
            "a node's label line has no values after it (data set 55)",
        ));
    }
    let mut shapes = Vec::with_capacity(rest.len() / 2);
    for pair in rest.chunks_exact(2) {
        let (n, l) = pair[0];
        let label = integer(
            n,
            numbers(n, l, 1, "a node label (data set 55)")?[0],
            "the node label",
        )?;
        let (m, v) = pair[1];
        let x = numbers(m, v, k, "a node's shape values (data set 55)")?;
        let mut six = [0.0; 6];
        six[..k].copy_from_slice(&x);
        shapes.push((m, label, six));
    }
    Ok((mode, shapes, k == 6))
}
