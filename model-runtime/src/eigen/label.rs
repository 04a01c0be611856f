//! A mode's name for people: every coordinate with a share of its energy above
//! [`LABEL_SHARE`], largest first, each signed by its phase against the first (`+` within a
//! quarter period of it, `−` beyond), and for two coordinates whether they move in phase or in
//! antiphase: `bogie1.z + bogie2.z, in phase`. A symmetric vehicle's pair of modes so gets two
//! names, where the dominant coordinate alone would name both after whichever won a tie.

use num_complex::Complex64;

use super::modes::Mode;

/// The least energy share of a coordinate named in a mode's label.
pub const LABEL_SHARE: f64 = 0.2;

/// The coordinates a label names: `(index, share, in phase with the first)`, largest share
/// first; at least the dominant one.
pub fn named_coordinates(mode: &Mode) -> Vec<(usize, f64, bool)> {
    let mut named: Vec<usize> = (0..mode.energy.len())
        .filter(|&i| mode.energy[i] >= LABEL_SHARE)
        .collect();
    if named.is_empty() {
        named.push(mode.dominant);
    }
    named.sort_by(|&a, &b| mode.energy[b].total_cmp(&mode.energy[a]).then(a.cmp(&b)));
    let first = mode.shape[named[0]];
    named
        .into_iter()
        .map(|i| (i, mode.energy[i], in_phase(mode.shape[i], first)))
        .collect()
}

/// Whether `z` lies within a quarter period of `reference`'s phase.
fn in_phase(z: Complex64, reference: Complex64) -> bool {
    (z * reference.conj()).re >= 0.0
}

/// The mode's label over the coordinate names `dofs`.
pub fn label(mode: &Mode, dofs: &[String]) -> String {
    let named = named_coordinates(mode);
    let mut text = dofs[named[0].0].clone();
    for &(i, _, same) in &named[1..] {
        text.push_str(if same { " + " } else { " − " });
        text.push_str(&dofs[i]);
    }
    if let [_, (_, _, same)] = named[..] {
        text.push_str(if same { ", in phase" } else { ", in antiphase" });
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(energy: Vec<f64>, shape: Vec<Complex64>) -> Mode {
        Mode {
            eigenvalue: Complex64::new(-1.0, 10.0),
            frequency_hz: 1.6,
            damped_hz: 1.59,
            damping_ratio: 0.1,
            dominant: 0,
            energy,
            shape,
            multiplicity: 1,
            defective: false,
        }
    }

    #[test]
    fn a_symmetric_pair_gets_two_names() {
        let dofs: Vec<String> = ["zc", "bogie1.z", "bogie2.z"].map(String::from).to_vec();
        let c = |re: f64, im: f64| Complex64::new(re, im);
        let bounce = mode(
            vec![0.02, 0.49, 0.49],
            vec![c(0.1, 0.0), c(1.0, 0.1), c(0.98, 0.2)],
        );
        let pitch = mode(
            vec![0.0, 0.49, 0.51],
            vec![c(0.0, 0.0), c(-1.0, 0.0), c(1.0, -0.1)],
        );
        assert_eq!(label(&bounce, &dofs), "bogie1.z + bogie2.z, in phase");
        assert_eq!(label(&pitch, &dofs), "bogie2.z − bogie1.z, in antiphase");
        let alone = mode(
            vec![0.99, 0.005, 0.005],
            vec![c(1.0, 0.0), c(0.0, 0.0), c(0.0, 0.0)],
        );
        assert_eq!(label(&alone, &dofs), "zc");
        let three = mode(
            vec![0.3, 0.35, 0.35],
            vec![c(-0.5, 0.0), c(1.0, 0.0), c(0.9, 0.0)],
        );
        assert_eq!(label(&three, &dofs), "bogie1.z + bogie2.z − zc");
    }
}
