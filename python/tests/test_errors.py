"""Every error class, with the command line's messages."""

import json
import pathlib

import pytest

import railvib

SDOF = str(pathlib.Path(__file__).resolve().parents[2] / "tests/models/sdof.rv")


def test_error_classes_are_value_errors():
    assert issubclass(railvib.ModelError, ValueError)
    assert issubclass(railvib.AnalysisError, ValueError)
    assert railvib.ModelError is not railvib.AnalysisError


def test_a_bad_file_raises_model_error_with_the_rendered_diagnostics(tmp_path, cli):
    bad = tmp_path / "bad.rv"
    bad.write_text(
        'vehicle bad "a body without mass"\n'
        "body car: rigid { bounce z }\n"
        "input track at 0\n"
        "vertical spring { between car and track at = 0 stiffness = 1e5 }\n"
        "output top on car at 0\n"
    )
    with pytest.raises(railvib.ModelError) as e:
        railvib.load(bad)
    message = str(e.value)
    assert f"{bad}:2:" in message and "^" in message, message
    # The command line prints the same diagnostics.
    done = cli.run("check", str(bad))
    assert done.returncode == 1 and message in done.stderr
    # And as data, the same as its JSON: a missing mass, E0019, at line 2.
    done = cli.run("check", str(bad), "--format", "json")
    assert done.returncode == 1
    assert e.value.diagnostics == json.loads(done.stdout)["errors"]
    (only,) = e.value.diagnostics
    assert (only["code"], only["primary"]["line"]) == ("E0019", 2), only


def test_a_file_not_in_utf8_is_e0001_at_its_first_bad_byte(tmp_path):
    bad = tmp_path / "latin1.rv"
    bad.write_bytes('vehicle q "20 °C"\n'.encode("latin-1"))
    with pytest.raises(railvib.ModelError) as e:
        railvib.load(bad)
    (only,) = e.value.diagnostics
    assert only["code"] == "E0001" and only["primary"]["start"] == 14, only


def test_unknown_model_names_the_compiled_ones():
    with pytest.raises(ValueError) as e:
        railvib.load("bogie")
    assert not isinstance(e.value, railvib.ModelError)
    assert "rigid, flexible" in str(e.value)


@pytest.mark.parametrize(
    "call, cli_args, needle",
    [
        (lambda m: m.rms(-5.0), ["rms", "--speed", "-5"], "speed must be positive"),
        (lambda m: m.rms(100.0, set={"nosuch": 1.0}), ["rms", "--speed", "100", "--set", "nosuch=1"], "unknown parameter `nosuch`"),
        (lambda m: m.rms(100.0, set={"czc": 1.0}), ["rms", "--speed", "100", "--set", "czc=1"], "derived"),
        (lambda m: m.rms(100.0, track="bumpy"), ["rms", "--speed", "100", "--track", "bumpy"], "unknown track `bumpy`"),
        (lambda m: m.rms(100.0, track="fra-4", method="exact"), ["rms", "--speed", "100", "--track", "fra-4", "--method", "exact"], "rational track"),
        (lambda m: m.psd(100.0, fmax=-1.0), ["psd", "--speed", "100", "--fmax", "-1"], "fmax -1, df 0.01: need 0 < fmax"),
        (lambda m: m.simulate(100.0, -3.0), ["simulate", "--speed", "100", "--length", "-3"], "length_m -3: a positive track length"),
        (lambda m: m.sweep([100.0, 0.0]), ["sweep", "--speed", "0:100:100"], "speed must be positive"),
        (lambda m: m.comfort(100.0, points=2), ["comfort", "--speed", "100", "--points", "2"], "points 2: between 3 and 10000"),
    ],
)
def test_bad_arguments_raise_value_error_with_the_cli_message(call, cli_args, needle, cli):
    m = railvib.load("rigid")
    with pytest.raises(ValueError) as e:
        call(m)
    assert not isinstance(e.value, (railvib.ModelError, railvib.AnalysisError))
    message = str(e.value)
    assert needle in message, message
    # Python names its own arguments (`fmax`, `length_m`), the command line its flags; what
    # is wrong, after the first colon, is said the same.
    assert "--" not in message, message
    done = cli.run(cli_args[0], "--model", "rigid", *cli_args[1:])
    assert done.returncode == 2
    reason = message.split(": ", 1)[-1]
    assert reason in done.stderr, (message, done.stderr)


def test_bad_choices_list_the_allowed_values():
    m = railvib.load("rigid")
    with pytest.raises(ValueError, match="possible values: auto, exact, quadrature"):
        m.rms(100.0, method="fast")
    with pytest.raises(ValueError, match="wb-en12299, wb-iso8041, wk, wd"):
        m.rms(100.0, weighting="wz")
    with pytest.raises(ValueError, match="a dict of parameter name to value"):
        m.rms(100.0, set=[("zeta_c", 0.2)])


def test_a_model_that_cannot_be_analysed_raises_analysis_error(cli):
    m = railvib.load("flexible")
    with pytest.raises(railvib.AnalysisError) as e:
        m.rms(200.0, set={"kzc": 0.0})
    message = str(e.value)
    assert "K is singular" in message and "`zc`" in message, message
    done = cli.run("rms", "--model", "flexible", "--speed", "200", "--set", "kzc=0")
    assert done.returncode == 1 and message in done.stderr


def test_an_undamped_mode_is_an_unbounded_rms_as_on_the_command_line(cli):
    m = railvib.load(SDOF)
    for method in ["auto", "exact", "quadrature"]:
        with pytest.raises(railvib.AnalysisError) as e:
            m.rms(100.0, set={"c": 0.0}, method=method)
        message = str(e.value)
        assert "the RMS is unbounded" in message and "1.0066 Hz" in message, message
    done = cli.run("rms", "--model", "tests/models/sdof.rv", "--speed", "100", "--set", "c=0")
    assert done.returncode == 1 and message in done.stderr


def test_an_unconverged_quadrature_raises_unless_allowed(cli):
    m = railvib.load(SDOF)
    with pytest.raises(railvib.AnalysisError, match="did not converge"):
        m.rms(100.0, set={"c": 1e-6}, method="quadrature")
    value = m.rms(100.0, set={"c": 1e-6}, method="quadrature", allow_unconverged=True)["top"]
    assert abs(value / 4703.064 - 1.0) < 1e-5, value


def test_a_files_warnings_are_those_of_check(cli):
    root = pathlib.Path(__file__).resolve().parents[2]
    path = str(root / "tests/bad_models/warnings/unused_parameter.rv")
    model = railvib.load(path)
    done = cli.run("check", path, "--format", "json")
    assert done.returncode == 0, done.stderr
    assert model.warnings == json.loads(done.stdout)["warnings"]
    (only,) = model.warnings
    assert (only["code"], only["severity"], only["primary"]["line"]) == ("W0001", "warning", 7)
    assert railvib.load("rigid").warnings == []


@pytest.mark.parametrize(
    "model, call, cli_args, python_terms",
    [
        # The runtime's advice names the argument to change: Python's, not the flag.
        ("rigid3d", lambda m: m.rms(160.0, track="fra-4"), ["rms", "--speed", "160", "--track", "fra-4"],
         'track="ore-b176-high"'),
        (SDOF, lambda m: m.rms(100.0, set={"c": 1e-6}, method="quadrature"),
         ["rms", "--speed", "100", "--set", "c=1e-6", "--method", "quadrature"], "allow_unconverged=True"),
    ],
)
def test_the_runtime_s_advice_is_in_python_terms(cli, model, call, cli_args, python_terms):
    with pytest.raises(ValueError) as e:
        call(railvib.load(model))
    message = str(e.value)
    assert python_terms in message and "--" not in message, message
    done = cli.run(cli_args[0], "--model", model, *cli_args[1:])
    assert done.returncode != 0 and "--" in done.stderr.split("error: ", 1)[-1]
    # The same reason up to the advice.
    assert message.split("`")[0] in done.stderr, (message, done.stderr)


def test_a_model_that_needs_a_speed_says_how_to_give_it_in_python_terms(root):
    bogie = railvib.load(str(root / "examples/bogie.rv"))
    with pytest.raises(ValueError) as e:
        bogie.modes()
    message = str(e.value)
    assert 'set={"speed": 50}' in message and "--" not in message, message
    # Given so, it answers.
    assert bogie.modes(set={"speed": 50.0})[0]["frequency_hz"] > 0
