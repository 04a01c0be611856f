"""Measured profiles from Python against the command line: the run on a profile and a
profile's spectrum."""

import numpy as np
import pytest

import railvib


def test_simulate_on_a_profile_equals_the_cli(root, cli):
    profile = root / "examples" / "profile.csv"
    m = railvib.load("rigid3d")
    run = m.simulate(120.0, track_profile=profile)
    doc = cli.json("simulate", "--model", "rigid3d", "--speed", "120", "--track-profile", str(profile))
    assert doc["seed"] is None and doc["length_m"] == 1000.0
    for name in m.outputs:
        rms = float(np.sqrt(np.mean(run[name] ** 2)))
        assert rms == pytest.approx(doc["rms"][name], rel=1e-12), name
    # 1000 m at 120 km/h, one sample a millisecond.
    assert len(run["time_s"]) == 30000
    short = m.simulate(120.0, 300.0, track_profile=str(profile))
    assert len(short["time_s"]) == 9000
    with pytest.raises(ValueError, match="track_profile"):
        m.simulate(120.0, track_profile=profile, seed=2)
    with pytest.raises(ValueError, match="at most the profile's 1000 m"):
        m.simulate(120.0, 2000.0, track_profile=profile)
    with pytest.raises(TypeError):
        m.simulate(120.0)


def test_a_profiles_spectrum_equals_the_cli_and_reads_back(root, cli, tmp_path):
    profile = root / "examples" / "profile.csv"
    est = railvib.profile_spectrum(profile, segment_m=100.0)
    done = cli.run("psd", "--from-profile", str(profile), "--segment", "100")
    assert done.returncode == 0, done.stderr
    assert est["table"] == done.stdout
    assert est["wavenumber_per_m"].shape == est["psd"].shape and est["psd"].max() > 0
    table = tmp_path / "level.psd"
    table.write_text(est["table"])
    rms = railvib.load("rigid").rms(120.0, track_file=table)
    assert rms["centre"] > 0
    with pytest.raises(ValueError, match="line 3, column 4"):
        bad = tmp_path / "bad.csv"
        bad.write_text("distance [m], level [mm]\n0, 1\n1, x\n")
        railvib.profile_spectrum(bad)
    with pytest.raises(ValueError, match="channel"):
        railvib.profile_spectrum(profile, channel="gauge")
