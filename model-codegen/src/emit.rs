//! Code emission: a checked vehicle becomes a Rust type implementing `model_runtime::Model`,
//! with fixed-size matrices assembled in straight-line code (the solver in `emit_solver`, the
//! geometry in `emit_layout`, the shared token helpers in `tokens`).

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use model_frontend::ir::ParamValue;
use model_frontend::values::Values;
use model_frontend::CheckedModel;

use crate::emit_params::Params;
use crate::tokens::{ident, literal_signed, poly_tokens, usize_lit, ShapeNames};

/// What the generated items are called and where the model file is.
pub struct EmitOptions {
    /// Visibility of the generated items, e.g. `pub`.
    pub vis: TokenStream,
    /// Name of the model type; the parameter struct is this name plus `Params`.
    pub type_name: Ident,
    /// An expression for the model file's text, normally `include_str!("/abs/path")` so that
    /// cargo rebuilds when the file changes.
    pub source: TokenStream,
}

/// Emits the model type, its parameter struct and their trait implementations.
pub fn emit(model: &CheckedModel, opts: &EmitOptions) -> TokenStream {
    let v = &model.vehicle;
    let s = &model.symbolic;
    let vis = &opts.vis;
    let ty = &opts.type_name;
    let params_ty = format_ident!("{}Params", ty);
    let (n, ni, no) = (v.dofs.len(), v.columns.len(), v.outputs.len());
    let (n_lit, ni_lit, no_lit) = (usize_lit(n), usize_lit(ni), usize_lit(no));
    let defaults = Values::defaults(v);

    let primary: Vec<_> = v.params.iter().filter(|p| !p.is_derived()).collect();
    let specs = v.params.iter().map(|p| {
        let name = &p.name;
        let unit = &p.unit;
        let doc = &p.doc;
        let default = literal_signed(defaults.get(name).unwrap_or(f64::NAN));
        let definition = match &p.value {
            ParamValue::Primary(_) => quote! { None },
            ParamValue::Derived(e) => {
                let text = e.to_string();
                quote! { Some(#text.into()) }
            }
        };
        let written = match &p.written {
            Some((value, unit)) => {
                let value = literal_signed(*value);
                quote! { Some((#value, #unit.into())) }
            }
            None => quote! { None },
        };
        quote! {
            ::model_runtime::ParamSpec {
                name: #name.into(), unit: #unit.into(), doc: #doc.into(), default: #default,
                definition: #definition, written: #written,
            },
        }
    });

    let unpack = primary.iter().map(|p| {
        let id = ident(&p.name);
        quote! { let #id = params.#id; }
    });
    let unpack: Vec<_> = unpack.collect();
    let shapes = ShapeNames::new(v, &[s]);
    let derive = v.params.iter().filter_map(|p| match &p.value {
        ParamValue::Derived(e) => {
            let id = ident(&p.name);
            let code = poly_tokens(e, &shapes);
            Some(quote! { let #id = #code; })
        }
        ParamValue::Primary(_) => None,
    });
    let derive: Vec<_> = derive.collect();
    let shape_lets: Vec<_> = shapes.lets.iter().collect();

    let assigns = crate::emit_derivative::assignments(s, &shapes);
    let derivative_fns = crate::emit_derivative::derivative_fns(model, &params_ty, (n, ni, no));

    let dof_names = v.dofs.iter().map(|d| &d.name);
    let input_names = v.columns.iter().map(|d| &d.name);
    let channels = v.columns.iter().map(|c| {
        let c = format_ident!("{}", format!("{:?}", c.channel));
        quote!(::model_runtime::Channel::#c)
    });
    let directions = v.outputs.iter().map(|o| {
        let d = format_ident!("{}", format!("{:?}", o.direction));
        quote!(::model_runtime::Direction::#d)
    });
    let output_names = v.outputs.iter().map(|d| &d.name);
    let wheelset_names = v.wheelsets.iter().map(|w| &v.bodies[w.body].name);
    let vname = &v.name;
    let vdoc = &v.doc;
    let symbolic = model.symbolic_text();
    let source = &opts.source;
    let type_doc = format!("{vdoc}\n\nCompiled from the vehicle file `{vname}`: {n} coordinates, {ni} inputs, {no} outputs.");
    let shape_fns = shapes.functions();
    let layout = crate::emit_layout::layout_tokens(v, &shapes);
    let solver = crate::emit_solver::output_receptance_body(s);

    let params_items = crate::emit_params::params_items(&Params {
        vehicle: v,
        shapes: &shapes,
        defaults: &defaults,
        vis,
        ty,
        params_ty: &params_ty,
        unpack: &unpack,
        derive: &derive,
    });

    quote! {
        #[doc = #type_doc]
        #[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
        #vis struct #ty;

        #params_items

        impl #ty {
            #(#shape_fns)*

            /// The matrices at `params`, in straight-line code.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn assemble(params: &#params_ty) -> ::model_runtime::FixedSystem<#n_lit, #ni_lit, #no_lit> {
                #(#unpack)*
                #(#derive)*
                #(#shape_lets)*
                let mut sys = ::model_runtime::FixedSystem::<#n_lit, #ni_lit, #no_lit>::zeros();
                #(#assigns)*
                sys
            }

            /// Output receptances of `sys` at `w` (rad/s), row-major (outputs x inputs), by the
            /// elimination planned for this vehicle's sparsity; false when singular.
            #[allow(unused_mut, unused_variables, clippy::all)]
            pub fn output_receptance(
                sys: &::model_runtime::FixedSystem<#n_lit, #ni_lit, #no_lit>,
                w: f64,
                out: &mut [::model_runtime::num_complex::Complex64],
            ) -> bool {
                #solver
            }

            #derivative_fns

            /// Why `name` is no primary parameter: the parameter struct's own error for it
            /// (unknown, derived from the ones named, or pinned at its default).
            fn not_primary(name: &str) -> ::model_runtime::ParamError {
                let mut probe = <#params_ty as ::core::default::Default>::default();
                ::model_runtime::ParamSet::set(&mut probe, name, f64::MAX)
                    .err()
                    .unwrap_or_else(|| ::model_runtime::ParamError::Unknown {
                        name: name.into(),
                        valid: ::std::vec::Vec::new(),
                    })
            }

            /// The matrices at `params` with the generated output solver.
            pub fn system(params: &#params_ty) -> ::model_runtime::CompiledSystem<#n_lit, #ni_lit, #no_lit> {
                ::model_runtime::CompiledSystem {
                    system: Self::assemble(params),
                    solver: Self::output_receptance,
                }
            }

            /// The geometry at `params`: bodies, outputs, element stiffnesses.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn layout_at(params: &#params_ty) -> ::model_runtime::Layout {
                #(#unpack)*
                #(#derive)*
                #(#shape_lets)*
                #layout
            }
        }

        impl ::model_runtime::Model for #ty {
            fn info(&self) -> &::model_runtime::ModelInfo {
                static INFO: ::std::sync::OnceLock<::model_runtime::ModelInfo> = ::std::sync::OnceLock::new();
                INFO.get_or_init(|| ::model_runtime::ModelInfo {
                    name: #vname.into(),
                    doc: #vdoc.into(),
                    dofs: [#(#dof_names),*].map(String::from).to_vec(),
                    inputs: [#(#input_names),*].map(String::from).to_vec(),
                    channels: vec![#(#channels),*],
                    outputs: [#(#output_names),*].map(String::from).to_vec(),
                    directions: vec![#(#directions),*],
                    wheelsets: vec![#(String::from(#wheelset_names)),*],
                    params: vec![#(#specs)*],
                    symbolic: #symbolic.into(),
                    source: #source.into(),
                })
            }

            fn build(
                &self,
                overrides: &[(&str, f64)],
            ) -> ::core::result::Result<::std::boxed::Box<dyn ::model_runtime::LinearSystem>, ::model_runtime::ParamError> {
                let params = <#params_ty as ::model_runtime::ParamSet>::from_overrides(overrides)?;
                Ok(::std::boxed::Box::new(Self::system(&params)))
            }

            fn layout(
                &self,
                overrides: &[(&str, f64)],
            ) -> ::core::result::Result<::model_runtime::Layout, ::model_runtime::ParamError> {
                let params = <#params_ty as ::model_runtime::ParamSet>::from_overrides(overrides)?;
                Ok(Self::layout_at(&params))
            }

            fn derivative(
                &self,
                overrides: &[(&str, f64)],
                param: &str,
            ) -> ::core::result::Result<::model_runtime::DynSystem, ::model_runtime::ParamError> {
                let params = <#params_ty as ::model_runtime::ParamSet>::from_overrides(overrides)?;
                match Self::derivative_at(&params, param) {
                    Some(d) => Ok(d),
                    None => Err(Self::not_primary(param)),
                }
            }

            fn symbolic_derivative(
                &self,
                param: &str,
            ) -> ::core::result::Result<::std::string::String, ::model_runtime::ParamError> {
                Self::symbolic_derivative_text(param)
                    .map(::std::string::String::from)
                    .ok_or_else(|| Self::not_primary(param))
            }
        }
    }
}
