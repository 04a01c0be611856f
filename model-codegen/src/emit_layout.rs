//! The geometry of a compiled vehicle as generated code: `layout_at(params)` builds the same
//! `model_runtime::Layout` as the front end evaluates for a file, from straight-line
//! expressions, so that a compiled model never needs its source at run time.

use proc_macro2::TokenStream;
use quote::quote;

use model_frontend::ir::{ModeShape, Vehicle};

use crate::tokens::{literal_signed, poly_tokens, usize_lit, ShapeNames};

/// The expression of the layout, reading the parameters as local variables.
pub(crate) fn layout_tokens(v: &Vehicle, shapes: &ShapeNames) -> TokenStream {
    let option = |x: Option<usize>| match x {
        Some(i) => {
            let i = usize_lit(i);
            quote! { Some(#i) }
        }
        None => quote! { None },
    };
    let bodies = v.bodies.iter().map(|b| {
        let name = &b.name;
        let centre = poly_tokens(&b.at, shapes);
        let length = match &b.length {
            Some(l) => {
                let l = poly_tokens(l, shapes);
                quote! { Some(#l) }
            }
            None => quote! { None },
        };
        let (bounce, pitch) = (option(b.bounce), option(b.pitch));
        let (lateral, roll, yaw) = (option(b.lateral), option(b.roll), option(b.yaw));
        let modes = b.modes.iter().map(|&mi| {
            let m = &v.modes[mi];
            let coordinate = usize_lit(m.coordinate);
            let length = poly_tokens(&m.length, shapes);
            let direction = direction_tokens(m.direction);
            let shape = match &m.shape {
                ModeShape::Beam(sh) => {
                    let order = proc_macro2::Literal::u32_unsuffixed(sh.order);
                    let fields = [
                        sh.lambda,
                        sh.g,
                        sh.one_minus_g,
                        sh.one_plus_g,
                        sh.parity,
                        sh.mass_ratio,
                    ]
                    .map(literal_signed);
                    let [lambda, g, omg, opg, parity, mass_ratio] = fields;
                    quote! {
                        ::model_runtime::ModeShape::Beam(::model_runtime::FreeFreeMode {
                            order: #order, lambda: #lambda, g: #g, one_minus_g: #omg,
                            one_plus_g: #opg, parity: #parity, mass_ratio: #mass_ratio,
                        })
                    }
                }
                ModeShape::File(f) => {
                    let file = &f.file;
                    let number = proc_macro2::Literal::i64_unsuffixed(f.number);
                    let stations = f.line.iter().map(|(x, u)| {
                        let x = literal_signed(*x);
                        let u = u.map(literal_signed);
                        quote! { (#x, [#(#u),*]) }
                    });
                    quote! {
                        ::model_runtime::ModeShape::File(::model_runtime::FileMode {
                            file: #file.into(),
                            number: #number,
                            line: vec![#(#stations),*],
                        })
                    }
                }
            };
            quote! {
                ::model_runtime::ModeLayout {
                    coordinate: #coordinate,
                    shape: #shape,
                    direction: #direction,
                    length: #length,
                },
            }
        });
        quote! {
            ::model_runtime::BodyLayout {
                name: #name.into(),
                centre: #centre,
                length: #length,
                bounce: #bounce,
                pitch: #pitch,
                lateral: #lateral,
                roll: #roll,
                yaw: #yaw,
                modes: vec![#(#modes)*],
            },
        }
    });
    let outputs = v.outputs.iter().map(|o| {
        let body = usize_lit(o.body);
        let at = poly_tokens(&o.at, shapes);
        let direction = direction_tokens(o.direction);
        let given = |p: &Option<model_frontend::poly::Poly>| match p {
            Some(p) => poly_tokens(p, shapes),
            None => quote! { 0.0 },
        };
        let (side, height) = (given(&o.side), given(&o.height));
        quote! {
            ::model_runtime::OutputLayout {
                body: #body, at: #at, direction: #direction, side: #side, height: #height,
            },
        }
    });
    let elements = v.elements.iter().map(|e| {
        let name = &e.name;
        let stiffness = poly_tokens(&e.stiffness, shapes);
        let inertance = poly_tokens(&e.inertance, shapes);
        let to_track = e.b.iter().any(|b| !b.is_zero());
        quote! {
            ::model_runtime::ElementLayout {
                name: #name.into(), stiffness: #stiffness, inertance: #inertance, to_track: #to_track,
            },
        }
    });
    let dofs = usize_lit(v.dofs.len());
    quote! {
        ::model_runtime::Layout {
            dofs: #dofs,
            bodies: vec![#(#bodies)*],
            outputs: vec![#(#outputs)*],
            elements: vec![#(#elements)*],
        }
    }
}

/// A direction as the path of its variant.
fn direction_tokens(d: model_frontend::ast::Direction) -> TokenStream {
    use model_frontend::ast::Direction;
    match d {
        Direction::Vertical => quote! { ::model_runtime::Direction::Vertical },
        Direction::Lateral => quote! { ::model_runtime::Direction::Lateral },
        Direction::Longitudinal => quote! { ::model_runtime::Direction::Longitudinal },
    }
}
