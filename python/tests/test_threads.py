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


def _child(barrier, out):
    """One engine in a process of its own, timed from a common start (the import is not timed)."""
    barrier.wait()
    t0 = time.time()
    run()
    out.put((t0, time.time()))


def two_processes():
    """The wall time of two engines in two processes at once: what this machine gives two workers right now."""
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    barrier, out = ctx.Barrier(2), ctx.Queue()
    procs = [ctx.Process(target=_child, args=(barrier, out)) for _ in range(2)]
    for p in procs:
        p.start()
    spans = [out.get(timeout=120) for _ in procs]
    for p in procs:
        p.join()
    return max(e for _, e in spans) - min(b for b, _ in spans)


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_two_threads_beat_one_after_the_other():
    """Two engines in two threads take less than 1/1.3 of running them in turn (best of three). On a machine that
    other jobs load, timing cannot show that: then two processes running the same engines at once are the
    reference, and the threads must do as well as they do (within 15 %); when even two processes do not reach
    1.3x, the test is skipped, saying so (test_python_runs_while_an_engine_runs shows the GIL released without
    timing)."""
    tries = []  # (threads, processes) speed-ups of each try, measured back to back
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
        speedup = serial / (time.perf_counter() - t0)
        if speedup > 1.3:
            return
        procs = serial / two_processes()
        if procs >= 1.3 and speedup >= 0.85 * procs:
            return
        tries.append((speedup, procs))
    said = ", ".join(f"threads {t:.2f}x, processes {p:.2f}x" for t, p in tries)
    if all(p < 1.3 for _, p in tries):
        pytest.skip(f"the machine gives no two cores now ({said})")
    pytest.fail(f"two threads do not run as two processes do ({said})")
