//! railvib's vehicle-model front end: the DSL's lexer, parser, composition (`extends`,
//! assemblies and their instances, flattened before names are resolved), resolution, IR,
//! symbolic assembly, beam modes, parameter values and diagnostics (over a source map of every
//! file read). Shared by the code generator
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
pub mod codes;
pub mod compose;
pub mod derivative;
pub mod diagnostic;
pub mod elimination;
pub mod ir;
pub mod layout;
pub mod lexer;
pub mod matrices;
pub mod modal;
pub mod parser;
pub mod poly;
pub mod read;
pub mod resolve;
pub mod source;
pub mod suggest;
pub mod tape;
pub mod units;
pub mod values;
mod warnings;

use std::collections::HashMap;

pub use assemble::{SymMatrix, SymbolicSystem};
pub use codes::{Code, Severity};
pub use compose::{Composed, FsLoader, Loader, MemoryLoader};
pub use diagnostic::{Diagnostic, Diagnostics, Label, Place, Span, Style};
pub use ir::{Channel, Vehicle};
pub use layout::{Extent, Layout};
pub use matrices::{Axis, MatrixKind};
pub use read::{read_file, read_file_at_most, read_text, read_text_at_most, ReadError};
pub use source::SourceMap;
pub use values::{ValueError, Values};

/// A checked vehicle, its symbolic equations of motion and its warnings.
#[derive(Debug, Clone)]
pub struct CheckedModel {
    /// The checked model.
    pub vehicle: Vehicle,
    /// Its symbolic matrices.
    pub symbolic: SymbolicSystem,
    /// What is valid but likely unintended (`W` codes, severity [`Severity::Warning`]), in
    /// source order, over the files read: rendered like errors, and none of them changes a
    /// result. A model with errors has no warnings: they are looked for after a successful
    /// check only.
    pub warnings: Diagnostics,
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

/// The most coordinates a model may have (bodies' bounce, pitch and bending coordinates and
/// the dampers' internal ones): the matrices are dense and the eigenproblem costs N^3, and
/// every analysis of a model at the limit takes seconds.
pub const MAX_COORDINATES: usize = 256;

/// The most elements a model may have: each has a deflection row over every coordinate, so
/// that a model at both limits takes about 100 MB and a second to check.
pub const MAX_ELEMENTS: usize = 10_000;

/// The text of a vehicle file read as bytes, a byte-order mark at its start skipped: UTF-8,
/// or a diagnostic at the first bad byte (`invalid UTF-8 (byte 0xE4)`, with its line and
/// column).
pub fn decode<'b>(file_name: &str, bytes: &'b [u8]) -> Result<&'b str, Diagnostics> {
    let bytes = bytes.strip_prefix("\u{FEFF}".as_bytes()).unwrap_or(bytes);
    std::str::from_utf8(bytes).map_err(|e| {
        let at = e.valid_up_to();
        let error = Diagnostic::error(
            Code::InvalidUtf8,
            Span {
                start: at,
                end: at + 1,
            },
            format!("invalid UTF-8 (byte 0x{:02X})", bytes[at]),
        )
        .with_help("vehicle files are UTF-8 text: save the file as UTF-8");
        let text = String::from_utf8_lossy(&bytes[..at]).into_owned()
            + &String::from_utf8_lossy(&bytes[at..]);
        Diagnostics::single(file_name, &text, vec![error])
    })
}

/// Parses and checks a vehicle file; `file_name` is used in messages, and the files it
/// extends are read relative to it. All errors of the model are returned together.
pub fn check(file_name: &str, text: &str) -> Result<CheckedModel, Diagnostics> {
    check_with(file_name, text, &mut FsLoader::new(""))
}

/// [`check`] with the base files read by `loader`.
pub fn check_with(
    file_name: &str,
    text: &str,
    loader: &mut dyn Loader,
) -> Result<CheckedModel, Diagnostics> {
    let (composed, errors) = composed(file_name, text, loader);
    finish(composed, errors, loader)
}

/// The model flattened into plain declarations (`railvib expand`), as text that checks and
/// computes exactly like the original; the model is checked first.
pub fn expand(file_name: &str, text: &str, loader: &mut dyn Loader) -> Result<String, Diagnostics> {
    expand_checked(file_name, text, loader).map(|(text, _)| text)
}

/// [`expand`], with the model checked (and its warnings).
pub fn expand_checked(
    file_name: &str,
    text: &str,
    loader: &mut dyn Loader,
) -> Result<(String, CheckedModel), Diagnostics> {
    let (composed, errors) = composed(file_name, text, loader);
    let header = format!(
        "{file_name}, expanded by `railvib expand`: no `extends`, `assembly` or `use` left.\nFiles: {}",
        composed
            .sources
            .files()
            .iter()
            .map(|f| f.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let mut flat = composed.file.clone();
    modal::files::from_root(&mut flat, &composed.sources, file_name);
    let text = compose::print(&flat, &header);
    finish(composed, errors, loader).map(|m| (text, m))
}

/// Composes a model, with the errors of composition (syntax, sizes, `extends`, instances).
fn composed(file_name: &str, text: &str, loader: &mut dyn Loader) -> (Composed, Vec<Diagnostic>) {
    let mut errors = Vec::new();
    let composed = compose::compose(file_name, text, loader, &mut errors);
    (composed, errors)
}

/// Resolves a composed model. Names are resolved only when composition found no error, so
/// that a declaration that failed to parse does not cascade into "unknown name" errors.
fn finish(
    composed: Composed,
    mut errors: Vec<Diagnostic>,
    loader: &mut dyn Loader,
) -> Result<CheckedModel, Diagnostics> {
    let vehicle = if errors.is_empty() {
        let modal = modal::files::load(&composed.file, &composed.sources, loader);
        resolve::resolve(&composed.sources, &composed.file, &modal, &mut errors)
    } else {
        None
    };
    match vehicle {
        Some(vehicle) if errors.is_empty() => {
            let symbolic = assemble::assemble(&vehicle);
            let found = warnings::find(&warnings::Model {
                file: &composed.file,
                vehicle: &vehicle,
                sources: &composed.sources,
                overrides: &composed.overrides,
            });
            Ok(CheckedModel {
                vehicle,
                symbolic,
                warnings: Diagnostics {
                    sources: composed.sources,
                    errors: found,
                },
            })
        }
        _ => {
            let mut errors = merge_repeated(&composed.sources, errors);
            errors.sort_by_key(|d| d.span.start);
            Err(Diagnostics {
                sources: composed.sources,
                errors,
            })
        }
    }
}

/// One diagnostic per mistake: those of one code and message at one place of the text (in
/// an assembly, once per instance and per use of an argument) become the first, which then,
/// if they were in several instances, stands at the definition with a note naming them.
fn merge_repeated(sources: &SourceMap, errors: Vec<Diagnostic>) -> Vec<Diagnostic> {
    let mut first: HashMap<(Code, String, usize, usize), usize> = HashMap::new();
    let mut merged: Vec<(Diagnostic, Vec<(String, String)>)> = Vec::new();
    for d in errors {
        let start = sources.unshifted(d.span.start);
        let key = (
            d.code,
            d.message.clone(),
            start,
            d.span.end.saturating_sub(d.span.start),
        );
        let instance = sources.locate(d.span.start).and_then(|l| {
            l.chain
                .last()
                .map(|f| (f.instance.clone(), f.assembly.clone()))
        });
        let at = *first.entry(key).or_insert_with(|| {
            merged.push((d, Vec::new()));
            merged.len() - 1
        });
        let instances = &mut merged[at].1;
        if let Some(i) = instance.filter(|i| !instances.contains(i)) {
            instances.push(i);
        }
    }
    merged
        .into_iter()
        .map(|(mut d, instances)| {
            if instances.len() > 1 {
                let start = sources.unshifted(d.span.start);
                d.span = Span::new(start, start + d.span.end.saturating_sub(d.span.start));
                let names: Vec<String> = instances.iter().map(|(i, _)| format!("`{i}`")).collect();
                d.notes.push(format!(
                    "in instances {} of `{}`",
                    names.join(", "),
                    instances[0].1
                ));
            }
            d
        })
        .collect()
}
