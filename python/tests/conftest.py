"""Shared fixtures: the CLI built beside the package (FOGLAB_CLI), the checkout (FOGLAB_SOURCE_DIR), test gyros."""
import json
import os
import subprocess

import pytest

import foglab

SRC = os.environ.get("FOGLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("FOGLAB_CLI", os.path.join(SRC, "build", "foglab"))
PAPER = os.path.join(SRC, "examples", "chen2020.toml")
KVH = os.path.join(SRC, "data", "kvh1750_static.jsonl")
BOARD = os.path.join(SRC, "examples", "board", "BOARD.toml")


def run_cli(*args, expect=0):
    """Runs build/foglab; returns (parsed --json stdout or stdout text, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert p.returncode == expect, f"foglab {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}"
    out = json.loads(p.stdout) if "--json" in args and p.returncode == 0 else p.stdout
    return out, p.stderr


def cli_error(*args):
    """The one-line message of a CLI input error (exit 2), without its 'foglab: error: ' prefix."""
    _, err = run_cli(*args, expect=2)
    line = err.strip().splitlines()[-1]
    assert line.startswith("foglab: error: "), err
    return line[len("foglab: error: "):]


def write_gyro(path, **changes):
    """The paper's gyro with changed keys, written as TOML for the CLI; returns (path, Gyro)."""
    g = foglab.Gyro.load(PAPER).with_(**changes)
    with open(path, "w") as f:
        f.write(g.to_toml())
    return str(path), foglab.Gyro.load(str(path))


@pytest.fixture(scope="session")
def gyros(tmp_path_factory):
    d = tmp_path_factory.mktemp("gyros")
    return {
        "fast": write_gyro(d / "fast.toml", **{"crosstalk.k": 1e-4, "loop.output_rate_hz": 4000.0}),
        "fast5": write_gyro(d / "fast5.toml", **{"crosstalk.k": 1e-5, "loop.output_rate_hz": 1000.0}),
        "supp": write_gyro(d / "supp.toml", **{"crosstalk.k": 1e-3, "loop.ramp_bits": 18}),
        "dir": d,
    }
