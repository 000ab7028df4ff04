#!/usr/bin/env python3
"""The Python package's performance figures (issue 16; the lead measures on an idle machine):

 (a) a study of N self-tests of the paper's gyro (examples/chen2020.toml, injected method, the paper's own procedure:
     a 2400 s sweep at 1.2e-4 (deg/h)/s; deadband's defaults from the gyro sweep 7 times longer): the default
     LocalCluster (one worker process per core, one thread each) against the same cases run one after the other in
     this process (the speedup, from a started cluster whose workers have imported foglab to the last case's
     record, and with the cluster's start), and the study runner's overhead per case: the time a worker spends
     between one case and the next (the scheduler's round trip, the record's transfer) and in run_case outside the
     case, per case, against a case's time; the rest of workers x wall - time in the cases is the run's fixed cost
     (the study's transfer to the workers before the first case, the last cases' imbalance);
 (b) foglab.simulate for 1e8 transit times against the C++ engine (the CLI's `foglab simulate`, best of R runs).

    PYTHONPATH=build/python /usr/bin/python3 bench/study_bench.py [--cases 40] [--smoke] [--cli build/foglab]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import foglab
from foglab import study as st

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
PAPER = os.path.join(ROOT, "examples", "chen2020.toml")


def _import_foglab():
    import foglab  # noqa: F401  (in a worker)


def _stamp_cases():
    """In a worker: wraps foglab.study.run_case so that each record also says when (wall clock) and where the case
    ran; the study's own tasks then carry the timing of the gaps between cases (the scheduler's round trip, the
    record's transfer), which is the runner's cost per case."""
    from foglab import study

    plain = study.run_case
    if getattr(plain, "stamped", False):
        return

    def run_case(state, case):
        start = time.time()
        record = plain(state, case)
        record["bench"] = {"pid": os.getpid(), "start": start, "end": time.time()}
        return record

    run_case.stamped = True
    study.run_case = run_case


def _per_case_gaps(records):
    """The time a worker spends between cases and in run_case outside the case's own seconds, summed."""
    by_worker = {}
    for r in records:
        b = r["bench"]
        by_worker.setdefault(b["pid"], []).append((b["start"], b["end"], r["seconds"]))
    idle = 0.0
    for runs in by_worker.values():
        runs.sort()
        idle += sum(nxt[0] - cur[1] for cur, nxt in zip(runs, runs[1:]))
        idle += sum(end - start - seconds for start, end, seconds in runs)
    return idle, sum(len(runs) - 1 for runs in by_worker.values())


def study_bench(cases):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "bench.toml")
        with open(path, "w") as f:
            f.write(f'[study]\nname = "bench"\ngyro = "{PAPER}"\nprocedure = "deadband"\nseed = 1\ndraws = {cases}\n'
                    '[options]\nmethod = "injected"\nsweep_rate = 1.2e-4\npoints = false\n')
        study = st.Study(path)
        t0 = time.perf_counter()
        for i in range(cases):
            c = study.case(i)
            foglab.deadband(study.case_gyro(c), **study.case_options(c))
        serial = time.perf_counter() - t0

        from dask.distributed import Client, LocalCluster

        workers = os.cpu_count() or 1
        t0 = time.perf_counter()
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None, silence_logs=40) as cluster, Client(cluster) as client:
            # The cluster's start includes each worker's first `import foglab` (numpy, the extension): a fixed
            # cost of the run, not of a case, so it is paid here, outside the run's figure.
            client.run(_import_foglab)
            client.run(_stamp_cases)
            started = time.perf_counter()
            records = st.run(study, os.path.join(d, "bench.jsonl"), client=client, quiet=True)
            ran = time.perf_counter()
        total = time.perf_counter() - t0
        in_cases = sum(r["seconds"] for r in records)
        assert all(r["status"] == "ok" for r in records), [r.get("error") for r in records]
        idle, gaps = _per_case_gaps(records)
        return {"cases": cases, "workers": workers, "serial_s": serial, "cluster_run_s": ran - started,
                "cluster_total_s": total, "speedup_run": serial / (ran - started), "speedup_total": serial / total,
                "case_mean_s": in_cases / cases,
                "overhead_per_case": idle / gaps / (in_cases / cases),
                "fixed_s": workers * (ran - started) - in_cases - idle}


def simulate_bench(cli, taus, repeats):
    g = foglab.Gyro.load(PAPER)
    tau = g.info().tau_s
    duration = repr(taus * tau)
    cmd = [cli, "simulate", PAPER, "--rate", "0.2", "--duration", duration, "--json", "--quiet", "--allow-long"]
    best_cli = best_py = best_py_trace = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
        best_cli = min(best_cli, time.perf_counter() - t0)
        t0 = time.perf_counter()
        r = foglab.simulate(g, rate=0.2, duration=duration, trace=False)
        best_py = min(best_py, time.perf_counter() - t0)
        t0 = time.perf_counter()
        foglab.simulate(g, rate=0.2, duration=duration)
        best_py_trace = min(best_py_trace, time.perf_counter() - t0)
        assert r.to_dict() == out
    return {"taus": out["steps"], "cli_s": best_cli, "python_s": best_py, "python_trace_s": best_py_trace,
            "python_over_cli": best_py / best_cli - 1.0, "python_trace_over_cli": best_py_trace / best_cli - 1.0}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--cases", type=int, default=40)
    p.add_argument("--taus", type=float, default=1e8)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "foglab"))
    p.add_argument("--smoke", action="store_true", help="4 cases, 1e7 transit times, one repeat: that it runs")
    a = p.parse_args()
    if a.smoke:
        a.cases, a.taus, a.repeats = 4, 1e7, 1
    s = study_bench(a.cases)
    print(f"study of {s['cases']} self-tests of the paper's gyro: serial {s['serial_s']:.2f} s, LocalCluster of "
          f"{s['workers']} workers {s['cluster_run_s']:.2f} s ({s['cluster_total_s']:.2f} s with its start): "
          f"{s['speedup_run']:.2f}x ({s['speedup_total']:.2f}x); a case {s['case_mean_s']:.3f} s, runner overhead "
          f"{100 * s['overhead_per_case']:.2f} % of a case, the run's fixed cost {s['fixed_s']:.2f} worker-s")
    m = simulate_bench(a.cli, a.taus, a.repeats)
    print(f"simulate, {m['taus']:.3g} transit times: C++ (foglab simulate) {m['cli_s']:.3f} s, Python "
          f"{m['python_s']:.3f} s ({100 * m['python_over_cli']:+.2f} %), with the trace {m['python_trace_s']:.3f} s "
          f"({100 * m['python_trace_over_cli']:+.2f} %)")
    print(json.dumps({"study": s, "simulate": m}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
