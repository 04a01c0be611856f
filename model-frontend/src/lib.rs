//! railvib's vehicle-model front end: the DSL's lexer, parser, resolution, IR, symbolic
//! assembly, beam modes, parameter values and diagnostics. Shared by the code generator
//! (`model-codegen`, behind the `vehicle!` macro) and the runtime (for files loaded at run
//! time); it has no proc-macro dependencies.
//!
//! ```
//! let src = r#"
//!     vehicle quarter "a single mass on a spring"
//!     param m = 1000 [kg] "mass"
//!     param k = 4e4 [N/m] "stiffness"
//!     body car: rigid { mass = m bounce z }
//!     input w at 0
//!     vertical spring { between car and w at = 0 stiffness = k }
//!     output top on car at 0
//! "#;
//! let model = model_frontend::check("quarter.rv", src).unwrap();
//! assert_eq!(model.symbolic.k.get(0, 0).to_string(), "k");
//! ```

pub mod assemble;
pub mod ast;
pub mod beam;
pub mod diagnostic;
pub mod ir;
pub mod layout;
pub mod lexer;
pub mod matrices;
pub mod parser;
pub mod poly;
pub mod resolve;
pub mod values;

pub use assemble::{SymMatrix, SymbolicSystem};
pub use diagnostic::{Diagnostic, Diagnostics, Span};
pub use ir::Vehicle;
pub use layout::{Extent, Layout};
pub use matrices::{Axis, MatrixKind};
pub use values::{ValueError, Values};

/// A checked vehicle and its symbolic equations of motion.
#[derive(Debug, Clone)]
pub struct CheckedModel {
    /// The checked model.
    pub vehicle: Vehicle,
    /// Its symbolic matrices.
    pub symbolic: SymbolicSystem,
}

impl CheckedModel {
    /// The symbolic matrices as readable text.
    pub fn symbolic_text(&self) -> String {
        assemble::symbolic_text(&self.vehicle, &self.symbolic)
    }

    /// The numeric matrices at `values`, `{:.6e}`.
    pub fn numeric_text(&self, values: &Values) -> String {
        assemble::numeric_text(&self.symbolic, values)
    }

    /// The parameter values at the file's defaults.
    pub fn defaults(&self) -> Values<'_> {
        Values::defaults(&self.vehicle)
    }
}

/// The largest vehicle file accepted (bytes).
pub const MAX_FILE_BYTES: usize = 1 << 20;

/// The text of a vehicle file read as bytes: UTF-8, or a diagnostic at the first bad byte
/// (`invalid UTF-8 (byte 0xE4)`, with its line and column).
pub fn decode<'b>(file_name: &str, bytes: &'b [u8]) -> Result<&'b str, Diagnostics> {
    std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        let error = Diagnostic::error(
            Span {
                start: at,
                end: at + 1,
            },
            format!("invalid UTF-8 (byte 0x{:02X})", bytes[at]),
        )
        .with_help("vehicle files are UTF-8 text: save the file as UTF-8");
        Diagnostics {
            file: file_name.to_string(),
            text: String::from_utf8_lossy(&bytes[..at]).into_owned()
                + &String::from_utf8_lossy(&bytes[at..]),
            errors: vec![error],
        }
    })
}

/// Parses and checks a vehicle file; `file_name` is used in messages. All errors of the file
/// are returned together.
pub fn check(file_name: &str, text: &str) -> Result<CheckedModel, Diagnostics> {
    let mut errors = Vec::new();
    if text.len() > MAX_FILE_BYTES {
        errors.push(
            Diagnostic::error(
                Span { start: 0, end: 0 },
                format!(
                    "the file is {} bytes; vehicle files may be at most {MAX_FILE_BYTES}",
                    text.len()
                ),
            )
            .with_help("a vehicle file is a few kilobytes: is this the right file?"),
        );
        return Err(Diagnostics {
            file: file_name.to_string(),
            text: String::new(),
            errors,
        });
    }
    let file = parser::parse(text, &mut errors);
    // Names are resolved only in a syntactically valid file, so that a declaration that failed
    // to parse does not cascade into "unknown name" errors.
    let vehicle = if errors.is_empty() {
        resolve::resolve(text, &file, &mut errors)
    } else {
        None
    };
    match vehicle {
        Some(vehicle) if errors.is_empty() => {
            let symbolic = assemble::assemble(&vehicle);
            Ok(CheckedModel { vehicle, symbolic })
        }
        _ => {
            errors.sort_by_key(|d| d.span.start);
            Err(Diagnostics {
                file: file_name.to_string(),
                text: text.to_string(),
                errors,
            })
        }
    }
}
