//! The keys of `{ KEY = VALUE .. }` blocks: one enum per block, its words in one place.

/// The keys of a `{ KEY = VALUE .. }` block, each an enum variant written as one word.
pub trait Key: Copy + 'static {
    /// Every key, in the order diagnostics list them.
    const ALL: &'static [Self];
    /// The key as written.
    fn keyword(self) -> &'static str;
    /// The key `word` is.
    fn from_keyword(word: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.keyword() == word)
    }
}

/// Declares a block's keys: an enum and its [`Key`] impl.
macro_rules! keys {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $variant:ident = $text:literal,)* }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum $name {
            $($(#[$vdoc])* $variant,)*
        }

        impl Key for $name {
            const ALL: &'static [Self] = &[$($name::$variant,)*];

            fn keyword(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)*
                }
            }
        }
    };
}

keys! {
    /// A key of a body block ([`BodyDecl`]).
    BodyKey {
        /// `mass = EXPR`.
        Mass = "mass",
        /// `inertia = EXPR`.
        Inertia = "inertia",
        /// `at = EXPR`.
        At = "at",
        /// `length = EXPR`.
        Length = "length",
        /// `bounce NAME`.
        Bounce = "bounce",
        /// `pitch NAME`.
        Pitch = "pitch",
        /// `lateral NAME`.
        Lateral = "lateral",
        /// `roll NAME`.
        Roll = "roll",
        /// `yaw NAME`.
        Yaw = "yaw",
        /// `roll_inertia = EXPR`.
        RollInertia = "roll_inertia",
        /// `yaw_inertia = EXPR`.
        YawInertia = "yaw_inertia",
        /// `mode NAME { .. }`.
        Mode = "mode",
        /// `on INPUT` (wheelsets).
        On = "on",
        /// `radius = EXPR` (wheelsets).
        Radius = "radius",
        /// `contact_half_width = EXPR` (wheelsets).
        ContactHalfWidth = "contact_half_width",
        /// `conicity = EXPR` (wheelsets).
        Conicity = "conicity",
        /// `f11 = EXPR` (wheelsets).
        F11 = "f11",
        /// `f22 = EXPR` (wheelsets).
        F22 = "f22",
        /// `lateral_gravity = EXPR` (wheelsets).
        LateralGravity = "lateral_gravity",
        /// `yaw_gravity = EXPR` (wheelsets).
        YawGravity = "yaw_gravity",
        /// `file = "PATH"` (modal bodies).
        File = "file",
        /// `modes = N [as NAME], ..` or `modes = frequency < F Hz` (modal bodies).
        Modes = "modes",
        /// `zeta = EXPR, ..` (modal bodies).
        Zeta = "zeta",
        /// `frame { .. }` (modal bodies).
        Frame = "frame",
        /// `pick = nearest TOLERANCE | fit COUNT` (modal bodies).
        Pick = "pick",
    }
}

keys! {
    /// A key of a modal body's `frame { .. }` ([`FrameDecl`]).
    FrameKey {
        /// `origin = (X, Y, Z)`.
        Origin = "origin",
        /// `axes = "x y z"`.
        Axes = "axes",
        /// `scale = NUMBER`.
        Scale = "scale",
    }
}

keys! {
    /// A key of a mode block ([`ModeDecl`]).
    ModeKey {
        /// `direction = vertical | lateral`.
        Direction = "direction",
        /// `order = N`.
        Order = "order",
        /// `frequency = EXPR`.
        Frequency = "frequency",
        /// `ei = EXPR`.
        Ei = "ei",
        /// `damping = EXPR`.
        Damping = "damping",
        /// `zeta = EXPR`.
        Zeta = "zeta",
        /// `modal_mass as NAME`.
        ModalMass = "modal_mass",
        /// `modal_stiffness as NAME`.
        ModalStiffness = "modal_stiffness",
    }
}

keys! {
    /// A key of an element block ([`ElementDecl`]).
    ElementKey {
        /// `between A and B`.
        Between = "between",
        /// `at = EXPR`.
        At = "at",
        /// `stiffness = EXPR`.
        Stiffness = "stiffness",
        /// `damping = EXPR`.
        Damping = "damping",
        /// `series_stiffness = EXPR`.
        SeriesStiffness = "series_stiffness",
        /// `inertance = EXPR`.
        Inertance = "inertance",
        /// `about = pitch | roll | yaw` (rotational elements).
        About = "about",
        /// `sides = EXPR`: a left and a right element.
        Sides = "sides",
    }
}

keys! {
    /// The matrix of an entry of a coupling block ([`CouplingDecl`]).
    CouplingKey {
        /// `K[ROW, COLUMN] = EXPR`.
        K = "K",
        /// `C[ROW, COLUMN] = EXPR`.
        C = "C",
        /// `M[ROW, COLUMN] = EXPR`.
        M = "M",
    }
}
