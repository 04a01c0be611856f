//! The `vehicle!` macro: compiles a vehicle DSL file into a fixed-size `model_runtime::Model`.
//! A thin shell: reading the file and reporting errors here, everything else in
//! `model-frontend` (parse, check, assemble) and `model-codegen` (emit).

use std::path::{Path, PathBuf};

use proc_macro::TokenStream;
use quote::{quote, quote_spanned};
use syn::parse::{Parse, ParseStream};
use syn::{Ident, LitStr, Token, Visibility};

/// `vehicle!(pub Rigid = "models/rigid.rv");`
///
/// Reads the file (relative to the crate's `CARGO_MANIFEST_DIR`; absolute paths are refused)
/// and the files it extends (relative to it), checks it and generates `Rigid` (implementing
/// `model_runtime::Model`) and `RigidParams`; every file read is an `include_str!`, so cargo
/// rebuilds when any changes.
/// Every error of the file becomes a `compile_error!` quoting `file:line:col`.
#[proc_macro]
pub fn vehicle(input: TokenStream) -> TokenStream {
    let call = syn::parse_macro_input!(input as Call);
    expand(&call).into()
}

struct Call {
    vis: Visibility,
    name: Ident,
    path: LitStr,
}

impl Parse for Call {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let vis = input.parse()?;
        let name = input.parse()?;
        input.parse::<Token![=]>()?;
        let path = input.parse()?;
        let _ = input.parse::<Option<Token![;]>>()?;
        Ok(Call { vis, name, path })
    }
}

/// Where the file is looked up: `RAILVIB_MANIFEST_DIR` (set by the trybuild tests, whose
/// crates live under `target/`) or else `CARGO_MANIFEST_DIR`.
fn manifest_dir() -> PathBuf {
    std::env::var_os("RAILVIB_MANIFEST_DIR")
        .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR"))
        .map_or_else(|| PathBuf::from("."), PathBuf::from)
}

fn expand(call: &Call) -> proc_macro2::TokenStream {
    let rel = call.path.value();
    let span = call.path.span();
    let vis = &call.vis;
    let name = &call.name;
    // Emitted beside any error so that uses of the type do not cascade into more errors.
    let fallback = quote! { #vis struct #name; };
    let fail = |msg: String| quote_spanned! {span=> ::core::compile_error!(#msg); #fallback };
    if Path::new(&rel).is_absolute() {
        return fail(format!(
            "absolute model path `{rel}` refused: give a path relative to the crate's Cargo.toml"
        ));
    }
    let full = manifest_dir().join(&rel);
    let text = match std::fs::read_to_string(&full) {
        Ok(t) => t,
        Err(e) => return fail(format!("cannot read model file `{}`: {e}", full.display())),
    };
    let mut loader = model_frontend::FsLoader::new(manifest_dir());
    match model_frontend::check_with(&rel, &text, &mut loader) {
        // `model.warnings` are dropped: a proc macro cannot emit a warning on stable Rust
        // (`proc_macro::Diagnostic` is unstable), and `compile_error!` would refuse the
        // model. `railvib check` shows them.
        Ok(model) => {
            let abs = full.to_string_lossy().into_owned();
            let opts = model_codegen::EmitOptions {
                vis: quote! { #vis },
                type_name: name.clone(),
                source: quote! { ::core::include_str!(#abs) },
            };
            let code = model_codegen::emit(&model, &opts);
            // Every base file too, so that cargo rebuilds when any of them changes.
            let bases = loader.read().iter().map(|p| {
                let p = p.to_string_lossy().into_owned();
                quote! { const _: &str = ::core::include_str!(#p); }
            });
            quote! { #code #(#bases)* }
        }
        Err(diags) => {
            let errors = diags.errors.iter().map(|d| {
                let msg = diags.render_short(d);
                quote_spanned! {span=> ::core::compile_error!(#msg); }
            });
            quote! { #(#errors)* #fallback }
        }
    }
}
