"""Gyro: load, from_dict, with_, to_toml, info, pickling."""
import pickle

import pytest

import foglab
from conftest import PAPER, run_cli


def test_round_trips():
    g = foglab.Gyro.load(PAPER)
    assert g.name == "chen2020"
    d = g.to_dict()
    assert d["crosstalk"]["k"] == 1.6e-7 and d["loop"]["ramp_reset"] == "bipolar"
    assert foglab.Gyro.from_dict(d).to_toml() == g.to_toml()
    assert foglab.Gyro.from_toml(g.to_toml()).to_dict() == d
    assert pickle.loads(pickle.dumps(g)).to_dict() == d
    cli, _ = run_cli("info", PAPER, "--json")
    assert d == cli["config"]


def test_with_is_a_changed_copy():
    g = foglab.Gyro.load(PAPER)
    h = g.with_(**{"crosstalk.k": 2e-7, "noise.seed": 5, "name": "other"})
    assert h.to_dict()["crosstalk"]["k"] == 2e-7 and h.name == "other" and h.to_dict()["noise"]["seed"] == 5
    assert g.to_dict()["crosstalk"]["k"] == 1.6e-7
    # The closed-form band scales with k.
    lo, hi = g.info().dead_band_theory_deg_per_h
    lo2, hi2 = h.info().dead_band_theory_deg_per_h
    assert (hi2 - lo2) / (hi - lo) == pytest.approx(2e-7 / 1.6e-7, rel=1e-6)


def test_docstrings_carry_the_cli_help():
    for f, option in [(foglab.simulate, "--duration"), (foglab.deadband, "--sweep-rate"), (foglab.allan, "--rate-hz"),
                      (foglab.analyze, "--applied-col"), (foglab.inject, "--taus"), (foglab.board, "--level-time"),
                      (foglab.suppression, "--jump-interval"), (foglab.characterize, "--points")]:
        assert option in f.__doc__, f.__name__
    assert "Gyro.load" in foglab.Gyro.__doc__
