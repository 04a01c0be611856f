//! "Did you mean": the known name closest to a misspelt one, as rustc finds it: a match
//! ignoring case first, else the least optimal-string-alignment (Damerau-Levenshtein)
//! distance within `max(len, 3) / 3` edits; of equally distant names, the one sharing the
//! longest start with the misspelt one (`verticle`: `vertical` rather than `vehicle`).

/// The candidate `name` most likely stands for, if one is close enough.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let candidates: Vec<&str> = candidates.into_iter().filter(|c| *c != name).collect();
    if let Some(same) = candidates.iter().find(|c| c.eq_ignore_ascii_case(name)) {
        return Some(same);
    }
    let limit = name.chars().count().max(3) / 3;
    let shared = |c: &str| {
        c.chars()
            .zip(name.chars())
            .take_while(|(a, b)| a == b)
            .count()
    };
    candidates
        .iter()
        .map(|c| (distance(name, c), *c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, c)| (*d, std::cmp::Reverse(shared(c))))
        .map(|(_, c)| c)
}

/// Edits (insertions, deletions, substitutions, transpositions of neighbours) from `a` to `b`.
pub fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let width = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * width];
    for i in 0..=a.len() {
        d[i * width] = i;
    }
    for (j, slot) in d.iter_mut().enumerate().take(width) {
        *slot = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[(i - 1) * width + j] + 1)
                .min(d[i * width + j - 1] + 1)
                .min(d[(i - 1) * width + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[(i - 2) * width + j - 2] + 1);
            }
            d[i * width + j] = best;
        }
    }
    d[a.len() * width + b.len()]
}

/// The most names a note lists in full.
pub const SHORT_LIST: usize = 16;

/// `names` joined, or `None` when there are more than [`SHORT_LIST`].
pub fn short_list(names: &[&str]) -> Option<String> {
    (!names.is_empty() && names.len() <= SHORT_LIST).then(|| names.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_count_each_kind_of_edit_once() {
        assert_eq!(distance("vertical", "vertical"), 0);
        assert_eq!(distance("verticle", "vertical"), 2);
        assert_eq!(distance("kzcc", "kzc"), 1);
        assert_eq!(distance("rr", "r"), 1);
        assert_eq!(distance("ab", "ba"), 1);
        assert_eq!(distance("", "abc"), 3);
    }

    #[test]
    fn the_closest_name_within_rustcs_threshold() {
        let keywords = [
            "param", "let", "body", "input", "output", "vertical", "assembly",
        ];
        assert_eq!(closest("verticle", keywords), Some("vertical"));
        // Two edits from both `vehicle` and `vertical`: the longer shared start decides.
        assert_eq!(
            closest("verticle", ["vehicle", "vertical"]),
            Some("vertical")
        );
        assert_eq!(closest("Param", keywords), Some("param"));
        assert_eq!(closest("kzcc", ["kzc", "kzb", "kthc"]), Some("kzc"));
        assert_eq!(closest("rr", ["r", "f1"]), Some("r"));
        // Too far: no guess.
        assert_eq!(closest("xyzzy", keywords), None);
        assert_eq!(closest("s", ["carbody", "frame"]), None);
    }
}
