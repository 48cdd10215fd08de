"""Couples ShipRoll.fmu and MpsTank.fmu with fmpy's FMU2Slave, a sequential master under the FMI
convention (a value set before doStep(t, h) is the input at t): each step the tank takes the
ship's roll at t, with its rate and acceleration as input derivatives, and steps; then the ship
takes the tank's moment over [t, t + h] (held over the step) and steps.

    .venv/bin/python examples/ship_roll.py --stop 20 --wave-period 1.3 --depth 0.1 --out out/ship_roll.csv

Run scripts/build-fmu first. Prints the roll amplitude over the last quarter of the run.
"""
import argparse
import csv
import os

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def open_slave(name, start, fmu_dir=None):
    path = os.path.join(fmu_dir or os.path.join(ROOT, "target", "fmu"), f"{name}.fmu")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    kind = {v.name: v.type for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=name, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for key, value in start.items():
        if kind[key] in ("Integer", "Enumeration"):
            s.setInteger([vr[key]], [int(value)])
        else:
            s.setReal([vr[key]], [float(value)])
    s.exitInitializationMode()
    return s, vr


def couple(stop=20.0, step=0.01, wave_period=1.3, depth=0.1, spacing=0.02, wave_moment=None, ship=None,
           tank=None, fmu_dir=None):
    """Runs the coupled ship + tank; returns rows (t + h, roll.theta and roll.omega at t + h, the
    tank's moment over [t, t + h]).
    depth = 0 runs the ship alone (an empty tank carries no moment); wave_moment = None keeps
    ShipRoll's default amplitude; `ship` and `tank` override other start values by name
    (`tank={"solver.model": 1}` couples the linear modal tank); `fmu_dir` holds both FMUs
    (default target/fmu)."""
    ship_start = {"wave.period": wave_period, **(ship or {})}
    if wave_moment is not None:
        ship_start["wave.moment_amplitude"] = wave_moment
    ship, sv = open_slave("ShipRoll", ship_start, fmu_dir)
    roll = [sv["roll.theta"], sv["roll.omega"], sv["roll.alpha"]]
    theta, omega, alpha = ship.getReal(roll)  # the roll at t = 0
    # The tank starts where the ship does (its liquid at rest in the tank at that roll).
    tank_start = {"fluid.depth": depth, "particle.spacing": spacing, "pivot.x_from_centre": 0.0, "pivot.z": 0.0,
                  "motion.theta": theta, **(tank or {})}
    tank = None
    if depth > 0:
        tank, tv = open_slave("MpsTank", tank_start, fmu_dir)
    rows, moment = [], 0.0
    for k in range(int(round(stop / step))):
        t = k * step
        if tank is not None:
            tank.setReal([tv["motion.theta"]], [theta])
            tank.setRealInputDerivatives([tv["motion.theta"]] * 2, [1, 2], [omega, alpha])
            tank.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            (moment,) = tank.getReal([tv["moment.y"]])
        ship.setReal([sv["tank.moment"]], [moment])
        ship.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        theta, omega, alpha = ship.getReal(roll)
        rows.append((t + step, theta, omega, moment))
    for s in (ship, tank):
        if s is not None:
            s.terminate()
            s.freeInstance()
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stop", type=float, default=20.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--wave-period", type=float, default=1.3)
    ap.add_argument("--depth", type=float, default=0.1, help="tank fill depth [m]; 0 = no tank")
    ap.add_argument("--spacing", type=float, default=0.02)
    ap.add_argument("--wave-moment", type=float, default=None,
                    help="wave moment amplitude [N m]; default: the ship model's")
    ap.add_argument("--scheme", type=int, default=None,
                    help="the tank's solver.scheme (1 improved, 2 smooth); default: the FMU's")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "ship_roll.csv"))
    a = ap.parse_args()
    tank = None if a.scheme is None else {"solver.scheme": a.scheme}
    rows = couple(a.stop, a.step, a.wave_period, a.depth, a.spacing, wave_moment=a.wave_moment, tank=tank)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", "roll.theta", "roll.omega", "tank.moment"])
        w.writerows(rows)
    late = [r[1] for r in rows[3 * len(rows) // 4:]]
    print(f"roll amplitude over the last quarter: {0.5 * (max(late) - min(late)):.5f} rad; wrote {a.out}")


if __name__ == "__main__":
    main()
