//! What an error or warning code of the DSL means, with an erroneous example and its
//! correction (as `rustc --explain`), or the list of codes: `railvib explain [CODE]` and
//! Python's `railvib.explain(code)`. The explanations are model-frontend's ([`Code`]).

use std::fmt::Write as _;

use model_frontend::{Code, Severity};

use super::Error;

/// The explanation of `code` (as printed in `error[E0015]` or `warning[W0001]`; leading
/// zeros, and an error's `E`, may be left out), or without one every code with its title, one
/// a line. A code that is none is a usage error saying which codes there are.
pub fn explain(code: Option<&str>) -> Result<String, Error> {
    let Some(asked) = code else {
        let mut list = String::new();
        for c in Code::ALL {
            let _ = writeln!(list, "{c}  {}", c.title());
        }
        return Ok(list);
    };
    let range = |s: Severity| {
        let codes: Vec<Code> = Code::of(s).collect();
        format!("{} to {}", codes[0], codes[codes.len() - 1])
    };
    let code = Code::parse(asked).ok_or_else(|| {
        Error::usage(format!(
            "no code `{asked}`: codes are {} and {} (`railvib explain` lists them)",
            range(Severity::Error),
            range(Severity::Warning)
        ))
    })?;
    Ok(code.explanation().to_string())
}
