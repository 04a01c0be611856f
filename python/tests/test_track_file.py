"""track_file= against `--track-file [CHANNEL=]FILE`: the same tables read by the same parser
(railvib::request::track_files), the same results, the same refusals in Python's terms."""

import json
import warnings

import numpy as np
import pytest

import railvib


def _table(path, unit: str, scale: float, lo: float = 0.0063, hi: float = 62.0) -> str:
    """A one-sided ORE B176-like spectrum sampled against wavenumber (rad/m)."""
    omega = np.geomspace(lo, hi, 200)
    psd = scale * 1.08e-6 * 0.0206 ** 2 / ((omega ** 2 + 0.0206 ** 2) * (omega ** 2 + 0.8246 ** 2))
    lines = [f"wavenumber [rad/m], psd [{unit}/(rad/m)]"] + [f"{o!r},{p!r}" for o, p in zip(omega.tolist(), psd.tolist())]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


@pytest.fixture(scope="module")
def tables(tmp_path_factory):
    d = tmp_path_factory.mktemp("tables")
    return {
        "vertical": _table(d / "vertical.csv", "m^2", 1.0),
        "cross-level": _table(d / "cross.csv", "rad^2", 0.4),
        "alignment": _table(d / "alignment.csv", "m^2", 0.6),
        "wide": _table(d / "wide.csv", "m^2", 1.0, lo=0.0063, hi=600.0),
    }


def test_one_table_drives_rms_psd_sweep_and_comfort_as_on_the_command_line(cli, tables):
    m = railvib.load("rigid")
    t = tables["vertical"]
    doc = cli.json("rms", "--model", "rigid", "--speed", "120", "--track-file", t)
    assert m.rms(120.0, track_file=t) == doc["rms"]
    # The table is not the preset: it is what drives the result.
    assert m.rms(120.0, track_file=t)["centre"] != m.rms(120.0)["centre"]
    header, rows = cli.csv("psd", "--model", "rigid", "--speed", "120", "--fmax", "5", "--track-file", t)
    psd = m.psd(120.0, fmax=5.0, track_file=t)
    # CSV writes 10 significant digits.
    column = header.index("centre_m2_per_s4_hz")
    assert np.allclose(psd["centre"], [r[column] for r in rows], rtol=5e-10, atol=0.0)
    done = cli.run("sweep", "--model", "rigid", "--speed", "100:140:20", "--track-file", t)
    assert done.returncode == 0, done.stderr
    header, *lines = done.stdout.strip().splitlines()
    front = [float(line.split(",")[header.split(",").index("front_m_s2")]) for line in lines]
    assert np.allclose(m.sweep([100.0, 120.0, 140.0], track_file=t)["front"], front, rtol=5e-10, atol=0.0)
    doc = cli.json("comfort", "--model", "rigid", "--speed", "120", "--percentile", "bandwidth",
                   "--track-file", t)
    assert m.comfort(120.0, percentile="bandwidth", track_file=t) == doc


def test_a_table_per_channel_as_a_dict(cli, tables):
    m = railvib.load("rigid3d")
    files = {c: tables[c] for c in ("vertical", "cross-level", "alignment")}
    args = [a for c, p in files.items() for a in ("--track-file", f"{c}={p}")]
    doc = cli.json("rms", "--model", "rigid3d", "--speed", "160", *args)
    assert m.rms(160.0, track_file=files) == doc["rms"]
    # A path-like object is a path.
    import pathlib
    assert m.rms(160.0, track_file={c: pathlib.Path(p) for c, p in files.items()}) == doc["rms"]


def _cli_error(cli, model, *files):
    args = [a for f in files for a in ("--track-file", f)]
    done = cli.run("rms", "--model", model, "--speed", "160", *args)
    assert done.returncode == 2
    return done.stderr.strip().removeprefix("error: ")


def test_refusals_are_the_command_s_in_python_terms(cli, tables, tmp_path):
    m = railvib.load("rigid3d")
    v, c = tables["vertical"], tables["cross-level"]
    # An angle's table for a length's channel: the same reason, the argument named as Python's.
    with pytest.raises(ValueError) as e:
        m.rms(160.0, track_file={"vertical": v, "alignment": c})
    message = str(e.value)
    assert message.startswith(f"track_file `{c}`: the table's PSD is an angle's") and "--" not in message
    cli_message = _cli_error(cli, "rigid3d", v, f"alignment={c}")
    assert cli_message.split(": ", 1)[1] == message.split(": ", 1)[1]
    # No vertical level.
    with pytest.raises(ValueError) as e:
        m.rms(160.0, track_file={"cross-level": c})
    assert "no table for the vertical level" in str(e.value) and "--" not in str(e.value)
    assert "no table for the vertical level" in _cli_error(cli, "rigid3d", f"cross-level={c}")
    # An unknown channel.
    with pytest.raises(ValueError, match="`crosslevel` is no channel"):
        m.rms(160.0, track_file={"vertical": v, "crosslevel": c})
    # A file that cannot be read, and one that is no table: the command's messages.
    for bad, text in [(tmp_path, None), (tmp_path / "ft.csv", "wavelength [ft], psd [m^2/(1/m)]\n1,2\n")]:
        if text:
            bad.write_text(text)
        with pytest.raises(ValueError) as e:
            m.rms(160.0, track_file=bad)
        assert str(e.value) == _cli_error(cli, "rigid3d", str(bad)), str(e.value)
    # A track and tables: one or the other.
    with pytest.raises(ValueError, match="give one"):
        m.rms(160.0, track="fra-4", track_file=v)
    with pytest.raises(TypeError, match="track_file"):
        m.rms(160.0, track_file=3)


def test_a_clipped_table_warns_as_the_command_notes(cli, tables):
    t = tables["wide"]
    with pytest.warns(UserWarning) as caught:
        value = railvib.load("rigid").rms(120.0, track_file=t)
    done = cli.run("rms", "--model", "rigid", "--speed", "120", "--track-file", t, "--format", "json")
    assert done.returncode == 0, done.stderr
    assert f"note: {caught[0].message}" in done.stderr.splitlines()
    assert value == json.loads(done.stdout)["rms"]
    # A table within the band says nothing.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        railvib.load("rigid").rms(120.0, track_file=tables["vertical"])
