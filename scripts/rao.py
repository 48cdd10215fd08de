"""The linear model's transfer functions of a tank (`mps-tank rao SCENE`, no time-domain run):
the roll moment and the sway force per unit motion, amplitude and phase against the period, for
the laminar boundary-layer damping the model takes and for larger ones. Writes docs/rao.png.

    .venv/bin/python scripts/rao.py [examples/anti_roll_tank.toml] [--damping 0.02 0.05] [--figure docs/rao.png]

Builds target/release/mps-tank if it is missing.
"""
import argparse
import csv
import io
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
RUNNER = os.path.join(ROOT, "target", "release", "mps-tank")


def transfer(scene, damping=None):
    """(header lines, rows) of `mps-tank rao SCENE [--damping Z]`."""
    if not os.path.exists(RUNNER):
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "mps-tank"], cwd=ROOT, check=True)
    cmd = [RUNNER, "rao", scene] + ([] if damping is None else ["--damping", str(damping)])
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    header = [line[2:] for line in out.splitlines() if line.startswith("#")]
    body = "\n".join(line for line in out.splitlines() if not line.startswith("#"))
    return header, [{k: (v if k == "dof" else float(v)) for k, v in r.items()} for r in csv.DictReader(io.StringIO(body))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", nargs="?", default=os.path.join(ROOT, "examples", "anti_roll_tank.toml"))
    ap.add_argument("--damping", type=float, nargs="*", default=[0.02, 0.05])
    ap.add_argument("--figure", default=os.path.join(ROOT, "docs", "rao.png"))
    a = ap.parse_args()
    runs = [(None, *transfer(a.scene))] + [(z, *transfer(a.scene, z)) for z in a.damping]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for z, header, rows in runs:
        label = header[0].split("damping ratio ")[1].split(",")[0] if z is None else f"{z} (set)"
        for col, (dof, key, unit) in enumerate([("roll", "moment", "N m/rad"), ("sway", "force_x", "N/m")]):
            sel = [r for r in rows if r["dof"] == dof]
            period = [r["period_s"] for r in sel]
            axes[0, col].semilogy(period, [r[f"{key}_amp"] for r in sel], label=f"damping ratio {label}")
            axes[1, col].plot(period, [r[f"{key}_phase_deg"] for r in sel])
            axes[0, col].set_title(f"{'roll moment per unit roll' if dof == 'roll' else 'sway force per unit sway'}")
            axes[0, col].set_ylabel(f"amplitude [{unit}]")
            axes[1, col].set_ylabel("phase of the load against the motion [deg]")
            axes[1, col].set_xlabel("period [s]")
    for ax in axes.flat:
        ax.grid(alpha=0.3, which="both")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"{os.path.relpath(a.scene, ROOT)}: the linear model's transfer functions\n"
                 f"({runs[0][1][0].split(': ', 1)[1]})", fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.figure)), exist_ok=True)
    fig.savefig(a.figure, dpi=110)
    print(f"wrote {a.figure}")


if __name__ == "__main__":
    main()
