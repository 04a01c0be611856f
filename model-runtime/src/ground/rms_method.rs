//! [`RmsMethod`]: the RMS method a request names, here below the analyses so that their
//! errors can name it too.

/// Which RMS method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RmsMethod {
    /// Exact (residues) where the spectrum is rational, the band is the whole axis and the
    /// pole-residue form passed its self-check; adaptive quadrature otherwise.
    #[default]
    Auto,
    /// Adaptive quadrature of the full matrices' receptances: the reference.
    Quadrature,
    /// Adaptive quadrature of the pole-residue receptances.
    Modal,
    /// Sum of residues (rational spectra, whole axis); an error where the pole-residue form
    /// cannot be trusted.
    Exact,
}

impl RmsMethod {
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            RmsMethod::Auto => "auto",
            RmsMethod::Quadrature => "quadrature",
            RmsMethod::Modal => "modal",
            RmsMethod::Exact => "exact",
        }
    }
}
