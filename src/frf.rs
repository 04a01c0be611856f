//! The frequency responses of `railvib frf` and Python's `Model.frf`, named and with their
//! units: each output's response per input column (`OUTPUT/INPUT`) and, at a running speed,
//! to the whole track of each channel (`OUTPUT/track`, `OUTPUT/track:CHANNEL` beside the
//! vertical one), and the JSON document of `frf --format json`.

use model_frontend::Channel;
use model_runtime::transmissibility::FrequencyResponse;
use model_runtime::{ModelInfo, Quantity};
use nalgebra::Complex;
use serde_json::json;

/// One response of an output.
#[derive(Debug, Clone)]
pub struct Response<'r> {
    /// The output's label (`centre`, `centre_lat:lateral`).
    pub output: String,
    /// What it responds to: an input column's name, `track` or `track:CHANNEL`.
    pub of: String,
    /// Its unit: `m/m`, `m/rad`, `m/s^2/m`, ..
    pub unit: String,
    /// The response at each frequency.
    pub values: &'r [Complex<f64>],
}

impl Response<'_> {
    /// Its magnitude at each frequency.
    pub fn magnitude(&self) -> Vec<f64> {
        self.values.iter().map(|z| z.norm()).collect()
    }

    /// Its phase (degrees, -180 to 180) at each frequency.
    pub fn phase_deg(&self) -> Vec<f64> {
        self.values.iter().map(|z| z.arg().to_degrees()).collect()
    }
}

/// The unit of a response to an input in `unit` (`m` or `rad`).
fn unit(quantity: Quantity, input: &str) -> String {
    match quantity {
        Quantity::Displacement => format!("m/{input}"),
        Quantity::Acceleration => format!("m/s^2/{input}"),
    }
}

/// The name of a quantity, as `--quantity` and Python's `quantity` take it.
pub fn quantity_name(quantity: Quantity) -> &'static str {
    match quantity {
        Quantity::Displacement => "displacement",
        Quantity::Acceleration => "acceleration",
    }
}

/// Every response, output by output: per input, then the whole track's of each channel.
pub fn responses<'r>(info: &ModelInfo, r: &'r FrequencyResponse) -> Vec<Response<'r>> {
    let mut out = Vec::new();
    for o in 0..info.outputs.len() {
        let output = info.output_label(o);
        for (j, input) in info.inputs.iter().enumerate() {
            out.push(Response {
                output: output.clone(),
                of: input.clone(),
                unit: unit(r.quantity, info.channels[j].unit()),
                values: r.per_input[o][j].as_slice(),
            });
        }
        for (c, total) in &r.total {
            let of = match c {
                Channel::Vertical => "track".to_string(),
                c => format!("track:{}", c.name()),
            };
            out.push(Response {
                output: output.clone(),
                of,
                unit: unit(r.quantity, c.unit()),
                values: total[o].as_slice(),
            });
        }
    }
    out
}

/// `{"model", "speed_kmh", "quantity", "frequency_hz", "outputs": {OUTPUT: {OF: {"unit",
/// "magnitude", "phase_deg"}}}}`, as `railvib frf --format json` writes it.
pub fn frf_json(
    info: &ModelInfo,
    r: &FrequencyResponse,
    speed_kmh: Option<f64>,
) -> serde_json::Value {
    let mut outputs = serde_json::Map::new();
    for s in responses(info, r) {
        let entry = outputs.entry(s.output.clone()).or_insert_with(|| json!({}));
        entry[&s.of] = json!({
            "unit": s.unit,
            "magnitude": s.magnitude(),
            "phase_deg": s.phase_deg(),
        });
    }
    json!({"model": info.name, "speed_kmh": speed_kmh, "quantity": quantity_name(r.quantity),
        "frequency_hz": r.freqs_hz, "outputs": outputs})
}
