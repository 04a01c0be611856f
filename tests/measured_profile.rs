//! A measured profile against the random realisation it was written from: a run on the
//! profile written to a file equals the run on the realisation once the start (level track
//! for the rear axles, instead of the realisation) has died away; one channel and three.

use std::fmt::Write as _;

use railvib::model_runtime::timedomain::{MeasuredProfile, Profile, SimulationOptions};
use railvib::model_runtime::track::{OreDisturbance, Track, TrackChannels};
use railvib::model_runtime::{kmh, Channel, Model};

/// The realisations `Model::simulate` draws for each channel of `model` (seeds `seed`,
/// `seed + 1`, .. in channel order), written as a profile file from the leading axle's start
/// (`span` m along the realisation) on.
fn written(model: &dyn Model, track: &TrackChannels, v: f64, length: f64) -> (String, usize) {
    let info = model.info();
    let opts = options();
    let sys = model.build(&at(model, v)).unwrap().to_dyn();
    let positions = sys.input_positions.as_slice();
    let span = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - positions.iter().copied().fold(f64::INFINITY, f64::min);
    let dx = opts.profile.dx;
    // The first row at the leading axle's start, then the realisation's grid points: the
    // file's linear interpolation is the realisation's.
    let first = (span / dx).floor() as usize + 1;
    let channels: Vec<Channel> = Channel::ALL
        .into_iter()
        .filter(|c| info.channels.contains(c))
        .collect();
    let total = v * opts.transient_s + length + span + 1.0;
    let profiles: Vec<Profile> = channels
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            let mut o = opts.profile.clone();
            o.seed += k as u64;
            Profile::generate(track.channel(c).unwrap(), total, &o).unwrap()
        })
        .collect();
    let names = ["level [m]", "cross-level [rad]", "alignment [m]"];
    let mut text = "distance [m]".to_string();
    for c in &channels {
        let k = Channel::ALL.iter().position(|x| x == c).unwrap();
        let _ = write!(text, ", {}", names[k]);
    }
    text.push('\n');
    let _ = write!(text, "{span:.17e}");
    for p in &profiles {
        let _ = write!(text, " {:.17e}", p.at(span).0);
    }
    text.push('\n');
    for i in first..profiles[0].z.len() {
        let _ = write!(text, "{:.17e}", i as f64 * dx);
        for p in &profiles {
            let _ = write!(text, " {:.17e}", p.z[i]);
        }
        text.push('\n');
    }
    // Sample n of the random run is sample n of the measured one: same position.
    let v_steps = ((v * opts.transient_s + length) / (v * opts.dt)).ceil() as usize;
    let recorded = (length / (v * opts.dt)).floor() as usize;
    (text, v_steps - recorded)
}

/// A run-in of 160 s, after which the two runs' different starts have died away to 1e-17
/// of the response (the slowest mode, rigid3d's at 0.46 Hz with 8.7 % damping, decays at
/// 0.25 /s).
fn options() -> SimulationOptions {
    SimulationOptions {
        transient_s: 160.0,
        ..Default::default()
    }
}

/// The overrides of a model at speed `v`: `speed` when its matrices depend on it.
fn at(model: &dyn Model, v: f64) -> Vec<(&'static str, f64)> {
    model.info().with_speed(&[], v).unwrap()
}

fn agree(model: &dyn Model, track: &TrackChannels, v: f64) {
    let length = 400.0;
    let (text, offset) = written(model, track, v, length);
    let profile = MeasuredProfile::parse("written.csv", &text).unwrap();
    let random = model
        .simulate(&at(model, v), track, v, length, &options())
        .unwrap();
    let measured = model
        .simulate_measured(&at(model, v), &profile, v, None, 1e-3)
        .unwrap();
    for (r, m) in random.acceleration.iter().zip(&measured.acceleration) {
        let scale = r.iter().map(|a| a * a).sum::<f64>().sqrt() / (r.len() as f64).sqrt();
        assert!(scale > 0.0);
        // After the run-in both runs have forgotten their starts; what is left is the slopes'
        // rounding (the rows' spacing at 5 km is 0.05 m to 4e-11).
        let worst = r
            .iter()
            .enumerate()
            .map(|(k, a)| (a - m[offset + k]).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-9 * scale,
            "{}: {worst} of {scale}",
            model.info().name
        );
    }
    // The inputs differ by the interpolations' rounding alone.
    for (r, m) in random.inputs.iter().zip(&measured.inputs) {
        let scale = r.iter().fold(0.0f64, |s, u| s.max(u.abs()));
        for (k, u) in r.iter().enumerate() {
            assert!((u - m[offset + k]).abs() < 1e-10 * scale, "input at {k}");
        }
    }
}

#[test]
fn a_written_realisation_drives_the_vehicle_as_the_realisation_does() {
    let track = TrackChannels::ore_b176(OreDisturbance::High);
    // Speeds off any rational multiple of the grid step per time step: at a whole number of
    // km/h the axles land on the grid's nodes, where the slope is either side's and the two
    // interpolations may take different sides (both right).
    let odd = 2f64.sqrt() * 1e-3;
    agree(
        railvib::models::find("rigid").unwrap(),
        &track,
        kmh(157.0) + odd,
    );
    agree(
        railvib::models::find("rigid3d").unwrap(),
        &track,
        kmh(113.0) + odd,
    );
}

#[test]
fn a_channel_the_profile_lacks_and_a_length_beyond_it_are_refused() {
    let profile =
        MeasuredProfile::parse("level.csv", "distance [m], level [mm]\n0 0\n100 1\n").unwrap();
    let rigid3d = railvib::models::find("rigid3d").unwrap();
    let e = rigid3d
        .simulate_measured(&at(rigid3d, 30.0), &profile, 30.0, None, 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("cross-level") && e.contains("level.csv"), "{e}");
    let rigid = railvib::models::find("rigid").unwrap();
    let e = rigid
        .simulate_measured(&[], &profile, 30.0, Some(101.0), 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most the profile's 100 m"), "{e}");
    // A ramp's end: the whole profile is run, every step recorded.
    let sim = rigid
        .simulate_measured(&[], &profile, 30.0, None, 1e-3)
        .unwrap();
    assert_eq!(
        sim.acceleration[0].len(),
        (100.0 / 0.03f64).floor() as usize
    );
}

#[test]
fn welch_on_a_profile_finds_its_spectrum_and_its_table_drives_the_vehicle_alike() {
    use railvib::model_runtime::timedomain::BandLimited;
    use railvib::model_runtime::track::TableSpectrum;
    use railvib::model_runtime::{OreB176, Prepared, RmsMethod, RmsOptions, TrackSpectrum};
    // 20 km of ORE B176 (high) on the 5 cm grid, wavelengths 1-200 m.
    let opts = SimulationOptions::default().profile;
    let ore = OreB176::default();
    let realisation = Profile::generate(&ore, 20_000.0, &opts).unwrap();
    let mut text = "distance [m], level [mm]\n".to_string();
    for (i, z) in realisation.z.iter().enumerate().take(400_001) {
        let _ = writeln!(text, "{:.3}, {:.12e}", i as f64 * opts.dx, z * 1e3);
    }
    let profile = MeasuredProfile::parse("ore.csv", &text).unwrap();
    let est = profile.spectrum(Channel::Vertical, 204.8).unwrap();
    assert_eq!((est.segment, est.segments), (4096, 194));
    // Each octave's variance within 8 % of the spectrum's (about 97 independent segments
    // and dozens of bins per octave: a few per cent of scatter).
    let phi = |n: f64| 2.0 * ore.wavenumber_psd(2.0 * std::f64::consts::PI * n);
    let dn = est.wavenumber[1] - est.wavenumber[0];
    let mut lo = 1.0 / 128.0;
    while lo < 0.5 {
        let band = |n: &f64| *n >= lo && *n < 2.0 * lo;
        let (mut measured, mut expected) = (0.0, 0.0);
        for (n, p) in est.wavenumber.iter().zip(&est.psd).filter(|(n, _)| band(n)) {
            measured += p * dn;
            expected += phi(*n) * dn;
        }
        assert!(
            (measured / expected - 1.0).abs() < 0.08,
            "octave from {lo} 1/m: {measured} vs {expected}"
        );
        lo *= 2.0;
    }
    // The table reads back as a spectrum; the vehicle's RMS on it is the realised band's.
    let table = TableSpectrum::parse("est", &est.table("ore.csv")).unwrap();
    let quad = RmsOptions {
        method: RmsMethod::Quadrature,
        ..Default::default()
    };
    let band = BandLimited {
        inner: &ore,
        lambda_min: opts.lambda_min,
        lambda_max: opts.lambda_max,
    };
    let rigid = Prepared::new(railvib::models::find("rigid").unwrap(), &[]).unwrap();
    let on_table = rigid.rms(&table, kmh(160.0), &quad).unwrap().rms;
    let on_band = rigid.rms(&band, kmh(160.0), &quad).unwrap().rms;
    for (t, b) in on_table.iter().zip(&on_band) {
        assert!((t / b - 1.0).abs() < 0.05, "{t} vs {b}");
    }
    // A segment longer than the profile, or shorter than 16 rows, is refused.
    assert!(profile.spectrum(Channel::Vertical, 30_000.0).is_err());
    assert!(profile.spectrum(Channel::Vertical, 0.5).is_err());
    assert!(profile.spectrum(Channel::Alignment, 200.0).is_err());
}
