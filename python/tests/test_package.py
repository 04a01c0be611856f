"""The package as a user meets it: help texts, stubs, the module's example, the Figure 4 script."""

import doctest
import importlib.resources
import subprocess
import sys

import numpy as np
import pytest

import railvib


def test_every_analysis_documents_itself():
    for name in ("rms", "psd", "sweep", "comfort", "simulate", "modes", "matrices"):
        doc = getattr(railvib.Model, name).__doc__
        assert doc and len(doc.split()) > 15, name
    assert "km/h" in railvib.Model.rms.__doc__ and "exact" in railvib.Model.rms.__doc__
    assert "GIL" in railvib.Model.sweep.__doc__
    assert "diagnostics" in railvib.load.__doc__


def test_the_package_ships_its_stubs_and_marker():
    files = {p.name for p in importlib.resources.files("railvib").iterdir()}
    assert {"_native.pyi", "py.typed", "__init__.py"} <= files, files


def test_the_module_example_runs():
    failures, tried = doctest.testmod(railvib)
    assert tried >= 2 and failures == 0


def test_the_figure_4_script(tmp_path, root):
    out = tmp_path / "figure4.png"
    done = subprocess.run(
        [sys.executable, str(root / "python" / "examples" / "figure4.py"), str(out)],
        capture_output=True, text=True, check=False,
    )
    assert done.returncode == 0, done.stderr
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        assert "matplotlib is not installed" in done.stdout
        # The rigid carbody's centre at 80 km/h, as the sweep gives it.
        rigid = railvib.load("rigid").sweep([80.0])["centre"][0]
        assert f"{rigid:8.4f}" in done.stdout
    else:
        assert out.stat().st_size > 10_000 and done.stdout.strip() == f"wrote {out}"



def test_defaults_equal_the_command_line_s(cli, tmp_path):
    # simulate's seed and psd's grid are the command line's defaults.
    m = railvib.load("rigid")
    out = tmp_path / "run.csv"
    done = cli.run("simulate", "--model", "rigid", "--speed", "160", "--length", "50",
                   "--sample-rate", "1000", "--out", str(out))
    assert done.returncode == 0, done.stderr
    lines = out.read_text().strip().splitlines()
    centre = [float(line.split(",")[lines[0].split(",").index("centre_m_s2")]) for line in lines[1:]]
    # CSV writes 10 significant digits.
    assert np.allclose(m.simulate(160.0, 50.0)["centre"], centre, rtol=5e-10, atol=0.0)
    header, rows = cli.csv("psd", "--model", "rigid", "--speed", "160")
    assert m.psd(160.0)["frequency_hz"].tolist() == [r[0] for r in rows]


def test_the_namespace_is_the_api_and_arguments_are_typed():
    assert railvib.__version__ == "0.1.0"
    # Exactly the public names: nothing imported (not even `annotations`) leaks.
    public = {n for n in dir(railvib) if not n.startswith("_")}
    assert public == set(railvib.__all__) - {"__version__"}, public
    assert len(railvib.__all__) == len(set(railvib.__all__))
    assert all(hasattr(railvib, n) for n in railvib.__all__)
    m = railvib.load("rigid")
    for bad in ("200", True, None):
        with pytest.raises(TypeError, match="speed_kmh"):
            m.rms(bad)
    with pytest.raises(TypeError, match="speed_kmh"):
        m.optimize({"zeta_c": (0.1, 0.4)}, output="centre", speed_kmh="200")
    with pytest.raises(TypeError, match="speeds_kmh"):
        m.sweep("100")
    # Weighted PSD and sweep, as the command line's --weighting.
    assert m.sweep([100.0], weighting="wb-en12299")["front"][0] == m.rms(100.0, weighting="wb-en12299")["front"]


def test_the_stubs_list_every_native_function_and_method():
    import ast

    from railvib import _native

    stub = ast.parse((importlib.resources.files("railvib") / "_native.pyi").read_text())
    functions = {n.name for n in stub.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: {m.name for m in n.body if isinstance(m, ast.FunctionDef)}
               for n in stub.body if isinstance(n, ast.ClassDef)}
    native = {n for n in dir(_native) if not n.startswith("_")}
    assert functions | set(classes) == native, native ^ (functions | set(classes))
    for name in ("NativeModel", "NativeTrack"):
        methods = {n for n in dir(getattr(_native, name)) if not n.startswith("_")}
        assert classes[name] == methods, (name, methods ^ classes[name])
