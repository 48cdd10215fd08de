"""ShipRoll.fmu (the second model of the same FMI layer): forced roll against the analytic
steady amplitude, and a short coupled run with MpsTank through fmpy's FMU2Slave."""
import math
import sys
import os

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

HERE = os.path.dirname(__file__)
SHIP = os.path.join(HERE, "..", "..", "target", "fmu", "ShipRoll.fmu")
TANK = os.path.join(HERE, "..", "..", "target", "fmu", "MpsTank.fmu")


def test_forced_roll_matches_the_linear_oscillator():
    md = {v.name: v for v in read_model_description(SHIP).modelVariables}
    inertia = float(md["ship.inertia"].start) + float(md["ship.added_inertia"].start)
    b, c = float(md["ship.damping"].start), float(md["ship.restoring"].start)
    m0, period = 2.0, 1.5
    res = simulate_fmu(SHIP, stop_time=40.0, output_interval=0.005, output=["roll.theta"],
                       start_values={"wave.period": period})
    w = 2 * math.pi / period
    exact = m0 / math.hypot(c - inertia * w * w, b * w)
    late = res["roll.theta"][res["time"] > 30.0]
    amplitude = 0.5 * (late.max() - late.min())
    assert abs(amplitude - exact) / exact < 0.01, (amplitude, exact)


def slave(path, name):
    md = read_model_description(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def test_coupled_ship_and_tank_run():
    ship, sv = slave(SHIP, "ship")
    tank, tv = slave(TANK, "tank")
    h, thetas = 0.01, []
    roll = [sv["roll.theta"], sv["roll.omega"], sv["roll.alpha"]]
    theta, omega, alpha = ship.getReal(roll)
    for k in range(100):
        t = k * h
        # The FMI convention: inputs set before doStep(t, h) are the inputs at t.
        tank.setReal([tv["motion.theta"]], [theta])
        tank.setRealInputDerivatives([tv["motion.theta"], tv["motion.theta"]], [1, 2], [omega, alpha])
        tank.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        (moment,) = tank.getReal([tv["moment.y"]])
        ship.setReal([sv["tank.moment"]], [moment])
        ship.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        theta, omega, alpha = ship.getReal(roll)
        thetas.append(theta)
    assert tank.getBoolean([tv["solver.healthy"]]) == [True]
    assert np.all(np.isfinite(thetas)) and max(abs(x) for x in thetas) > 0
    for s in (ship, tank):
        s.terminate()
        s.freeInstance()


def test_coupling_example_runs(tmp_path):
    import subprocess
    import sys

    script = os.path.join(HERE, "..", "..", "examples", "ship_roll.py")
    out = tmp_path / "roll.csv"
    r = subprocess.run([sys.executable, script, "--stop", "0.3", "--out", str(out)],
                       capture_output=True, text=True, check=True)
    assert "roll amplitude" in r.stdout
    assert len(out.read_text().splitlines()) == 31


def test_the_coupling_example_passes_the_roll_at_the_step_start():
    """examples/ship_roll.py under the FMI convention: the tank's moment after each step is the
    mean over that step of the quasi-static moment of the ship's roll, to well within what a
    one-step shift of the roll changes it by. A slow roll (a 20 s free oscillation of a massive
    ship that the tank's moment hardly moves) of a small linear tank (first sloshing period 0.65
    s), 50 ms steps."""
    sys.path.insert(0, os.path.join(HERE, "..", "..", "examples"))
    from ship_roll import couple

    length, depth, breadth, period, step = 0.3, 0.15, 0.1, 20.0, 0.05
    inertia = 1e6
    ship = {"ship.inertia": inertia, "ship.added_inertia": 0.0, "ship.damping": 0.0,
            "ship.restoring": inertia * (2 * math.pi / period) ** 2, "roll.theta0": 0.03}
    tank = {"solver.model": 1, "tank.length": length, "tank.height": 2 * depth, "tank.breadth": breadth}
    rows = couple(stop=10.0, step=step, depth=depth, wave_moment=0.0, ship=ship, tank=tank)
    weight = 1000.0 * 9.81 * length * depth * breadth

    def quasi_static(theta):
        tn = math.tan(theta)
        arm_x = -tn * length ** 2 / (12 * depth)
        arm_z = depth / 2 + tn * tn * length ** 2 / (24 * depth)
        return arm_x * (-weight * math.cos(theta)) - arm_z * (-weight * math.sin(theta))

    thetas = [0.03] + [r[1] for r in rows]  # the roll at each step's start, then at its end
    errors, shifts = [], []
    for k, (_, _, _, moment) in enumerate(rows[2:-2], start=2):
        # The mean over [t_k, t_k+1] of the quasi-static moment (Simpson with the mid-step roll
        # from the neighbours), and the same one step later.
        mean = lambda a, b, c: (quasi_static(a) + 4 * quasi_static(b) + quasi_static(c)) / 6
        mid = lambda j: (-thetas[j - 1] + 9 * thetas[j] + 9 * thetas[j + 1] - thetas[j + 2]) / 16
        want = mean(thetas[k], mid(k), thetas[k + 1])
        errors.append(abs(moment - want))
        shifts.append(abs(mean(thetas[k + 1], mid(k + 1), thetas[k + 2]) - want))
    shift = max(shifts)
    assert shift > 0.002, shift
    print(f"largest error {max(errors):.5f} N m, a one-step shift {shift:.5f} N m")
    assert max(errors) < 0.3 * shift, (max(errors), shift)


# The three-master comparison runs 4 s and compares the roll amplitude over the last second,
# long enough for the tank to take a quarter off the ship's amplitude (0.0247 rad without water,
# about 0.016 rad with it).
STOP = 4.0
# Ensemble members: the ship's wave moment (2 N m by default) changed by k x 1e-4. The particle
# model is chaotic at that scale: single runs of one master scatter by 5-10 %.
MEMBERS = [2.0 * (1.0 + 1e-4 * k) for k in range(10)]


def libcosim_roll_amplitude(wave_moment):
    """examples/osp/ShipRollTank.xml in libcosim (wired by OSP-IS port)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    osp = os.path.abspath(os.path.join(HERE, "..", "..", "examples", "osp", "ShipRollTank.xml"))
    execution = CosimExecution.from_osp_config_file(osp_path=osp)
    ship = execution.slave_index_from_instance_name("ship")
    ship_vr = {v.name.decode(): v.reference for v in execution.slave_variables(ship)}
    assert execution.real_initial_value(ship, ship_vr["wave.moment_amplitude"], wave_moment)
    theta_vr = ship_vr["roll.theta"]
    observer = CosimObserver.create_time_series()
    execution.add_observer(observer)
    observer.start_time_series(ship, value_reference=theta_vr, variable_type=CosimVariableType.REAL)
    assert execution.simulate_until(int(STOP * 1e9))
    n = int(round(STOP / 0.01))
    _times, _steps, theta = observer.time_series_real_samples(ship, value_reference=theta_vr, from_step=0,
                                                              sample_count=n + 50)
    assert len(theta) == n
    return 0.5 * (max(theta[3 * n // 4:]) - min(theta[3 * n // 4:]))


def fmpy_roll_amplitude(wave_moment, depth=0.1):
    """examples/ship_roll.py (fmpy FMU2Slave, passes input derivatives)."""
    import subprocess
    import sys
    import tempfile

    script = os.path.join(HERE, "..", "..", "examples", "ship_roll.py")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "ship_roll.csv")
        subprocess.run([sys.executable, script, "--stop", str(STOP), "--depth", str(depth),
                        "--wave-moment", repr(wave_moment), "--out", out], check=True, capture_output=True)
        rows = np.genfromtxt(out, delimiter=",", names=True)
    late = rows["rolltheta"][3 * len(rows) // 4:]
    return 0.5 * (late.max() - late.min())


def rust_roll_amplitude(wave_moment):
    """examples/ship_roll.rs (the fmi crate); it prints the amplitude over the last quarter."""
    import re
    import subprocess

    root = os.path.abspath(os.path.join(HERE, "..", ".."))
    r = subprocess.run(["cargo", "run", "--release", "--quiet", "--example", "ship_roll", "--", str(STOP), "0.1",
                        repr(wave_moment)], cwd=root, check=True, capture_output=True, text=True)
    return float(re.search(r"water: ([0-9.eE+-]+) rad", r.stdout).group(1))


MASTERS = {"libcosim": libcosim_roll_amplitude, "fmpy": fmpy_roll_amplitude, "rust": rust_roll_amplitude}


def _master_member(job):
    master, wave_moment = job
    return master, MASTERS[master](wave_moment)


def test_three_masters_agree():
    """One ship + tank system (0.1 m fill, 10 ms steps, 4 s) under three masters: libcosim with
    the OSP-IS port connection, fmpy and the Rust fmi crate. They differ by design in what the
    tank gets: fmpy passes roll rate and acceleration as input derivatives, the other two pass the
    angle only and the tank extrapolates from its history; libcosim also steps both models from
    the other's previous outputs (Jacobi), the other two Gauss-Seidel.

    Each master runs an ensemble of ten members (wave moments 1e-4 apart), since in the improved
    scheme single runs scatter too much to compare (fmpy's ten members spread over 20 %,
    0.0145-0.0178 rad). In the default smooth scheme the members hardly scatter (0.018279-0.018280
    rad in fmpy's first three), fmpy and Rust agree to 1e-5 rad and libcosim's Jacobi stepping,
    where each model sees the other's output one 10 ms step late, comes out 3.6 % above them.
    So: fmpy and Rust must agree within three standard errors of their difference plus 2e-4 rad
    and within 10 %; libcosim within 15 % of each of them (for the Jacobi delay). Every mean must
    lie below 85 % of the ship's amplitude without water, so the agreement is about something."""
    import subprocess
    from multiprocessing import Pool

    # Build the Rust master once, before two workers would wait on cargo's lock for it.
    subprocess.run(["cargo", "build", "--release", "--quiet", "--example", "ship_roll"],
                   cwd=os.path.abspath(os.path.join(HERE, "..", "..")), check=True)
    jobs = [(m, w) for m in MASTERS for w in MEMBERS]
    with Pool(2) as pool:
        results = pool.map(_master_member, jobs)
    amps = {m: np.array([a for k, a in results if k == m]) for m in MASTERS}
    dry = fmpy_roll_amplitude(MEMBERS[0], depth=0.0)
    mean = {m: a.mean() for m, a in amps.items()}
    se = {m: a.std(ddof=1) / math.sqrt(len(a)) for m, a in amps.items()}
    print("roll amplitude over 3-4 s, ensemble mean +- standard error: "
          + ", ".join(f"{m} {mean[m]:.5f} +- {se[m]:.5f} rad" for m in MASTERS) + f"; no water {dry:.5f} rad")
    assert all(a < 0.85 * dry for a in mean.values()), (amps, dry)
    diff = abs(mean["fmpy"] - mean["rust"])
    assert diff < 3 * math.hypot(se["fmpy"], se["rust"]) + 2e-4, amps
    assert diff < 0.10 * min(mean["fmpy"], mean["rust"]), amps
    for gauss_seidel in ("fmpy", "rust"):
        jacobi_gap = abs(mean["libcosim"] - mean[gauss_seidel]) / mean[gauss_seidel]
        assert jacobi_gap < 0.15, (gauss_seidel, amps)


def test_a_master_that_retries_steps_gets_the_same_answer():
    """A master that tries each 20 ms step, rolls the tank back and redoes it as two 10 ms steps
    ends bit for bit where a master that takes 10 ms steps from the start ends."""
    def run(retry):
        tank, tv = slave(TANK, "tank")
        out = []
        for k in range(10):
            t = 0.02 * k
            if retry:
                state = tank.getFMUstate()
                tank.setReal([tv["motion.theta"]], [0.05 * math.sin(4.0 * t)])
                tank.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
                tank.setFMUstate(state)  # rejected: redo it in two halves
                tank.freeFMUstate(state)
            for half in (0, 1):
                th = t + 0.01 * half
                tank.setReal([tv["motion.theta"]], [0.05 * math.sin(4.0 * th)])
                tank.doStep(currentCommunicationPoint=th, communicationStepSize=0.01)
            out.append(tuple(tank.getReal([tv["moment.y"], tv["force.x"], tv["sensor[1].p"]])))
        tank.terminate()
        tank.freeInstance()
        return out

    assert run(retry=True) == run(retry=False)


def _ensemble_member(args):
    import sys

    sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
    from step_convergence import response_amplitude

    step, member = args
    return step, response_amplitude(step, member, stop=12.0, fit_from=5.0)


def test_coupled_response_is_step_independent_within_the_noise_floor():
    """Ship + tuned tank at T = 1.5 s (scripts/step_convergence.py has the full study): the roll
    response at the wave frequency for 40 ms and 5 ms communication steps. The particle model is
    chaotic (a 1e-4 change of the wave moment changes a run by several per cent; single runs
    scatter by 15 %), so each step size is an ensemble of six runs that differ only by such a
    change (three gave +23 % once: the 15 % bound was one standard error); the two ensemble means
    must agree within three standard errors of their difference plus 1e-4 rad/(N m) (2 %, so
    that an ensemble that happens to agree closely does not make the test flaky) and within
    15 %, i.e. the coupling error of a 40 ms step is below the model's own noise floor."""
    from multiprocessing import Pool

    jobs = [(h, m) for h in (0.04, 0.005) for m in range(6)]
    with Pool(2) as pool:
        results = pool.map(_ensemble_member, jobs)
    coarse = np.array([a for h, a in results if h == 0.04])
    fine = np.array([a for h, a in results if h == 0.005])
    se = math.sqrt(coarse.var(ddof=1) / len(coarse) + fine.var(ddof=1) / len(fine))
    diff = coarse.mean() - fine.mean()
    print(f"roll per wave moment: 40 ms {coarse.mean():.5f} +- {coarse.std(ddof=1):.5f}, "
          f"5 ms {fine.mean():.5f} +- {fine.std(ddof=1):.5f} rad/(N m); difference {diff:+.5f} "
          f"({diff / fine.mean():+.1%}), standard error {se:.5f}")
    assert abs(diff) < 3 * se + 1e-4 and abs(diff) < 0.15 * fine.mean(), (coarse, fine)
