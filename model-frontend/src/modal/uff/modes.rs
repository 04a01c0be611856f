//! Data set 55: one normal mode, its frequency, modal mass and damping, and its shape at
//! every node; the data sets read in parallel.

use std::collections::HashMap;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::sets::{integer, label, numbers, DataSet};
use crate::modal::{ModalError, Mode, Node};

/// A data set 55 read: its mode and whether it has six values a node.
type Read = Result<(Mode, bool), ModalError>;

/// Each data set 55 read, in order, on as many threads as the machine has, each taking the
/// next set not yet taken (the chosen modes may lie anywhere in the file).
pub(super) fn read_in_parallel(
    sets: &[&DataSet],
    nodes: &[Node],
    index: &HashMap<i64, usize>,
    keep: &(dyn Fn(i64, f64) -> bool + Sync),
) -> Vec<Read> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, sets.len().max(1));
    if threads == 1 {
        return sets
            .iter()
            .map(|s| data_at_nodes(s, nodes, index, keep))
            .collect();
    }
    let next = AtomicUsize::new(0);
    let mut read: Vec<(usize, Read)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(set) = sets.get(k) else {
                            return mine;
                        };
                        mine.push((k, data_at_nodes(set, nodes, index, keep)));
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a reading thread does not panic"))
            .collect()
    });
    read.sort_by_key(|(k, _)| *k);
    read.into_iter().map(|(_, r)| r).collect()
}

/// Data set 55: the mode with its shape at every node (none unless `keep` chooses it), and
/// whether it has six values a node.
fn data_at_nodes(
    set: &DataSet,
    nodes: &[Node],
    index: &HashMap<i64, usize>,
    keep: &(dyn Fn(i64, f64) -> bool + Sync),
) -> Read {
    let mut lines = set.lines();
    let mut records = Vec::with_capacity(8);
    for _ in 0..8 {
        match lines.next() {
            Some(r) => records.push(r),
            None => {
                let at = records.last().map_or(set.at, |r| r.0);
                return Err(at.err("data set 55 ends before its record 8 (the mode's frequency)"));
            }
        }
    }
    let (a6, r6) = records[5];
    let r = numbers::<6>(a6, r6, "record 6 of data set 55")?;
    let (analysis, data_type, per_node) = (r[1], r[4], r[5]);
    if analysis != 2.0 {
        return Err(a6.err(format!(
            "analysis type {analysis}: a modal body reads normal modes (2)"
        )));
    }
    if data_type != 2.0 && data_type != 4.0 {
        return Err(a6.err(format!(
            "data type {data_type}: normal modes are real (2, or 4 in double precision)"
        )));
    }
    if per_node != 3.0 && per_node != 6.0 {
        return Err(a6.err(format!(
            "{per_node} values per node: 3 (translations) or 6 (and rotations)"
        )));
    }
    let (a7, r7) = records[6];
    let number = integer(
        a7,
        numbers::<4>(a7, r7, "record 7 of data set 55")?[3],
        "the mode number",
    )?;
    let (a8, r8) = records[7];
    let r = numbers::<4>(a8, r8, "record 8 of data set 55")?;
    if r[0] < 0.0 {
        return Err(a8.err(format!("frequency {} Hz: not negative", r[0])));
    }
    if r[1] < 0.0 {
        return Err(a8.err(format!("modal mass {}: not negative", r[1])));
    }
    let six = per_node == 6.0;
    let mut mode = Mode {
        number,
        frequency_hz: r[0],
        modal_mass: (r[1] > 0.0).then_some(r[1]),
        damping_ratio: r[2],
        shape: Vec::new(),
    };
    if !keep(number, r[0]) {
        return Ok((mode, six));
    }
    let mut shape = vec![[f64::NAN; 6]; nodes.len()];
    let mut j = 0;
    while let Some((at, l)) = lines.next() {
        let label = label(at, l, "a node label (data set 55)")?;
        let Some((next, v)) = lines.next() else {
            return Err(at.err("a node's label line has no values after it (data set 55)"));
        };
        // Nodes in the file's order need no lookup.
        let i = match nodes.get(j) {
            Some(node) if node.label == label => j,
            _ => *index
                .get(&label)
                .ok_or_else(|| at.err(format!("node {label} has a shape but no coordinates")))?,
        };
        j = i + 1;
        let what = "a node's shape values (data set 55)";
        shape[i] = if six {
            numbers::<6>(next, v, what)?
        } else {
            let [x, y, z] = numbers::<3>(next, v, what)?;
            [x, y, z, 0.0, 0.0, 0.0]
        };
    }
    if let Some(i) = shape.iter().position(|v| v[0].is_nan()) {
        return Err(set.at.err(format!(
            "mode {number} has no shape at node {}",
            nodes[i].label
        )));
    }
    mode.shape = shape;
    Ok((mode, six))
}
