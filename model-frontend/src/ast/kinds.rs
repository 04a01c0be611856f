//! The kinds of bodies and elements, and the directions and axes they act in.

/// Kind of body: the word after `body NAME:`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyKind {
    /// Rigid: bounce and pitch.
    Rigid,
    /// Free-free Euler-Bernoulli beam: bounce, pitch and bending modes.
    Beam,
    /// A wheelset on the rails at one input: lateral and yaw, with creep forces.
    Wheelset,
    /// Rigid motion and elastic modes read from a file of nodes and mode shapes (finite
    /// elements or a modal test).
    Modal,
}

impl BodyKind {
    /// Every kind, in the order diagnostics list them.
    pub const ALL: [BodyKind; 4] = [
        BodyKind::Rigid,
        BodyKind::Beam,
        BodyKind::Wheelset,
        BodyKind::Modal,
    ];

    /// Its keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            BodyKind::Rigid => "rigid",
            BodyKind::Beam => "beam",
            BodyKind::Wheelset => "wheelset",
            BodyKind::Modal => "modal",
        }
    }

    /// The kind `word` names.
    pub fn from_keyword(word: &str) -> Option<BodyKind> {
        BodyKind::ALL.into_iter().find(|k| k.keyword() == word)
    }

    /// Whether it has bending modes (and needs one).
    pub fn bends(self) -> bool {
        match self {
            BodyKind::Rigid | BodyKind::Wheelset | BodyKind::Modal => false,
            BodyKind::Beam => true,
        }
    }
}

/// Kind of Kelvin-Voigt element: what its deflection is, and its keyword.
///
/// The one place a kind is added (a `lateral` element, rotations `about` other axes): the
/// parser, printer and resolver match on it exhaustively.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// Relative vertical displacement.
    Vertical,
    /// Relative lateral displacement (positive to the left).
    Lateral,
    /// Relative longitudinal displacement of two points at given elevations.
    Longitudinal,
    /// Relative rotation about an [`Axis`] (pitch unless its `about` says otherwise).
    Rotational,
}

/// What an element's deflection measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Deflection {
    /// A length: coefficients in N/m, N s/m, kg.
    Translation,
    /// An angle: coefficients in N m/rad, N m s/rad, kg m^2.
    Rotation,
}

impl ElementKind {
    /// Every kind, in the order diagnostics list them.
    pub const ALL: [ElementKind; 4] = [
        ElementKind::Vertical,
        ElementKind::Lateral,
        ElementKind::Longitudinal,
        ElementKind::Rotational,
    ];

    /// Its keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            ElementKind::Vertical => "vertical",
            ElementKind::Lateral => "lateral",
            ElementKind::Longitudinal => "longitudinal",
            ElementKind::Rotational => "rotational",
        }
    }

    /// The kind `word` declares.
    pub fn from_keyword(word: &str) -> Option<ElementKind> {
        ElementKind::ALL.into_iter().find(|k| k.keyword() == word)
    }

    /// What its deflection measures.
    pub fn deflection(self) -> Deflection {
        match self {
            ElementKind::Vertical | ElementKind::Lateral | ElementKind::Longitudinal => {
                Deflection::Translation
            }
            ElementKind::Rotational => Deflection::Rotation,
        }
    }

    /// Whether its ends' `height` (elevation) matters: a point above the reference line
    /// moves longitudinally when the body pitches, laterally when it rolls.
    pub fn uses_heights(self) -> bool {
        match self {
            ElementKind::Lateral | ElementKind::Longitudinal => true,
            ElementKind::Vertical | ElementKind::Rotational => false,
        }
    }

    /// Whether its ends' `side` (lateral offset) matters: a point off the centre line
    /// moves vertically when the body rolls, longitudinally when it yaws.
    pub fn uses_sides(self) -> bool {
        match self {
            ElementKind::Vertical | ElementKind::Longitudinal => true,
            ElementKind::Lateral | ElementKind::Rotational => false,
        }
    }

    /// The direction of its deflection, for a translation.
    pub fn direction(self) -> Option<Direction> {
        match self {
            ElementKind::Vertical => Some(Direction::Vertical),
            ElementKind::Lateral => Some(Direction::Lateral),
            ElementKind::Longitudinal => Some(Direction::Longitudinal),
            ElementKind::Rotational => None,
        }
    }
}

/// A direction of translation, along the vehicle's axes (x forward, y left, z up): of an
/// element's deflection, an output's motion or a bending mode's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Direction {
    /// z, up.
    #[default]
    Vertical,
    /// y, to the left.
    Lateral,
    /// x, forward.
    Longitudinal,
}

impl Direction {
    /// Every direction, in the order diagnostics list them.
    pub const ALL: [Direction; 3] = [
        Direction::Vertical,
        Direction::Lateral,
        Direction::Longitudinal,
    ];

    /// Its keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            Direction::Vertical => "vertical",
            Direction::Lateral => "lateral",
            Direction::Longitudinal => "longitudinal",
        }
    }

    /// The direction `word` names.
    pub fn from_keyword(word: &str) -> Option<Direction> {
        Direction::ALL.into_iter().find(|d| d.keyword() == word)
    }
}

/// An axis of rotation: pitch about y (front up), roll about x (left side up), yaw about z
/// (nose left).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Axis {
    /// About y.
    #[default]
    Pitch,
    /// About x.
    Roll,
    /// About z.
    Yaw,
}

impl Axis {
    /// Every axis, in the order diagnostics list them.
    pub const ALL: [Axis; 3] = [Axis::Pitch, Axis::Roll, Axis::Yaw];

    /// Its keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            Axis::Pitch => "pitch",
            Axis::Roll => "roll",
            Axis::Yaw => "yaw",
        }
    }

    /// The axis `word` names.
    pub fn from_keyword(word: &str) -> Option<Axis> {
        Axis::ALL.into_iter().find(|a| a.keyword() == word)
    }
}
