"""The three fidelities of MpsTank on the anti-roll tank of examples/anti_roll_tank.toml (0.8 m x
0.45 m, 0.3 m breadth, 0.12 m of water, pivot 0.35 m below the bottom), rolled 2 and 5 degrees at
periods of 1.3, 1.53 (its first mode), 2.0 and 3.0 s: the roll moment's first harmonic, amplitude
and phase, of the linear model, the shallow-water model and the particle model (the default
smooth scheme at l0 = 0.005 m, MEMBERS members whose amplitudes differ by 1e-3). Writes
docs/shallow-rung.csv and docs/shallow-rung.png and prints the table.

    .venv/bin/python scripts/shallow_rung.py                 (about an hour on 2 cores)
    .venv/bin/python scripts/shallow_rung.py --replot        (from docs/shallow-rung.csv)
    .venv/bin/python scripts/shallow_rung.py --models shallow shallow-dispersive
                                  (rerun those models only; the others' rows are kept)

Each run goes through the sweep runner (scripts/sweep.py): a finished run is not run again.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import matplotlib.pyplot as plt  # noqa: E402
from fidelity import forced_response  # noqa: E402
from sweep import Runner  # noqa: E402

ROOT = os.path.abspath(os.path.join(HERE, ".."))
TANK = {"tank.length": 0.8, "tank.height": 0.45, "tank.breadth": 0.3, "fluid.depth": 0.12,
        "pivot.x_from_centre": 0.0, "pivot.z": -0.35}
MODELS = {"linear": {"solver.model": 1}, "shallow": {"solver.model": 2},
          "shallow-dispersive": {"solver.model": 2, "shallow.dispersion": 1},
          "particles": {"solver.model": 0, "particle.spacing": 0.005, "solver.threads": 1}}
AMPLITUDES = [2.0, 5.0]
PERIODS = [1.3, 1.53, 2.0, 3.0]
MEMBERS = 2
FIRST = 2 * math.pi / 1.528  # the first sloshing mode, rad/s
CSV = os.path.join(ROOT, "docs", "shallow-rung.csv")


def run(job, fmu=None):
    """A sweep-runner job: one model, amplitude, period and member; 4 s of ramp, then 8
    periods fitted."""
    omega = 2 * math.pi / job["period"]
    amplitude = math.radians(job["amplitude"]) * (1 + 1e-3 * job["member"])
    out = forced_response({**TANK, **MODELS[job["model"]]}, "theta", amplitude, omega, ramp=4.0,
                          stop=5.0 + 8 * job["period"], step=0.01, free_frequencies=[FIRST],
                          **({"fmu": fmu} if fmu else {}))
    return {"moment": out["moment.y"] / amplitude * math.radians(job["amplitude"]),
            "phase": out["moment.y_phase"], "steepness": out["steepness"]}


def table(rows):
    """Per (amplitude, period): each model's mean amplitude and phase."""
    out = {}
    for r in rows:
        key = (float(r["amplitude"]), float(r["period"]))
        out.setdefault(key, {}).setdefault(r["model"], []).append((float(r["moment"]), float(r["phase"])))
    return {k: {m: (sum(a for a, _ in v) / len(v), sum(p for _, p in v) / len(v), len(v)) for m, v in ms.items()}
            for k, ms in out.items()}


def report(rows):
    t = table(rows)
    print("amplitude period | linear [N m, deg] | shallow | shallow-dispersive | particles (members) | "
          "shallow, shallow-dispersive vs particles")
    for (amp, period), ms in sorted(t.items()):
        line = f"{amp:>4.0f} deg {period:>5.2f} s"
        for m in ("linear", "shallow", "shallow-dispersive", "particles"):
            if m in ms:
                a, p, n = ms[m]
                line += f" | {a:8.2f} {p:7.1f}" + (f" ({n})" if m == "particles" else "")
        for m in ("shallow", "shallow-dispersive"):
            if m in ms and "particles" in ms:
                (a, p, _), (b, q, _) = ms[m], ms["particles"]
                line += f" | {100 * (a / b - 1):+.1f} %, {p - q:+.1f} deg"
        print(line)


def figure(rows, path):
    t = table(rows)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for col, amp in enumerate(AMPLITUDES):
        for m, style in (("linear", "o--"), ("shallow", "o-"), ("shallow-dispersive", "^:"),
                         ("particles", "s")):
            pts = sorted((p, *t[(amp, p)][m][:2]) for (a, p) in t if a == amp and m in t[(a, p)])
            if not pts:
                continue
            axes[0, col].plot([x[0] for x in pts], [x[1] for x in pts], style, label=m)
            axes[1, col].plot([x[0] for x in pts], [x[2] for x in pts], style, label=m)
        axes[0, col].set_title(f"roll {amp:g} degrees")
        axes[0, col].set_ylabel("roll moment, first harmonic [N m]")
        axes[1, col].set_ylabel("its phase against the roll [deg]")
        axes[1, col].set_xlabel("roll period [s]")
        axes[0, col].set_yscale("log")
    for ax in axes.flat:
        ax.grid(alpha=0.3, which="both")
    axes[0, 0].legend()
    fig.suptitle("The anti-roll tank (0.8 m, 0.12 m of water, pivot 0.35 m below): linear, shallow-water (hydrostatic and "
                 f"dispersive) and particle (l0 = 0.005 m, {MEMBERS} members) models", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--replot", action="store_true")
    ap.add_argument("--models", nargs="+", default=list(MODELS))
    a = ap.parse_args()
    if not a.replot:
        jobs = [{"model": m, "amplitude": amp, "period": p, "member": k}
                for m in a.models for amp in AMPLITUDES for p in PERIODS
                for k in range(MEMBERS if m == "particles" else 1)]
        with Runner(os.path.join(ROOT, "out", "shallow-rung")) as runner:
            results = runner.map(run, jobs)
        rows = [{**j, **{k: r[k] for k in ("moment", "phase", "steepness")}}
                for j, r in zip(jobs, results) if r["status"] == "ok"]
        if os.path.exists(CSV):
            with open(CSV) as f:
                rows = [r for r in csv.DictReader(f) if r["model"] not in a.models] + rows
        failed = [(j, r["message"]) for j, r in zip(jobs, results) if r["status"] != "ok"]
        for j, m in failed:
            print(f"failed: {j}: {m}")
        os.makedirs(os.path.dirname(CSV), exist_ok=True)
        with open(CSV, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["model", "amplitude", "period", "member", "moment", "phase",
                                              "steepness"])
            w.writeheader()
            w.writerows(rows)
    with open(CSV) as f:
        rows = list(csv.DictReader(f))
    report(rows)
    figure(rows, os.path.join(ROOT, "docs", "shallow-rung.png"))


if __name__ == "__main__":
    main()
