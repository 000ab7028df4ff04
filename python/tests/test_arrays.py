"""Traces are numpy views of the C++ vectors: no copy, read-only, keeping the result alive."""
import gc

import numpy as np
import pytest

import foglab
from conftest import PAPER


def address(a):
    return a.__array_interface__["data"][0]


def test_simulate_trace_is_a_view():
    r = foglab.simulate(PAPER, rate=0.2, duration=1.0)
    t = r.trace
    assert len(t["time_s"]) == 100 and t["time_s"].dtype == np.float64 and t["resets"].dtype == np.int64
    for a in t.values():
        assert not a.flags.owndata and not a.flags.writeable
        assert a.base is r
    assert address(r.trace["rate_rad_per_s"]) == address(t["rate_rad_per_s"])  # the same memory on every access
    with pytest.raises(ValueError):
        t["rate_rad_per_s"][0] = 1.0
    # The mean of the output samples is the mean rate (which the result reads off the unwrapped ramp instead).
    assert np.mean(t["rate_rad_per_s"]) * 180 / np.pi * 3600 == pytest.approx(r.mean_rate_deg_per_h, rel=1e-3)


def test_views_keep_the_result_alive():
    a = foglab.simulate(PAPER, rate=0.2, duration=0.5).trace["time_s"]
    gc.collect()
    assert a[-1] == pytest.approx(0.495, abs=1e-3)


def test_deadband_and_characterize_traces(tmp_path):
    g = foglab.Gyro.load(PAPER).with_(**{"crosstalk.k": 1e-4, "loop.output_rate_hz": 4000.0})
    r = foglab.deadband(g, from_=-60, to=60, sweep_rate=10)
    t = r.trace
    assert t["time_s"].base is r and address(r.trace["time_s"]) == address(t["time_s"])
    np.testing.assert_allclose(t["output_rad_per_s"] * 180 / np.pi * 3600, r.points.output_deg_per_h, rtol=1e-15)
    c = foglab.characterize(PAPER, engine="phase", points=16)
    np.testing.assert_array_equal(c.trace["error_rad"], c.error_rad)
    assert not c.trace["error_rad"].flags.owndata


def test_allan_curve_is_a_strided_view():
    x = np.random.default_rng(1).normal(size=4096)
    r = foglab.allan(x, rate_hz=100)
    t = r.trace
    assert t["tau_s"].strides[0] > 8  # a column of the C++ vector of points
    np.testing.assert_array_equal(t["tau_s"], r.tau_s)
    np.testing.assert_array_equal(t["deviation_deg_per_h"], r.adev_deg_per_h)


def test_no_trace_when_not_asked():
    r = foglab.simulate(PAPER, rate=0.2, duration=0.5, trace=False)
    assert r.trace is None
    with pytest.raises(foglab.InputError):
        r.report("x.html")
