"""Parameter studies on Dask: many gyros, one procedure, results in an append-only JSON Lines store.

A study file (TOML, docs/studies.md)::

    [study]
    name = "lot"
    gyro = "../examples/chen2020.toml"   # the base gyro, relative to the study file
    procedure = "deadband"               # simulate | deadband | characterize | inject | suppression | plan | info
    seed = 2024                          # the study seed: each case's draws and noise seed derive from it
    draws = 200                          # random cases per grid point (when [vary] draws at random)

    [options]                            # the procedure's keyword arguments, as foglab.deadband(...) takes them
    method = "injected"

    [vary]                               # config keys ("section.key") or options ("options.name")
    "crosstalk.k" = { lognormal = { median = 1.6e-7, factor = 2.0 } }
    "noise.arw_deg_per_sqrt_h" = 0.0003                        # a constant
    "loop.gain" = [0.2, 0.25]                                  # a list: a grid axis
    "site.latitude_deg" = { range = { start = 0, stop = 60, num = 4 } }   # evenly spaced, ends included
    "optics.coil_length_m" = { normal = { mean = 2200, sd = 20 } }        # also uniform = { low, high }

    [spec]                               # yield limits on result fields (dotted paths into the result)
    half_width_deg_per_h = { max = 0.07 }

Cases: the Cartesian product of the grid axes (lists and ranges, in file order) times `draws` random cases at each
point; case i draws its random values from numpy's SeedSequence([seed, i]) and runs with [noise] seed drawn from
the same sequence, so a case's result depends on the study file and i only, never on the workers or their order.
"""

import argparse
import copy
import hashlib
import itertools
import json
import math
import os
import sys
import time
import tomllib

import numpy as np

PROCEDURES = ("simulate", "deadband", "characterize", "inject", "suppression", "plan", "info")
DISTRIBUTIONS = ("normal", "lognormal", "uniform")
STORE_FORMAT = "foglab-study-1"


class StudyError(ValueError):
    """A study file or store that cannot run: one line naming the file and key."""


# ----------------------------------------------------------------------------------------------------------------
# The study file


class Study:
    """A parsed study file: the base gyro (as TOML text), the procedure, its options, the varied keys and the spec."""

    def __init__(self, path=None, *, text=None, base_dir=".", gyro_toml=None):
        self.path = os.fspath(path) if path is not None else "<study>"
        if text is None:
            with open(self.path, "rb") as f:
                text = f.read().decode("utf-8")
            base_dir = os.path.dirname(os.path.abspath(self.path))
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise StudyError(f"{self.path}: {e}") from None
        self.base_dir = base_dir
        for section in doc:
            if section not in ("study", "options", "vary", "spec"):
                raise StudyError(f"{self.path}: [{section}]: unknown section (study, options, vary, spec)")
        s = doc.get("study")
        if not isinstance(s, dict):
            raise StudyError(f"{self.path}: [study]: missing")
        for key in s:
            if key not in ("name", "gyro", "procedure", "seed", "draws"):
                raise StudyError(f"{self.path}: study.{key}: unknown key")
        self.name = str(s.get("name", os.path.splitext(os.path.basename(self.path))[0]))
        if "gyro" not in s:
            raise StudyError(f"{self.path}: study.gyro: required key is missing")
        self.gyro_path = os.path.normpath(os.path.join(base_dir, s["gyro"]))
        self.procedure = s.get("procedure", "deadband")
        if self.procedure not in PROCEDURES:
            raise StudyError(f"{self.path}: study.procedure: \"{self.procedure}\" is not one of {', '.join(PROCEDURES)}")
        self.seed = s.get("seed", 1)
        if not isinstance(self.seed, int) or self.seed < 0:
            raise StudyError(f"{self.path}: study.seed: must be a whole number >= 0")
        self.options = dict(doc.get("options", {}))
        self.constants, self.grid, self.random = {}, [], []
        for key, value in doc.get("vary", {}).items():
            self._add_vary(key, value)
        draws = s.get("draws", 1 if not self.random else None)
        if draws is None:
            raise StudyError(f"{self.path}: study.draws: required when [vary] draws at random")
        if not isinstance(draws, int) or draws < 1:
            raise StudyError(f"{self.path}: study.draws: must be a whole number >= 1")
        self.draws = draws
        self.spec = {}
        for key, limit in doc.get("spec", {}).items():
            if not isinstance(limit, dict) or not set(limit) <= {"min", "max"} or not limit:
                raise StudyError(f"{self.path}: spec.{key}: expected {{ min = x }}, {{ max = y }} or both")
            self.spec[key] = {k: float(v) for k, v in limit.items()}
        import foglab

        try:  # a worker gets the base gyro's text: it need not see the study's files
            self.gyro = (foglab.Gyro.from_toml(gyro_toml, self.gyro_path) if gyro_toml is not None
                         else foglab.Gyro.load(self.gyro_path))
        except foglab.InputError as e:
            raise StudyError(f"{self.path}: study.gyro: {e}") from None
        self.gyro_toml = self.gyro.to_toml()
        # Every case's config must load: check the first one now (a typo in a key fails before any run).
        try:
            self.case_gyro(self.case(0))
        except foglab.InputError as e:
            raise StudyError(f"{self.path}: [vary]: {e}") from None

    def _add_vary(self, key, value):
        where = f"{self.path}: vary.\"{key}\""
        if isinstance(value, list):
            if not value:
                raise StudyError(f"{where}: an empty list")
            self.grid.append((key, list(value)))
        elif isinstance(value, dict):
            if len(value) != 1:
                raise StudyError(f"{where}: one of range, {', '.join(DISTRIBUTIONS)}")
            (kind, p), = value.items()
            if kind == "range":
                try:
                    num = int(p["num"])
                    values = np.linspace(float(p["start"]), float(p["stop"]), num).tolist()
                except (KeyError, TypeError, ValueError):
                    raise StudyError(f"{where}: range = {{ start = a, stop = b, num = n }}") from None
                if num < 1:
                    raise StudyError(f"{where}: range: num must be >= 1")
                self.grid.append((key, values))
            elif kind in DISTRIBUTIONS:
                need = {"normal": ("mean", "sd"), "lognormal": ("median", "factor"), "uniform": ("low", "high")}[kind]
                if set(p) != set(need):
                    raise StudyError(f"{where}: {kind} = {{ {', '.join(f'{n} = x' for n in need)} }}")
                a, b = (float(p[n]) for n in need)
                if not (math.isfinite(a) and math.isfinite(b)) or (kind == "normal" and b < 0) or \
                        (kind == "lognormal" and (a <= 0 or b < 1)) or (kind == "uniform" and b < a):
                    raise StudyError(f"{where}: {kind}: bad parameters {p}")
                self.random.append((key, kind, a, b))
            else:
                raise StudyError(f"{where}: \"{kind}\" is not one of range, {', '.join(DISTRIBUTIONS)}")
        else:
            self.constants[key] = value

    @property
    def grid_points(self):
        return math.prod(len(v) for _, v in self.grid)

    @property
    def cases(self):
        return self.grid_points * self.draws

    @property
    def varied_keys(self):
        return [k for k, _ in self.grid] + [k for k, *_ in self.random]

    def fingerprint(self):
        """What the results depend on: a store written for another fingerprint is not resumed."""
        d = {"gyro": self.gyro_toml, "procedure": self.procedure, "seed": self.seed, "draws": self.draws,
             "options": self.options, "constants": self.constants, "grid": self.grid, "random": self.random}
        return hashlib.sha256(json.dumps(d, sort_keys=True, default=str).encode()).hexdigest()[:16]

    def case(self, i):
        """Case i: its index, noise seed and the values of every varied key (deterministic in the file and i)."""
        if not 0 <= i < self.cases:
            raise IndexError(i)
        point, draw = divmod(i, self.draws)
        params = dict(self.constants)
        sizes = [len(v) for _, v in self.grid]
        for (key, values), idx in zip(self.grid, np.unravel_index(point, sizes) if sizes else []):
            params[key] = values[int(idx)]
        ss = np.random.SeedSequence([self.seed, i])
        noise_seed, draw_seed = (int(x) for x in ss.generate_state(2, dtype=np.uint64))
        rng = np.random.default_rng(draw_seed)
        for key, kind, a, b in self.random:
            if kind == "normal":
                params[key] = float(rng.normal(a, b))
            elif kind == "lognormal":
                params[key] = float(a * math.exp(rng.normal(0.0, math.log(b))))
            else:
                params[key] = float(rng.uniform(a, b))
        return {"case": i, "seed": noise_seed >> 2, "params": params}  # [noise] seed: a non-negative int64

    def case_gyro(self, case):
        import foglab

        config = {k: v for k, v in case["params"].items() if not k.startswith("options.")}
        config["noise.seed"] = case["seed"]
        return foglab.Gyro.from_toml(self.gyro_toml, self.gyro_path).with_(**config)

    def case_options(self, case):
        opts = dict(self.options)
        for k, v in case["params"].items():
            if k.startswith("options."):
                opts[k[len("options."):]] = v
        return opts


# ----------------------------------------------------------------------------------------------------------------
# One case (runs in a worker)

_GYRO_CACHE = {}


def flatten(d, prefix="", out=None):
    """A result's scalars (numbers, bools, strings, nulls) under dotted keys; arrays of at most 4 numbers as
    key[i]; longer arrays are left out (the store keeps the numbers a summary needs)."""
    out = {} if out is None else out
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            flatten(v, key + ".", out)
        elif isinstance(v, list):
            if len(v) <= 4 and all(isinstance(x, (int, float)) for x in v):
                for j, x in enumerate(v):
                    out[f"{key}[{j}]"] = x
        else:
            out[key] = v
    return out


def run_case(study_state, case):
    """Runs one case; returns its store record. Never raises for the case's own errors: they are recorded."""
    import foglab

    start = time.perf_counter()
    record = {"case": case["case"], "seed": case["seed"], "params": case["params"]}
    try:
        study = _study_from_state(study_state)
        gyro = study.case_gyro(case)
        opts = study.case_options(case)
        if study.procedure == "info":
            result = gyro.info()
        else:
            result = getattr(foglab, study.procedure)(gyro, **opts)
        record["status"] = "ok"
        record["result"] = flatten(result.to_dict())
    except Exception as e:  # a case that raises is recorded and does not stop the others
        record["status"] = "error"
        record["error"] = f"{type(e).__name__}: {e}"
    record["seconds"] = time.perf_counter() - start
    return record


def _study_from_state(state):
    key = state["fingerprint"]
    s = _GYRO_CACHE.get(key)
    if s is None:
        s = _GYRO_CACHE[key] = Study(state["path"], text=state["text"], base_dir=state["base_dir"],
                                     gyro_toml=state["gyro_toml"])
    return s


def study_state(study, text):
    return {"fingerprint": study.fingerprint(), "path": study.path, "text": text, "base_dir": study.base_dir,
            "gyro_toml": study.gyro_toml}


# ----------------------------------------------------------------------------------------------------------------
# The store


class Store:
    """Append-only JSON Lines: a header line, then one line per finished case, written as each case finishes.

    A line is written whole and flushed; a killed run may leave a last line without its newline, which the next
    run cuts off (that case runs again)."""

    def __init__(self, path, study, restart=False):
        self.path = path
        self.records = {}
        header = {"format": STORE_FORMAT, "study": study.name, "fingerprint": study.fingerprint(),
                  "cases": study.cases, "procedure": study.procedure}
        if restart and os.path.exists(path):
            os.remove(path)
        if os.path.exists(path):
            self._load(header)
        else:
            self.file = open(path, "w", encoding="utf-8")
            self._write(header)

    def _load(self, header):
        with open(self.path, "rb") as f:
            data = f.read()
        good = data.rfind(b"\n") + 1  # a torn last line (a kill mid-write) is cut off
        lines = data[:good].decode("utf-8").splitlines()
        if not lines:
            self.file = open(self.path, "w", encoding="utf-8")
            self._write(header)
            return
        try:
            first = json.loads(lines[0])
        except json.JSONDecodeError:
            first = {}
        if first.get("format") != STORE_FORMAT:
            raise StudyError(f"{self.path}: not a foglab study store")
        if first.get("fingerprint") != header["fingerprint"]:
            raise StudyError(f"{self.path}: written by another study (or the study file changed): "
                             "give --restart to start over, or another --store")
        for n, line in enumerate(lines[1:], start=2):
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                raise StudyError(f"{self.path}:{n}: not a JSON line") from None
            self.records[r["case"]] = r  # a later line of a case (a retried error) replaces the earlier
        if good != len(data):
            with open(self.path, "r+b") as f:
                f.truncate(good)
        self.file = open(self.path, "a", encoding="utf-8")

    def _write(self, obj):
        self.file.write(json.dumps(obj, allow_nan=False) + "\n")
        self.file.flush()

    def add(self, record):
        self.records[record["case"]] = record
        self._write(record)

    def close(self):
        self.file.close()


def read_store(path):
    """The records of a store (header first), for a notebook: (header, [records by case])."""
    with open(path, encoding="utf-8") as f:
        lines = [json.loads(x) for x in f.read().splitlines() if x.strip()]
    records = {}
    for r in lines[1:]:
        records[r["case"]] = r
    return lines[0], [records[k] for k in sorted(records)]


# ----------------------------------------------------------------------------------------------------------------
# Running


class Progress:
    """A one-line progress bar on stderr (a line per 10 % when stderr is not a terminal)."""

    def __init__(self, name, total, done, quiet):
        self.name, self.total, self.done, self.quiet = name, total, done, quiet
        self.start = time.monotonic()
        self.first = done
        self.failed = 0
        self.tty = sys.stderr.isatty()
        self.last_tenth = -1

    def update(self, failed):
        self.done += 1
        self.failed += failed
        if self.quiet:
            return
        frac = self.done / self.total if self.total else 1.0
        ran = self.done - self.first
        rate = ran / max(time.monotonic() - self.start, 1e-9)
        eta = (self.total - self.done) / rate if rate > 0 else float("inf")
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        line = (f"foglab study {self.name}: [{bar}] {self.done}/{self.total} cases, {self.failed} failed, "
                f"eta {eta:.0f} s")
        if self.tty:
            sys.stderr.write("\r" + line + ("\n" if self.done == self.total else ""))
            sys.stderr.flush()
        elif int(10 * frac) != self.last_tenth:
            self.last_tenth = int(10 * frac)
            sys.stderr.write(line + "\n")


def run(study, store_path=None, *, text=None, scheduler=None, workers=None, restart=False, retry_errors=False,
        quiet=False, serial=False, client=None):
    """Runs the cases of `study` the store does not hold yet; returns the records of every case, by case.

    scheduler: a Dask scheduler address (tcp://HOST:PORT); else a LocalCluster of `workers` processes with one thread
    each (default: the machine's cores) on the loopback interface; serial=True runs in this process; client: an
    existing dask.distributed Client."""
    if text is None:
        with open(study.path, encoding="utf-8") as f:
            text = f.read()
    store_path = store_path or os.path.splitext(study.path)[0] + ".jsonl"
    store = Store(store_path, study, restart=restart)
    try:
        todo = [i for i in range(study.cases)
                if i not in store.records or (retry_errors and store.records[i].get("status") != "ok")]
        progress = Progress(study.name, study.cases, study.cases - len(todo), quiet)
        state = study_state(study, text)
        if not todo:
            pass
        elif serial:
            for i in todo:
                r = run_case(state, study.case(i))
                store.add(r)
                progress.update(r["status"] != "ok")
        else:
            _run_dask(study, state, todo, store, progress, scheduler, workers, client)
        return [store.records[i] for i in sorted(store.records)]
    finally:
        store.close()


def _run_dask(study, state, todo, store, progress, scheduler, workers, client):
    from dask.distributed import Client, LocalCluster, as_completed

    own = []
    if client is None:
        if scheduler:
            client = Client(scheduler)
        else:
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address=None, silence_logs=40)
            own.append(cluster)
            client = Client(cluster)
        own.insert(0, client)
    try:
        state_future = client.scatter(state, broadcast=True)
        futures = [client.submit(run_case, state_future, study.case(i), pure=False, key=f"{study.name}-case-{i}")
                   for i in todo]
        index = {f.key: i for f, i in zip(futures, todo)}
        for f in as_completed(futures):
            try:
                r = f.result()
            except Exception as e:  # the worker died (a crash inside a case): recorded like a case's error
                i = index[f.key]
                case = study.case(i)
                r = {"case": i, "seed": case["seed"], "params": case["params"], "status": "error",
                     "error": f"{type(e).__name__}: {e}", "seconds": 0.0}
            store.add(r)
            progress.update(r["status"] != "ok")
            f.release()
    finally:
        for x in own:
            x.close()


# ----------------------------------------------------------------------------------------------------------------
# Summary


def wilson_interval(k, n, confidence=0.95):
    """The Wilson score interval of a binomial proportion k / n."""
    if n == 0:
        return (0.0, 1.0)
    from statistics import NormalDist

    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    p = k / n
    den = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, centre - half), min(1.0, centre + half))


def summarize(study, records, confidence=0.95):
    """Percentiles of each numeric result field over the cases that ran, and the yield against [spec]."""
    ok = [r for r in records if r.get("status") == "ok"]
    failed = [r for r in records if r.get("status") != "ok"]
    fields = {}
    for r in ok:
        for k, v in r["result"].items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                fields.setdefault(k, []).append(float(v))
    pct = {}
    for k, vals in fields.items():
        a = np.asarray(vals)
        pct[k] = {"n": int(a.size), "mean": float(a.mean()), "sd": float(a.std(ddof=1)) if a.size > 1 else 0.0,
                  "min": float(a.min()), "p5": float(np.percentile(a, 5)), "p50": float(np.percentile(a, 50)),
                  "p95": float(np.percentile(a, 95)), "max": float(a.max())}
    summary = {"study": study.name, "procedure": study.procedure, "cases": study.cases, "finished": len(records),
               "ok": len(ok), "failed": len(failed), "percentiles": pct}
    if failed:
        summary["errors"] = sorted({r.get("error", "") for r in failed})[:10]
    if study.spec:
        passed = 0
        for r in ok:
            good = True
            for key, lim in study.spec.items():
                v = r["result"].get(key)
                if not isinstance(v, (int, float)) or isinstance(v, bool):
                    good = False
                elif ("min" in lim and not v >= lim["min"]) or ("max" in lim and not v <= lim["max"]):
                    good = False
            passed += good
        lo, hi = wilson_interval(passed, len(ok), confidence)
        summary["yield"] = {"spec": study.spec, "passed": passed, "of": len(ok),
                            "fraction": passed / len(ok) if ok else 0.0, "confidence": confidence,
                            "interval": [lo, hi], "method": "Wilson score"}
    return summary


def summary_text(summary):
    lines = [f"foglab study {summary['study']}: {summary['ok']} of {summary['cases']} cases ok, "
             f"{summary['failed']} failed ({summary['procedure']})"]
    # The spec's fields first, then the result's top-level numbers (the store and --json hold every field).
    spec = list(summary.get("yield", {}).get("spec", {}))
    keys = spec + [k for k in summary["percentiles"] if "." not in k and "[" not in k and k not in spec][:24]
    keys = [k for k in keys if k in summary["percentiles"]]
    if keys:
        lines.append(f"  {'field':<40} {'p5':>12} {'p50':>12} {'p95':>12}")
        for k in keys:
            p = summary["percentiles"][k]
            lines.append(f"  {k:<40} {p['p5']:>12.5g} {p['p50']:>12.5g} {p['p95']:>12.5g}")
    if "yield" in summary:
        y = summary["yield"]
        spec = ", ".join(f"{k} in [{v.get('min', '-inf')}, {v.get('max', 'inf')}]" for k, v in y["spec"].items())
        lines.append(f"  yield {y['fraction']:.4f} ({y['passed']}/{y['of']}), {100 * y['confidence']:.0f} % interval "
                     f"[{y['interval'][0]:.4f}, {y['interval'][1]:.4f}] ({y['method']}); spec {spec}")
    for e in summary.get("errors", []):
        lines.append(f"  error: {e}")
    return "\n".join(lines)


def _histogram_chart(cid, title, values, label, limit=None):
    a = np.asarray(values, dtype=float)
    bins = max(5, min(40, int(math.sqrt(a.size)) + 1))
    counts, edges = np.histogram(a, bins=bins)
    chart = {"id": cid, "title": title, "x_label": label, "y_label": "cases",
             "x": (0.5 * (edges[1:] + edges[:-1])).tolist(),
             "series": [{"label": "cases", "y": counts.astype(float).tolist(), "style": "bars"}]}
    if limit:
        lo = limit.get("min", float(edges[0]))
        hi = limit.get("max", float(edges[-1]))
        chart["shades"] = [{"from": lo, "to": hi, "label": "spec"}]
        chart["caption"] = "Shaded: inside the spec."
    return chart


def report_charts(study, records, summary):
    ok = [r for r in records if r.get("status") == "ok"]
    charts = []
    targets = list(study.spec) or [k for k in summary["percentiles"]][:1]
    for k in targets:
        vals = [r["result"][k] for r in ok if isinstance(r["result"].get(k), (int, float))]
        if vals:
            charts.append(_histogram_chart(f"hist-{k}", f"Distribution of {k}", vals, k, study.spec.get(k)))
    for key in study.varied_keys:
        vals = [r["params"][key] for r in ok]
        charts.append(_histogram_chart(f"hist-{key}", f"Drawn values of {key}", vals, key))
        for k in targets:
            pts = sorted((r["params"][key], r["result"][k]) for r in ok if isinstance(r["result"].get(k), (int, float)))
            if pts:
                charts.append({"id": f"scatter-{k}-{key}", "title": f"{k} against {key}", "x_label": key,
                               "y_label": k, "x": [p[0] for p in pts],
                               "series": [{"label": k, "y": [p[1] for p in pts], "style": "points"}]})
    # Measured against the closed-form truth of each case, when the result has it (deadband).
    if "half_width_deg_per_h" in summary["percentiles"] and "theory_half_width_deg_per_h" in summary["percentiles"]:
        pts = sorted((r["result"]["theory_half_width_deg_per_h"], r["result"]["half_width_deg_per_h"]) for r in ok
                     if isinstance(r["result"].get("theory_half_width_deg_per_h"), (int, float)))
        charts.append({"id": "measured-vs-truth", "title": "Measured half width against each case's closed form",
                       "x_label": "closed-form half width (deg/h)", "y_label": "measured half width (deg/h)",
                       "x": [p[0] for p in pts],
                       "series": [{"label": "measured", "y": [p[1] for p in pts], "style": "points"},
                                  {"label": "measured = closed form", "y": [p[0] for p in pts], "style": "dashed"}],
                       "caption": "Each point is one gyro of the study; on the dashed line the self-test reads the "
                                  "truth."})
    return charts


def write_report(study, records, summary, path):
    """The study's HTML page, in the style of foglab's reports (report/report_page.hpp)."""
    from . import _foglab

    result = {k: v for k, v in summary.items() if k != "percentiles"}
    result["percentiles"] = {k: v for k, v in summary["percentiles"].items() if not k.startswith("points")}
    config = json.loads(json.dumps(study.gyro.to_dict()))
    _foglab._write_report(os.fspath(path), "study", f"foglab study {study.name}: {summary['ok']} gyros, "
                          f"{study.procedure}", json.dumps(config), json.dumps(result, allow_nan=False),
                          report_charts(study, records, summary))


# ----------------------------------------------------------------------------------------------------------------
# Command line


def main(argv=None):
    p = argparse.ArgumentParser(prog="foglab study", description="Runs a parameter study of foglab on Dask "
                                "(docs/studies.md): every case of STUDY.toml the store does not hold yet.")
    p.add_argument("study", metavar="STUDY.toml")
    p.add_argument("--store", help="the JSON Lines store (default: STUDY.jsonl beside the study file)")
    p.add_argument("--scheduler", help="a Dask scheduler's address (tcp://HOST:PORT); default: a LocalCluster")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: the machine's cores)")
    p.add_argument("--serial", action="store_true", help="run every case in this process, one after the other")
    p.add_argument("--restart", action="store_true", help="discard the store and run every case again")
    p.add_argument("--retry-errors", action="store_true", help="run again the cases the store holds as failed")
    p.add_argument("--report", metavar="FILE.html", help="write the study's HTML report")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        p.error("--workers: must be at least 1")
    import foglab

    try:
        study = Study(a.study)
        records = run(study, a.store, scheduler=a.scheduler, workers=a.workers, restart=a.restart,
                      retry_errors=a.retry_errors, quiet=a.quiet, serial=a.serial)
        summary = summarize(study, records)
        if a.report:
            write_report(study, records, summary, a.report)
    except (StudyError, foglab.InputError, OSError) as e:
        print(f"foglab study: error: {e}", file=sys.stderr)
        return 2
    if a.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
    else:
        print(summary_text(summary))
    return 0
