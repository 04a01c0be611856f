//! Code emission: a checked vehicle becomes a Rust type implementing `model_runtime::Model`,
//! with fixed-size matrices assembled in straight-line code (the solver in `emit_solver`, the
//! geometry in `emit_layout`).

use std::collections::{BTreeMap, HashMap};

use proc_macro2::{Ident, Literal, Span as PmSpan, TokenStream};
use quote::{format_ident, quote};

use model_frontend::ir::{ParamValue, Vehicle};
use model_frontend::poly::{Atom, Monomial, Poly};
use model_frontend::values::Values;
use model_frontend::CheckedModel;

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
    let (n, ni, no) = (v.dofs.len(), v.inputs.len(), v.outputs.len());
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
    let input_names = v.inputs.iter().map(|d| &d.name);
    let output_names = v.outputs.iter().map(|d| &d.name);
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
            /// (unknown, or derived from the ones named).
            fn not_primary(name: &str) -> ::model_runtime::ParamError {
                let mut probe = <#params_ty as ::core::default::Default>::default();
                ::model_runtime::ParamSet::set(&mut probe, name, 1.0)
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
                    outputs: [#(#output_names),*].map(String::from).to_vec(),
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

/// What the parameter struct's code is made from.
pub(crate) struct Params<'a> {
    pub vehicle: &'a Vehicle,
    pub shapes: &'a ShapeNames<'a>,
    pub defaults: &'a Values<'a>,
    pub vis: &'a TokenStream,
    pub ty: &'a Ident,
    pub params_ty: &'a Ident,
    /// `let NAME = params.NAME;` for each primary parameter.
    pub unpack: &'a [TokenStream],
    /// `let NAME = EXPR;` for each derived parameter, in dependency order.
    pub derive: &'a [TokenStream],
}

/// The mode-shape values used by the matrices, bound once to local variables.
pub(crate) struct ShapeNames<'v> {
    vehicle: &'v Vehicle,
    locals: BTreeMap<Atom, Ident>,
    pub(crate) lets: Vec<TokenStream>,
}

impl<'v> ShapeNames<'v> {
    pub(crate) fn new(v: &'v Vehicle, systems: &[&model_frontend::SymbolicSystem]) -> Self {
        let mut atoms = Vec::new();
        for s in systems {
            for (_, mat) in s.named() {
                for p in &mat.data {
                    p.atoms(&mut atoms);
                }
            }
        }
        let mut me = ShapeNames {
            vehicle: v,
            locals: BTreeMap::new(),
            lets: Vec::new(),
        };
        let mut count: HashMap<(String, u8), usize> = HashMap::new();
        for a in atoms {
            if let Atom::Shape { mode, deriv, xi } = &a {
                let k = count.entry((mode.clone(), *deriv)).or_insert(0);
                let prefix = match deriv {
                    0 => "x".to_string(),
                    1 => "dx".to_string(),
                    k => format!("d{k}x"),
                };
                let local = format_ident!("{}_{}_{}", prefix, rust_name(&mode.to_lowercase()), *k);
                *k += 1;
                let call = shape_call(&me, mode, *deriv, xi);
                me.lets.push(quote! { let #local = #call; });
                me.locals.insert(a.clone(), local);
            }
        }
        me
    }

    /// `shape_<dof>` and `slope_<dof>` for each mode: the eigenfunction with its constants.
    fn functions(&self) -> Vec<TokenStream> {
        let mut out = Vec::new();
        for m in &self.vehicle.modes {
            let sh = &m.shape;
            let lambda = literal(sh.lambda);
            let g = literal_signed(sh.g);
            let omg = literal_signed(sh.one_minus_g);
            let opg = literal_signed(sh.one_plus_g);
            let x = shape_fn(&m.dof, 0);
            let dx = shape_fn(&m.dof, 1);
            let doc_x = format!(
                "Mode shape X of `{}` (free-free beam mode {}) at `xi` from the beam centre: \
                 sin u + sinh u - g (cos u + cosh u), u = bL (xi/L + 1/2), written without the \
                 cancellation of sinh u - g cosh u.",
                m.dof, sh.order
            );
            let doc_dx = format!("Slope dX/dxi (1/m) of the mode shape of `{}`.", m.dof);
            let dk = shape_fn(&m.dof, 2);
            let doc_dk = format!(
                "The k-th derivative d^k X/dxi^k (1/m^k) of the mode shape of `{}` (in the \
                 derivatives of the matrices with respect to positions and lengths).",
                m.dof
            );
            out.push(quote! {
                #[doc = #doc_x]
                #[allow(dead_code)]
                fn #x(xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    u.sin() - #g * u.cos() + 0.5 * (#omg * u.exp() - #opg * (-u).exp())
                }
                #[doc = #doc_dx]
                #[allow(dead_code)]
                fn #dx(xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    #lambda / length * (u.cos() + #g * u.sin() + 0.5 * (#omg * u.exp() + #opg * (-u).exp()))
                }
                #[doc = #doc_dk]
                #[allow(dead_code)]
                fn #dk(k: i32, xi: f64, length: f64) -> f64 {
                    let u = #lambda * (xi / length + 0.5);
                    let shift = f64::from(k) * ::std::f64::consts::FRAC_PI_2;
                    let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                    (#lambda / length).powi(k)
                        * ((u + shift).sin() - #g * (u + shift).cos()
                            + 0.5 * (#omg * u.exp() - sign * #opg * (-u).exp()))
                }
            });
        }
        out
    }
}

fn shape_fn(mode: &str, deriv: u8) -> Ident {
    let m = rust_name(&mode.to_lowercase());
    match deriv {
        0 => format_ident!("shape_{}", m),
        1 => format_ident!("slope_{}", m),
        _ => format_ident!("shape_derivative_{}", m),
    }
}

/// The call that computes mode `mode`'s shape derivative of order `deriv` at `xi`.
fn shape_call(locals: &ShapeNames, mode: &str, deriv: u8, xi: &Poly) -> TokenStream {
    let f = shape_fn(mode, deriv);
    let inner = poly_tokens(xi, locals);
    let length = locals
        .vehicle
        .mode(mode)
        .map_or_else(Poly::zero, |m| m.length.clone());
    let l = poly_tokens(&length, locals);
    if deriv <= 1 {
        quote! { Self::#f(#inner, #l) }
    } else {
        let k = proc_macro2::Literal::i32_unsuffixed(i32::from(deriv));
        quote! { Self::#f(#k, #inner, #l) }
    }
}

pub(crate) fn field_doc(doc: &str, unit: &str) -> String {
    if unit.is_empty() {
        doc.to_string()
    } else {
        format!("{doc} [{unit}]")
    }
}

/// The Rust identifier of a DSL name: an instance's dotted name (`front.m_T`) with `__` for
/// each dot.
pub(crate) fn ident(name: &str) -> Ident {
    Ident::new(&rust_name(name), PmSpan::call_site())
}

/// A DSL name as a Rust identifier's text: dots become `__`.
pub(crate) fn rust_name(name: &str) -> String {
    name.replace('.', "__")
}

pub(crate) fn usize_lit(x: usize) -> Literal {
    Literal::usize_unsuffixed(x)
}

pub(crate) fn literal(x: f64) -> Literal {
    Literal::f64_unsuffixed(x)
}

pub(crate) fn literal_signed(x: f64) -> TokenStream {
    if x.is_nan() {
        quote! { f64::NAN }
    } else if x < 0.0 {
        let l = literal(-x);
        quote! { -#l }
    } else {
        let l = literal(x);
        quote! { #l }
    }
}

/// Rust code computing a polynomial from local variables named after the parameters.
pub(crate) fn poly_tokens(p: &Poly, locals: &ShapeNames) -> TokenStream {
    let mut out = TokenStream::new();
    let terms: Vec<(&Monomial, f64)> = p.terms().collect();
    if terms.is_empty() {
        return quote! { 0.0 };
    }
    for (i, (m, c)) in terms.into_iter().enumerate() {
        let mag = term_tokens(m, c.abs(), locals);
        out.extend(match (i, c < 0.0) {
            (0, true) => quote! { -#mag },
            (0, false) => mag,
            (_, true) => quote! { - #mag },
            (_, false) => quote! { + #mag },
        });
    }
    out
}

fn term_tokens(m: &Monomial, c: f64, locals: &ShapeNames) -> TokenStream {
    let num: Vec<TokenStream> =
        m.0.iter()
            .filter(|(_, e)| *e > 0)
            .map(|(a, e)| factor_tokens(a, *e, locals))
            .collect();
    let den: Vec<TokenStream> =
        m.0.iter()
            .filter(|(_, e)| *e < 0)
            .map(|(a, e)| factor_tokens(a, -e, locals))
            .collect();
    let mut t = if num.is_empty() || c != 1.0 {
        let l = literal(c);
        quote! { #l }
    } else {
        TokenStream::new()
    };
    for (k, f) in num.iter().enumerate() {
        if k == 0 && t.is_empty() {
            t = f.clone();
        } else {
            t.extend(quote! { * #f });
        }
    }
    for f in den {
        t.extend(quote! { / #f });
    }
    t
}

fn factor_tokens(a: &Atom, e: i32, locals: &ShapeNames) -> TokenStream {
    let base = atom_tokens(a, locals);
    if e == 1 {
        base
    } else {
        let e = Literal::i32_unsuffixed(e);
        quote! { #base.powi(#e) }
    }
}

fn atom_tokens(a: &Atom, locals: &ShapeNames) -> TokenStream {
    if let Some(local) = locals.locals.get(a) {
        return quote! { #local };
    }
    match a {
        Atom::Param(n) => {
            let id = ident(n);
            quote! { #id }
        }
        Atom::Func(f, arg) => {
            let inner = poly_tokens(arg, locals);
            let method = format_ident!("{}", f.name());
            quote! { (#inner).#method() }
        }
        // A shape not bound to a local is computed in place.
        Atom::Shape { mode, deriv, xi } => shape_call(locals, mode, *deriv, xi),
        Atom::Pow(b, e) => {
            let b = poly_tokens(b, locals);
            let e = poly_tokens(e, locals);
            quote! { (#b).powf(#e) }
        }
    }
}
