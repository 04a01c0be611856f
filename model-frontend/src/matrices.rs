//! The seven matrices of `M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u)`, `y = O q`: their
//! names, order and what their rows and columns are, defined once for every crate.

/// One of the system matrices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MatrixKind {
    /// Mass (coordinates x coordinates), symmetric.
    M,
    /// Damping (coordinates x coordinates), symmetric.
    C,
    /// Stiffness (coordinates x coordinates), symmetric.
    K,
    /// Stiffness coupling to the inputs (coordinates x inputs).
    Ku,
    /// Damping coupling to the inputs (coordinates x inputs).
    Cu,
    /// Inertance coupling to the inputs (coordinates x inputs): inerters with a track end.
    Mu,
    /// Output rows (outputs x coordinates).
    O,
}

/// What the rows or the columns of a matrix stand for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// The vehicle's coordinates.
    Coordinates,
    /// The wheelset inputs.
    Inputs,
    /// The output points.
    Outputs,
}

impl MatrixKind {
    /// Every matrix, in the order M, C, K, Ku, Cu, Mu, O.
    pub const ALL: [MatrixKind; 7] = [
        MatrixKind::M,
        MatrixKind::C,
        MatrixKind::K,
        MatrixKind::Ku,
        MatrixKind::Cu,
        MatrixKind::Mu,
        MatrixKind::O,
    ];

    /// Its name as printed: `M`, `C`, `K`, `Ku`, `Cu`, `Mu`, `O`.
    pub fn name(self) -> &'static str {
        match self {
            MatrixKind::M => "M",
            MatrixKind::C => "C",
            MatrixKind::K => "K",
            MatrixKind::Ku => "Ku",
            MatrixKind::Cu => "Cu",
            MatrixKind::Mu => "Mu",
            MatrixKind::O => "O",
        }
    }

    /// The name of its field in the system structs: `m`, `c`, `k`, `ku`, `cu`, `mu`, `out`.
    pub fn field(self) -> &'static str {
        match self {
            MatrixKind::O => "out",
            MatrixKind::Ku => "ku",
            MatrixKind::Cu => "cu",
            MatrixKind::Mu => "mu",
            MatrixKind::M => "m",
            MatrixKind::C => "c",
            MatrixKind::K => "k",
        }
    }

    /// What its rows and its columns stand for.
    pub fn axes(self) -> (Axis, Axis) {
        match self {
            MatrixKind::M | MatrixKind::C | MatrixKind::K => (Axis::Coordinates, Axis::Coordinates),
            MatrixKind::Ku | MatrixKind::Cu | MatrixKind::Mu => (Axis::Coordinates, Axis::Inputs),
            MatrixKind::O => (Axis::Outputs, Axis::Coordinates),
        }
    }

    /// True for M, C and K.
    pub fn is_symmetric(self) -> bool {
        matches!(self, MatrixKind::M | MatrixKind::C | MatrixKind::K)
    }

    /// Its row and column labels, picked from the three label lists.
    pub fn labels<'a, T>(
        self,
        coordinates: &'a [T],
        inputs: &'a [T],
        outputs: &'a [T],
    ) -> (&'a [T], &'a [T]) {
        let pick = |axis| match axis {
            Axis::Coordinates => coordinates,
            Axis::Inputs => inputs,
            Axis::Outputs => outputs,
        };
        let (rows, cols) = self.axes();
        (pick(rows), pick(cols))
    }
}

impl std::fmt::Display for MatrixKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
