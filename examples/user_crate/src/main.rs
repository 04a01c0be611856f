//! `cargo run -p user-crate`: the RMS of each output of `vehicles/first.rv`, compiled.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ride = user_crate::ride()?;
    for (name, rms) in ride.outputs.iter().zip(&ride.rms.rms) {
        println!(
            "{name}: {rms:.6} m/s^2 RMS at 120 km/h ({:?})",
            ride.rms.method
        );
    }
    Ok(())
}
