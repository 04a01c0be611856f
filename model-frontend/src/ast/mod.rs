//! Syntax tree of a vehicle file, as written (names unresolved).

use crate::diagnostic::Span;

mod keys;
mod kinds;

pub use keys::*;
pub use kinds::*;

/// A name and where it was written.
#[derive(Debug, Clone, PartialEq)]
pub struct Name {
    /// The text.
    pub text: String,
    /// Where.
    pub span: Span,
}

/// An arithmetic expression.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where.
    pub span: Span,
}

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `^`
    Pow,
}

/// Expression forms.
#[derive(Debug, Clone, PartialEq)]
pub enum ExprKind {
    /// A literal.
    Num(f64),
    /// A parameter or the constant `pi`.
    Name(String),
    /// Unary minus.
    Neg(Box<Expr>),
    /// `a op b`.
    Bin(BinOp, Box<Expr>, Box<Expr>),
    /// `f(args)`.
    Call(Name, Vec<Expr>),
}

/// A whole file.
#[derive(Debug, Clone, Default)]
pub struct File {
    /// `vehicle NAME "doc"`.
    pub vehicle: Option<(Name, Option<String>)>,
    /// Everything else, in order.
    pub items: Vec<Item>,
}

/// Top-level declarations.
#[derive(Debug, Clone)]
pub enum Item {
    /// `param` or `let`.
    Param(ParamDecl),
    /// `body NAME: rigid|beam { .. }`.
    Body(Box<BodyDecl>),
    /// `input NAME at EXPR`.
    Input(InputDecl),
    /// `output NAME on BODY at EXPR`.
    Output(Box<OutputDecl>),
    /// `vertical|longitudinal|rotational NAME { .. }` ([`ElementKind`]).
    Element(Box<ElementDecl>),
    /// `coupling NAME { K[q1, q2] = EXPR .. }`.
    Coupling(Box<CouplingDecl>),
    /// `extends "PATH"`: every item of that file.
    Extends(Extends),
    /// `without NAME, NAME, ..`: items of the base removed by name.
    Without(Vec<Name>),
    /// `assembly NAME(ARG, ARG = DEFAULT, ..) { ITEMS }`: a template.
    Assembly(Box<AssemblyDecl>),
    /// `use ASSEMBLY INSTANCE(EXPR, .., ARG = EXPR, ..)`: an instance of a template.
    Use(UseDecl),
}

impl Item {
    /// The name an item declares (`None` for `extends`, `without` and `use`).
    pub fn name(&self) -> Option<&Name> {
        match self {
            Item::Param(p) => Some(&p.name),
            Item::Body(b) => Some(&b.name),
            Item::Input(i) => Some(&i.name),
            Item::Output(o) => Some(&o.name),
            Item::Element(e) => Some(&e.name),
            Item::Coupling(c) => Some(&c.name),
            Item::Assembly(a) => Some(&a.name),
            Item::Extends(_) | Item::Without(_) | Item::Use(_) => None,
        }
    }

    /// The declaration the item is.
    pub fn decl(&self) -> Decl {
        match self {
            Item::Param(p) if p.derived => Decl::Let,
            Item::Param(_) => Decl::Param,
            Item::Body(_) => Decl::Body,
            Item::Input(_) => Decl::Input,
            Item::Output(_) => Decl::Output,
            Item::Element(e) => Decl::Element(e.kind),
            Item::Coupling(_) => Decl::Coupling,
            Item::Extends(_) => Decl::Extends,
            Item::Without(_) => Decl::Without,
            Item::Assembly(_) => Decl::Assembly,
            Item::Use(_) => Decl::Use,
        }
    }

    /// The keyword that starts the item.
    pub fn keyword(&self) -> &'static str {
        self.decl().keyword()
    }
}

/// A keyword that starts a declaration; reserved, it never names anything.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decl {
    /// `vehicle`.
    Vehicle,
    /// `param`.
    Param,
    /// `let`.
    Let,
    /// `body`.
    Body,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// An element, by its kind's keyword.
    Element(ElementKind),
    /// `coupling`.
    Coupling,
    /// `extends`.
    Extends,
    /// `without`.
    Without,
    /// `assembly`.
    Assembly,
    /// `use`.
    Use,
}

impl Decl {
    /// Every declaration, in the order diagnostics list them.
    pub fn all() -> impl Iterator<Item = Decl> {
        use Decl::*;
        [Vehicle, Param, Let, Body, Input, Output]
            .into_iter()
            .chain(ElementKind::ALL.map(Element))
            .chain([Coupling, Extends, Without, Assembly, Use])
    }

    /// The declaration `word` starts, if it is a keyword.
    pub fn from_keyword(word: &str) -> Option<Decl> {
        Decl::all().find(|d| d.keyword() == word)
    }

    /// Its keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            Decl::Vehicle => "vehicle",
            Decl::Param => "param",
            Decl::Let => "let",
            Decl::Body => "body",
            Decl::Input => "input",
            Decl::Output => "output",
            Decl::Element(kind) => kind.keyword(),
            Decl::Coupling => "coupling",
            Decl::Extends => "extends",
            Decl::Without => "without",
            Decl::Assembly => "assembly",
            Decl::Use => "use",
        }
    }

    /// Allowed at the top level only, not in an assembly.
    pub fn top_level_only(self) -> bool {
        match self {
            Decl::Vehicle
            | Decl::Param
            | Decl::Let
            | Decl::Extends
            | Decl::Without
            | Decl::Assembly => true,
            Decl::Body
            | Decl::Input
            | Decl::Output
            | Decl::Element(_)
            | Decl::Coupling
            | Decl::Use => false,
        }
    }

    /// The same declaration, every element kind counting as one.
    pub fn like(self, other: Decl) -> bool {
        self == other || matches!((self, other), (Decl::Element(_), Decl::Element(_)))
    }
}

/// `words` as "`a`, `b` or `c`" (quoted in backticks when `quoted`).
pub fn either<'a>(words: impl IntoIterator<Item = &'a str>, quoted: bool) -> String {
    let words: Vec<String> = words
        .into_iter()
        .map(|w| {
            if quoted {
                format!("`{w}`")
            } else {
                w.to_string()
            }
        })
        .collect();
    match words.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// `extends "PATH"`.
#[derive(Debug, Clone)]
pub struct Extends {
    /// The path as written, relative to the file that names it.
    pub path: String,
    /// The whole line.
    pub span: Span,
}

/// `assembly NAME(ARG, ..) { ITEMS }`.
#[derive(Debug, Clone)]
pub struct AssemblyDecl {
    /// Its name.
    pub name: Name,
    /// The arguments' names, in order, each with its default (an expression in the
    /// vehicle's scope, substituted like a value given).
    pub args: Vec<(Name, Option<Expr>)>,
    /// Bodies, inputs, elements, outputs and nested `use`s.
    pub items: Vec<Item>,
    /// From `assembly` to the closing `}`.
    pub span: Span,
}

/// `use ASSEMBLY INSTANCE(ARG = EXPR, ..)`.
#[derive(Debug, Clone)]
pub struct UseDecl {
    /// The assembly instantiated.
    pub assembly: Name,
    /// The instance's name: the prefix of its items.
    pub instance: Name,
    /// The arguments, as written: by position (no name) or by name.
    pub args: Vec<(Option<Name>, Expr)>,
    /// From `use` to the closing `)`.
    pub span: Span,
}

/// `param NAME = EXPR [unit] "doc"` (primary) or `let ...` (derived).
#[derive(Debug, Clone)]
pub struct ParamDecl {
    /// Its name.
    pub name: Name,
    /// Default value (primary) or defining expression (derived).
    pub value: Expr,
    /// `let` rather than `param`.
    pub derived: bool,
    /// The unit as written (inside the brackets) and where its brackets are.
    pub unit: Option<Name>,
    /// One-line doc.
    pub doc: Option<String>,
}

/// A key of a block and its value, with the key's span.
#[derive(Debug, Clone)]
pub struct Keyed<T> {
    /// The key's span.
    pub key: Span,
    /// The value.
    pub value: T,
}

/// A body block.
#[derive(Debug, Clone)]
pub struct BodyDecl {
    /// Its name.
    pub name: Name,
    /// Rigid or beam.
    pub kind: BodyKind,
    /// `mass = EXPR`.
    pub mass: Option<Keyed<Expr>>,
    /// `inertia = EXPR` (pitch).
    pub inertia: Option<Keyed<Expr>>,
    /// `at = EXPR` (longitudinal position of its centre).
    pub at: Option<Keyed<Expr>>,
    /// `length = EXPR` (beams).
    pub length: Option<Keyed<Expr>>,
    /// `bounce NAME`.
    pub bounce: Option<Name>,
    /// `pitch NAME`.
    pub pitch: Option<Name>,
    /// `lateral NAME`.
    pub lateral: Option<Name>,
    /// `roll NAME`.
    pub roll: Option<Name>,
    /// `yaw NAME`.
    pub yaw: Option<Name>,
    /// `roll_inertia = EXPR` (about the centre of gravity, kg m^2).
    pub roll_inertia: Option<Keyed<Expr>>,
    /// `yaw_inertia = EXPR` (kg m^2).
    pub yaw_inertia: Option<Keyed<Expr>>,
    /// `mode NAME { .. }` (beams).
    pub modes: Vec<ModeDecl>,
    /// `on INPUT` (wheelsets): the input whose rails it runs on.
    pub on: Option<Name>,
    /// The wheel-rail contact (wheelsets).
    pub contact: ContactDecl,
    /// The file and its modes (modal bodies).
    pub modal: ModalDecl,
}

/// The file of a modal body and what is taken from it: each key `Some` where written.
#[derive(Debug, Clone, Default)]
pub struct ModalDecl {
    /// `file = "PATH"`, relative to the model file, and the path's span.
    pub file: Option<Keyed<(String, Span)>>,
    /// `modes = ..`.
    pub modes: Option<Keyed<ModeSelection>>,
    /// `zeta = EXPR, ..`: one damping ratio for every mode, or one per mode.
    pub zeta: Option<Keyed<Vec<Expr>>>,
    /// `frame { .. }`.
    pub frame: Option<Keyed<FrameDecl>>,
    /// `pick = ..`, and its span.
    pub pick: Option<Keyed<(PickDecl, Span)>>,
}

/// Which of a file's modes a modal body takes.
#[derive(Debug, Clone)]
pub enum ModeSelection {
    /// `modes = 7, 8 as Tc, ..`: by the file's numbers, each with its coordinate's name.
    Listed(Vec<ModeChoice>),
    /// `modes = frequency < 25 Hz`: every elastic mode below a frequency (Hz).
    Below(f64, Span),
}

/// One mode by the file's number: `7` or `7 as NAME`.
#[derive(Debug, Clone)]
pub struct ModeChoice {
    /// The file's mode number.
    pub number: i64,
    /// Its span.
    pub span: Span,
    /// `as NAME`: its coordinate's name.
    pub name: Option<Name>,
}

/// `frame { origin = (X, Y, Z)  axes = "x y z"  scale = S }`: the file's axes and length unit
/// mapped to the body's.
#[derive(Debug, Clone, Default)]
pub struct FrameDecl {
    /// The file's point at the body's centre, in the file's axes and unit.
    pub origin: Option<Keyed<[f64; 3]>>,
    /// The file's axis along each of the body's (`"-x y -z"`), and the string's span.
    pub axes: Option<Keyed<(String, Span)>>,
    /// Metres per unit of the file's lengths.
    pub scale: Option<Keyed<(f64, Span)>>,
}

/// How the points of a modal body take their shapes from the file's nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PickDecl {
    /// `nearest TOLERANCE`: the nearest node, within the tolerance (m).
    Nearest(f64),
    /// `fit COUNT`: a linear fit over the nearest nodes.
    Fit(usize),
}

/// The wheel-rail contact of a wheelset body: each key `Some` where written.
#[derive(Debug, Clone, Default)]
pub struct ContactDecl {
    /// `radius = EXPR`: rolling radius r0 (m).
    pub radius: Option<Keyed<Expr>>,
    /// `contact_half_width = EXPR`: half the distance between the contact points l0 (m).
    pub contact_half_width: Option<Keyed<Expr>>,
    /// `conicity = EXPR`: equivalent conicity lambda.
    pub conicity: Option<Keyed<Expr>>,
    /// `f11 = EXPR`: Kalker's longitudinal creep coefficient per wheel (N).
    pub f11: Option<Keyed<Expr>>,
    /// `f22 = EXPR`: Kalker's lateral creep coefficient per wheel (N).
    pub f22: Option<Keyed<Expr>>,
    /// `lateral_gravity = EXPR`: lateral gravitational stiffness (N/m).
    pub lateral_gravity: Option<Keyed<Expr>>,
    /// `yaw_gravity = EXPR`: gravitational yaw stiffness (N m/rad).
    pub yaw_gravity: Option<Keyed<Expr>>,
}

impl ContactDecl {
    /// Every key with its slot, in the order of [`BodyKey::ALL`].
    pub fn slots(&self) -> [(BodyKey, &Option<Keyed<Expr>>); 7] {
        [
            (BodyKey::Radius, &self.radius),
            (BodyKey::ContactHalfWidth, &self.contact_half_width),
            (BodyKey::Conicity, &self.conicity),
            (BodyKey::F11, &self.f11),
            (BodyKey::F22, &self.f22),
            (BodyKey::LateralGravity, &self.lateral_gravity),
            (BodyKey::YawGravity, &self.yaw_gravity),
        ]
    }

    /// The same, mutable.
    pub fn slots_mut(&mut self) -> [(BodyKey, &mut Option<Keyed<Expr>>); 7] {
        [
            (BodyKey::Radius, &mut self.radius),
            (BodyKey::ContactHalfWidth, &mut self.contact_half_width),
            (BodyKey::Conicity, &mut self.conicity),
            (BodyKey::F11, &mut self.f11),
            (BodyKey::F22, &mut self.f22),
            (BodyKey::LateralGravity, &mut self.lateral_gravity),
            (BodyKey::YawGravity, &mut self.yaw_gravity),
        ]
    }
}

/// A bending mode of a beam.
#[derive(Debug, Clone)]
pub struct ModeDecl {
    /// The modal coordinate's name.
    pub dof: Name,
    /// `direction = vertical | lateral` (vertical when absent).
    pub direction: Option<Keyed<(Direction, Span)>>,
    /// `order = N`: 1 is the first bending mode.
    pub order: Option<Keyed<(u32, Span)>>,
    /// `frequency = EXPR` in Hz.
    pub frequency: Option<Keyed<Expr>>,
    /// `ei = EXPR` in N m^2.
    pub ei: Option<Keyed<Expr>>,
    /// `damping = EXPR` modal damping in N s/m.
    pub damping: Option<Keyed<Expr>>,
    /// `zeta = EXPR` modal damping ratio.
    pub zeta: Option<Keyed<Expr>>,
    /// `modal_mass as NAME`.
    pub modal_mass: Option<Name>,
    /// `modal_stiffness as NAME`.
    pub modal_stiffness: Option<Name>,
}

/// `input NAME at EXPR "doc"`.
#[derive(Debug, Clone)]
pub struct InputDecl {
    /// Its name.
    pub name: Name,
    /// Longitudinal position.
    pub at: Expr,
    /// Doc.
    pub doc: Option<String>,
}

/// `output NAME on BODY at EXPR "doc"`.
#[derive(Debug, Clone)]
pub struct OutputDecl {
    /// Its name.
    pub name: Name,
    /// The direction observed (`output NAME lateral on ..`; vertical when absent).
    pub direction: Option<(Direction, Span)>,
    /// The body observed.
    pub body: Name,
    /// Longitudinal position.
    pub at: Expr,
    /// `side EXPR`: lateral offset from the centre line (m, positive left).
    pub side: Option<Expr>,
    /// `height EXPR`: elevation above the body's reference line (m).
    pub height: Option<Expr>,
    /// `node N`: the node of a modal body's file that serves the point, and its span.
    pub node: Option<(i64, Span)>,
    /// Doc.
    pub doc: Option<String>,
}

/// One end of an element: a body or input, with an elevation for longitudinal links.
#[derive(Debug, Clone)]
pub struct End {
    /// Body or input name.
    pub name: Name,
    /// `at EXPR`: the end's own longitudinal position (m); the element's `at` otherwise.
    pub at: Option<Expr>,
    /// `height EXPR`: elevation above the body's reference line.
    pub height: Option<Expr>,
    /// `side EXPR`: lateral offset from the centre line (positive left).
    pub side: Option<Expr>,
    /// `node N`: the node of a modal body's file that serves the end, and its span.
    pub node: Option<(i64, Span)>,
}

/// An element block.
#[derive(Debug, Clone)]
pub struct ElementDecl {
    /// Kind.
    pub kind: ElementKind,
    /// Its name.
    pub name: Name,
    /// `between A and B`: deflection is the motion of A minus that of B.
    pub between: Option<Keyed<(End, End)>>,
    /// `at = EXPR`: longitudinal position.
    pub at: Option<Keyed<Expr>>,
    /// `stiffness = EXPR`.
    pub stiffness: Option<Keyed<Expr>>,
    /// `damping = EXPR`.
    pub damping: Option<Keyed<Expr>>,
    /// `series_stiffness = EXPR`: a spring in series with the damper.
    pub series_stiffness: Option<Keyed<Expr>>,
    /// `inertance = EXPR`: an inerter in parallel.
    pub inertance: Option<Keyed<Expr>>,
    /// `about = pitch | roll | yaw`: a rotational element's axis (pitch when absent).
    pub about: Option<Keyed<(Axis, Span)>>,
    /// `sides = EXPR`: a left and a right element at `+S` and `-S` on both ends. Composition
    /// replaces the element by the two, `NAME.left` and `NAME.right`, which keep it.
    pub sides: Option<Keyed<Expr>>,
}

/// `coupling NAME { K[q1, q2] = EXPR .. }`: entries added to M, C or K by coordinate name.
#[derive(Debug, Clone)]
pub struct CouplingDecl {
    /// Its name.
    pub name: Name,
    /// The entries, in order.
    pub entries: Vec<CouplingEntry>,
}

/// `K[ROW, COLUMN] = EXPR` (or `C`, `M`): added to that matrix's row and column.
#[derive(Debug, Clone)]
pub struct CouplingEntry {
    /// `M`, `C` or `K`, and where its letter is.
    pub matrix: Keyed<crate::matrices::MatrixKind>,
    /// The coordinate of the row (the equation the entry adds to).
    pub row: Name,
    /// The coordinate of the column (the coordinate it multiplies).
    pub col: Name,
    /// The value.
    pub value: Expr,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keywords_read_back_as_their_kinds() {
        for d in Decl::all() {
            assert_eq!(Decl::from_keyword(d.keyword()), Some(d));
        }
        for k in ElementKind::ALL {
            assert_eq!(ElementKind::from_keyword(k.keyword()), Some(k));
        }
        for k in BodyKind::ALL {
            assert_eq!(BodyKind::from_keyword(k.keyword()), Some(k));
        }
        assert_eq!(Decl::from_keyword("rigid"), None);
    }

    #[test]
    fn declarations_are_listed_in_the_order_diagnostics_give() {
        let all: Vec<&str> = Decl::all().map(Decl::keyword).collect();
        assert_eq!(
            all.join(" "),
            "vehicle param let body input output vertical lateral longitudinal rotational \
             coupling extends without assembly use"
        );
        assert_eq!(
            either(ElementKind::ALL.map(ElementKind::keyword), false),
            "vertical, lateral, longitudinal or rotational"
        );
        assert_eq!(either(["rigid", "beam"], true), "`rigid` or `beam`");
    }
}
