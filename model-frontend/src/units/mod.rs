//! Units and dimensions: the text in `[..]` after a parameter parsed to a factor to SI and a
//! dimension ([`parse`]), and the dimensions' algebra ([`Dim`]). The resolver infers every
//! expression's dimension from these and checks it against what each property needs.

mod dim;
mod infer;
mod parse;

pub use dim::Dim;
pub use infer::{solve, Equation, Form, Solution};
pub use parse::{parse, Unit, UnitError};
