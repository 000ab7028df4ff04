"""The engines run with the GIL released: Python threads run them in parallel."""
import os
import threading
import time

import pytest

import foglab
from conftest import PAPER

# About 0.5 s of the phase engine on one core.
DURATION = 500


def run():
    foglab.simulate(PAPER, rate=0.2, duration=DURATION, trace=False)


def test_python_runs_while_an_engine_runs():
    """Not a timing test: while the engine runs in a thread, this thread keeps executing Python bytecode, which it
    could not if the call held the GIL."""
    t = threading.Thread(target=run)
    ticks = 0
    t.start()
    time.sleep(0.05)
    start = time.perf_counter()
    while t.is_alive():
        ticks += 1
    elapsed = time.perf_counter() - start
    t.join()
    assert elapsed > 0.1, "the run was too short to tell"
    assert ticks > 1000 * elapsed, f"{ticks} Python iterations in {elapsed:.2f} s beside the engine"


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_two_threads_beat_one_after_the_other():
    """Loose: two engines in two threads take less than 1/1.3 of running them in turn, in the best of three tries.
    Timing cannot show it while other jobs hold the cores (a load average above 1 besides this test): then the
    test is skipped, saying so; test_python_runs_while_an_engine_runs shows the GIL released without timing."""
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        run()
        run()
        serial = time.perf_counter() - t0
        threads = [threading.Thread(target=run) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        best = max(best, serial / (time.perf_counter() - t0))
        if best > 1.3:
            return
    load = os.getloadavg()[0]
    if load > 2.0:  # this test itself keeps about one core busy
        pytest.skip(f"speed-up {best:.2f} with a load average of {load:.1f} on {os.cpu_count()} cores")
    assert best > 1.3, f"speed-up {best:.2f} (load average {load:.1f})"
