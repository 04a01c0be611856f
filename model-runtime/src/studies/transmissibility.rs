//! Frequency response functions: each output's response to each input column (a wheel's
//! track level, cross-level or alignment), and to the whole track of each channel at a
//! running speed, every wheel seeing the same profile later by its delay
//! `tau_j = (x_1 - x_j) / V`: `H_o(f) = sum_j Y_oj(f) exp(-i w tau_j)` over the channel's
//! columns. Displacement per input (a transmissibility: m/m, m/rad for cross-level), or
//! acceleration per input (`-w^2` times it).

use model_frontend::Channel;
use num_complex::Complex64;

use crate::frequency::response::{delays, Quantity};
use crate::ground::error::{check_speed, AnalysisError};
use crate::studies::analysis::Prepared;

/// The most complex values a frequency response keeps (320 MB).
pub const MAX_VALUES: usize = 20_000_000;

/// The frequency responses of every output.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    /// The grid (Hz).
    pub freqs_hz: Vec<f64>,
    /// What each output gives per input: displacement or acceleration.
    pub quantity: Quantity,
    /// `[output][input column][frequency]`.
    pub per_input: Vec<Vec<Vec<Complex64>>>,
    /// At the running speed: each channel the inputs see with `[output][frequency]`, the
    /// whole track's response; empty without a speed.
    pub total: Vec<(Channel, Vec<Vec<Complex64>>)>,
}

/// The frequency responses of `p` on `freqs_hz`, with the whole track's at speed `v` (m/s)
/// when given.
pub fn frequency_response(
    p: &Prepared,
    freqs_hz: &[f64],
    quantity: Quantity,
    v: Option<f64>,
) -> Result<FrequencyResponse, AnalysisError> {
    let sys = p.system();
    let (_, ni, no) = sys.dims();
    // Every response is kept: bounded so that no grid exhausts memory (16 bytes each).
    let values = no.saturating_mul(ni + 3).saturating_mul(freqs_hz.len());
    if values > MAX_VALUES {
        return Err(AnalysisError::out_of_range(
            "frequency responses (outputs x inputs x frequencies)",
            values,
            format!("at most {MAX_VALUES}: fewer frequencies (a larger df or a lower fmax)"),
        ));
    }
    let mut per_input = vec![vec![Vec::with_capacity(freqs_hz.len()); ni]; no];
    let mut y = vec![Complex64::new(0.0, 0.0); ni * no];
    for &f in freqs_hz {
        if !(f.is_finite() && f >= 0.0) {
            return Err(AnalysisError::out_of_range(
                "frequency (Hz)",
                f,
                "finite, >= 0",
            ));
        }
        let w = 2.0 * std::f64::consts::PI * f;
        if !sys.output_receptance(w, &mut y) {
            return Err(AnalysisError::SingularAt { hz: Some(f) });
        }
        let scale = match quantity {
            Quantity::Acceleration => -w * w,
            Quantity::Displacement => 1.0,
        };
        for (o, row) in per_input.iter_mut().enumerate() {
            for (j, series) in row.iter_mut().enumerate() {
                series.push(scale * y[o * ni + j]);
            }
        }
    }
    let total = match v {
        None => Vec::new(),
        Some(v) => {
            let tau = delays(sys.input_positions(), check_speed(v)?);
            let columns = &p.info().channels;
            Channel::ALL
                .into_iter()
                .filter(|c| columns.contains(c))
                .map(|c| {
                    let sum = |o: usize| -> Vec<Complex64> {
                        (0..freqs_hz.len())
                            .map(|k| {
                                let w = 2.0 * std::f64::consts::PI * freqs_hz[k];
                                (0..ni)
                                    .filter(|&j| columns[j] == c)
                                    .map(|j| {
                                        per_input[o][j][k] * Complex64::from_polar(1.0, -w * tau[j])
                                    })
                                    .sum()
                            })
                            .collect()
                    };
                    (c, (0..no).map(sum).collect())
                })
                .collect()
        }
    };
    Ok(FrequencyResponse {
        freqs_hz: freqs_hz.to_vec(),
        quantity,
        per_input,
        total,
    })
}
