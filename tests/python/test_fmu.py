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
    """Changing only the tank's size: the default sensors and gauges move with its walls (their
    coordinates stay -1, "its default place for this tank")."""
    messages = []
    slave, vr = _open({"tank.length": 0.6, "tank.height": 0.4}, messages)
    try:
        xs = slave.getReal([vr[f"sensor[{k}].x"] for k in range(1, 9)])
        assert xs == [-1.0] * 8
        for k in range(20):
            slave.setReal([vr["motion.x"]], [0.005 * np.sin(5.0 * k * 0.01)])
            slave.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        (mass,) = slave.getReal([vr["fluid.mass"]])
        assert mass == pytest.approx(RHO * 0.6 * 0.3 * 0.1, rel=1e-9)
        # Sensors 1 and 5 sit on the left and right walls at 1/12 of the height: they read the
        # hydrostatic pressure there; the gauges read the fill inside the tank.
        for k in (1, 5):
            p = slave.getReal([vr[f"sensor[{k}].p_mean"]])[0]
            want = RHO * G * (0.3 - 0.4 / 12)
            assert abs(p - want) / want < 0.1, (k, p, want)
        gauges = slave.getReal([vr[f"gauge[{k}].elevation"] for k in range(1, 5)])
        assert all(abs(g - 0.3) < 0.05 for g in gauges), gauges
        assert slave.getBoolean([vr["solver.healthy"]]) == [True]
    finally:
        slave.terminate()
        slave.freeInstance()


def test_every_xml_start_value_applied_gives_a_working_fmu_for_any_tank():
    """A master that sets every start value of the XML, then changes only the tank: it
    initialises, steps, and at rest its moment about the pivot (by default the bottom's centre)
    is below 0.5 % of weight x length."""
    from fmpy import read_model_description

    md = read_model_description(FMU)
    start = {v.name: v.start for v in md.modelVariables
             if v.causality == "parameter" and v.start is not None}
    start.update({"tank.length": 0.8, "tank.height": 0.45, "fluid.depth": 0.12})
    messages = []
    slave, vr = _open(start, messages)
    try:
        for k in range(50):
            slave.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        moment, mass = slave.getReal([vr["moment.y"], vr["fluid.mass"]])
        weight_length = mass * G * 0.8
        assert abs(moment) < 0.005 * weight_length, (moment, weight_length)
        assert slave.getBoolean([vr["solver.healthy"]]) == [True]
        # At rest the frozen liquid's loads are the whole loads.
        fz, frozen_fz, frozen_m = slave.getReal([vr["force.z"], vr["frozen.force.z"], vr["frozen.moment.y"]])
        assert abs(fz - frozen_fz) < 0.01 * mass * G and abs(frozen_m) < 1e-9 * weight_length
    finally:
        slave.terminate()
        slave.freeInstance()


def test_an_error_after_initialisation_names_the_variable():
    messages = []
    slave, vr = _open({}, messages)
    try:
        with pytest.raises(Exception):
            slave.setReal([vr["tank.length"]], [0.8])
        assert any("tank.length" in m and "cannot be set" in m for m in messages), messages
    finally:
        slave.terminate()
        slave.freeInstance()


def test_degrees_typed_as_radians_log_a_warning_and_run_on():
    messages = []
    slave, vr = _open({}, messages)
    try:
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
        slave.setReal([vr["motion.theta"]], [5.0])
        try:
            slave.doStep(currentCommunicationPoint=0.01, communicationStepSize=0.01)
        except Exception:
            pass  # a 286-degree roll within 10 ms may well break the flow; the warning comes first
        warned = [m for m in messages if "motion.theta" in m and "degrees" in m]
        assert warned, messages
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


def test_a_chamfered_tank_with_a_baffle_is_set_by_strings_and_loads_its_baffle():
    """tank.shape and tank.internals by fmi2SetString: an octagonal section with a baffle on its
    bottom runs, carries its weight, its default sensors sit on its walls and read the liquid's
    head, the baffle's load at rest is its top's weight and no net push; getString gives the
    canonical text back."""
    messages = []
    start = {"tank.height": 0.7, "fluid.depth": 0.21, "tank.breadth": 1.0,
             "tank.shape": "Chamfered 0.15  0.2", "tank.internals": "baffle 0.5 0 0.5 0.1 0.08"}
    slave, vr = _open(start, messages)
    try:
        shape, internals = slave.getString([vr["tank.shape"], vr["tank.internals"]])
        assert (shape, internals) == (b"chamfered 0.15 0.2", b"baffle 0.5 0 0.5 0.1 0.08")
        for k in range(50):
            slave.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
        fz, mass = slave.getReal([vr["force.z"], vr["fluid.mass"]])
        assert abs(-fz - mass * G) < 0.01 * mass * G
        # Sensor 1 defaults to (0, 0.7 / 12), below the chamfer's top: it moves onto the chamfer.
        p1 = slave.getReal([vr["sensor[1].p_mean"]])[0]
        assert 0.6 * RHO * G * 0.21 > p1 > 0.3 * RHO * G * 0.21, p1
        bx, bz = slave.getReal([vr["internal[1].force_x"], vr["internal[1].force_z"]])
        on_top = RHO * G * 0.08 * (0.21 - 0.1)
        assert abs(bz + on_top) < 0.1 * on_top and abs(bx) < 0.1 * on_top, (bx, bz, on_top)
        assert slave.getReal([vr["internal[2].force_x"]]) == [0.0]
    finally:
        slave.terminate()
        slave.freeInstance()


@pytest.mark.parametrize("start_values, parameter, words", [
    ({"tank.shape": "hexagon"}, "tank.shape", "not a shape"),
    ({"tank.shape": "polygon 0 0, 1 0.6, 1 0, 0 0.6"}, "tank.shape", "simple polygon"),
    ({"tank.internals": "baffle 0.5 0 0.5 0.15 0.01"}, "tank.internals", "thickness"),
    ({"tank.internals": "baffle 0.5 0 0.5 0.8 0.08"}, "tank.internals", "outside"),
    ({"tank.shape": "chamfered 0.1 0.1", "solver.model": 1}, "tank.shape", "only the rectangle"),
    ({"tank.internals": "baffle 0.5 0 0.5 0.1 0.08", "solver.model": 2}, "tank.internals", "no internals"),
])
def test_a_bad_shape_names_the_parameter_and_the_fault(start_values, parameter, words):
    messages = []
    with pytest.raises(Exception):
        _open(start_values, messages)
    assert any(parameter in m and words in m for m in messages), messages
