"""The SPHERIC Test 10 impact ensemble through the sweep runner: N members (roll amplitudes 1e-6
apart), each `target/release/mps-study --case spheric10 --member K --spacing L` on one worker
thread, then per impact the ensemble's mean, sd and range next to the experiment's
(tests/data/spheric10_impacts.csv). Writes out/spheric10/<spacing>-<variant>/ (the runner's
tables: a finished member is not run again), and with --figure a plot of every member's peaks
against the experiment's scatter.

    .venv/bin/python scripts/spheric10.py --members 8 --spacing 0.00465   (h / 20, the impact scheme)
    .venv/bin/python scripts/spheric10.py --members 16 --spacing 0.006643 0.00465 \
        --variant impact --figure docs/spheric10.png
"""
import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# The impact scheme (solver.scheme = impact; docs/validation.md#impact-pressures).
IMPACT_SETTING = "impact"
ROOT = os.path.abspath(os.path.join(HERE, ".."))
sys.path.insert(0, HERE)
from sweep import Runner  # noqa: E402

STUDY = os.path.join(ROOT, "target", "release", "mps-study")
DEPTH = 0.093  # still-water depth [m] (src/study/spheric10.rs)


def member(job, fmu=None):
    """A sweep-runner job: one member's impact peaks [Pa] (p_max and 1 ms p_mean per event)."""
    out = subprocess.run([STUDY, "--case", "spheric10", "--member", str(job["member"]), "--spacing",
                          str(job["spacing"]), "--variant", job["variant"]], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip())
    _, p_max, p_mean, wall, simulated, substeps, peak_at = out.stdout.strip().split(",")
    return {"p_max": p_max, "p_mean": p_mean, "peak_at_s": peak_at, "solver_wall_s": float(wall),
            "simulated_s": float(simulated), "substeps": int(substeps)}


def experiment():
    with open(os.path.join(ROOT, "tests", "data", "spheric10_impacts.csv")) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return [(float(m), float(s)) for _, m, s in rows]


def ensemble(runner, spacing, members, variant):
    """Per member, its p_max peak [mbar] per event (members that failed are reported and left out)."""
    jobs = [{"member": m, "spacing": spacing, "variant": variant} for m in range(members)]
    rows = runner.map(member, jobs)
    for r in rows:
        if r["status"] != "ok":
            print(f"member {r['member']} at {spacing} m failed: {r['message']}")
    return [[float(p) / 100 for p in r["p_max"].split(";")] for r in rows if r["status"] == "ok"]


def report(spacing, variant, peaks):
    """The per-impact table of `mps-study --compare` (one source for the statistics)."""
    print(f"SPHERIC 10, {len(peaks)} members at l0 = {spacing} m (h / {DEPTH / spacing:.0f}, {variant}); "
          "p_max peaks, impact k is event k (event 0: the start-up's run-up)")
    lines = "".join(";".join(f"{100 * p:.3f}" for p in member) + "\n" for member in peaks)
    out = subprocess.run([STUDY, "--case", "spheric10", "--compare"], input=lines, capture_output=True,
                         text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stderr.strip())
    print(out.stdout, end="")


def figure(path, variant, ensembles):
    """Each member's peak per impact (dots), the ensemble means (bars) and the experiment's mean
    with its 1 and 2 sd bands, one column of dots per spacing; the members' peaks beside it as CSV."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    exp = experiment()
    fig, ax = plt.subplots(figsize=(8, 4.8))
    for k, (mean, sd) in enumerate(exp):
        x = k + 1
        ax.fill_between([x - 0.42, x + 0.42], mean - 2 * sd, mean + 2 * sd, color="0.9", lw=0,
                        label="experiment, 2 sd (100 runs)" if k == 0 else None)
        ax.fill_between([x - 0.42, x + 0.42], mean - sd, mean + sd, color="0.75", lw=0,
                        label="experiment, 1 sd" if k == 0 else None)
        ax.plot([x - 0.42, x + 0.42], [mean, mean], color="k", lw=1.5,
                label="experiment, mean" if k == 0 else None)
    width = 0.6 / max(len(ensembles), 1)
    for n, (spacing, peaks) in enumerate(ensembles):
        offset = -0.3 + width * (n + 0.5)
        colour = f"C{n}"
        for k in range(len(exp)):
            v = [p[k + 1] for p in peaks]
            xs = [k + 1 + offset + width * 0.5 * (i / max(len(v) - 1, 1) - 0.5) for i in range(len(v))]
            ax.scatter(xs, v, s=14, color=colour, alpha=0.7, zorder=3,
                       label=f"h / {DEPTH / spacing:.0f} ({spacing * 1000:.2f} mm), {len(v)} members"
                       if k == 0 else None)
            m = sum(v) / len(v)
            ax.plot([k + 1 + offset - width * 0.4, k + 1 + offset + width * 0.4], [m, m], color=colour,
                    lw=2.5, zorder=4)
    ax.set_xticks(range(1, len(exp) + 1), [f"impact {k}" for k in range(1, len(exp) + 1)])
    ax.set_ylabel("p_max peak on the sensor [mbar]")
    ax.set_ylim(0, ax.get_ylim()[1] * 1.25)  # headroom, so that the legend hides no member
    ax.set_title(f"SPHERIC Test 10 lateral water impact, {variant}\n"
                 "dots: each member's peak; coloured bars: the ensemble's mean", fontsize=10)
    ax.legend(fontsize=8, loc="upper left", ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    with open(os.path.splitext(path)[0] + ".csv", "w", newline="") as f:
        f.write("# SPHERIC Test 10 ensemble peaks of MpsTank (p_max per impact), written by scripts/spheric10.py "
                f"--variant {variant} --figure {os.path.relpath(path, ROOT)}\n")
        w = csv.writer(f)
        w.writerow(["spacing_m", "member"] + [f"impact_{k}_mbar" for k in range(1, len(exp) + 1)])
        for spacing, peaks in ensembles:
            for i, p in enumerate(peaks):
                w.writerow([spacing, i] + [f"{x:.1f}" for x in p[1:len(exp) + 1]])
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--members", type=int, default=8)
    ap.add_argument("--spacing", type=float, nargs="+", default=[DEPTH / 20],
                    help="one ensemble per spacing [m]")
    ap.add_argument("--variant", default=IMPACT_SETTING,
                    help=f"an mps-study variant (default {IMPACT_SETTING}, the impact scheme)")
    ap.add_argument("--figure", help="write the peaks against the experiment to this PNG (and .csv)")
    ap.add_argument("--scheduler")
    a = ap.parse_args()
    ensembles = []
    for spacing in a.spacing:
        with Runner(os.path.join(ROOT, "out", "spheric10", f"{spacing:g}-{a.variant}"),
                    scheduler=a.scheduler) as runner:
            peaks = ensemble(runner, spacing, a.members, a.variant)
        if peaks:
            report(spacing, a.variant, peaks)
            ensembles.append((spacing, peaks))
    if a.figure and ensembles:
        figure(a.figure, a.variant, ensembles)


if __name__ == "__main__":
    main()
