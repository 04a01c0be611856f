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

mod modes;
mod sets;

use sets::{data_sets, integer, label, numbers};

/// The most nodes and shapes a file may hold (a node's shape in one mode, 48 bytes read, is
/// one): 100 000 nodes in 99 modes.
pub const MAX_VALUES: usize = 10_000_000;

fn err(line: usize, message: impl Into<String>) -> ModalError {
    ModalError {
        line,
        message: message.into(),
    }
}

/// Reads the nodes (15, 2411) and the normal modes (55) of a Universal File; the modes'
/// data sets are read in parallel.
pub fn parse(text: &str) -> Result<Modes, ModalError> {
    parse_chosen(text, &|_, _| true)
}

/// [`parse`], the shapes read only of the modes `keep(number, frequency in Hz)` chooses (the
/// others' records 6 to 8 only: [`Modes::every`] lists them).
pub fn parse_chosen(
    text: &str,
    keep: &(dyn Fn(i64, f64) -> bool + Sync),
) -> Result<Modes, ModalError> {
    let sets = data_sets(text)?;
    let mut nodes: Vec<Node> = Vec::new();
    for set in &sets {
        match set.number {
            15 => {
                for (at, l) in set.lines() {
                    let v = numbers::<7>(at, l, "a node (data set 15)")?;
                    nodes.push(Node {
                        label: integer(at, v[0], "the node's label")?,
                        position: [v[4], v[5], v[6]],
                    });
                }
            }
            2411 => {
                let mut lines = set.lines();
                while let Some((at, l)) = lines.next() {
                    let what = "a node's record 1 (data set 2411)";
                    let label = label(at, l, what)?;
                    numbers::<4>(at, l, what)?;
                    let Some((next, c)) = lines.next() else {
                        return Err(
                            at.err("a node (data set 2411) has its label line but no coordinates")
                        );
                    };
                    nodes.push(Node {
                        label,
                        position: numbers::<3>(next, c, "a node's coordinates (data set 2411)")?,
                    });
                }
            }
            _ => {}
        }
        if nodes.len() > MAX_VALUES {
            return Err(set.at.err(format!("more than {MAX_VALUES} nodes")));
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
    let modal: Vec<&sets::DataSet> = sets.iter().filter(|s| s.number == 55).collect();
    if modal.is_empty() {
        return Err(err(0, "the file has no normal modes (data set 55)"));
    }
    if nodes.len().saturating_mul(modal.len() + 1) > MAX_VALUES {
        return Err(modal[0].at.err(format!(
            "{} nodes and {} modes: more than {MAX_VALUES} nodes and shape values",
            nodes.len(),
            modal.len()
        )));
    }
    let read = modes::read_in_parallel(&modal, &nodes, &index, keep);
    let mut out: Vec<Mode> = Vec::with_capacity(read.len());
    let mut every = Vec::with_capacity(read.len());
    let mut rotations: Option<(usize, bool)> = None;
    for (k, (set, result)) in modal.iter().zip(read).enumerate() {
        let (mode, six) = result?;
        match rotations {
            Some((first, r)) if r != six => {
                return Err(set.at.err(format!(
                    "this mode has {} values a node, the mode of line {} {}",
                    if six { 6 } else { 3 },
                    modal[first].at.line(),
                    if r { 6 } else { 3 }
                )))
            }
            None => rotations = Some((k, six)),
            _ => {}
        }
        if every.iter().any(|&(n, _)| n == mode.number) {
            return Err(set.at.err(format!("mode {} is given twice", mode.number)));
        }
        every.push((mode.number, mode.frequency_hz));
        if !mode.shape.is_empty() {
            out.push(mode);
        }
    }
    Ok(Modes {
        nodes,
        modes: out,
        every,
        rotations: rotations.is_some_and(|r| r.1),
    })
}
