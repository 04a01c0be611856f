//! The checked vehicle: parameters, bodies, coordinates, elements, inputs and outputs, with
//! every quantity a symbolic expression of the parameters.

use crate::ast::{Axis, BodyKind, Direction, ElementKind};
use crate::beam::FreeFreeMode;
use crate::diagnostic::Span;
use crate::poly::Poly;
use crate::units::Dim;

/// A checked vehicle model.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// Name from the `vehicle` line.
    pub name: String,
    /// Description from the `vehicle` line.
    pub doc: String,
    /// Parameters, ordered so that each comes after everything it depends on.
    pub params: Vec<Param>,
    /// Bodies in file order.
    pub bodies: Vec<Body>,
    /// Generalised coordinates, in body order (bounce, pitch, modes).
    pub dofs: Vec<Dof>,
    /// Bending modes of beams.
    pub modes: Vec<BendingMode>,
    /// Track inputs, in file order.
    pub inputs: Vec<Input>,
    /// The columns of the input matrices: each input's vertical level, then its cross-level
    /// and alignment where an element sees them (a vertical-only model: one column per input).
    pub columns: Vec<InputColumn>,
    /// Output points, in file order.
    pub outputs: Vec<Output>,
    /// Kelvin-Voigt elements with their deflection vectors.
    pub elements: Vec<Element>,
    /// Entries added to M, C and K by coordinate, one per entry of a `coupling`, in file
    /// order.
    pub couplings: Vec<Coupling>,
    /// The wheelsets (their creep terms are among [`Vehicle::couplings`]).
    pub wheelsets: Vec<Wheelset>,
    /// Sign conditions on masses, lengths, stiffnesses, dampings and frequencies, checked
    /// at the defaults by the compiler and for every parameter set by [`crate::Values::check`]
    /// and the generated `ParamSet::check`.
    pub constraints: Vec<Constraint>,
    /// How each point of a modal body takes its shape from the file's nodes.
    pub modal_points: Vec<ModalPoint>,
    /// The parameters that place points of modal bodies (they keep their defaults).
    pub pinned: Vec<Pinned>,
}

/// A quantity that must be positive (or, with `allow_zero`, not negative).
#[derive(Debug, Clone)]
pub struct Constraint {
    /// The quantity in terms of the parameters.
    pub poly: Poly,
    /// What it is, e.g. "mass of `carbody`".
    pub what: String,
    /// Its unit.
    pub unit: String,
    /// Zero allowed.
    pub allow_zero: bool,
}

impl Constraint {
    /// Whether `x` satisfies it (NaN does not).
    pub fn holds(&self, x: f64) -> bool {
        x.is_finite() && if self.allow_zero { x >= 0.0 } else { x > 0.0 }
    }
}

/// A parameter.
#[derive(Debug, Clone)]
pub struct Param {
    /// Name.
    pub name: String,
    /// Its SI unit: as written when that is SI, else the SI unit of its dimension (`N/m` for
    /// `[kN/m]`, or the dimension its uses demand when it has no unit); empty when
    /// dimensionless or undecided.
    pub unit: String,
    /// Its dimension, when its unit gives it or its uses decide it.
    pub dim: Option<Dim>,
    /// The default as written, when its unit is not SI: `(3500, "kN/m")` for a default of
    /// 3.5e6 N/m.
    pub written: Option<(f64, String)>,
    /// One-line doc.
    pub doc: String,
    /// Default (primary) or definition (derived).
    pub value: ParamValue,
    /// Where it was declared.
    pub span: Span,
}

/// How a parameter gets its value.
#[derive(Debug, Clone)]
pub enum ParamValue {
    /// Set by the user; this is the default.
    Primary(f64),
    /// Computed from other parameters.
    Derived(Poly),
}

impl Param {
    /// True when computed from other parameters.
    pub fn is_derived(&self) -> bool {
        matches!(self.value, ParamValue::Derived(_))
    }
}

/// A body.
#[derive(Debug, Clone)]
pub struct Body {
    /// Name.
    pub name: String,
    /// Rigid or beam.
    pub kind: BodyKind,
    /// Mass (kg).
    pub mass: Poly,
    /// Pitch inertia about the centre (kg m^2), when it has a pitch coordinate.
    pub inertia: Option<Poly>,
    /// Longitudinal position of its centre.
    pub at: Poly,
    /// Length (beams).
    pub length: Option<Poly>,
    /// Index of its bounce coordinate.
    pub bounce: Option<usize>,
    /// Index of its pitch coordinate.
    pub pitch: Option<usize>,
    /// Index of its lateral coordinate.
    pub lateral: Option<usize>,
    /// Index of its roll coordinate.
    pub roll: Option<usize>,
    /// Index of its yaw coordinate.
    pub yaw: Option<usize>,
    /// Roll inertia about its centre of gravity (kg m^2), with a roll coordinate.
    pub roll_inertia: Option<Poly>,
    /// Yaw inertia (kg m^2), with a yaw coordinate.
    pub yaw_inertia: Option<Poly>,
    /// Indices into [`Vehicle::modes`].
    pub modes: Vec<usize>,
    /// A wheelset's input (index into [`Vehicle::inputs`]): its bounce and roll are the
    /// rails' there.
    pub on: Option<usize>,
}

/// A wheelset's contact with the rails (linear, Kalker, no spin): its creep forces and
/// gravitational stiffness, added to C, K and Ku as [`Coupling`]s (docs/model.md).
#[derive(Debug, Clone)]
pub struct Wheelset {
    /// Index into [`Vehicle::bodies`].
    pub body: usize,
    /// Index into [`Vehicle::inputs`].
    pub input: usize,
    /// Rolling radius r0 (m).
    pub radius: Poly,
    /// Half the distance between the contact points l0 (m).
    pub contact_half_width: Poly,
    /// Equivalent conicity lambda.
    pub conicity: Poly,
    /// Kalker's longitudinal creep coefficient per wheel (N).
    pub f11: Poly,
    /// Kalker's lateral creep coefficient per wheel (N).
    pub f22: Poly,
    /// Lateral gravitational stiffness (N/m).
    pub lateral_gravity: Poly,
    /// Gravitational yaw stiffness (N m/rad).
    pub yaw_gravity: Poly,
}

/// What a coordinate measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofKind {
    /// Vertical displacement of the centre (m).
    Bounce,
    /// Pitch angle, front up (rad).
    Pitch,
    /// Lateral displacement of the centre, positive left (m).
    Lateral,
    /// Roll angle, left side up (rad).
    Roll,
    /// Yaw angle, nose left (rad).
    Yaw,
    /// Modal coordinate of a bending mode (index into [`Vehicle::modes`]).
    Mode(usize),
    /// Elongation of the damper of an element with a series stiffness (index into
    /// [`Vehicle::elements`]): a massless internal coordinate (m, or rad on a rotational
    /// element).
    Internal(usize),
}

/// A generalised coordinate.
#[derive(Debug, Clone)]
pub struct Dof {
    /// Name.
    pub name: String,
    /// Owning body (for an internal coordinate: its element's first body end).
    pub body: usize,
    /// What it measures.
    pub kind: DofKind,
}

/// A bending mode of a beam body.
#[derive(Debug, Clone)]
pub struct BendingMode {
    /// Its coordinate's name.
    pub dof: String,
    /// Index of its coordinate in [`Vehicle::dofs`].
    pub coordinate: usize,
    /// Owning body (for an internal coordinate: its element's first body end).
    pub body: usize,
    /// Its shape: a beam's eigenfunction or a file's mode.
    pub shape: ModeShape,
    /// Vertical or lateral bending (a beam's mode; a file's mode moves in every direction).
    pub direction: Direction,
    /// The beam's length.
    pub length: Poly,
    /// Name of the derived modal-mass parameter.
    pub modal_mass: String,
    /// Name of the derived modal-stiffness parameter.
    pub modal_stiffness: String,
    /// Modal damping (N s/m).
    pub damping: Poly,
}

/// The shape of a mode.
#[derive(Debug, Clone, PartialEq)]
pub enum ModeShape {
    /// A free-free beam's bending mode, in the mode's direction.
    Beam(FreeFreeMode),
    /// A mode read from a file of nodes and shapes; every point's shape is taken from the
    /// file's nodes when the model is checked ([`Vehicle::modal_points`]).
    File(FileMode),
}

impl ModeShape {
    /// The beam's eigenfunction, for a beam's mode.
    pub fn beam(&self) -> Option<&FreeFreeMode> {
        match self {
            ModeShape::Beam(b) => Some(b),
            ModeShape::File(_) => None,
        }
    }
}

/// A mode of a modal body's file.
#[derive(Debug, Clone, PartialEq)]
pub struct FileMode {
    /// The file, as named from the model's directory.
    pub file: String,
    /// The file's mode number.
    pub number: i64,
    /// The shape along the body's centre line, for the analyses along the body: stations
    /// `xi` (m from the body's centre, increasing) and the translations (m) and rotations
    /// (rad) there per unit modal coordinate, in the vehicle's axes; linear between stations.
    pub line: Vec<(f64, [f64; 6])>,
}

impl FileMode {
    /// The translations and rotations at `xi` on the centre line: linear between stations,
    /// the end station's beyond them.
    pub fn at(&self, xi: f64) -> [f64; 6] {
        let Some(first) = self.line.first() else {
            return [0.0; 6];
        };
        let k = self.line.partition_point(|(x, _)| *x <= xi);
        if k == 0 {
            return first.1;
        }
        if k == self.line.len() {
            return self.line[k - 1].1;
        }
        let ((x0, u0), (x1, u1)) = (&self.line[k - 1], &self.line[k]);
        let t = (xi - x0) / (x1 - x0);
        std::array::from_fn(|c| u0[c] + t * (u1[c] - u0[c]))
    }
}

/// How a point of a modal body takes its shape from the file's nodes (`railvib check` lists
/// them).
#[derive(Debug, Clone, PartialEq)]
pub struct ModalPoint {
    /// The body.
    pub body: usize,
    /// The element end or output, e.g. "`secondary`, first end".
    pub point: String,
    /// Its position in the body's frame (m: along, left, up).
    pub position: [f64; 3],
    /// The method and the nodes used, e.g. "nearest node 31 (1.300 m away)".
    pub nodes: String,
    /// Where its rotations come from: the file's, or the shape between neighbouring nodes.
    pub rotations_from_file: bool,
}

/// A parameter that places a point of a modal body: the nodes were picked at its default,
/// so it cannot change.
#[derive(Debug, Clone, PartialEq)]
pub struct Pinned {
    /// The primary parameter.
    pub param: String,
    /// The point it places, as [`ModalPoint::point`], and its body.
    pub point: String,
}

/// A track input.
#[derive(Debug, Clone)]
pub struct Input {
    /// Name.
    pub name: String,
    /// Longitudinal position.
    pub at: Poly,
    /// Doc.
    pub doc: String,
}

/// Which irregularity of the track an input column carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Channel {
    /// Vertical level z_v (m): the mean height of the two rails.
    Vertical,
    /// Cross-level angle phi_c (rad): the rails' height difference over their distance
    /// (`z_left = z_v + b phi_c`, `z_right = z_v - b phi_c` at half distance b).
    CrossLevel,
    /// Alignment y_t (m): the mean lateral position of the two rails, positive left.
    Alignment,
}

impl Channel {
    /// The three, vertical first: the order of an input's columns.
    pub const ALL: [Channel; 3] = [Channel::Vertical, Channel::CrossLevel, Channel::Alignment];

    /// A short name (`vertical`, `cross-level`, `alignment`).
    pub fn name(self) -> &'static str {
        match self {
            Channel::Vertical => "vertical",
            Channel::CrossLevel => "cross-level",
            Channel::Alignment => "alignment",
        }
    }

    /// The channel called `name` (the names of [`Channel::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The unit of the irregularity: `m`, or `rad` for the cross-level angle.
    pub fn unit(self) -> &'static str {
        match self {
            Channel::CrossLevel => "rad",
            Channel::Vertical | Channel::Alignment => "m",
        }
    }

    /// Its position among an input's three channels.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The label of `input`'s column of this channel: the input's name for the vertical
    /// level, `w1/cross-level` and `w1/alignment` for the others.
    pub fn column_label(self, input: &str) -> String {
        match self {
            Channel::Vertical => input.to_string(),
            _ => format!("{input}/{}", self.name()),
        }
    }
}

impl std::fmt::Display for Channel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One column of the input matrices: one channel of the track at one input.
#[derive(Debug, Clone, PartialEq)]
pub struct InputColumn {
    /// Index into [`Vehicle::inputs`].
    pub input: usize,
    /// The irregularity it carries.
    pub channel: Channel,
    /// Its label ([`Channel::column_label`]).
    pub name: String,
}

/// An output point.
#[derive(Debug, Clone)]
pub struct Output {
    /// Name.
    pub name: String,
    /// Observed body.
    pub body: usize,
    /// Longitudinal position.
    pub at: Poly,
    /// The direction observed.
    pub direction: Direction,
    /// Its distance to the left of the body's centre line, if given.
    pub side: Option<Poly>,
    /// Its height above the body's reference line, if given.
    pub height: Option<Poly>,
    /// Its displacement in that direction as a row over the coordinates.
    pub row: Vec<Poly>,
    /// Doc.
    pub doc: String,
}

/// A Kelvin-Voigt element with deflection `d = a.q + b.u`.
#[derive(Debug, Clone)]
pub struct Element {
    /// Name.
    pub name: String,
    /// Kind.
    pub kind: ElementKind,
    /// A rotational element's axis (pitch for the others, unused).
    pub about: Axis,
    /// Deflection per coordinate.
    pub a: Vec<Poly>,
    /// Deflection per input column ([`Vehicle::columns`]).
    pub b: Vec<Poly>,
    /// Stiffness.
    pub stiffness: Poly,
    /// Damping.
    pub damping: Poly,
    /// The stiffness in series with the damper, with the index of the internal coordinate
    /// (the damper's elongation) it adds.
    pub series: Option<(Poly, usize)>,
    /// Inertance of an inerter in parallel (kg; kg m^2 on a rotational element), force
    /// `b d''`.
    pub inertance: Poly,
}

/// One entry of a `coupling`: `value` added to `matrix[row, col]` (not mirrored).
#[derive(Debug, Clone)]
pub struct Coupling {
    /// The coupling's name.
    pub name: String,
    /// M, C or K (from a `coupling`), or Ku (a wheelset's creep on its alignment).
    pub matrix: crate::matrices::MatrixKind,
    /// The row's coordinate (index into [`Vehicle::dofs`]).
    pub row: usize,
    /// The column's coordinate (for Ku: index into [`Vehicle::columns`]).
    pub col: usize,
    /// The value.
    pub value: Poly,
}

/// The name of the running speed (m/s): usable in any expression, it is then an implicit
/// primary parameter of the vehicle with no default, given when the model is built.
pub const SPEED: &str = "speed";

impl Vehicle {
    /// Whether an expression uses the running speed, the primary parameter [`SPEED`]: such a
    /// vehicle is built only at a given speed.
    pub fn depends_on_speed(&self) -> bool {
        self.param(SPEED).is_some()
    }

    /// The parameter called `name`.
    pub fn param(&self, name: &str) -> Option<&Param> {
        self.params.iter().find(|p| p.name == name)
    }

    /// Whether the parameter `name` places a point of a modal body: the first such point.
    pub fn pinned(&self, name: &str) -> Option<&Pinned> {
        self.pinned.iter().find(|p| p.param == name)
    }

    /// The mode whose coordinate is called `dof`.
    pub fn mode(&self, dof: &str) -> Option<&BendingMode> {
        self.modes.iter().find(|m| m.dof == dof)
    }
}
