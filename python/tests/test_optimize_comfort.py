"""N_MV as a design objective from Python: the optimum and objective equal the command line's."""

import pytest

import railvib


def test_n_mv_at_a_floor_point_equals_the_cli(root, cli):
    flexible = railvib.load(str(root / "models/flexible.rv"))
    got = flexible.optimize({"zeta_c": (0.05, 0.4)}, output="centre", speed_kmh=160.0, objective="n_mv")
    doc = cli.json(
        "optimize", "--model", "models/flexible.rv", "--param", "zeta_c=0.05:0.4",
        "--objective", "n_mv", "--output", "centre", "--speed", "160",
    )
    assert got["optimum"]["zeta_c"] == doc["optimum"]["zeta_c"]
    assert got["objective"] == doc["objective"]
    assert got["converged"]


def test_n_mv_requests_are_checked(root):
    flexible = railvib.load(str(root / "models/flexible.rv"))
    with pytest.raises(ValueError, match="floor point"):
        flexible.optimize({"zeta_c": (0.05, 0.4)}, speed_kmh=160.0, objective="n_mv")
    with pytest.raises(ValueError, match="along goes with"):
        flexible.optimize(
            {"zeta_c": (0.05, 0.4)}, output="centre", along="carbody", speed_kmh=160.0, objective="n_mv"
        )
    with pytest.raises(ValueError, match="Wb"):
        flexible.optimize(
            {"zeta_c": (0.05, 0.4)}, output="centre", weighting="wd", speed_kmh=160.0, objective="n_mv"
        )
