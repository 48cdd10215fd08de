"""MpsTank.fmu driven by fmpy the way a user would: validation, a calm tank, a swayed tank."""
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

FMU = os.path.join(os.path.dirname(__file__), "..", "..", "target", "fmu", "MpsTank.fmu")
RHO, G = 1000.0, 9.81


def test_validates():
    assert validate_fmu(FMU) == []


def test_calm_tank_is_hydrostatic():
    # Default scene: 1 m x 0.6 m tank, 0.3 m of water, breadth 0.1 m, l0 = 0.02 m.
    res = simulate_fmu(FMU, stop_time=1.0, output_interval=0.01,
                       output=["sensor[1].p_mean", "sensor[2].p_mean", "force.z", "solver.healthy",
                               "solver.fluid_particles"])
    late = res[res["time"] > 0.5]
    weight = RHO * G * 1.0 * 0.3 * 0.1
    assert abs(-late["force.z"].mean() - weight) / weight < 0.01
    for name, z in (("sensor[1].p_mean", 0.05), ("sensor[2].p_mean", 0.15)):
        exact = RHO * G * (0.3 - z)
        assert abs(late[name].mean() - exact) / exact < 0.05, (name, late[name].mean(), exact)
    assert res["solver.healthy"].all()
    assert (res["solver.fluid_particles"] == 50 * 15).all()


def test_sinusoidal_sway_gives_physical_outputs():
    t = np.linspace(0, 2.0, 201)
    sway = np.array(list(zip(t, 0.01 * np.sin(2 * np.pi * t / 1.2))),
                    dtype=[("time", np.float64), ("motion.x", np.float64)])
    res = simulate_fmu(FMU, stop_time=2.0, output_interval=0.01, input=sway,
                       output=["force.x", "force.z", "sensor[1].p", "sensor[1].p_max", "solver.healthy"])
    assert res["solver.healthy"].all()
    # The tank pushes the water back and forth: a horizontal force that changes sign.
    assert res["force.x"].max() > 0 > res["force.x"].min()
    # p_max over each communication step is at least the end-of-step value.
    assert (res["sensor[1].p_max"] >= res["sensor[1].p"] - 1e-9).all()
    weight = RHO * G * 1.0 * 0.3 * 0.1
    assert abs(-res["force.z"][res["time"] > 0.5].mean() - weight) / weight < 0.05


def test_bad_parameter_is_an_error():
    with pytest.raises(Exception):
        simulate_fmu(FMU, stop_time=0.1, start_values={"fluid.depth": 5.0})


def test_exports_exactly_the_34_fmi2_functions():
    import subprocess
    import zipfile

    with zipfile.ZipFile(FMU) as z:
        names = z.namelist()
        assert "binaries/linux64/MpsTank.so" in names
        assert "modelDescription.xml" in names and "documentation/index.html" in names
    so = os.path.join(os.path.dirname(FMU), "MpsTank", "binaries", "linux64", "MpsTank.so")
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    fmi2 = sorted(line.split()[-1] for line in out.splitlines() if line.split()[-1].startswith("fmi2"))
    assert len(fmi2) == 34, fmi2
    assert len(set(fmi2)) == 34


def test_fmu_carries_its_osp_port_declaration():
    """The OSP-IS file is packed into the FMU and also lies beside it, where libcosim looks."""
    import zipfile
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(FMU) as z:
        inside = z.read("OspModelDescription.xml").decode()
    beside = open(FMU.replace("MpsTank.fmu", "MpsTank_OspModelDescription.xml")).read()
    assert inside == beside
    ns = {"osp": "http://opensimulationplatform.com/MSMI/OSPModelDescription"}
    port = ET.fromstring(inside).find("osp:VariableGroups/osp:AngularMechanicalQuasiPort", ns)
    assert port.get("name") == "tank.roll"
    assert port.find("osp:Torque/osp:Variable", ns).get("ref") == "moment.y"
    assert port.find("osp:AngularDisplacement/osp:Variable", ns).get("ref") == "motion.theta"


def _open(start_values, messages):
    """An initialised FMU2Slave with the given start values; the FMU's log texts go to `messages`."""
    import sys

    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
    from sweep import open_fmu

    return open_fmu(FMU, start_values, _Texts(messages))


class _Texts(list):
    """Receives (status, category, text) and keeps the text in the caller's list."""

    def __init__(self, target):
        super().__init__()
        self.target = target

    def append(self, entry):
        self.target.append(entry[2])


def test_a_resized_tank_runs_with_probes_that_follow_it():
    """Changing only the tank's size: the default sensors and gauges move with its walls."""
    messages = []
    slave, vr = _open({"tank.length": 0.6, "tank.height": 0.4}, messages)
    try:
        xs = slave.getReal([vr[f"sensor[{k}].x"] for k in range(1, 9)])
        zs = slave.getReal([vr[f"sensor[{k}].z"] for k in range(1, 9)])
        gauges = slave.getReal([vr[f"gauge[{k}].x"] for k in range(1, 5)])
        assert xs == [0.0] * 4 + [0.6] * 4
        assert max(zs) == pytest.approx(0.3) and min(zs) > 0
        assert all(0 < g < 0.6 for g in gauges)
        for k in range(20):
            slave.setReal([vr["motion.x"]], [0.005 * np.sin(5.0 * k * 0.01)])
            slave.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        (mass,) = slave.getReal([vr["fluid.mass"]])
        assert mass == pytest.approx(RHO * 0.6 * 0.3 * 0.1, rel=1e-9)
        p1 = slave.getReal([vr["sensor[1].p_mean"]])[0]
        assert abs(p1 - RHO * G * (0.3 - zs[0])) / (RHO * G * (0.3 - zs[0])) < 0.1
        assert slave.getBoolean([vr["solver.healthy"]]) == [True]
    finally:
        slave.terminate()
        slave.freeInstance()


def test_a_probe_outside_the_tank_is_refused_by_name():
    messages = []
    with pytest.raises(Exception):
        _open({"sensor[3].z": 0.7}, messages)
    assert any("sensor[3]" in m and "not on a wall" in m for m in messages), messages
    messages.clear()
    with pytest.raises(Exception):
        _open({"tank.length": 0.6, "gauge[2].x": 0.8}, messages)
    assert any("gauge[2].x" in m for m in messages), messages


@pytest.mark.parametrize("start_values, parameter", [
    ({"particle.spacing": 0.1}, "fluid.depth"),           # spacing larger than a fifth of the fill
    ({"tank.length": 0.08}, "tank.length"),               # a tank of fewer than five spacings
    ({"fluid.depth": 0.7}, "fluid.depth"),                # fill above the roof
    ({"fluid.column_length": 1.5}, "fluid.column_length"),  # column longer than the tank
    ({"sensor[2].size": -0.01}, "sensor[2].size"),        # a face of negative size
    ({"solver.sound_speed": 0.5}, "solver.sound_speed"),  # slower than any flow it must carry
    ({"solver.pair_collision": 1.5}, "solver.pair_collision"),  # would act on lattice pairs
    ({"solver.kernel_radius": 4.0}, "solver.kernel_radius"),  # beyond the wall's dummy layers
    ({"solver.density_feedback_time": -0.02}, "solver.density_feedback_time"),  # negative time
])
def test_a_bad_combination_names_the_parameter_and_its_range(start_values, parameter):
    messages = []
    with pytest.raises(Exception):
        _open(start_values, messages)
    assert any(parameter in m and "must be" in m for m in messages), messages
