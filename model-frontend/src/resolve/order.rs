//! The parameters' order: each after its dependencies, cycles named.

use super::*;

impl Resolver<'_> {
    /// Orders parameters so that each follows its dependencies; reports cycles.
    pub(super) fn order_params(&mut self, params: &[Param]) -> Vec<usize> {
        let index: HashMap<&str, usize> = params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.name.as_str(), i))
            .collect();
        let deps: Vec<Vec<usize>> = params
            .iter()
            .map(|p| match &p.value {
                ParamValue::Derived(e) => e
                    .params()
                    .iter()
                    .filter_map(|n| index.get(n.as_str()).copied())
                    .collect(),
                ParamValue::Primary(_) => Vec::new(),
            })
            .collect();
        let mut state = vec![0u8; params.len()]; // 0 new, 1 on stack, 2 done
        let mut order: Vec<usize> = (0..params.len())
            .filter(|&i| !params[i].is_derived())
            .collect();
        for &i in &order {
            state[i] = 2;
        }
        let mut reported: HashSet<Vec<usize>> = HashSet::new();
        for start in 0..params.len() {
            let mut stack = Vec::new();
            self.visit(
                start,
                &deps,
                &mut state,
                &mut stack,
                &mut order,
                params,
                &mut reported,
            );
        }
        order
    }

    /// Depth-first from `i` with an explicit stack (a chain of 100 000 `let`s is no deeper
    /// for the call stack than one), pushing each parameter after its dependencies.
    #[allow(clippy::too_many_arguments)]
    fn visit(
        &mut self,
        i: usize,
        deps: &[Vec<usize>],
        state: &mut [u8],
        stack: &mut Vec<usize>,
        order: &mut Vec<usize>,
        params: &[Param],
        reported: &mut HashSet<Vec<usize>>,
    ) {
        if state[i] != 0 {
            return;
        }
        // The path from `i`, and for each node on it the next dependency to look at.
        let mut next: Vec<usize> = Vec::new();
        state[i] = 1;
        stack.push(i);
        next.push(0);
        while let (Some(&top), Some(k)) = (stack.last(), next.last_mut()) {
            let Some(&d) = deps[top].get(*k) else {
                stack.pop();
                next.pop();
                state[top] = 2;
                order.push(top);
                continue;
            };
            *k += 1;
            match state[d] {
                0 => {
                    state[d] = 1;
                    stack.push(d);
                    next.push(0);
                }
                1 => self.cycle(d, stack, params, reported),
                _ => {}
            }
        }
    }

    /// Reports the cycle that closes at `i`, once per set of parameters.
    fn cycle(
        &mut self,
        i: usize,
        stack: &[usize],
        params: &[Param],
        reported: &mut HashSet<Vec<usize>>,
    ) {
        let from = stack.iter().position(|&j| j == i).unwrap_or(0);
        let cycle: Vec<usize> = stack[from..].to_vec();
        let mut key = cycle.clone();
        key.sort();
        if !reported.insert(key) {
            return;
        }
        let mut names: Vec<&str> = cycle.iter().map(|&j| params[j].name.as_str()).collect();
        names.push(&params[i].name);
        let mut d = Diagnostic::error(
            Code::DerivedCycle,
            params[i].span,
            format!("derived parameters form a cycle: {}", names.join(" -> ")),
        );
        // Each step of the cycle at its declaration.
        for (k, &j) in cycle.iter().enumerate().skip(1) {
            let next = cycle.get(k + 1).map_or(i, |&n| n);
            d = d.with_label(
                params[j].span,
                format!("`{}` depends on `{}`", params[j].name, params[next].name),
            );
        }
        self.errors.push(d.with_help(
            "a derived parameter cannot depend on itself: make one of them a `param` with a value",
        ));
    }
}
