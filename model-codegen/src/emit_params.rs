//! The parameter struct of a compiled vehicle: its fields (the primary parameters), their
//! defaults, every value primary and derived, and `ParamSet` (get, set, check).

use proc_macro2::{Ident, TokenStream};
use quote::quote;

use model_frontend::ir::{ParamValue, Vehicle};
use model_frontend::values::Values;

use crate::tokens::{field_doc, ident, literal_signed, poly_tokens, usize_lit, ShapeNames};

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

/// The struct, its `Default` and its `ParamSet` implementation.
pub(crate) fn params_items(p: &Params) -> TokenStream {
    let (v, shapes, defaults) = (p.vehicle, p.shapes, p.defaults);
    let (vis, ty, params_ty) = (p.vis, p.ty, p.params_ty);
    let (unpack, derive) = (p.unpack, p.derive);
    let primary: Vec<_> = v.params.iter().filter(|p| !p.is_derived()).collect();
    let fields = primary.iter().map(|p| {
        let id = ident(&p.name);
        let doc = field_doc(&p.doc, &p.unit);
        quote! { #[doc = #doc] pub #id: f64, }
    });
    let field_defaults = primary.iter().map(|p| {
        let id = ident(&p.name);
        let ParamValue::Primary(x) = p.value else {
            unreachable!("primary")
        };
        let lit = literal_signed(x);
        quote! { #id: #lit, }
    });

    let primary_names: Vec<String> = primary.iter().map(|p| p.name.clone()).collect();
    let get_arms = v.params.iter().enumerate().map(|(i, p)| {
        let name = &p.name;
        if p.is_derived() {
            let i = usize_lit(i);
            quote! { #name => Ok(self.all_values()[#i]), }
        } else {
            let id = ident(&p.name);
            quote! { #name => Ok(self.#id), }
        }
    });
    let set_arms = v.params.iter().map(|p| {
        let name = &p.name;
        match &p.value {
            ParamValue::Primary(x) => {
                let id = ident(&p.name);
                match v.pinned(&p.name) {
                    // Its default placed a modal body's point (its nodes are picked).
                    Some(pin) => {
                        let point = &pin.point;
                        let default = literal_signed(*x);
                        quote! {
                            #name if value != #default => return Err(::model_runtime::ParamError::Pinned {
                                name: name.to_string(),
                                point: #point.to_string(),
                            }),
                            #name => &mut self.#id,
                        }
                    }
                    None => quote! { #name => &mut self.#id, },
                }
            }
            ParamValue::Derived(e) => {
                let from = e.params();
                quote! {
                    #name => return Err(::model_runtime::ParamError::Derived {
                        name: name.to_string(),
                        from: [#(#from),*].iter().map(|s| s.to_string()).collect(),
                    }),
                }
            }
        }
    });
    let all_idents = v.params.iter().map(|p| ident(&p.name));
    let np = usize_lit(v.params.len());

    let all_names: Vec<&str> = v.params.iter().map(|p| p.name.as_str()).collect();
    let all_values: Vec<Ident> = v.params.iter().map(|p| ident(&p.name)).collect();
    let n_constraints = usize_lit(v.constraints.len());
    let constraints = v.constraints.iter().map(|c| {
        let code = poly_tokens(&c.poly, shapes);
        let (what, unit, allow_zero) = (&c.what, &c.unit, c.allow_zero);
        let roots = defaults.primaries(&c.poly.params());
        quote! { (#code, #what, #unit, #allow_zero, &[#(#roots),*]), }
    });

    let params_doc =
        format!("Primary parameters of [`{ty}`]; `Default` gives the model file's values.");
    quote! {
        #[doc = #params_doc]
        #[derive(Debug, Clone, PartialEq)]
        #[allow(non_snake_case)]
        #vis struct #params_ty {
            #(#fields)*
        }

        impl ::core::default::Default for #params_ty {
            fn default() -> Self {
                Self { #(#field_defaults)* }
            }
        }

        impl #params_ty {
            /// Every parameter's value, primary and derived, in the order of the model's `info().params`.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn all_values(&self) -> [f64; #np] {
                let params = self;
                #(#unpack)*
                #(#derive)*
                [#(#all_idents),*]
            }
        }

        impl ::model_runtime::ParamSet for #params_ty {
            fn get(&self, name: &str) -> ::core::result::Result<f64, ::model_runtime::ParamError> {
                match name {
                    #(#get_arms)*
                    _ => Err(::model_runtime::ParamError::Unknown {
                        name: name.to_string(),
                        valid: [#(#primary_names),*].iter().map(|s| s.to_string()).collect(),
                    }),
                }
            }

            fn set(&mut self, name: &str, value: f64) -> ::core::result::Result<(), ::model_runtime::ParamError> {
                let slot = match name {
                    #(#set_arms)*
                    _ => return Err(::model_runtime::ParamError::Unknown {
                        name: name.to_string(),
                        valid: [#(#primary_names),*].iter().map(|s| s.to_string()).collect(),
                    }),
                };
                if !value.is_finite() {
                    return Err(::model_runtime::ParamError::NotFinite { name: name.to_string(), value });
                }
                *slot = value;
                Ok(())
            }

            #[allow(non_snake_case, unused_variables, clippy::all)]
            fn check(&self) -> ::core::result::Result<(), ::model_runtime::ParamError> {
                let params = self;
                #(#unpack)*
                #(#derive)*
                let constraints: [::model_runtime::model::Constraint; #n_constraints] = [#(#constraints)*];
                ::model_runtime::model::check_constraints(
                    &[#((#all_names, #all_values)),*],
                    &constraints,
                )
            }
        }
    }
}
