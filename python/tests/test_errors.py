"""Input errors raise foglab.InputError (a ValueError) with the CLI's one-line message."""
import pytest

import foglab
from conftest import KVH, PAPER, cli_error


def message(call):
    with pytest.raises(foglab.InputError) as e:
        call()
    return str(e.value)


def test_error_classes():
    assert issubclass(foglab.InputError, ValueError)
    assert issubclass(foglab.InternalError, RuntimeError)
    assert not issubclass(foglab.InternalError, ValueError)


@pytest.mark.parametrize("py, cli", [
    (lambda: foglab.simulate(PAPER, rate="1furlong/h"), ("simulate", PAPER, "--rate", "1furlong/h")),
    (lambda: foglab.simulate(PAPER, rate="1e12"), ("simulate", PAPER, "--rate", "1e12")),
    (lambda: foglab.simulate(PAPER, rate=1e12), ("simulate", PAPER, "--rate", "1000000000000.0")),  # repr(1e12)
    (lambda: foglab.simulate(PAPER, duration=0), ("simulate", PAPER, "--duration", "0")),
    (lambda: foglab.simulate(PAPER, duration="10 parsecs"), ("simulate", PAPER, "--duration", "10 parsecs")),
    (lambda: foglab.deadband(PAPER, from_=-1), ("deadband", PAPER, "--from", "-1")),
    (lambda: foglab.deadband(PAPER, from_=1, to=1), ("deadband", PAPER, "--from", "1", "--to", "1")),
    (lambda: foglab.deadband(PAPER, sweep_rate=-1), ("deadband", PAPER, "--sweep-rate", "-1")),
    (lambda: foglab.deadband(PAPER, method="turntable", strategy="adaptive"),
     ("deadband", PAPER, "--method", "turntable", "--strategy", "adaptive")),
    (lambda: foglab.inject(PAPER, rate=0.1, taus=10, format="npy"),
     ("inject", PAPER, "--rate", "0.1", "--taus", "10", "--format", "npy")),
    (lambda: foglab.characterize(PAPER, points=1), ("characterize", PAPER, "--points", "1")),
    (lambda: foglab.allan(KVH, rate_col="nope"), ("allan", KVH, "--rate-col", "nope")),
    (lambda: foglab.allan(KVH, taus="0.1,-1"), ("allan", KVH, "--taus", "0.1,-1")),
    (lambda: foglab.simulate("/no/such.toml"), ("simulate", "/no/such.toml")),
    (lambda: foglab.suppression(PAPER, methods="none,bogus"), ("suppression", PAPER, "--methods", "none,bogus")),
])
def test_messages_are_the_clis(py, cli):
    assert message(py) == cli_error(*cli)


def test_config_errors_name_the_key(tmp_path):
    g = foglab.Gyro.load(PAPER)
    assert "loop.gain" in message(lambda: g.with_(**{"loop.gain": 2.0}))
    assert "crosstalk.nope: unknown key" in message(lambda: g.with_(**{"crosstalk.nope": 1}))
    bad = tmp_path / "bad.toml"
    bad.write_text(open(PAPER).read().replace("gain = 0.25", "gain = 7"))
    assert message(lambda: foglab.Gyro.load(bad)) == cli_error("info", bad)


def test_range_checks_the_cli_parser_makes():
    assert message(lambda: foglab.deadband(PAPER, method="turntable", table_rate=-1)) == \
        "--table-rate: must lie in (0, 100] deg/s (got '-1')"
    assert "--confidence" in message(lambda: foglab.allan(KVH, confidence=1.0))
    assert "--engine" in message(lambda: foglab.simulate(PAPER, engine="warp"))


def test_wrong_types_are_type_errors():
    with pytest.raises(TypeError):
        foglab.simulate(PAPER, rate=[1, 2])
    with pytest.raises(TypeError):
        foglab.simulate(PAPER, rate=True)


def test_array_logs_are_read_as_files_are():
    import numpy as np

    x = np.ones(100)
    x[5] = np.nan
    assert message(lambda: foglab.allan(x, rate_hz=10)) == "<array>:6: 0: not a finite number"
    assert message(lambda: foglab.allan({"a": np.ones(10), "b": np.ones(9)}, rate_hz=10)) == \
        "<array>: column 'b' has 9 rows, column 'a' 10"
    assert message(lambda: foglab.allan(np.ones(100))) == "<array>: no time column: give --rate-hz"
    assert message(lambda: foglab.allan(np.ones((100, 2)), rate_col="7", rate_hz=10)) == \
        "<array>: --rate-col: no column '7' (columns: 0, 1)"
    assert message(lambda: foglab.allan(np.full(100, 1e12), rate_hz=10)).startswith("<array>:1: 0: 1e+12 is out of range")


def test_long_runs_need_allow_long():
    assert message(lambda: foglab.simulate(PAPER, duration="2000h")) == cli_error("simulate", PAPER, "--duration",
                                                                                   "2000h")
