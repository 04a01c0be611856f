"""Model.frf against `railvib frf --format json`: the same grid, responses, units and
phases, bit for bit; the command's defaults; errors in Python's terms."""

import numpy as np
import pytest

import railvib


def _equal(py: dict, doc: dict) -> None:
    """``py`` (numpy arrays) is the command's JSON ``doc``, float for float."""
    assert py["model"] == doc["model"]
    assert py["speed_kmh"] == doc["speed_kmh"] and py["quantity"] == doc["quantity"]
    assert py["frequency_hz"].dtype == np.float64
    assert py["frequency_hz"].tolist() == doc["frequency_hz"]
    assert list(py["outputs"]) == list(doc["outputs"])
    for output, responses in doc["outputs"].items():
        assert list(py["outputs"][output]) == list(responses), output
        for of, r in responses.items():
            mine = py["outputs"][output][of]
            assert mine["unit"] == r["unit"], (output, of)
            assert mine["magnitude"].tolist() == r["magnitude"], (output, of)
            assert mine["phase_deg"].tolist() == r["phase_deg"], (output, of)


@pytest.mark.parametrize(
    "model, kwargs, flags",
    [
        ("rigid", {}, []),
        ("flexible", {"speed_kmh": 160.0, "fmax": 5.0, "df": 0.05}, ["--speed", "160", "--fmax", "5", "--df", "0.05"]),
        ("flexible", {"quantity": "acceleration", "set": {"zeta_c": 0.3}, "fmax": 3.0},
         ["--quantity", "acceleration", "--set", "zeta_c=0.3", "--fmax", "3"]),
        # Three channels: per input, then the whole track of each channel.
        ("rigid3d", {"speed_kmh": 120.0, "fmax": 4.0, "df": 0.1}, ["--speed", "120", "--fmax", "4", "--df", "0.1"]),
    ],
)
def test_frf_equals_the_cli_json(cli, model, kwargs, flags):
    m = railvib.load(model)
    py = m.frf(**kwargs)
    _equal(py, cli.json("frf", "--model", model, *flags))
    totals = {of for r in py["outputs"].values() for of in r if of.startswith("track")}
    if "speed_kmh" in kwargs:
        assert "track" in totals
        if model == "rigid3d":
            assert {"track:cross-level", "track:alignment"} <= totals, totals
    else:
        assert not totals and py["speed_kmh"] is None


def test_frf_defaults_are_the_command_s(cli):
    # 0 to 20 Hz by 0.01 Hz, displacement, no speed: as `railvib frf` with no options.
    m = railvib.load("rigid")
    py = m.frf()
    assert len(py["frequency_hz"]) == 2001 and py["frequency_hz"][-1] == 20.0
    assert py["quantity"] == "displacement"
    (of,) = [k for k in py["outputs"]["centre"] if k == m.inputs[0]]
    assert py["outputs"]["centre"][of]["unit"] == "m/m"
    # At 0 Hz a carbody follows its wheels: the four inputs' transmissibilities sum to one.
    total = sum(py["outputs"]["centre"][i]["magnitude"][0] for i in m.inputs)
    assert abs(total - 1.0) < 1e-9, total


@pytest.mark.parametrize(
    "kwargs, flags, needle",
    [
        ({"fmax": -1.0}, ["--fmax", "-1"], "fmax -1, df 0.01: need 0 < fmax"),
        ({"speed_kmh": -5.0}, ["--speed", "-5"], "speed must be positive"),
        ({"set": {"nosuch": 1.0}}, ["--set", "nosuch=1"], "unknown parameter `nosuch`"),
    ],
)
def test_frf_errors_are_the_command_s_in_python_terms(cli, kwargs, flags, needle):
    with pytest.raises(ValueError) as e:
        railvib.load("rigid").frf(**kwargs)
    message = str(e.value)
    assert needle in message and "--" not in message, message
    done = cli.run("frf", "--model", "rigid", *flags)
    assert done.returncode == 2 and message.split(": ", 1)[-1] in done.stderr


def test_frf_quantity_is_checked():
    m = railvib.load("rigid")
    with pytest.raises(ValueError, match="possible values: displacement, acceleration"):
        m.frf(quantity="velocity")
    with pytest.raises(TypeError, match="speed_kmh"):
        m.frf("200")
