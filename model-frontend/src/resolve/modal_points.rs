//! The shape of a modal body at a point: the point's position at the defaults, the nodes
//! that serve it ([`crate::modal::pick`]), and each chosen mode's translations and rotations
//! there.
//!
//! The point takes `u(p) = sum w_i u_i + r x (p - sum w_i n_i)`: the nodes' weighted
//! translations, carried to the point by the rotation `r` as a rigid offset (a stick model's
//! nodes on the centre line serve points at a height or a side). `r` is the file's rotations,
//! weighted alike, or, when the file has none, the rotation of the shape's gradient over the
//! nearest nodes: each component `1/2 (du_c/dx_b - du_b/dx_c)`, or the one term whose
//! direction the nodes span (a beam's nodes on a line: the slope `-du_z/dx` about y).

use super::modal::ModalBody;
use super::*;
use crate::modal::pick::{pick, Pick, Picked};
use crate::modal::Node as FileNode;

/// Nodes in the fit that gives a node's rotations when the file has none: the node and its
/// two neighbours on a line of nodes (a central difference), seven on a surface or a solid.
const NEIGHBOURS: [usize; 2] = [3, 7];
/// Stations of a 3D mesh's centre line (the layout's).
const STATIONS: usize = 101;

/// The parameters' values at the defaults, before the vehicle is built.
pub(super) struct Defaults {
    values: HashMap<String, f64>,
    params: HashMap<String, ParamValue>,
}

impl Defaults {
    /// Every parameter's default (derived ones computed; NaN where a definition is circular
    /// or waits for the speed).
    pub fn of(params: &[Param]) -> Defaults {
        let mut d = Defaults {
            values: HashMap::new(),
            params: params
                .iter()
                .map(|p| (p.name.clone(), p.value.clone()))
                .collect(),
        };
        for p in params {
            if let ParamValue::Primary(x) = p.value {
                d.values.insert(p.name.clone(), x);
            }
        }
        let derived: Vec<(&String, &Poly)> = params
            .iter()
            .filter_map(|p| match &p.value {
                ParamValue::Derived(e) => Some((&p.name, e)),
                ParamValue::Primary(_) => None,
            })
            .collect();
        // Each pass settles at least one more level of definitions.
        for _ in 0..=derived.len() {
            let next: Vec<(String, f64)> = derived
                .iter()
                .map(|(n, e)| ((*n).clone(), e.eval(&d)))
                .collect();
            let settled = next
                .iter()
                .all(|(n, x)| d.values.get(n).is_some_and(|y| y.to_bits() == x.to_bits()));
            d.values.extend(next);
            if settled {
                break;
            }
        }
        d
    }

    /// The primary parameters `p` depends on.
    pub fn primaries(&self, p: &Poly) -> Vec<String> {
        crate::values::primaries_of(&p.params(), |n| self.params.get(n))
    }
}

impl crate::poly::Env for Defaults {
    fn param(&self, name: &str) -> f64 {
        self.values.get(name).copied().unwrap_or(f64::NAN)
    }

    fn shape(&self, _mode: &str, _deriv: u8, _xi: f64) -> f64 {
        f64::NAN
    }
}

impl Resolver<'_> {
    /// Whether `name` is a modal body (its points' heights pick nodes).
    pub(super) fn is_modal(&self, scene: &super::elements::Scene, name: &str) -> bool {
        matches!(scene.nodes.get(name), Some(Node::Body(i)) if self.modal_bodies.contains_key(i))
    }

    /// Each chosen mode's shape at a point of body `bi` (its coordinate and the translations
    /// and rotations there); empty unless the body is modal. `what` names the point in
    /// messages and in [`Vehicle::modal_points`].
    pub(super) fn modal_shapes(
        &mut self,
        bi: usize,
        point: &Point,
        span: Span,
        node: Option<(i64, Span)>,
        what: String,
    ) -> Vec<(usize, [f64; 6])> {
        let (Some(modal), Some(defaults)) = (self.modal_bodies.get(&bi), &self.defaults) else {
            if let Some((_, at)) = node {
                self.err(
                    Code::ConflictingProperties,
                    at,
                    format!("{what} names a node, but its body is not modal"),
                    "`node N` picks a node of a modal body's file: remove it",
                );
            }
            return Vec::new();
        };
        let zero = Poly::zero();
        let coordinates = [
            point.xi,
            point.side.unwrap_or(&zero),
            point.height.unwrap_or(&zero),
        ];
        let at = coordinates.map(|c| c.eval(defaults));
        let mut pins: Vec<String> = coordinates
            .iter()
            .flat_map(|c| defaults.primaries(c))
            .collect();
        pins.sort();
        pins.dedup();
        let body = modal.name.clone();
        let pick = node.map_or(modal.pick, |(label, _)| Pick::Node(label));
        let rotations = modal.modes.rotations;
        let shapes = if at.iter().all(|x| x.is_finite()) {
            Some(shapes_at(modal, pick, at))
        } else {
            None
        };
        let shapes = match shapes {
            Some(Ok(s)) => s,
            None => {
                self.err(
                    Code::ModalPoint,
                    span,
                    format!("{what} on modal body `{body}` has no position at the defaults"),
                    "a point of a modal body is placed by numbers or parameters with defaults \
                     (not the speed)",
                );
                return Vec::new();
            }
            Some(Err(why)) => {
                let help = match pick {
                    Pick::Node(_) => "name a node of the file",
                    Pick::Nearest(_) => {
                        "widen the tolerance (`pick = nearest 0.5`), or interpolate (`pick = fit 4`)"
                    }
                    _ => "check the point's position against the file's nodes and `frame`",
                };
                self.err(
                    Code::ModalPoint,
                    span,
                    format!(
                        "{what} on modal body `{body}` at ({:.3}, {:.3}, {:.3}) m: {why}",
                        at[0], at[1], at[2]
                    ),
                    help,
                );
                return Vec::new();
            }
        };
        for param in pins {
            self.pinned.push(Pinned {
                param,
                point: format!("{what} on `{body}`"),
            });
        }
        self.modal_points.push(ModalPoint {
            body: bi,
            point: what,
            position: at,
            nodes: shapes.nodes,
            rotations_from_file: rotations,
        });
        shapes.values
    }

    /// Every chosen mode's shape along the body's centre line, for the layout.
    pub(super) fn centre_lines(&self, modal: &ModalBody, modes: &mut [BendingMode]) {
        let nodes = &modal.modes.nodes;
        let stick = modal.on_a_line
            && nodes
                .iter()
                .all(|n| n.position[1].abs() < 1e-9 && n.position[2].abs() < 1e-9);
        let mut stations: Vec<(f64, Picked)> = if stick {
            let mut order: Vec<usize> = (0..nodes.len()).collect();
            order.sort_by(|&a, &b| nodes[a].position[0].total_cmp(&nodes[b].position[0]));
            order
                .into_iter()
                .map(|i| (nodes[i].position[0], single(i)))
                .collect()
        } else {
            let (lo, hi) = nodes
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), n| {
                    (l.min(n.position[0]), h.max(n.position[0]))
                });
            (0..STATIONS)
                .filter_map(|k| {
                    let x = lo + (hi - lo) * k as f64 / (STATIONS - 1) as f64;
                    let p = pick(nodes, [x, 0.0, 0.0], Pick::Fit(8)).ok()?;
                    Some((x, p))
                })
                .collect()
        };
        stations.dedup_by(|a, b| a.0 == b.0);
        let around: Vec<Option<Picked>> = stations
            .iter()
            .map(|(_, p)| rotation_fit(modal, p))
            .collect();
        for &(mi, coordinate) in &modal.chosen {
            let Some(m) = modes.iter_mut().find(|m| m.coordinate == coordinate) else {
                continue;
            };
            if let ModeShape::File(f) = &mut m.shape {
                f.line = stations
                    .iter()
                    .zip(&around)
                    .map(|((x, p), a)| (*x, shape_of(modal, mi, p, a.as_ref(), [*x, 0.0, 0.0])))
                    .collect();
            }
        }
    }
}

/// A node's own pick.
fn single(i: usize) -> Picked {
    Picked {
        weights: vec![(i, 1.0)],
        gradient: Vec::new(),
        distance: 0.0,
    }
}

/// The shapes at a point and the nodes that serve it, in words.
struct Shapes {
    values: Vec<(usize, [f64; 6])>,
    nodes: String,
}

fn shapes_at(modal: &ModalBody, how: Pick, at: [f64; 3]) -> Result<Shapes, String> {
    let nodes = &modal.modes.nodes;
    let picked = pick(nodes, at, how)?;
    let labels = |p: &Picked| {
        p.weights
            .iter()
            .map(|&(i, _)| nodes[i].label.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let words = match how {
        Pick::Node(l) => format!("node {l} ({:.3} m away)", picked.distance),
        Pick::Nearest(_) => format!(
            "nearest node {} ({:.3} m away)",
            labels(&picked),
            picked.distance
        ),
        Pick::Fit(k) => format!(
            "linear fit over the {k} nearest nodes ({})",
            labels(&picked)
        ),
    };
    let around = rotation_fit(modal, &picked);
    let values = modal
        .chosen
        .iter()
        .map(|&(mi, coordinate)| {
            (
                coordinate,
                shape_of(modal, mi, &picked, around.as_ref(), at),
            )
        })
        .collect();
    Ok(Shapes {
        values,
        nodes: words,
    })
}

/// The fit whose gradient gives the rotations when the file has none: the pick's own fit, or
/// one over the picked node and its neighbours.
fn rotation_fit(modal: &ModalBody, picked: &Picked) -> Option<Picked> {
    if modal.modes.rotations {
        return None;
    }
    if !picked.gradient.is_empty() {
        return Some(picked.clone());
    }
    let centre = picked.weights[0].0;
    let k = NEIGHBOURS[usize::from(!modal.on_a_line)];
    pick(
        &modal.modes.nodes,
        modal.modes.nodes[centre].position,
        Pick::Fit(k),
    )
    .ok()
}

/// Mode `mi`'s translations and rotations at `at`, from the picked nodes (and, without the
/// file's rotations, the gradient of the fit `around`).
fn shape_of(
    modal: &ModalBody,
    mi: usize,
    picked: &Picked,
    around: Option<&Picked>,
    at: [f64; 3],
) -> [f64; 6] {
    let nodes = &modal.modes.nodes;
    let shape = &modal.modes.modes[mi].shape;
    let mut u = [0.0; 3];
    let mut base = [0.0; 3];
    let mut r = [0.0; 3];
    for &(i, w) in &picked.weights {
        for k in 0..3 {
            u[k] += w * shape[i][k];
            base[k] += w * nodes[i].position[k];
            r[k] += w * shape[i][k + 3];
        }
    }
    if !modal.modes.rotations {
        r = around.map_or([0.0; 3], |p| rotation_of_gradient(nodes, shape, p));
    }
    let d = [0, 1, 2].map(|k| at[k] - base[k]);
    let offset = [
        r[1] * d[2] - r[2] * d[1],
        r[2] * d[0] - r[0] * d[2],
        r[0] * d[1] - r[1] * d[0],
    ];
    [
        u[0] + offset[0],
        u[1] + offset[1],
        u[2] + offset[2],
        r[0],
        r[1],
        r[2],
    ]
}

/// The rotation of a shape's gradient over the fitted nodes (see the module).
fn rotation_of_gradient(nodes: &[FileNode], shape: &[[f64; 6]], p: &Picked) -> [f64; 3] {
    // g[a][b] = du_a / dx_b.
    let mut g = [[0.0; 3]; 3];
    for &(i, w) in &p.gradient {
        for a in 0..3 {
            for b in 0..3 {
                g[a][b] += w[b] * shape[i][a];
            }
        }
    }
    let spread = [0, 1, 2].map(|k| {
        let (lo, hi) = p
            .gradient
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &(i, _)| {
                (l.min(nodes[i].position[k]), h.max(nodes[i].position[k]))
            });
        hi - lo
    });
    let widest = spread.iter().copied().fold(0.0, f64::max);
    let spanned = spread.map(|s| s > 1e-6 * widest && s > 0.0);
    // r_a = 1/2 (du_c/dx_b - du_b/dx_c) for (a, b, c) cyclic.
    [(0, 1, 2), (1, 2, 0), (2, 0, 1)].map(|(_, b, c)| {
        let first = spanned[b].then_some(g[c][b]);
        let second = spanned[c].then_some(-g[b][c]);
        match (first, second) {
            (Some(x), Some(y)) => 0.5 * (x + y),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => 0.0,
        }
    })
}
