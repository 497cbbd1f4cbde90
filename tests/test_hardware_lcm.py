"""`driver.interface: lcm`: the hardware station over Drake's PandaCommandSender and
PandaStatusReceiver, against the simulated station's arm answering on memq:// (as
drake-franka-driver would), the hand from franky-sim on 127.0.0.1."""

import dataclasses
import time

import numpy as np
import pytest

from ttp_drake.hardware.stopping import FrankaError
from ttp_drake.resources import HARDWARE_SCENARIO
from ttp_drake.scenario import load_scenario


def _scenarios():
    sim = dataclasses.replace(load_scenario(), cameras=[])
    hw = load_scenario(HARDWARE_SCENARIO)
    driver = dataclasses.replace(hw.driver, interface="lcm", franka_hostname="127.0.0.1", realtime=False,
                                 relative_dynamics_factor=0.3,
                                 realsense_serials=[])
    return sim, dataclasses.replace(hw, cameras=[], driver=driver)


def _pump(robot_sim):
    robot_sim.AdvanceTo(robot_sim.get_context().get_time() + 0.005)


def _run(stations, until_s, target_of_t=None, step_s=0.01):
    """Advance the robot side and the hardware station side by side (one memq:// bus)."""
    (robot_sim, robot), (hw_sim, hw) = stations
    while hw_sim.get_context().get_time() < until_s - 1e-9:
        t = hw_sim.get_context().get_time()
        if target_of_t is not None:
            hw.GetInputPort("panda.position").FixValue(hw_sim.get_mutable_context(), target_of_t(t))
        robot_sim.AdvanceTo(t + step_s)
        hw_sim.AdvanceTo(t + step_s)


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_the_lcm_station_drives_the_simulated_panda_and_stops_it(franky_server):
    from pydrake.lcm import DrakeLcm
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.lcm import MakeSimulatedLcmPanda
    from ttp_drake.hardware.station import MakeHardwareStation

    sim_scenario, hw_scenario = _scenarios()
    lcm = DrakeLcm("memq://")
    robot = MakeSimulatedLcmPanda(sim_scenario, lcm)
    robot_sim = Simulator(robot)
    robot.GetInputPort("hand.position").FixValue(robot_sim.get_mutable_context(), [0.08])
    station = MakeHardwareStation(hw_scenario, lcm=lcm, lcm_pump=lambda: _pump(robot_sim))
    hw_sim = Simulator(station)
    hw_ctx = hw_sim.get_mutable_context()
    station.GetInputPort("hand.position").FixValue(hw_ctx, [0.08])
    stations = ((robot_sim, robot), (hw_sim, station))
    q0 = np.array(sim_scenario.panda.q0)
    ramp = lambda t: q0 + [0.2 * min(t, 1.0), 0, 0, 0, 0, 0, -0.2 * min(t, 1.0)]  # noqa: E731
    _run(stations, 2.0, ramp)
    q_robot = robot.GetOutputPort("panda.position_measured").Eval(robot_sim.get_context())
    q_hw = station.GetOutputPort("panda.position_measured").Eval(hw_ctx)
    assert np.max(np.abs(q_robot - ramp(2.0))) < 0.01, q_robot - ramp(2.0)
    assert np.max(np.abs(q_hw - q_robot)) < 2e-3  # what the status said 5 ms ago
    assert station.GetOutputPort("panda.state_estimated").Eval(hw_ctx).shape == (14,)

    bad = ramp(2.0).copy()
    bad[3] = 0.1  # joint 4 out of range: never sent, the arm held where it was measured
    with pytest.raises(FrankaError, match=r"joint 4 target 0\.1000 rad is outside"):
        _run(stations, 2.1, lambda t: bad)
    q_stop = robot.GetOutputPort("panda.position_measured").Eval(robot_sim.get_context())
    robot_sim.AdvanceTo(robot_sim.get_context().get_time() + 1.0)
    q_later = robot.GetOutputPort("panda.position_measured").Eval(robot_sim.get_context())
    assert np.max(np.abs(q_later - q_stop)) < 2e-3 and q_later[3] < -1.0


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_a_silent_lcm_bus_is_a_lost_connection(franky_server):
    from pydrake.lcm import DrakeLcm
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.lcm import MakeSimulatedLcmPanda
    from ttp_drake.hardware.station import MakeHardwareStation

    sim_scenario, hw_scenario = _scenarios()
    lcm = DrakeLcm("memq://")
    with pytest.raises(FrankaError, match="no PANDA_STATUS on memq://"):
        MakeHardwareStation(hw_scenario, lcm=lcm)
    robot = MakeSimulatedLcmPanda(sim_scenario, lcm)
    robot_sim = Simulator(robot)
    robot.GetInputPort("hand.position").FixValue(robot_sim.get_mutable_context(), [0.08])
    station = MakeHardwareStation(hw_scenario, lcm=lcm, lcm_pump=lambda: _pump(robot_sim))
    hw_sim = Simulator(station)
    hw_sim.set_target_realtime_rate(1.0)
    station.GetInputPort("hand.position").FixValue(hw_sim.get_mutable_context(), [0.08])
    _run(((robot_sim, robot), (hw_sim, station)), 0.3)
    t0 = time.monotonic()  # the driver goes silent
    with pytest.raises(FrankaError, match="no new PANDA_STATUS for .* ms: the connection to the driver is "):
        hw_sim.AdvanceTo(5.0)
    # what the gate measured: the status had not advanced for this long when it was found (a
    # 50 ms timeout checked every 10 ms period); the bound
    gate = station.GetSubsystemByName("lcm_arm_gate")
    assert gate.detected_after_s < 0.1, gate.detected_after_s
    assert time.monotonic() - t0 < 0.5  # the test's wall clock, on a loaded machine


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_hardware_check_reads_the_arm_from_the_lcm_bus_and_the_hand_from_franky(franky_server):
    from pydrake.lcm import DrakeLcm
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.check import run_check
    from ttp_drake.hardware.lcm import MakeSimulatedLcmPanda

    sim_scenario, hw_scenario = _scenarios()
    lcm = DrakeLcm("memq://")
    silent = run_check(hw_scenario, lcm=lcm)  # nobody answers on the bus: one line, not ok
    assert not silent["ok"] and "no PANDA_STATUS on memq://" in silent["problems"][0]
    with pytest.raises(ValueError, match="drake-franka-driver's"):  # never silently skipped
        run_check(hw_scenario, lcm=lcm, move_home=True)
    robot = MakeSimulatedLcmPanda(sim_scenario, lcm)
    robot_sim = Simulator(robot)
    robot.GetInputPort("hand.position").FixValue(robot_sim.get_mutable_context(), [0.08])
    report = run_check(hw_scenario, lcm=lcm, lcm_pump=lambda: _pump(robot_sim))
    assert report["ok"], report["problems"]
    assert report["interface"] == "lcm" and report["arm"]["in_envelope"]
    assert np.allclose(report["arm"]["q"], sim_scenario.panda.q0, atol=2e-3)
    assert report["arm"]["robot_mode"] in ("other", "idle", "move") and not report["arm"]["has_errors"]
    assert 0.0 <= report["hand"]["width_m"] <= report["hand"]["max_width_m"]
