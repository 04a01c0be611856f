"""The package as a user meets it: help texts, stubs, the module's example, the Figure 4 script."""

import doctest
import importlib.resources
import subprocess
import sys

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
