"""The shallow-water fidelity of MpsTank.fmu (solver.model = 2) as an FMU: at rest, bad input,
state, the range warning. Its physics is tested in Rust (src/shallow/tests.rs,
tests/shallow_water.rs, tests/coupling_timing.rs)."""
import math
import os
import sys

import pytest

HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from fidelity import open_tank  # noqa: E402

from fmu_state import assert_state_restores  # noqa: E402

# The anti-roll tank of examples/anti_roll_tank.toml: 0.8 m long, 0.12 m of water.
SHALLOW = {"solver.model": 2, "tank.length": 0.8, "tank.height": 0.45, "tank.breadth": 0.3,
           "fluid.depth": 0.12, "pivot.z": -0.35}


def test_shallow_model_at_rest_carries_the_weight_and_reads_hydrostatic_pressure():
    s, vr = open_tank(SHALLOW)
    try:
        for k in range(20):
            s.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        fx, fz, my, mass = s.getReal([vr[n] for n in ("force.x", "force.z", "moment.y", "fluid.mass")])
        assert mass == pytest.approx(1000 * 0.8 * 0.12 * 0.3, rel=1e-12)
        assert fz == pytest.approx(-mass * 9.81, rel=1e-9)
        assert abs(fx) < 1e-9 * mass * 9.81 and abs(my) < 1e-9 * mass * 9.81 * 0.8
        # Sensor 1 at its default place, 1/12 of the tank's height up the left wall.
        (p1, e1) = s.getReal([vr["sensor[1].p"], vr["gauge[1].elevation"]])
        assert p1 == pytest.approx(1000 * 9.81 * (0.12 - 0.45 / 12), rel=1e-9)
        assert e1 == pytest.approx(0.12, abs=1e-12)
        assert s.getInteger([vr["solver.fluid_particles"]]) == [0]
        (dispersion,) = s.getReal([vr["shallow.dispersion_error"]])
        assert 0 < dispersion < 0.05
    finally:
        s.terminate()
        s.freeInstance()


@pytest.mark.parametrize("start, parameter", [
    ({**SHALLOW, "shallow.cells": 1}, "shallow.cells"),
    ({**SHALLOW, "fluid.column_length": 0.9}, "fluid.column_length"),
    ({**SHALLOW, "shallow.dispersion": 2}, "shallow.dispersion"),
])
def test_bad_shallow_parameters_are_refused(start, parameter):
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException):
        open_tank(start)


def test_a_deep_fill_warns_that_it_leaves_shallow_water():
    s, vr = open_tank({"solver.model": 2})  # the default tank: 0.3 m of water in 1 m
    try:
        (dispersion,) = s.getReal([vr["shallow.dispersion_error"]])
        assert dispersion > 0.05
        assert any("shallow.dispersion_error" in text for _, _, text in s.messages), s.messages
    finally:
        s.terminate()
        s.freeInstance()


def test_the_dispersive_correction_holds_the_default_tanks_first_mode():
    # Green-Naghdi dispersion at fill / length 0.3: -0.6 % against linear theory, no warning.
    s, vr = open_tank({"solver.model": 2, "shallow.dispersion": 1})
    try:
        (dispersion,) = s.getReal([vr["shallow.dispersion_error"]])
        assert -0.01 < dispersion < 0
        assert not any("shallow.dispersion_error" in text for _, _, text in s.messages), s.messages
    finally:
        s.terminate()
        s.freeInstance()


def test_shallow_state_restores_bit_for_bit():
    s, vr = open_tank(SHALLOW)

    def roll(t):
        # 5 degrees at the first mode's period, ramped in over 1 s.
        ramp = math.sin(0.5 * math.pi * min(t, 1.0)) ** 2
        return {"motion.theta": math.radians(5) * ramp * math.sin(4.1 * t)}
    try:
        assert_state_restores(s, vr, roll, 150, 40)  # saved among the bores
    finally:
        s.terminate()
        s.freeInstance()


def test_the_linear_model_leaving_its_range_in_a_shallow_fill_names_the_shallow_model_once():
    s, vr = open_tank({**SHALLOW, "solver.model": 1})
    try:
        for k in range(600):  # 6 s of 2 degrees at the first mode's period
            t = k * 0.01
            ramp = math.sin(0.5 * math.pi * min(t, 1.0)) ** 2
            s.setReal([vr["motion.theta"]], [math.radians(2) * ramp * math.sin(4.1 * t)])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
        warned = [text for _, _, text in s.messages if "wave.steepness" in text]
        assert len(warned) == 1 and "solver.model = 2" in warned[0], warned
    finally:
        s.terminate()
        s.freeInstance()
