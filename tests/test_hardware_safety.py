"""Stop first, always, and the safety envelope: every check refusing to send, and every
fault kind stopping the arm, against franky-sim run as a separate process on 127.0.0.1 (so it
can be killed and frozen)."""

import dataclasses
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from ttp_drake.hardware.config import Box, SafetySettings
from ttp_drake.hardware.envelope import EnvelopeError, SafetyEnvelope
from ttp_drake.hardware.limits import FR3, PANDA
from ttp_drake.resources import HARDWARE_SCENARIO
from ttp_drake.scenario import load_scenario
from ttp_drake.scene import panda
from ttp_drake.task import layout

HOME = np.array(panda.HOME_Q)
HARDWARE_YAML = HARDWARE_SCENARIO


def _q_with_tcp_at(p_W):
    """Joint angles putting the hand's TCP at p_W, pointing down (inverse kinematics)."""
    from pydrake.math import RigidTransform

    from ttp_drake.scene import motions

    return motions.solve_ik(motions.arm_model(), RigidTransform(motions.R_WG_DOWN_Y, p_W), HOME)


def _envelope(limits=PANDA, **settings):
    return SafetyEnvelope(limits, SafetySettings(**settings), 0.01)


def test_each_robot_model_has_its_own_joint_ranges():
    q = HOME.copy()
    q[5] = 0.2  # inside the Panda's joint 6 range, below the FR3's (0.5445 rad)
    assert np.array_equal(_envelope(PANDA).check_position(q), q)
    with pytest.raises(EnvelopeError, match=r"joint 6 target 0\.2000 rad is outside \[0\.5945, 4\.4669\] "
                                            r"\(fr3 range less 0\.05 rad\)"):
        _envelope(FR3).check_position(q)
    q = HOME.copy()
    q[3] = 0.1  # the Panda's joint 4 stays below -0.0698
    with pytest.raises(EnvelopeError, match=r"joint 4 target 0\.1000 rad"):
        _envelope(PANDA).check_position(q)
    with pytest.raises(EnvelopeError, match="7 finite"):
        _envelope().check_position([0.0] * 6)


def test_the_position_margin_keeps_targets_off_the_stops():
    q = HOME.copy()
    q[0] = PANDA.q_max[0] - 0.02
    _envelope(position_margin_rad=0.0).check_position(q)
    with pytest.raises(EnvelopeError, match=r"joint 1 target 2\.8773 rad is outside \[-2\.8473, 2\.8473\]"):
        _envelope(position_margin_rad=0.05).check_position(q)


def test_a_target_below_the_workspace_is_refused_naming_the_point():
    bx, by, bz = layout.ROBOT_BASE_XYZ_M
    q = _q_with_tcp_at([bx - 0.35, by, 0.05])  # 5 cm above the floor, 0.35 m below the base
    with pytest.raises(EnvelopeError, match=r"panda_hand(_tcp)? at \([-+.\d, ]+\) m would leave the "
                                            r"workspace box"):
        _envelope().check_position(q)


def test_a_target_inside_a_keep_out_box_is_refused_naming_the_box():
    c = layout.COUNTER
    p = [0.5 * (c.x_min + c.x_max), 0.5 * (c.y_min + c.y_max), layout.COUNTER_TOP_Z_M - 0.05]
    q = _q_with_tcp_at(p)  # inside the counter, 5 cm below its top
    with pytest.raises(EnvelopeError, match=r"panda_hand_tcp at .* m would enter keep-out box 'counter'"):
        _envelope().check_position(q)
    # the same target with no keep-out box is inside the workspace
    _envelope(keep_out=[]).check_position(q)
    p_tcp = SafetyEnvelope(PANDA, SafetySettings(), 0.01).points_W(HOME)["panda_hand_tcp"]
    box = Box("shelf", list(p_tcp - 0.05), list(p_tcp + 0.05))  # around the home posture's TCP
    with pytest.raises(EnvelopeError, match="panda_hand_tcp .* 'shelf'"):
        _envelope(keep_out=[box]).check_position(HOME)


def test_a_stream_faster_than_the_model_is_refused():
    env = _envelope(PANDA)
    env.reset(HOME)
    for k in range(1, 5):  # 1.5 rad/s on joint 7: within the Panda's 2.61 (less 10 %)
        env.accept(HOME + [0, 0, 0, 0, 0, 0, 0.015 * k])
    env = _envelope(PANDA)
    env.reset(HOME)
    with pytest.raises(EnvelopeError, match=r"joint 1 target velocity \+2\.500 rad/s exceeds 1\.957 rad/s"):
        for k in range(1, 5):
            env.accept(HOME + [0.025 * k, 0, 0, 0, 0, 0, 0])
    # at a dynamics factor of 0.2, franky would leave the arm behind a 0.5 rad/s stream
    env = SafetyEnvelope(PANDA, SafetySettings(), 0.01, dynamics_factor=0.2)
    env.reset(HOME)
    with pytest.raises(EnvelopeError, match=r"joint 1 target velocity \+0\.500 rad/s exceeds 0\.391 rad/s "
                                            r"\(panda limit less margin, times dynamics factor 0\.2\)"):
        for k in range(1, 5):
            env.accept(HOME + [0.005 * k, 0, 0, 0, 0, 0, 0])
    # FR3's joint 5 is faster than the Panda's
    env = _envelope(FR3)
    env.reset(HOME)
    for k in range(1, 5):
        env.accept(HOME + [0, 0, 0, 0, 0.04 * k, 0, 0])


def test_measured_velocity_and_tracking_error_are_watched():
    env = _envelope(PANDA, tracking_error_rad=0.05)
    env.check_measured(HOME, np.zeros(7), HOME + 0.04)
    with pytest.raises(EnvelopeError, match=r"joint 6 measured velocity \+3\.410 rad/s exceeds 2\.610"):
        env.check_measured(HOME, np.array([0, 0, 0, 0, 0, 3.41, 0]), None)
    with pytest.raises(EnvelopeError, match=r"joint 2 is 0\.060 rad from its target"):
        env.check_measured(HOME, np.zeros(7), HOME + [0, 0.06, 0, 0, 0, 0, 0])


def test_the_hardware_scenario_names_its_robot_and_envelope():
    s = load_scenario(HARDWARE_YAML)
    assert s.driver.robot == "panda" and s.driver.interface == "franky"
    assert [b.name for b in s.driver.safety.keep_out] == ["counter", "dishwasher_base"]
    # the margin the planner keeps (scene/panda.py): the envelope never refuses a plan's posture
    assert s.driver.safety.position_margin_rad == panda.JOINT_MARGIN_RAD == pytest.approx(0.05)


# --- against franky-sim in a process of its own ---------------------------------------------

def _arm_only_scenario(fault_timeout_s=0.3):
    """The hardware scenario on 127.0.0.1 without cameras. franky-sim's clock falls behind
    the wall clock on a loaded machine (0.65x seen), so the arm lags the stream by more than
    the real robot would: the tracking bound is not what these tests are about; and starved
    of CPU it has missed 50 ms of its loop: a fault timeout of 0.3 s but where it is tested."""
    s = load_scenario(HARDWARE_YAML)
    safety = dataclasses.replace(s.driver.safety, tracking_error_rad=1.0, fault_timeout_s=fault_timeout_s)
    driver = dataclasses.replace(s.driver, franka_hostname="127.0.0.1", realtime=False,
                                 relative_dynamics_factor=0.3, realsense_serials=[], safety=safety)
    return dataclasses.replace(s, cameras=[], driver=driver)


def _moving_station(scenario):
    """The hardware station (franky-sim, no cameras) with joint 1 on its way +0.4 rad."""
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.franka import connect
    from ttp_drake.hardware.station import MakeHardwareStation, arm_driver

    robot, gripper = connect("127.0.0.1", realtime=False)
    station = MakeHardwareStation(scenario, robot, gripper, [])
    sim = Simulator(station)
    sim.set_target_realtime_rate(1.0)
    ctx = sim.get_mutable_context()
    q0 = np.array(robot.current_joint_state.position)
    station.GetInputPort("hand.position").FixValue(ctx, [0.08])
    # a ramp the arm can follow: 0.4 rad in 2 s
    return sim, station, ctx, robot, arm_driver(station), q0


def _ramp(station, ctx, q0, t, rate=0.2):
    station.GetInputPort("panda.position").FixValue(ctx, q0 + [min(rate * t, 0.4), 0, 0, 0, 0, 0, 0])


def _advance_ramp(sim, station, ctx, q0, until_s, rate=0.2):
    while ctx.get_time() < until_s - 1e-9:
        _ramp(station, ctx, q0, ctx.get_time(), rate)
        sim.AdvanceTo(ctx.get_time() + 0.01)


def _still(robot, q_stop=None):
    """How far the arm went after it was stopped (from `q_stop`, or from now) until it came
    to rest (franky-sim's joints lag their commands by up to ~0.03 rad), and how far it
    moved over the half second after that (rad; franky-sim starved of CPU still settles by a
    millirad or so)."""
    q1 = np.array(robot.current_joint_state.position) if q_stop is None else q_stop
    time.sleep(0.5)
    q2 = np.array(robot.current_joint_state.position)
    time.sleep(0.5)
    q3 = np.array(robot.current_joint_state.position)
    return float(np.max(np.abs(q2 - q1))), float(np.max(np.abs(q3 - q2)))


@pytest.mark.slow
@pytest.mark.timeout(60)
def test_a_bad_target_mid_motion_is_not_sent_and_stops_the_arm(franky_server):
    from ttp_drake.hardware.stopping import FrankaError

    sim, station, ctx, robot, driver, q0 = _moving_station(_arm_only_scenario())
    _advance_ramp(sim, station, ctx, q0, 1.0)
    assert np.max(np.abs(robot.current_joint_state.velocity)) > 0.1  # moving
    q_stop = np.array(robot.current_joint_state.position)
    bad = q_stop.copy()
    bad[3] = 0.1
    station.GetInputPort("panda.position").FixValue(ctx, bad)
    with pytest.raises(FrankaError, match=r"joint 4 target 0\.1000 rad is outside"):
        sim.AdvanceTo(ctx.get_time() + 0.1)
    assert driver.cause.startswith("joint 4 target") and driver.stop_s < 1.0, driver.stop_s
    coasted, moved = _still(robot, q_stop)
    assert coasted < 0.1 and moved < 3e-3, (coasted, moved)  # before: +0.58 rad in 3 s
    print(f"bad target: stop motion {1000 * driver.stop_s:.0f} ms, coasted {coasted:.4f} rad "
          f"(decelerating), then {moved:.5f} rad in 0.5 s")
    sim.Initialize()
    with pytest.raises(FrankaError, match="the arm was stopped: joint 4"):  # it stays stopped
        sim.AdvanceTo(ctx.get_time() + 0.1)


@pytest.mark.slow
@pytest.mark.timeout(60)
@pytest.mark.parametrize("how", ["frozen", "killed"])
def test_a_lost_connection_is_found_within_100_ms(franky_server, how):
    from ttp_drake.hardware.stopping import FrankaError

    sim, station, ctx, robot, driver, q0 = _moving_station(_arm_only_scenario(fault_timeout_s=0.05))
    _advance_ramp(sim, station, ctx, q0, 0.5)
    os.kill(franky_server.pid, signal.SIGSTOP if how == "frozen" else signal.SIGKILL)
    t0 = time.monotonic()
    with pytest.raises(FrankaError, match="connection to the Franka is lost|the Franka failed"):
        _advance_ramp(sim, station, ctx, q0, 10.0)
    found_s = time.monotonic() - t0
    print(f"server {how}: found {1000 * driver.detected_after_s:.0f} ms after the last robot state, "
          f"raised {1000 * found_s:.0f} ms after the signal")
    # what the driver measured: the robot's state had not advanced for this long when it was
    # found (a 50 ms timeout checked every 10 ms period: 50-60 ms); the bound
    assert driver.detected_after_s < 0.1, driver.detected_after_s
    assert found_s < 0.5, found_s  # the test's wall clock, on a loaded machine


@pytest.mark.slow
@pytest.mark.timeout(60)
def test_the_hardware_station_keeps_the_robots_time_itself(franky_server):
    """No real-time rate set on the simulator, and a stall in between: the driver paces the
    diagram to the robot's clock (franky-sim's runs slower than the wall clock on a loaded
    machine; a real robot's is real time) and does not play the stalled time fast afterwards."""
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.franka import connect
    from ttp_drake.hardware.station import MakeHardwareStation

    robot, gripper = connect("127.0.0.1", realtime=False)
    station = MakeHardwareStation(_arm_only_scenario(), robot, gripper, [])
    sim = Simulator(station)  # as fast as it can, were it not for the driver
    ctx = sim.get_mutable_context()
    station.GetInputPort("hand.position").FixValue(ctx, [0.08])
    station.GetInputPort("panda.position").FixValue(ctx, np.array(robot.current_joint_state.position))
    sim.AdvanceTo(0.05)  # the stream runs: paced on the robot's clock from here

    def robot_s_to(t_s):
        r0 = robot.state.time.to_sec()
        sim.AdvanceTo(t_s)
        return robot.state.time.to_sec() - r0

    first = robot_s_to(1.05)
    time.sleep(0.3)  # the diagram stalls (perception, planning)
    after = robot_s_to(1.55)
    assert 0.95 < first < 1.5 and 0.45 < after < 0.8, (first, after)


@pytest.mark.slow
@pytest.mark.timeout(60)
def test_a_diagram_that_stops_ticking_stops_the_arm(franky_server):
    """Ctrl-C caught in a notebook leaves the arm driver unticked: its watchdog stops the arm
    (it went on 0.685 rad over 4 s before)."""
    sim, station, ctx, robot, driver, q0 = _moving_station(_arm_only_scenario())
    _advance_ramp(sim, station, ctx, q0, 1.0)
    assert np.max(np.abs(robot.current_joint_state.velocity)) > 0.1  # moving
    q_stall = np.array(robot.current_joint_state.position)
    time.sleep(driver._safety.watchdog_s)  # nobody advances the simulator
    coasted, moved = _still(robot, q_stall)
    assert coasted < 0.15 and moved < 3e-3, (coasted, moved)
    assert driver.cause is None  # paused, not stopped: advancing again resumes the stream
    _advance_ramp(sim, station, ctx, q0, 1.5)
    assert np.max(np.abs(robot.current_joint_state.velocity)) > 0.05


@pytest.mark.slow
@pytest.mark.timeout(60)
def test_the_tracking_watchdog_stops_an_arm_left_behind(franky_server):
    from ttp_drake.hardware.stopping import FrankaError

    s = _arm_only_scenario()
    s.driver.safety.tracking_error_rad = 0.01
    sim, station, ctx, robot, driver, q0 = _moving_station(s)
    # a stream that starts at 0.5 rad/s from rest: at the dynamics factor of 0.3, franky takes
    # 0.12 s to get joint 1 up to speed (4 rad/s^2), 0.03 rad behind
    with pytest.raises(FrankaError, match=r"joint 1 is 0\.0\d\d rad from its target \(tracking bound 0\.01"):
        _advance_ramp(sim, station, ctx, q0, 2.0, rate=0.5)
    _, moved = _still(robot)
    assert moved < 3e-3, moved


CHILD = """
import sys, time, numpy as np
from pydrake.systems.analysis import Simulator
from ttp_drake.hardware.franka import connect
from ttp_drake.hardware.station import MakeHardwareStation, arm_driver
from ttp_drake.hardware.stopping import guarded
from test_hardware_safety import _arm_only_scenario
robot, gripper = connect("127.0.0.1", realtime=False)
station = MakeHardwareStation(_arm_only_scenario(), robot, gripper, [])
sim = Simulator(station)
sim.set_target_realtime_rate(1.0)
ctx = sim.get_mutable_context()
q0 = np.array(robot.current_joint_state.position)
station.GetInputPort("hand.position").FixValue(ctx, [0.08])
try:
    with guarded():
        while ctx.get_time() < 30.0:
            t = ctx.get_time()
            station.GetInputPort("panda.position").FixValue(ctx, q0 + [min(0.2 * t, 0.8), 0, 0, 0, 0, 0, 0])
            sim.AdvanceTo(t + 0.01)
            if abs(t - 0.5) < 0.005:
                print("moving", flush=True)
except Exception as e:
    print(f"stopped {time.monotonic()} {arm_driver(station).stop_s}", flush=True)
    print(f"ttp-drake: {e}", file=sys.stderr)
    sys.exit(e.exit_code)
"""


@pytest.mark.timeout(30)
def test_a_signal_wrapped_by_a_drivers_own_error_handler_still_ends_the_run_as_the_signal():
    """The signal handler's exception surfaces wherever the main thread is: inside a driver's
    own `except` (the hand driver reports what its gripper calls raise as its failure) it
    comes out as that driver's failure, yet the run ends with the signal's status."""
    from ttp_drake.hardware import stopping

    class Arm:  # what `stopping` holds of a connected arm driver
        robot = None

        def __init__(self):
            self.causes = []

        def stop(self, cause):
            self.causes.append(cause)

        def close(self):
            pass

    arm = Arm()
    stopping.register(arm)
    try:
        with pytest.raises(stopping.Interrupted) as caught, stopping.guarded():
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(5.0)
            except Exception as e:
                raise stopping.FrankaError(f"the Franka hand failed: {e}") from None
    finally:
        stopping.unregister(arm)
    assert caught.value.exit_code == 128 + signal.SIGINT and arm.causes == ["SIGINT received"]


@pytest.mark.slow
@pytest.mark.timeout(90)
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_to_a_process_running_a_motion_stops_the_arm(franky_server, sig):
    from ttp_drake.hardware.franka import connect

    root = Path(__file__).resolve().parents[1]
    child = subprocess.Popen([sys.executable, "-c", CHILD], cwd=root, text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             env={**os.environ, "PYTHONPATH": f"{root}:{root / 'tests'}"})
    if child.stdout.readline().strip() != "moving":
        child.kill()
        pytest.fail(child.communicate()[1])
    time.sleep(0.3)
    t0 = time.monotonic()
    child.send_signal(sig)
    out, err = child.communicate(timeout=30)
    exit_s = time.monotonic() - t0
    assert child.returncode == 128 + sig, err
    assert err.strip().splitlines() == [f"ttp-drake: stopped the arm: {signal.Signals(sig).name} received"]
    # both processes read the same monotonic clock: from the signal to the arm stopped, less
    # the stop motion itself, is how long the child took to notice (and unwind)
    stopped_at, stop_s = (float(x) for x in out.split()[-2:])
    detected_s = stopped_at - t0 - stop_s
    print(f"{signal.Signals(sig).name}: the child noticed within {1000 * detected_s:.0f} ms, its stop "
          f"motion took {1000 * stop_s:.0f} ms, it exited {1000 * exit_s:.0f} ms after the signal")
    assert detected_s < 0.1 and stop_s < 1.0 and exit_s < 2.0, (detected_s, stop_s, exit_s)
    robot, _ = connect("127.0.0.1", realtime=False, with_gripper=False)
    _, moved = _still(robot)
    assert moved < 3e-3, moved


def test_the_planners_postures_keep_the_envelopes_margin():
    """A hand pose the arm reaches with joint 5 0.01 rad from its stop (where the rack pull took
    it, 2.888 rad): the planner's inverse kinematics moves the posture inside the ranges less
    the margin the default envelope keeps; and no posture of the closed loop's plans is refused
    by the default envelope (joint ranges, workspace, keep-out boxes)."""
    from ttp_drake.hardware.tracking import closed_loop_plans
    from ttp_drake.scene import motions

    model = motions.arm_model()
    env = _envelope()
    assert np.all(env.q_lo == np.add(panda.Q_MIN, panda.JOINT_MARGIN_RAD))
    q_near = HOME.copy()
    q_near[4] = panda.Q_MAX[4] - 0.01
    X = motions.tcp_pose(model, q_near)
    q = motions.solve_ik(model, X, q_near)
    assert np.all(q >= env.q_lo) and np.all(q <= env.q_hi), q
    assert motions.tcp_pose(model, q).translation() == pytest.approx(X.translation(), abs=1.5e-3)
    for _, plan in closed_loop_plans(model, HOME):
        for w in plan:
            env.check_position(w.q)
