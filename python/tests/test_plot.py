"""Model.plot against `railvib plot KIND`: the same file, byte for byte, written atomically;
without `out`, a matplotlib Figure of the same data."""

import os

import numpy as np
import pytest

import railvib

KINDS = [
    ("frf", {"speed_kmh": 160.0, "fmax": 5.0, "df": 0.05}, ["--speed", "160", "--fmax", "5", "--df", "0.05"]),
    ("frf", {}, []),
    ("psd", {"speed_kmh": 160.0, "weighting": "wb-en12299"}, ["--speed", "160", "--weighting", "wb-en12299"]),
    ("rms-speed", {"speeds_kmh": [50.0, 100.0, 150.0, 200.0]}, ["--speed", "50:200:50"]),
    ("modes", {"count": 4}, ["--count", "4"]),
    ("comfort", {"speed_kmh": 160.0}, ["--speed", "160"]),
]


@pytest.mark.parametrize("kind, kwargs, flags", KINDS)
def test_the_svg_is_the_command_s(cli, tmp_path, kind, kwargs, flags):
    mine, theirs = tmp_path / "mine.svg", tmp_path / "theirs.svg"
    assert railvib.load("flexible").plot(kind, mine, **kwargs) is None
    done = cli.run("plot", kind, "--model", "flexible", *flags, "--out", str(theirs))
    assert done.returncode == 0, done.stderr
    assert mine.read_bytes() == theirs.read_bytes()
    assert mine.read_text().lstrip().startswith("<svg") or "<svg" in mine.read_text()[:300]


def test_a_png_and_a_track_file_as_the_command_s(cli, tmp_path):
    table = tmp_path / "t.csv"
    omega = np.geomspace(0.01, 60.0, 100).tolist()
    table.write_text("wavenumber [rad/m], psd [mm^2/(rad/m)]\n" + "".join(
        f"{o!r},{1e-2 / (o * o + 0.04)!r}\n" for o in omega))
    mine, theirs = tmp_path / "mine.png", tmp_path / "theirs.png"
    railvib.load("rigid").plot("psd", str(mine), speed_kmh=120.0, track_file=str(table))
    done = cli.run("plot", "psd", "--model", "rigid", "--speed", "120", "--track-file", str(table),
                   "--out", str(theirs))
    assert done.returncode == 0, done.stderr
    assert mine.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert mine.read_bytes() == theirs.read_bytes()


def test_the_file_is_replaced_atomically(tmp_path):
    out = tmp_path / "f.svg"
    out.write_text("old")
    railvib.load("rigid").plot("modes", out, count=2)
    assert out.read_text() != "old" and os.listdir(tmp_path) == ["f.svg"]
    # A figure that cannot be made leaves the file as it was, and no other file.
    with pytest.raises(ValueError):
        railvib.load("rigid").plot("psd", out, speed_kmh=-1.0)
    assert os.listdir(tmp_path) == ["f.svg"]


@pytest.mark.parametrize(
    "kind, out, kwargs, needle",
    [
        ("psd", "x.svg", {}, "plot psd needs speed_kmh"),
        ("rms-speed", "x.svg", {}, "plot rms-speed needs speeds_kmh"),
        ("frf", "x.pdf", {}, "x.pdf`: name the figure .svg or .png"),
        ("bars", "x.svg", {}, "possible values: frf, psd, rms-speed, modes, comfort"),
        ("psd", "x.svg", {"speed_kmh": 100.0, "weighting": "wz"}, "possible values: wb-en12299"),
        ("psd", "x.svg", {"speeds_kmh": [100.0]}, "speeds_kmh goes with rms-speed"),
    ],
)
def test_bad_arguments_are_said_in_python_terms(tmp_path, kind, out, kwargs, needle):
    with pytest.raises(ValueError) as e:
        railvib.load("rigid").plot(kind, tmp_path / out, **kwargs)
    assert needle in str(e.value) and "--" not in str(e.value), str(e.value)
    assert os.listdir(tmp_path) == []


def test_without_out_a_matplotlib_figure_of_the_same_data():
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    m = railvib.load("flexible")
    fig = m.plot("psd", speed_kmh=160.0)
    assert isinstance(fig, Figure)
    axes = [a for a in fig.axes if a.get_visible()]
    psd = m.psd(160.0)
    assert len(axes) == len(m.outputs)
    for ax, output in zip(axes, m.outputs):
        (line,) = ax.get_lines()
        assert line.get_xdata().tolist() == psd["frequency_hz"].tolist()
        assert line.get_ydata().tolist() == psd[output].tolist()
        assert ax.get_yscale() == "log" and output in ax.get_title()
    # The frequency responses per input, one curve per input in each output's panel.
    fig = m.plot("frf", fmax=5.0, df=0.05)
    frf = m.frf(fmax=5.0, df=0.05)
    for ax, output in zip(fig.axes, m.outputs):
        lines = ax.get_lines()
        assert [ln.get_label() for ln in lines] == m.inputs
        for ln, i in zip(lines, m.inputs):
            assert ln.get_ydata().tolist() == frf["outputs"][output][i]["magnitude"].tolist()
    # The comfort classes shaded behind N_MV.
    fig = m.plot("comfort", speed_kmh=160.0)
    assert len(fig.axes[0].patches) == 5
