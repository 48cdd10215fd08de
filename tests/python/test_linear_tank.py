"""MpsTank rolled harmonically at small amplitude against the linear potential-flow theory of a
rolling rectangular tank (scripts/linear_tank.py), and that theory against its static limit."""
import math
import os
import sys

import numpy as np
HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples"))
from linear_tank import RollingTank, sloshing_frequency, static_moment_coefficient  # noqa: E402
from motions import ramped_harmonic  # noqa: E402
from ship_roll import open_slave  # noqa: E402
L, H, B = 1.0, 0.3, 0.1  # MpsTank's default tank, filled to its tuned depth


def test_theory_reduces_to_the_tilted_tank_at_zero_frequency():
    """H(0) is the moment of the fluid's weight at the centroid of a tilted rectangle, a result
    that uses none of the potential-flow machinery."""
    for depth, zp in [(0.3, 0.0), (0.1, 0.0), (0.3, 0.2)]:
        tank = RollingTank(L, depth, B, pivot=(L / 2, zp))
        exact = static_moment_coefficient(L, depth, B, pivot_z=zp)
        assert abs(tank.moment_coefficient(1e-6).real - exact) < 1e-6 * exact


def test_theory_resonates_at_the_first_sloshing_mode():
    tank = RollingTank(L, H, B)
    s1 = sloshing_frequency(L, H)
    below, above = tank.moment_coefficient(0.99 * s1).real, tank.moment_coefficient(1.01 * s1).real
    assert below > 20 * tank.moment_coefficient(0.0).real and above < -below / 2


def forced_roll_moment(omega, amplitude, stop=8.0, step=0.01, ramp=2.0):
    """Runs MpsTank under theta = amplitude r(t) sin(omega t), r rising smoothly from 0 to 1 over
    `ramp` seconds (so the free sloshing mode is hardly excited), passing exact derivatives.
    Returns the moment amplitude per unit roll at omega (least squares over t > ramp + 0.5 s,
    with the first sloshing mode and a mean fitted alongside)."""
    s, vr = open_slave("MpsTank", {"fluid.depth": H, "pivot.x_from_centre": 0.0, "pivot.z": 0.0})
    motion = ramped_harmonic(amplitude, omega, ramp)
    times, moments = [], []
    for k in range(int(round(stop / step))):
        # The roll at the step's start (the FMI convention); the moment is the mean over the
        # step, stamped at its middle.
        t = k * step
        theta, rate, accel = motion(t)
        s.setReal([vr["motion.theta"]], [theta])
        s.setRealInputDerivatives([vr["motion.theta"]] * 2, [1, 2], [rate, accel])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        times.append(t + 0.5 * step)
        moments.append(s.getReal([vr["moment.y"]])[0])
    s.terminate()
    s.freeInstance()
    t, m = np.array(times), np.array(moments)
    s1 = sloshing_frequency(L, H)
    sel = t > ramp + 0.5
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.sin(s1 * t), np.cos(s1 * t),
                             np.ones_like(t)])[sel]
    c, *_ = np.linalg.lstsq(basis, m[sel], rcond=None)
    return math.hypot(c[0], c[1]) / amplitude


# The bound on each frequency's ensemble mean. At 3 rad/s the particle model's sloshing, damped
# numerically (docs/validation.md#the-first-modes-damping), falls short of the inviscid theory's by
# 11.2 +- 1.0 % (8 members): held to 15 %.
BOUND = {2.0: 0.10, 3.0: 0.15, 8.0: 0.10}


def test_forced_roll_moment_follows_linear_theory():
    """1 degree of roll at l0 = 0.02 m, below, near and above the first sloshing frequency
    (4.76 rad/s). The particle model is chaotic, so each frequency is an ensemble of six members
    whose amplitudes differ by 1e-3 (members 1e-6 apart stay correlated over the run and
    understate the scatter) and their mean is held to BOUND."""
    theory = RollingTank(L, H, B)
    for omega in (2.0, 3.0, 8.0):
        members = [forced_roll_moment(omega, math.radians(1.0) * (1 + 1e-3 * k)) for k in range(6)]
        mps = float(np.mean(members))
        lin = abs(theory.moment_coefficient(omega))
        spread = ", ".join(f"{m / lin - 1:+.1%}" for m in members)
        print(f"omega {omega}: |M/theta| MPS {mps:.1f} N m/rad ({spread}), linear theory {lin:.1f} "
              f"({mps / lin - 1:+.1%})")
        assert abs(mps / lin - 1) < BOUND[omega], (omega, members, lin)
