"""Stability map: each pressure scheme driven through the scenes where particle methods fail, at
Courant numbers from 0.1 to 1.0, through the FMU (fmpy's FMU2Slave), the way a user meets a
failure. Writes docs/stability.csv and docs/stability.png.

    scripts/stability            (about 15 minutes on 2 cores; --quick for a smoke run; the runs go
                                  through the sweep runner, scripts/sweep.py, one per core)

For each run: survived or failed; how it failed (the solver's typed error, as the FMU logged it
with fmi2Error: NaN, PPE not converging, particle escaped, Courant exceeded, time step collapsed)
or, for a run that survived, whether its particles clustered (smallest pair distance below
CLUSTER_LIMIT l0); the status and the FMU's message; the time of failure. After every step the
outputs are checked: a step that returned fmi2OK with non-finite or absurd outputs is reported as
GARBAGE, which is a bug in the FMU, not a data point.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import fmu_log  # noqa: E402
from linear_tank import G, sloshing_frequency  # noqa: E402
from motions import ramped_harmonic  # noqa: E402
from sweep import Runner  # noqa: E402

FMU = os.path.join(ROOT, "target", "fmu", "MpsTank.fmu")
COURANT = [0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
# name: solver.scheme, the three the FMU offers.
SCHEMES = {"standard": 0, "improved": 1, "smooth": 2}
CLUSTER_LIMIT = 0.3
STEP = 0.01


def velocity_step(t0, speed):
    """At rest until t0, then moving at `speed` at once (an impulsive start)."""
    def motion(t):
        return (speed * (t - t0), speed, 0.0) if t > t0 else (0.0, 0.0, 0.0)
    return motion


def at_rest(_t):
    return (0.0, 0.0, 0.0)


# name: (parameters, motion, duration). Tank 1 m x 0.6 m, l0 = 0.02 m unless stated.
SCENES = {
    "resonant sway, breaking": ({"fluid.depth": 0.3}, ramped_harmonic(0.03, sloshing_frequency(1.0, 0.3), 1.0), 6.0),
    "dam break, wall impact": ({"fluid.depth": 0.5, "fluid.column_length": 0.25}, at_rest, 1.5),
    "high fill, roof impacts": ({"fluid.depth": 0.5}, ramped_harmonic(0.02, sloshing_frequency(1.0, 0.5), 1.0), 5.0),
    "thin layer (5 particles)": ({"fluid.depth": 0.1}, ramped_harmonic(0.02, sloshing_frequency(1.0, 0.1), 1.0), 5.0),
    "velocity step 1 m/s": ({"fluid.depth": 0.3}, velocity_step(0.5, 1.0), 1.5),
}


def run(job, fmu=FMU):
    """A sweep-runner job: one scene, scheme and Courant number; never raises (a host-side
    exception is a data point here, and a bug)."""
    try:
        return run_checked(job, fmu)
    except Exception as e:  # noqa: BLE001 - reported as a data point, and as a bug below
        return dict(result="GARBAGE", failure=f"host-side exception {type(e).__name__}", fmi_status="",
                    log=str(e), time_s="", min_pair="", max_courant_seen="")


def run_checked(job, fmu_path=FMU):
    scene, scheme, courant = job["scene"], job["scheme"], job["courant"]
    params, motion, duration = SCENES[scene]
    messages = []  # (status, category, text)
    callbacks = fmu_log.callbacks(messages)
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier="MpsTank",
                    instanceName="tank")
    fmu.instantiate(callbacks=callbacks, loggingOn=True)
    fmu.setDebugLogging(True, ["logStatusError"])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    scheme_number = SCHEMES[scheme]
    start = {"particle.spacing": 0.02, "solver.courant": courant, **params}
    for key, value in start.items():
        fmu.setReal([vr[key]], [value])
    fmu.setInteger([vr["solver.scheme"], vr["solver.threads"]], [scheme_number, 1])
    fmu.exitInitializationMode()
    weight = 1000.0 * G * 0.1 * params["fluid.depth"] * (params.get("fluid.column_length") or 1.0)
    # fmi_status and log: how the FMU ended the run, in its own words (the runner's own status
    # and message say whether the job ran).
    outcome = dict(result="survived", failure="", fmi_status="OK", log="", time_s="", min_pair=1.0,
                   max_courant_seen=0.0)
    n = int(round(duration / STEP))
    for k in range(n):
        t = k * STEP
        x, v, a = motion(t + STEP)
        fmu.setReal([vr["motion.x"]], [x])
        fmu.setRealInputDerivatives([vr["motion.x"]] * 2, [1, 2], [v, a])
        try:
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
        except FMICallException as e:
            errors = [m for s, c, m in messages if s >= 3]
            text = errors[-1] if errors else str(e)
            outcome.update(result="failed", failure=classify(text), fmi_status="Error", log=text,
                           time_s=f"{t:.2f}")
            # The outputs must still be readable (the last good state) and finite.
            if not all(math.isfinite(y) for y in fmu.getReal([vr["force.x"], vr["force.z"], vr["moment.y"]])):
                outcome.update(result="GARBAGE", failure="non-finite outputs after fmi2Error")
            break
        fx, fz, p, pair, cmax = fmu.getReal([vr["force.x"], vr["force.z"], vr["sensor[1].p"],
                                             vr["solver.min_pair_distance"], vr["solver.max_courant"]])
        (healthy,) = fmu.getBoolean([vr["solver.healthy"]])
        if not all(math.isfinite(y) for y in (fx, fz, p, pair, cmax)) or abs(fx) + abs(fz) > 1e4 * weight \
                or not healthy:
            outcome.update(result="GARBAGE", failure="fmi2OK with non-finite or absurd outputs",
                           time_s=f"{t + STEP:.2f}")
            break
        outcome["min_pair"] = min(outcome["min_pair"], pair)
        outcome["max_courant_seen"] = max(outcome["max_courant_seen"], cmax)
    if outcome["result"] == "survived" and outcome["min_pair"] < CLUSTER_LIMIT:
        outcome.update(result="clustered", failure=f"pairs at {outcome['min_pair']:.2f} l0")
    if outcome["fmi_status"] == "OK":
        fmu.terminate()  # not allowed in the Error state (FMI 2.0 state machine): free only
    fmu.freeInstance()
    fmu_log.release(callbacks)
    return outcome


def classify(message):
    m = message.lower()
    for key, label in [("non-finite", "NaN"), ("did not converge", "PPE not converging"),
                       ("left the tank", "particle escaped"), ("courant", "Courant exceeded"),
                       ("vanishingly", "time step collapsed"), ("collapsed", "time step collapsed")]:
        if key in m:
            return label
    return "other"


def plot(rows, path):
    colours = {"survived": "#4caf50", "clustered": "#ffb300", "failed": "#e53935", "GARBAGE": "black"}
    scenes = list(SCENES)
    fig, axes = plt.subplots(1, len(SCHEMES), figsize=(6 * len(SCHEMES), 4.2), sharey=True)
    for ax, scheme in zip(axes, SCHEMES):
        for i, scene in enumerate(scenes):
            for j, c in enumerate(COURANT):
                r = next((r for r in rows if r["scene"] == scene and r["scheme"] == scheme
                          and r["courant"] == c), None)
                if r is None:
                    continue
                ax.add_patch(plt.Rectangle((j - 0.45, i - 0.45), 0.9, 0.9, color=colours[r["result"]]))
                label = {"survived": "ok", "clustered": "clust."}.get(r["result"], r["failure"])
                if r["result"] == "failed":
                    label = f"{short(r['failure'])}\n{r['time_s']} s"
                ax.text(j, i, label, ha="center", va="center", fontsize=6.5,
                        color="white" if r["result"] in ("failed", "GARBAGE") else "black")
        ax.set_xlim(-0.5, len(COURANT) - 0.5)
        ax.set_ylim(-0.5, len(scenes) - 0.5)
        ax.set_xticks(range(len(COURANT)), [str(c) for c in COURANT])
        ax.set_yticks(range(len(scenes)), scenes, fontsize=8)
        ax.set_xlabel("Courant number (solver.courant)")
        ax.set_title(scheme, fontsize=10)
        ax.invert_yaxis()
    fig.suptitle("MpsTank stability map, l0 = 0.02 m (green survived, amber clustered, red failed with "
                 "fmi2Error)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def short(failure):
    return {"PPE not converging": "PPE", "particle escaped": "escape", "Courant exceeded": "Courant",
            "time step collapsed": "dt->0"}.get(failure, failure)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="one scene, two Courant numbers (smoke test)")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs"))
    a = ap.parse_args()
    global COURANT
    if a.quick:
        COURANT = [0.2, 1.0]
        for k in list(SCENES)[1:]:
            del SCENES[k]
    jobs = [{"scene": s, "scheme": sch, "courant": c} for s in SCENES for sch in SCHEMES for c in COURANT]
    with Runner(os.path.join(ROOT, "out", "stability")) as runner:
        table = runner.map(run, jobs)
    # The map's own columns, as the plot and the CSV have them.
    keep = {"scene": "scene", "scheme": "scheme", "courant": "courant", "result": "result",
            "failure": "failure", "status": "fmi_status", "message": "log", "time_s": "time_s",
            "min_pair": "min_pair", "max_courant_seen": "max_courant_seen"}
    rows = [{k: r.get(src, "") for k, src in keep.items()} for r in table]
    for r in rows:
        r["courant"] = float(r["courant"])
        print(f"{r['scene']:>26} {r['scheme']:>34} C={r['courant']:<4} {r['result']:>9} {r['failure']} "
              f"{r['time_s']}")
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "stability.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, os.path.join(a.out, "stability.png"))
    garbage = [r for r in rows if r["result"] == "GARBAGE"]
    for r in garbage:
        print(f"BUG: {r['scene']} {r['scheme']} C={r['courant']}: {r['failure']}", file=sys.stderr)
    sys.exit(1 if garbage else 0)


if __name__ == "__main__":
    main()
