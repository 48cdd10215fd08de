"""Resonant sway of the default tank with and without a baffle: MpsTank.fmu (particles, the
default smooth scheme at l0 = 0.01 m) in the 1 m x 0.6 m tank filled to 0.3 m, swayed 10 mm,
empty and with a 0.04 m plate standing on its bottom at the middle to half the fill's height
(0.15 m). Each tank is driven at the empty tank's first period (1.319 s) and at the baffled
tank's (1.464 s, linear potential flow: tests/data/potential_periods.csv). Amplitudes over the
last three driving periods of 10 s: the side-wall pressure at sensor[3] (left wall, 0.25 m up),
the force on the tank and the baffle's horizontal load. Writes docs/baffle-sway.csv and .png.

    scripts/build-fmu && .venv/bin/python scripts/baffle_sway.py   (about 6 minutes on 2 cores)
"""
import csv
import math
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from motions import ramped_harmonic  # noqa: E402
from sweep import open_fmu  # noqa: E402

FMU = os.path.join(ROOT, "target", "fmu", "MpsTank.fmu")
BAFFLE = "baffle 0.5 0 0.5 0.15 0.04"
AMPLITUDE, STOP, STEP = 0.01, 10.0, 0.01
PERIODS = {"empty tank's T1": 1.319, "baffled tank's T1": 1.464}
OUT = os.path.join(ROOT, "docs", "baffle-sway")


def run(internals, period):
    motion = ramped_harmonic(AMPLITUDE, 2 * math.pi / period, 2.0)
    slave, vr = open_fmu(FMU, {"particle.spacing": 0.01, "tank.internals": internals}, [])
    names = ["sensor[3].p_mean", "force.x", "internal[1].force_x"]
    rows = []
    try:
        for k in range(int(round(STOP / STEP))):
            t = k * STEP
            x, v, _ = motion(t)
            slave.setReal([vr["motion.x"]], [x])
            slave.setRealInputDerivatives([vr["motion.x"]], [1], [v])
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            rows.append([t + STEP] + slave.getReal([vr[n] for n in names]))
    finally:
        slave.terminate()
        slave.freeInstance()
    return np.array(rows)


def amplitude(rows, column, period):
    late = rows[rows[:, 0] > STOP - 3 * period][:, column]
    return 0.5 * (late.max() - late.min())


def main():
    results, traces = [], {}
    for tank, internals in (("empty", ""), ("baffled", BAFFLE)):
        for label, period in PERIODS.items():
            rows = run(internals, period)
            traces[(tank, label)] = rows
            result = {"tank": tank, "driven at": label, "period_s": period,
                      "wall_pressure_Pa": amplitude(rows, 1, period),
                      "force_x_N": amplitude(rows, 2, period),
                      "baffle_force_x_N": amplitude(rows, 3, period) if internals else 0.0}
            results.append(result)
            print(", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in result.items()))
    with open(OUT + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0]))
        w.writeheader()
        w.writerows(results)
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    colours = dict(zip(traces, ("tab:blue", "tab:orange", "tab:green", "tab:red")))
    for (tank, label), rows in traces.items():
        style = "-" if tank == "baffled" else "--"
        for ax, column in zip(axes, (1, 2, 3)):
            if column == 3 and tank == "empty":
                continue
            ax.plot(rows[:, 0], rows[:, column], style, lw=0.8, color=colours[(tank, label)],
                    label=f"{tank}, driven at the {label}")
    for ax, ylabel in zip(axes, ("sensor[3].p_mean [Pa]", "force.x [N]", "internal[1].force_x [N]")):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("1 m x 0.6 m tank, 0.3 m fill, 10 mm sway: empty and with a 0.15 m bottom baffle")
    fig.tight_layout()
    fig.savefig(OUT + ".png", dpi=110)
    print(f"wrote {os.path.relpath(OUT)}.csv and .png")


if __name__ == "__main__":
    sys.exit(main())
