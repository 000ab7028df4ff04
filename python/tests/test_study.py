"""Studies: cases, seeds, the store, resume, failed cases, Dask (a LocalCluster on loopback), the summary."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import foglab
from foglab import study as st
from conftest import PAPER, SRC

# Eight fast gyros (k 1e-4 around a lognormal spread), each a short injected self-test (~0.1 s).
STUDY = f"""
[study]
name = "small"
gyro = "{PAPER}"
procedure = "deadband"
seed = 11
draws = 4

[options]
from_ = -60
to = 60
sweep_rate = 20

[vary]
"loop.output_rate_hz" = 4000.0
"crosstalk.k" = {{ lognormal = {{ median = 1e-4, factor = 1.3 }} }}
"loop.gain" = [0.25, 0.3]

[spec]
half_width_deg_per_h = {{ max = 40.0 }}
"""


def write(tmp_path, text=STUDY, name="small.toml"):
    p = tmp_path / name
    p.write_text(text)
    return st.Study(p)


def results(records):
    return [(r["case"], r["seed"], r["params"], r["status"], r.get("result")) for r in records]


def test_cases_are_deterministic(tmp_path):
    s = write(tmp_path)
    assert s.cases == 8 and s.varied_keys == ["loop.gain", "crosstalk.k"]
    a = [s.case(i) for i in range(8)]
    assert a == [write(tmp_path).case(i) for i in range(8)]
    assert len({c["seed"] for c in a}) == 8
    assert [c["params"]["loop.gain"] for c in a] == [0.25] * 4 + [0.3] * 4
    ks = [c["params"]["crosstalk.k"] for c in a]
    assert len(set(ks)) == 8 and all(5e-5 < k < 2e-4 for k in ks)


def test_the_lot_example_draws_its_lognormal_k():
    # examples/study_lot.toml: 200 cases, k = 1.6e-7 x exp(N(0, ln 2)). Over 200 draws the mean of ln k has a
    # standard error ln 2 / sqrt(200) = 0.049 and the sd of ln k a relative one 1 / sqrt(2 x 199) = 5 %: 4 of each.
    s = st.Study(os.path.join(SRC, "examples", "study_lot.toml"))
    assert s.cases == 200 and s.options["method"] == "injected"
    logs = np.log([s.case(i)["params"]["crosstalk.k"] for i in range(s.cases)])
    assert abs(logs.mean() - np.log(1.6e-7)) < 4 * np.log(2.0) / np.sqrt(200)
    assert abs(logs.std(ddof=1) / np.log(2.0) - 1.0) < 4 / np.sqrt(2 * 199)
    assert all(s.case(i)["params"]["noise.arw_deg_per_sqrt_h"] == 0.0003 for i in range(3))


def test_serial_one_and_two_workers_agree(tmp_path):
    from dask.distributed import Client, LocalCluster

    s = write(tmp_path)
    serial = st.run(s, tmp_path / "serial.jsonl", serial=True, quiet=True)
    assert all(r["status"] == "ok" for r in serial) and len(serial) == 8
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None, silence_logs=40) as cluster, Client(cluster) as client:
            got = st.run(s, tmp_path / f"w{workers}.jsonl", client=client, quiet=True)
        assert results(got) == results(serial), f"{workers} workers"
    # Each case's result is the library's for that gyro and seed.
    c = s.case(3)
    direct = foglab.deadband(s.case_gyro(c), **s.case_options(c)).to_dict()
    assert serial[3]["result"]["half_width_deg_per_h"] == direct["half_width_deg_per_h"]


def test_store_resume_and_failed_cases(tmp_path):
    text = STUDY.replace('"loop.gain" = [0.25, 0.3]', '"loop.gain" = [0.25, 2.0]')
    s = write(tmp_path, text)
    store = tmp_path / "s.jsonl"
    recs = st.run(s, store, serial=True, quiet=True)
    assert [r["status"] for r in recs] == ["ok"] * 4 + ["error"] * 4
    assert "loop.gain" in recs[4]["error"] and recs[4]["error"].startswith("InputError")
    lines = store.read_text().splitlines()
    assert json.loads(lines[0])["format"] == st.STORE_FORMAT and len(lines) == 9
    # Resuming runs nothing; --retry-errors runs the failed ones again.
    again = st.run(s, store, serial=True, quiet=True)
    assert results(again) == results(recs) and len(store.read_text().splitlines()) == 9
    st.run(s, store, serial=True, quiet=True, retry_errors=True)
    assert len(store.read_text().splitlines()) == 13
    # A store of another study is refused.
    other = write(tmp_path, text.replace("seed = 11", "seed = 12"), "other.toml")
    with pytest.raises(st.StudyError, match="another study"):
        st.run(other, store, serial=True, quiet=True)
    summary = st.summarize(s, recs)
    assert summary["ok"] == 4 and summary["failed"] == 4
    y = summary["yield"]
    assert y["passed"] == 4 and y["of"] == 4 and y["interval"][0] == pytest.approx(0.5101, abs=1e-3)


def test_resume_after_a_killed_run(tmp_path):
    text = STUDY.replace("draws = 4", "draws = 10")
    path = tmp_path / "kill.toml"
    path.write_text(text)
    store = tmp_path / "kill.jsonl"
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    cmd = [sys.executable, "-m", "foglab", "study", str(path), "--serial", "--quiet", "--store", str(store)]
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not store.exists() or len(store.read_text().splitlines()) < 5):
        time.sleep(0.02)
    p.send_signal(signal.SIGKILL)
    p.wait()
    text_before = store.read_text()
    before = text_before[:text_before.rfind("\n") + 1].splitlines()  # a torn last line is cut off on resume
    assert 5 <= len(before) < 21, "the run finished before it was killed"
    done = {json.loads(x)["case"]: x for x in before[1:]}
    q = subprocess.run(cmd + ["--json"], env=env, capture_output=True, text=True, timeout=300)
    assert q.returncode == 0, q.stderr
    after = store.read_text().splitlines()
    assert after[:len(before)] == before  # append-only: the finished cases are kept as they were, not recomputed
    cases = [json.loads(x)["case"] for x in after[1:]]
    assert sorted(cases) == list(range(20)) and len(cases) == 20
    assert json.loads(q.stdout)["ok"] == 20
    for c, line in done.items():
        assert line in after


def test_report_and_command_line(tmp_path):
    s = write(tmp_path)
    st.run(s, tmp_path / "small.jsonl", serial=True, quiet=True)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    q = subprocess.run([sys.executable, "-m", "foglab", "study", str(tmp_path / "small.toml"), "--report",
                        str(tmp_path / "small.html")], env=env, capture_output=True, text=True, timeout=120)
    assert q.returncode == 0, q.stderr
    y = st.summarize(s, st.read_store(tmp_path / "small.jsonl")[1])["yield"]
    assert f"yield {y['fraction']:.4f} ({y['passed']}/8)" in q.stdout and "(Wilson score)" in q.stdout
    html = (tmp_path / "small.html").read_text()
    assert "foglab-report-1" in html and "measured-vs-truth" in html
    bad = subprocess.run([sys.executable, "-m", "foglab", "study", str(tmp_path / "missing.toml")], env=env,
                         capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and bad.stderr.startswith("foglab study: error:")


def test_bad_study_files(tmp_path):
    with pytest.raises(st.StudyError, match="study.procedure"):
        write(tmp_path, STUDY.replace('procedure = "deadband"', 'procedure = "fly"'))
    with pytest.raises(st.StudyError, match="lognormal"):
        write(tmp_path, STUDY.replace("factor = 1.3", "factor = 0.5"))
    with pytest.raises(st.StudyError, match="crosstalk.kk"):
        write(tmp_path, STUDY.replace('"crosstalk.k" =', '"crosstalk.kk" ='))


def test_wilson_interval():
    lo, hi = st.wilson_interval(90, 100)
    assert lo == pytest.approx(0.8256, abs=1e-4) and hi == pytest.approx(0.9448, abs=1e-4)
    assert st.wilson_interval(0, 10)[0] == pytest.approx(0.0, abs=1e-12)
