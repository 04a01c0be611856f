"""Every analysis against the command line: equal bit for bit (floats compared with ==),
with the array shapes and dtypes the API promises."""

import pathlib

import numpy as np
import pytest

import railvib


@pytest.fixture(scope="module")
def flexible():
    return railvib.load("flexible")


def test_a_model_names_its_parts(flexible):
    assert flexible.name == "flexible"
    assert flexible.outputs == ["centre", "front", "rear"]
    assert len(flexible.inputs) == 4 and len(flexible.dofs) == 7
    params = flexible.params
    assert params["fvb"] == 8.0 and params["zeta_c"] == 0.12
    # Derived parameters are there too, at the defaults.
    assert "czc" in params and params["czc"] > 0
    assert set(railvib.models()) >= {"rigid", "flexible", "series_dampers"}
    assert "flexible" in repr(flexible)


@pytest.mark.parametrize(
    "extra",
    [
        {},
        {"set": {"zeta_c": 0.3}},
        {"track": "fra-4"},
        {"track": "white-acceleration:A=1e-7"},
        {"weighting": "wb-en12299"},
        {"method": "quadrature"},
    ],
)
def test_rms_equals_the_cli(flexible, cli, extra):
    args = ["rms", "--model", "flexible", "--speed", "160"]
    for name, value in extra.get("set", {}).items():
        args += ["--set", f"{name}={value}"]
    if "track" in extra:
        args += ["--track", extra["track"]]
    if "weighting" in extra:
        args += ["--weighting", extra["weighting"]]
    if "method" in extra:
        args += ["--method", extra["method"]]
    got = flexible.rms(160.0, **extra)
    want = cli.json(*args)["rms"]
    assert got == want
    assert all(type(v) is float for v in got.values())


def test_a_file_model_equals_the_cli(cli, root):
    path = root / "models" / "series_dampers.rv"
    m = railvib.load(path)
    assert m.name == "series_dampers"
    assert m.rms(120.0) == cli.json("rms", "--model", str(path), "--speed", "120")["rms"]


def test_matrices_equal_the_cli(flexible, cli):
    got = flexible.matrices(set={"fvb": 10.0})
    want = cli.json("matrices", "--model", "flexible", "--set", "fvb=10")["matrices"]
    assert list(got) == list(want)
    n, ni, no = len(flexible.dofs), len(flexible.inputs), len(flexible.outputs)
    shapes = {"M": (n, n), "C": (n, n), "K": (n, n), "Ku": (n, ni), "Cu": (n, ni), "O": (no, n)}
    for name, shape in shapes.items():
        assert got[name].shape == shape and got[name].dtype == np.float64
    for name, m in got.items():
        assert m.tolist() == want[name]["values"], name


def test_modes_equal_the_cli(flexible, cli):
    got = flexible.modes()
    want = cli.json("modes", "--model", "flexible")["modes"]
    assert len(got) == len(want) == len(flexible.dofs)
    for g, w in zip(got, want):
        for key in ("frequency_hz", "damped_hz", "damping_ratio", "dominant", "multiplicity"):
            assert g[key] == w[key], key
        assert g["shape"].dtype == np.complex128 and g["shape"].shape == (len(flexible.dofs),)
    # A shape is an eigenvector: (s^2 M + s C + K) phi = 0 for the mode's eigenvalue.
    mats = flexible.matrices()
    mode = got[0]
    zeta, wn = mode["damping_ratio"], 2 * np.pi * mode["frequency_hz"]
    s = complex(-zeta * wn, wn * np.sqrt(1 - zeta**2))
    residual = (s * s * mats["M"] + s * mats["C"] + mats["K"]) @ mode["shape"]
    assert np.abs(residual).max() < 1e-6 * np.abs(mats["K"] @ mode["shape"]).max()


def test_psd_equals_the_cli(flexible, cli):
    got = flexible.psd(200.0, fmax=5.0, df=0.05)
    header, rows = cli.csv("psd", "--model", "flexible", "--speed", "200", "--fmax", "5", "--df", "0.05")
    outputs = ["centre", "front", "rear"]
    assert header == ["frequency_hz"] + [o + "_m2_per_s4_hz" for o in outputs]
    table = np.array(rows)
    assert got["frequency_hz"].shape == (101,) and got["centre"].dtype == np.float64
    assert got["frequency_hz"].tolist() == table[:, 0].tolist()
    # CSV writes 10 significant digits.
    for k, name in enumerate(outputs, start=1):
        assert np.allclose(got[name], table[:, k], rtol=5e-10, atol=0.0), name
    # The default grid, the command line's: 0 to 20 Hz by 0.01 Hz.
    assert flexible.psd(200.0)["frequency_hz"].shape == (2001,)


def test_sweep_equals_the_cli(flexible, cli):
    got = flexible.sweep([100.0, 150.0, 200.0], set={"fvb": 6.0})
    rows = cli.json("sweep", "--model", "flexible", "--set", "fvb=6", "--speed", "100:200:50")["rows"]
    assert got["speed_kmh"].tolist() == [100.0, 150.0, 200.0]
    for name in flexible.outputs:
        assert got[name].shape == (3,) and got[name].dtype == np.float64
        assert got[name].tolist() == [r["rms"][name] for r in rows]
    # The sweep's values are the RMS at each speed.
    assert got["centre"][2] == flexible.rms(200.0, set={"fvb": 6.0})["centre"]


def test_comfort_equals_the_cli(flexible, cli):
    got = flexible.comfort(200.0, set={"fvb": 10.0})
    want = cli.json("comfort", "--model", "flexible", "--speed", "200", "--set", "fvb=10")
    assert got == want
    assert got["weighting"] == "wb-en12299" and set(got["points"]) == set(flexible.outputs)
    assert got["floor"]["front"]["missing"] == ["x", "y"]
    assert got["floor"]["front"]["n_mv"] == got["points"]["front"]["n_mv"]
    wk = flexible.comfort(200.0, weighting="wk")
    assert wk == cli.json("comfort", "--model", "flexible", "--speed", "200", "--weighting", "wk")


def test_simulate_equals_the_cli(flexible, cli, tmp_path):
    got = flexible.simulate(160.0, 200.0, seed=3)
    out = tmp_path / "run.csv"
    done = cli.run(
        "simulate", "--model", "flexible", "--speed", "160", "--length", "200", "--seed", "3",
        "--sample-rate", "1000", "--out", str(out),
    )
    assert done.returncode == 0, done.stderr
    lines = out.read_text().strip().splitlines()
    header = lines[0].split(",")
    table = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    steps = table.shape[0]
    assert got["time_s"].shape == (steps,) and got["time_s"].dtype == np.float64
    assert got["time_s"].tolist() == table[:, 0].tolist()
    # CSV writes 10 significant digits.
    for name in flexible.outputs:
        assert np.allclose(got[name], table[:, header.index(f"{name}_m_s2")], rtol=5e-10, atol=0.0), name
    for name in flexible.inputs:
        assert np.allclose(got[f"track:{name}"], table[:, header.index(f"{name}_m")], rtol=5e-10, atol=0.0)
    # The seed is the track's: another gives another history, the same gives the same.
    again = flexible.simulate(160.0, 200.0, seed=3)
    other = flexible.simulate(160.0, 200.0, seed=4)
    assert again["centre"].tolist() == got["centre"].tolist()
    assert other["centre"].tolist() != got["centre"].tolist()


def test_three_plane_vehicles_name_their_directions_and_channels():
    car = railvib.load("rigid3d")
    assert car.directions[car.outputs.index("centre_lat")] == "lateral"
    assert car.directions[car.outputs.index("centre")] == "vertical"
    assert car.channels[:3] == ["vertical", "cross-level", "alignment"]
    assert car.inputs[1] == "axle1/cross-level"
    rms = car.rms(160.0)
    plane = railvib.load("rigid").rms(160.0)
    assert abs(rms["centre"] / plane["centre"] - 1) < 1e-10


def test_mean_comfort_in_three_directions_equals_the_cli(cli):
    car = railvib.load("rigid3d")
    got = car.comfort(160.0, percentile="bandwidth")
    want = cli.json("comfort", "--model", "rigid3d", "--speed", "160", "--percentile", "bandwidth")
    assert got == want
    front = got["floor"]["front"]
    assert front["outputs"] == {"x": "front_lon", "y": "front_lat", "z": "front"}
    a = [front[k] for k in ("a_xp95", "a_yp95", "a_zp95")]
    assert abs(front["n_mv"] - 6 * sum(x * x for x in a) ** 0.5) <= 1e-12 * front["n_mv"]
    assert front["class"] in ("very comfortable", "comfortable", "medium")


def test_the_complete_method_equals_the_cli(cli):
    seated = railvib.load(str(pathlib.Path(__file__).resolve().parents[2] / "models/seated3d.rv"))
    got = seated.comfort_complete(160.0, percentile="bandwidth")
    want = cli.json("comfort", "--model", "models/seated3d.rv", "--speed", "160", "--method",
                    "complete", "--percentile", "bandwidth")
    assert got == want
    f, a, d = got["floor"], got["seat_pan"], got["seat_back"]
    n_va = 4 * f["a_zp95"] + 2 * (a["a_ya95"] ** 2 + a["a_za95"] ** 2) ** 0.5 + 4 * d["a_xd95"]
    assert abs(got["n_va"] - n_va) <= 1e-12 * n_va


def test_a_comfort_map_equals_the_cli(cli):
    car = railvib.load("rigid3d")
    got = car.comfort_map([100.0, 150.0], percentile="bandwidth", points=21)
    want = cli.json("comfort", "--model", "rigid3d", "--speed", "100:150:50", "--percentile",
                    "bandwidth", "--points", "21")
    assert got == want
    assert [r["speed_kmh"] for r in got["rows"]] == [100.0, 150.0]
