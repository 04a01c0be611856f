//! Inputs and outputs.

use super::*;

impl Resolver<'_> {
    /// The inputs, and the presence of inputs, outputs and bodies.
    pub(super) fn inputs(&mut self, items: &Items) -> Vec<Input> {
        let mut inputs = Vec::new();
        for inp in &items.inputs {
            let at = self.poly(&inp.at).unwrap_or_default();
            inputs.push(Input {
                name: inp.name.text.clone(),
                at,
                doc: inp.doc.clone().unwrap_or_default(),
            });
        }
        if items.inputs.is_empty() {
            self.err(
                Code::IncompleteVehicle,
                Span::new(0, 0),
                "the vehicle has no `input`",
                "declare the wheelset inputs, e.g. `input axle1 at ac + ab`",
            );
        }
        if items.outputs.is_empty() {
            self.err(
                Code::IncompleteVehicle,
                Span::new(0, 0),
                "the vehicle has no `output`",
                "declare an output point, e.g. `output centre on carbody at 0`",
            );
        }
        if items.bodies.is_empty() {
            self.err(Code::IncompleteVehicle, Span::new(0, 0), "the vehicle has no `body`", "declare a body, e.g. `body carbody: rigid { mass = mc inertia = Jc bounce zc pitch thc }`");
        }
        inputs
    }

    /// The outputs: each on a body, with its row over the coordinates.
    pub(super) fn outputs(
        &mut self,
        items: &Items,
        nodes: &HashMap<String, Node>,
        bodies: &[Body],
        modes: &[BendingMode],
        n: usize,
    ) -> Vec<Output> {
        let mut outputs = Vec::new();
        for o in &items.outputs {
            let at = self.poly(&o.at).unwrap_or_default();
            let body = match nodes.get(&o.body.text) {
                Some(Node::Body(i)) => *i,
                Some(Node::Input(_)) => {
                    self.err(
                        Code::OutputOnInput,
                        o.body.span,
                        format!("output `{}` is on input `{}`", o.name.text, o.body.text),
                        format!(
                            "outputs observe bodies: {}",
                            list(items.bodies.iter().map(|b| &b.name.text))
                        ),
                    );
                    continue;
                }
                None => {
                    let names: Vec<&str> =
                        items.bodies.iter().map(|b| b.name.text.as_str()).collect();
                    self.errors.push(
                        Diagnostic::error(
                            Code::UnknownBody,
                            o.body.span,
                            format!("unknown body `{}`", o.body.text),
                        )
                        .suggesting(
                            &o.body.text,
                            &names,
                            format!("bodies are: {}", list(&names)),
                        ),
                    );
                    continue;
                }
            };
            let local = at.sub(&bodies[body].at);
            if bodies[body].length.is_some() {
                self.beam_points.push((body, local.clone(), o.at.span));
            }
            let side = o.side.as_ref().and_then(|x| self.poly(x));
            let height = o.height.as_ref().and_then(|x| self.poly(x));
            let mut point = Point {
                xi: &local,
                side: side.as_ref(),
                height: height.as_ref(),
                modal: &[],
            };
            let what = format!("output `{}`", o.name.text);
            let modal = self.modal_shapes(body, &point, o.at.span, o.node, what);
            point.modal = &modal;
            let direction = o.direction.map(|(d, _)| d).unwrap_or_default();
            let mut row = vec![Poly::zero(); n];
            add_displacement(&mut row, &bodies[body], modes, &point, direction, 1.0);
            outputs.push(Output {
                name: o.name.text.clone(),
                body,
                at,
                direction,
                side,
                height,
                row,
                doc: o.doc.clone().unwrap_or_default(),
            });
        }
        outputs
    }
}
