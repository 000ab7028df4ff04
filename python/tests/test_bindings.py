"""Every binding against the CLI's --json on the same inputs: the same numbers, bit for bit."""
import numpy as np
import pytest

import foglab
from conftest import BOARD, KVH, PAPER, run_cli, write_gyro


def same(py_result, *cli_args):
    cli, _ = run_cli(*cli_args, "--json")
    assert py_result.to_dict() == cli
    return cli


def test_info():
    same(foglab.Gyro.load(PAPER).info(), "info", PAPER)


def test_simulate(tmp_path):
    r = foglab.simulate(PAPER, rate=0.2, duration=0.5, out=tmp_path / "py.csv")
    cli, _ = run_cli("simulate", PAPER, "--rate", "0.2", "--duration", "0.5", "--json", "--out", tmp_path / "py.csv")
    assert r.to_dict() == cli
    assert r.mean_rate_deg_per_h == cli["mean_rate_deg_per_h"] and r.locked == cli["locked"]
    # Rates as strings with units and numbers in deg/h are the same input.
    assert foglab.simulate(PAPER, rate="0.2deg/h", duration="500ms").to_dict()["mean_rate_deg_per_h"] == \
        cli["mean_rate_deg_per_h"]


def test_simulate_sample_engine():
    g = PAPER.replace("chen2020.toml", "chen2020_drive.toml")
    same(foglab.simulate(g, rate=0.02, duration=0.02, engine="sample"), "simulate", g, "--rate", "0.02", "--duration",
         "0.02", "--engine", "sample")


def test_deadband_injected(gyros, tmp_path):
    path, g = gyros["fast"]
    r = foglab.deadband(g, from_=-60, to=60, sweep_rate=10)
    cli = same(r, "deadband", path, "--from", "-60", "--to", "60", "--sweep-rate", "10", "--quiet")
    assert r.fit.lower_deg_per_h == cli["fit"]["lower_deg_per_h"]
    assert r.theory_half_width_deg_per_h == pytest.approx(0.5 * (cli["theory_upper_deg_per_h"] -
                                                                 cli["theory_lower_deg_per_h"]))
    np.testing.assert_array_equal(r.points.time_s, cli["points"]["time_s"])
    # --no-points
    same(foglab.deadband(g, from_=-60, to=60, sweep_rate=10, points=False), "deadband", path, "--from", "-60", "--to",
         "60", "--sweep-rate", "10", "--quiet", "--no-points")


def test_deadband_turntable_and_adaptive(gyros):
    path, g = gyros["fast5"]
    same(foglab.deadband(g, method="turntable", table_rate=1), "deadband", path, "--method", "turntable",
         "--table-rate", "1", "--quiet")
    path, g = gyros["fast"]
    r = foglab.deadband(g, strategy="adaptive")
    assert isinstance(r, foglab.AdaptiveSearchResult)
    same(r, "deadband", path, "--strategy", "adaptive", "--quiet")


def test_characterize():
    same(foglab.characterize(PAPER, engine="phase", points=16), "characterize", PAPER, "--engine", "phase", "--points",
         "16")
    same(foglab.characterize(PAPER, engine="sample", points=4, taus=20), "characterize", PAPER, "--engine", "sample",
         "--points", "4", "--taus", "20")


def test_inject(tmp_path):
    same(foglab.inject(PAPER, rate=0.3, taus=100), "inject", PAPER, "--rate", "0.3", "--taus", "100")
    text, _ = run_cli("inject", PAPER, "--rate", "0.058", "--taus", "1000", "--format", "c")
    assert foglab.inject(PAPER, rate=0.058, taus=1000, format="c").text == text
    r = foglab.inject(PAPER, rate="0.01lsb", taus=64, out=tmp_path / "steps.hex")
    assert r.text == "" and (tmp_path / "steps.hex").exists()


def test_allan_file_and_arrays():
    args = ("--rate-col", "wx,wy", "--units", "deg/s", "--rate-hz", "250", "--modified")
    r = foglab.allan(KVH, rate_col=["wx", "wy"], units="deg/s", rate_hz=250, modified=True)
    cli = same(r, "allan", KVH, *args)
    assert r.arw_deg_per_sqrt_h == cli["arw_deg_per_sqrt_h"]
    # The same numbers from arrays (the log read by the caller): identical but for the log's name and its timestamps
    # (the arrays here have no time column, as --time-col none).
    import json

    rows = [json.loads(x) for x in open(KVH)]
    data = {"wx": np.array([r_["wx"] for r_ in rows]), "wy": np.array([r_["wy"] for r_ in rows])}
    a = foglab.allan(data, rate_col="wx,wy", units="deg/s", rate_hz=250, modified=True)
    cli_nt, _ = run_cli("allan", KVH, *args, "--time-col", "none", "--json")
    d = a.to_dict()
    assert d["log"] == "<array>"
    d["log"] = cli_nt["log"]
    assert d == cli_nt


def test_analyze_file_and_arrays(tmp_path):
    # A sweep of 6000 output samples: the log-only fit takes under a second.
    path, g = write_gyro(tmp_path / "g.toml", **{"crosstalk.k": 1e-4, "loop.output_rate_hz": 1000.0})
    sweep = tmp_path / "sweep.csv"
    foglab.deadband(g, from_=-60, to=60, sweep_rate=20, out=sweep)
    r = foglab.analyze(sweep)
    same(r, "analyze", sweep)
    same(foglab.analyze(sweep, gyro=g), "analyze", sweep, "--gyro", path)
    cols = np.genfromtxt(sweep, delimiter=",", names=True)
    arrays = {name: np.ascontiguousarray(cols[name]) for name in cols.dtype.names}
    a = foglab.analyze(arrays).to_dict()
    f = r.to_dict()
    assert a.pop("log") == "<array>"
    f.pop("log")
    assert a == f


def test_board():
    same(foglab.board(BOARD, procedure="open-loop", levels=3, level_time=0.01), "board", BOARD, "--procedure",
         "open-loop", "--levels", "3", "--level-time", "0.01")
    same(foglab.board(BOARD, procedure="paper", target=0, injector=1, sweep_rate=0.2), "board", BOARD, "--procedure",
         "paper", "--target", "0", "--injector", "1", "--sweep-rate", "0.2")


def test_suppression(gyros):
    path, g = gyros["supp"]
    same(foglab.suppression(g, methods=["none", "phase-jumps", "random-walk-modulation"], settle=0.5, dwell=0.5,
                            noise_duration=4),
         "suppression", path, "--methods", "none,phase-jumps,random-walk-modulation", "--settle", "0.5", "--dwell",
         "0.5", "--noise-duration", "4", "--quiet")


def test_seed_overrides_the_config(gyros):
    path, g = gyros["fast"]
    noisy = g.with_(**{"noise.arw_deg_per_sqrt_h": 0.001})
    a = foglab.simulate(noisy, rate=1, duration=0.2, seed=7).to_dict()
    assert a["seed"] == 7
    assert a == foglab.simulate(noisy.with_(**{"noise.seed": 7}), rate=1, duration=0.2).to_dict()


def test_reports_are_the_clis(gyros, tmp_path):
    """The page's data (the --json object and the charts) is the CLI's for the same run."""
    import json
    import re

    path, g = gyros["fast"]

    def page_data(file):
        html = open(file).read()
        m = re.search(r'<script type="application/json" id="foglab-data">(.*?)</script>', html, re.S)
        assert m, "no data block in the page"
        d = json.loads(m.group(1))
        d.pop("version", None)
        return d

    foglab.deadband(g, from_=-60, to=60, sweep_rate=10).report(tmp_path / "py.html")
    run_cli("deadband", path, "--from", "-60", "--to", "60", "--sweep-rate", "10", "--quiet", "--report",
            tmp_path / "cli.html")
    assert page_data(tmp_path / "py.html") == page_data(tmp_path / "cli.html")
    foglab.simulate(PAPER, rate=0.2, duration=2).report(tmp_path / "s.html")
    run_cli("simulate", PAPER, "--rate", "0.2", "--duration", "2", "--quiet", "--report", tmp_path / "sc.html")
    assert page_data(tmp_path / "s.html") == page_data(tmp_path / "sc.html")


def test_plan_and_the_firmware_strategy(gyros):
    same(foglab.plan(PAPER), "plan", PAPER)
    same(foglab.plan(PAPER, precision="5%"), "plan", PAPER, "--precision", "5%")
    path, g = gyros["fast"]
    r = foglab.deadband(g, strategy="firmware", engine="phase")
    assert isinstance(r, foglab.FirmwareSelftestResult) and r.strategy == "firmware"
    same(r, "deadband", path, "--strategy", "firmware", "--engine", "phase", "--quiet")
