#!/usr/bin/env python3
"""A tour of foglab from Python, as in a notebook, runnable headless (matplotlib's Agg backend, PNGs written):

  1. the paper's gyro (examples/chen2020.toml): its closed-form dead band, and the injected self-test whose sweep
     reproduces the paper's Fig. 6 (output and applied rate against time; output against applied rate, the dead
     band shaded) -> fig6_self_test.png;
  2. the dead band of the same gyro as k varies (Gyro.with_) -> half_width_vs_k.png;
  3. the Allan deviation of the KVH 1750 IMU at rest (data/kvh1750_static.jsonl, three axes) with its confidence
     intervals and the ARW read off it -> allan_kvh1750.png.

    PYTHONPATH=build/python /usr/bin/python3 examples/notebook_tour.py [--out DIR]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import foglab  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEG_PER_H = 180 / np.pi * 3600  # rad/s -> deg/h


def fig6(out):
    g = foglab.Gyro.load(os.path.join(HERE, "chen2020.toml"))
    lo, hi = g.info().dead_band_theory_deg_per_h
    print(f"{g.name}: closed-form dead band [{lo:.4f}, {hi:.4f}] deg/h")
    r = foglab.deadband(g, method="injected")
    print(f"self-test: half width {r.half_width_deg_per_h:.4f} deg/h (fit sd {r.fit.half_width_sd_deg_per_h:.2g}), "
          f"k estimate {r.k_estimate:.4g}, {r.gyro_time_s:.0f} s of gyro time")
    t = r.trace  # numpy views of the C++ record: no copy
    applied = t["input_rad_per_s"] * DEG_PER_H
    output = t["output_rad_per_s"] * DEG_PER_H
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    a.plot(t["time_s"], applied, label="applied (true + injected)", color="tab:gray")
    a.plot(t["time_s"], output, label="gyro output", color="tab:blue")
    z = r.zero_output
    if z.found:
        a.axvspan(z.start_s, z.end_s, color="tab:orange", alpha=0.2, label="zero output")
    a.set(xlabel="time (s)", ylabel="rate (deg/h)", title="Self-test sweep (cf. the paper's Fig. 6)")
    a.legend()
    b.plot(applied, output, ".", ms=2, label="block means")
    b.plot(applied, applied, "--", color="tab:gray", label="output = input")
    b.axvspan(r.lower_deg_per_h, r.upper_deg_per_h, color="tab:orange", alpha=0.2,
              label=f"dead band +-{r.half_width_deg_per_h:.4f} deg/h")
    b.set(xlabel="applied rate (deg/h)", ylabel="output (deg/h)", title="Output against input")
    b.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_self_test.png"), dpi=120)
    r.report(os.path.join(out, "fig6_self_test.html"))  # the page `foglab deadband --report` writes
    return g


def half_width_vs_k(g, out):
    ks = np.array([0.5, 1.0, 1.6, 2.5, 4.0]) * 1e-7
    theory, measured = [], []
    for k in ks:
        gk = g.with_(**{"crosstalk.k": float(k)})
        lo, hi = gk.info().dead_band_theory_deg_per_h
        theory.append(0.5 * (hi - lo))
        measured.append(foglab.deadband(gk, points=False).half_width_deg_per_h)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ks, theory, "-", label="closed form")
    ax.plot(ks, measured, "o", label="injected self-test")
    ax.set(xlabel="crosstalk k (rad/rad)", ylabel="half width (deg/h)", title="Dead band against k")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "half_width_vs_k.png"), dpi=120)


def allan_kvh(out):
    log = os.path.join(HERE, "..", "data", "kvh1750_static.jsonl")
    r = foglab.allan(log, rate_col="wx,wy,wz", units="deg/s", rate_hz=250)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for axis, curve in zip(r.axes, r.traces):  # r.traces: numpy views of each column's curve
        ax.loglog(curve["tau_s"], curve["deviation_deg_per_h"],
                  label=f"{axis.column}: ARW {axis.arw_deg_per_sqrt_h:.3g} deg/sqrt(h)")
        ax.fill_between(curve["tau_s"], curve["lower_deg_per_h"], curve["upper_deg_per_h"], alpha=0.2)
    ax.set(xlabel="tau (s)", ylabel="Allan deviation (deg/h)", title="KVH 1750 at rest (overlapping ADEV)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "allan_kvh1750.png"), dpi=120)
    print(f"KVH 1750: ARW {r.arw_deg_per_sqrt_h:.4g} deg/sqrt(h) on {r.column}, "
          f"bias instability {r.bias_instability_deg_per_h:.3g} deg/h")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="tour", help="folder for the PNGs (default ./tour)")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    g = fig6(a.out)
    half_width_vs_k(g, a.out)
    allan_kvh(a.out)
    print(f"figures in {a.out}/")


if __name__ == "__main__":
    main()
