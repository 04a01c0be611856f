//! A modal table: the same nodes and normal modes as a Universal File, as one CSV row per
//! mode and node, for every program that writes tables more easily than data sets.
//!
//! `#` starts a comment; the first other line is the header, then one row per line, values
//! separated by commas, semicolons or white space:
//!
//! ```text
//! mode, frequency_hz, modal_mass, node, x, y, z, ux, uy, uz
//! 7, 8.0, 0, 1, 0.5, 0.0, 1.2, 0.0, 0.0, 1.0
//! 7, 8.0, 0, 2, 1.0, 0.0, 1.2, 0.0, 0.0, -1.0
//! ```
//!
//! The columns, in any order: `mode` and `node` (whole numbers), `frequency_hz`,
//! `modal_mass` (0 for mass-normalised shapes), the node's `x, y, z` and its shape's
//! `ux, uy, uz`, optionally the rotations `rx, ry, rz` and the damping ratio `zeta`. A node
//! has the same position in every mode, a mode the same frequency and mass at every node,
//! and every mode a row at every node.

use std::collections::HashMap;

use super::{ModalError, Mode, Modes, Node};

const REQUIRED: [&str; 10] = [
    "mode",
    "frequency_hz",
    "modal_mass",
    "node",
    "x",
    "y",
    "z",
    "ux",
    "uy",
    "uz",
];
const OPTIONAL: [&str; 4] = ["rx", "ry", "rz", "zeta"];

/// The most rows a table may have.
pub const MAX_ROWS: usize = 10_000_000;

fn err(line: usize, message: impl Into<String>) -> ModalError {
    ModalError {
        line,
        message: message.into(),
    }
}

/// A mode as the rows give it: its first line, the mode, its shape at each node so far.
type PartialMode = (usize, Mode, Vec<Option<[f64; 6]>>);

/// Reads a modal table.
pub fn parse(text: &str) -> Result<Modes, ModalError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let split = |l: &str| -> Vec<String> {
        l.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect()
    };
    let Some((hline, header)) = lines.next() else {
        return Err(err(
            0,
            format!(
                "the table is empty: expected the header {}",
                REQUIRED.join(", ")
            ),
        ));
    };
    from_rows(hline, &split(header), lines.map(|(l, t)| Ok((l, split(t)))))
}

/// The modes of a table whose header (on line `hline`) is `names` and whose rows are
/// `(line, cells)`; a row that could not be read is its error.
pub(super) fn from_rows(
    hline: usize,
    names: &[String],
    rows: impl Iterator<Item = Result<(usize, Vec<String>), ModalError>>,
) -> Result<Modes, ModalError> {
    let mut column: HashMap<&str, usize> = HashMap::new();
    for (i, n) in names.iter().enumerate() {
        let known = REQUIRED.iter().chain(&OPTIONAL).find(|k| **k == n.as_str());
        let Some(&k) = known else {
            return Err(err(
                hline,
                format!(
                    "`{n}` is no column: {} (and {})",
                    REQUIRED.join(", "),
                    OPTIONAL.join(", ")
                ),
            ));
        };
        if column.insert(k, i).is_some() {
            return Err(err(hline, format!("the column `{n}` is given twice")));
        }
    }
    if let Some(missing) = REQUIRED.iter().find(|k| !column.contains_key(*k)) {
        return Err(err(hline, format!("the header has no `{missing}` column")));
    }
    let rotations = ["rx", "ry", "rz"]
        .iter()
        .filter(|k| column.contains_key(*k))
        .count();
    if rotations != 0 && rotations != 3 {
        return Err(err(hline, "the rotations come as `rx, ry, rz` together"));
    }
    let at = |k: &str| column[k];
    let mut nodes: Vec<Node> = Vec::new();
    let mut node_index: HashMap<i64, (usize, usize)> = HashMap::new();
    let mut modes: Vec<PartialMode> = Vec::new();
    let mut mode_index: HashMap<i64, usize> = HashMap::new();
    let mut count = 0usize;
    for row in rows {
        let (line, cells) = row?;
        count += 1;
        if count > MAX_ROWS {
            return Err(err(
                line,
                format!("the table has more than {MAX_ROWS} rows"),
            ));
        }
        if cells.len() != names.len() {
            return Err(err(
                line,
                format!(
                    "a row has {} values, as the header; this one has {}",
                    names.len(),
                    cells.len()
                ),
            ));
        }
        let value = |k: &str| -> Result<f64, ModalError> {
            let cell = &cells[at(k)];
            cell.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| err(line, format!("`{k}`: `{cell}` is not a finite number")))
        };
        let whole = |k: &str| -> Result<i64, ModalError> {
            let x = value(k)?;
            if x.fract() == 0.0 && x.abs() < 1e15 {
                Ok(x as i64)
            } else {
                Err(err(line, format!("`{k}`: `{x}` is not a whole number")))
            }
        };
        let (m, n) = (whole("mode")?, whole("node")?);
        let position = [value("x")?, value("y")?, value("z")?];
        let node = match node_index.get(&n) {
            Some(&(i, first)) => {
                if nodes[i].position != position {
                    return Err(err(
                        line,
                        format!("node {n} is at another position than on line {first}"),
                    ));
                }
                i
            }
            None => {
                node_index.insert(n, (nodes.len(), line));
                nodes.push(Node { label: n, position });
                for (_, _, shapes) in &mut modes {
                    shapes.push(None);
                }
                nodes.len() - 1
            }
        };
        let (f, mass) = (value("frequency_hz")?, value("modal_mass")?);
        let zeta = if column.contains_key("zeta") {
            value("zeta")?
        } else {
            0.0
        };
        if f < 0.0 || mass < 0.0 {
            return Err(err(
                line,
                "the frequency and the modal mass are not negative",
            ));
        }
        let k = match mode_index.get(&m) {
            Some(&k) => {
                let (first, mode, _) = &modes[k];
                if mode.frequency_hz != f
                    || mode.modal_mass != (mass > 0.0).then_some(mass)
                    || mode.damping_ratio != zeta
                {
                    return Err(err(
                        line,
                        format!("mode {m} has another frequency, modal mass or damping than on line {first}"),
                    ));
                }
                k
            }
            None => {
                mode_index.insert(m, modes.len());
                let mode = Mode {
                    number: m,
                    frequency_hz: f,
                    modal_mass: (mass > 0.0).then_some(mass),
                    damping_ratio: zeta,
                    shape: Vec::new(),
                };
                modes.push((line, mode, vec![None; nodes.len()]));
                modes.len() - 1
            }
        };
        let mut v = [value("ux")?, value("uy")?, value("uz")?, 0.0, 0.0, 0.0];
        if rotations == 3 {
            v[3..].copy_from_slice(&[value("rx")?, value("ry")?, value("rz")?]);
        }
        let slot = &mut modes[k].2[node];
        if slot.is_some() {
            return Err(err(line, format!("mode {m} at node {n} is given twice")));
        }
        *slot = Some(v);
    }
    if modes.is_empty() {
        return Err(err(0, "the table has no rows"));
    }
    let mut out = Vec::with_capacity(modes.len());
    for (first, mut mode, shapes) in modes {
        let mut shape = Vec::with_capacity(shapes.len());
        for (i, s) in shapes.into_iter().enumerate() {
            shape.push(s.ok_or_else(|| {
                err(
                    first,
                    format!("mode {} has no row at node {}", mode.number, nodes[i].label),
                )
            })?);
        }
        mode.shape = shape;
        out.push(mode);
    }
    Ok(Modes {
        nodes,
        every: out.iter().map(|m| (m.number, m.frequency_hz)).collect(),
        modes: out,
        rotations: rotations == 3,
    })
}
