"""The hardware station's drivers, against franky-sim (libfranka's protocol on 127.0.0.1) and
librealsense software devices: the real driver code paths, no robot or camera attached."""

import dataclasses
import time

import numpy as np
import pytest

from ttp_drake.errors import UserError
from ttp_drake.hardware.config import SafetySettings
from ttp_drake.hardware.franka import hand_command
from ttp_drake.hardware.limits import FR3
from ttp_drake.hardware.realsense import depth_to_image, image_to_depth_u16
from ttp_drake.hardware.sim_server import franky_sim_process
from ttp_drake.resources import HARDWARE_SCENARIO as HARDWARE_YAML
from ttp_drake.scenario import HardwareDriver, load_scenario
from ttp_drake.task import layout

SHARED_PORTS = ["panda.position_measured", "panda.velocity_estimated", "panda.state_estimated",
                "hand.state", "dishwasher.state"] + [
    f"camera{i}.{p}" for i in range(3) for p in ("rgb_image", "depth_image", "X_WB")]


def test_hand_closes_with_a_grasp_and_opens_with_a_move():
    assert hand_command(0.0, 0.08).kind == "grasp"
    assert hand_command(0.08, 0.01).kind == "move"
    assert hand_command(0.0805, 0.08) is None
    assert hand_command(0.2, 0.03).width_m == 0.08  # clipped to the hand's stroke


def test_depth_round_trips_at_the_depth_unit():
    d = np.array([[0.0, 0.5123, np.inf], [1.0, np.nan, 2.0004]], dtype=np.float32)
    back = depth_to_image(image_to_depth_u16(d, 0.001), 0.001).data[:, :, 0]
    assert np.allclose(back, [[0, 0.512, 0], [1.0, 0, 2.0]], atol=1e-6)


def test_hardware_scenario_defaults_to_the_robots_usual_address():
    s = load_scenario(HARDWARE_YAML)
    assert s.hardware and s.driver.franka_hostname == "172.16.0.2"
    assert len(s.driver.realsense_serials) == len(s.cameras) == 3


def test_unreachable_cameras_are_a_one_line_error():
    from ttp_drake.hardware.realsense import open_camera

    with pytest.raises(UserError, match="cannot start RealSense NO-SUCH-SERIAL"):
        open_camera("NO-SUCH-SERIAL")


@pytest.fixture(scope="module")
def franka_sim():
    pytest.importorskip("franky_sim")
    from ttp_drake.hardware.franka import connect

    with franky_sim_process():
        yield connect("127.0.0.1", realtime=False)


def _software_cameras(scenario):
    from ttp_drake.hardware.realsense import software_cameras

    return software_cameras(scenario.cameras)


def sim_station_at_rest():
    """The default simulated station holding its start, to render what the cameras see."""
    from ttp_drake.station import MakeStation, fix_commands

    sim_scenario = load_scenario()
    sim_station = MakeStation(sim_scenario)
    sim_ctx = sim_station.CreateDefaultContext()
    fix_commands(sim_station, sim_ctx, sim_scenario)
    return sim_scenario, sim_station, sim_ctx


def _inputs(d):
    return {d.get_input_port(i).get_name() for i in range(d.num_input_ports())}


def _outputs(d):
    return {d.get_output_port(i).get_name() for i in range(d.num_output_ports())}


def _hardware_scenario(relative_dynamics_factor=0.2, position_margin_rad=0.05, tracking_error_rad=0.5):
    """The hardware scenario on 127.0.0.1. franky-sim's joints lag their commands by up to
    0.15 rad when its clock runs slow on a loaded machine (a real arm's, by ~1 mrad): a
    tracking bound of 0.5 rad."""
    s = load_scenario(HARDWARE_YAML)
    safety = SafetySettings(position_margin_rad=position_margin_rad, tracking_error_rad=tracking_error_rad,
                            fault_timeout_s=0.3)  # franky-sim starved of CPU has missed 50 ms
    return dataclasses.replace(s, driver=HardwareDriver(
        franka_hostname="127.0.0.1", realtime=False, relative_dynamics_factor=relative_dynamics_factor,
        realsense_serials=["software"] * 3, safety=safety))


@pytest.mark.slow
def test_hardware_station_moves_the_arm_and_hand_and_exports_the_sim_ports(franka_sim):
    from pydrake.systems.analysis import Simulator

    from ttp_drake.hardware.station import MakeHardwareStation
    from ttp_drake.station import MakeStation

    arm, gripper = franka_sim
    scenario = _hardware_scenario()
    station = MakeHardwareStation(scenario, arm, gripper, _software_cameras(scenario))
    sim_station = MakeStation(load_scenario())
    assert _inputs(station) == _inputs(sim_station) == {"panda.position", "hand.position"}
    assert set(SHARED_PORTS) <= _outputs(station) and set(SHARED_PORTS) <= _outputs(sim_station)

    simulator = Simulator(station)
    simulator.set_target_realtime_rate(1.0)
    ctx = simulator.get_mutable_context()
    q0 = np.array(arm.current_joint_state.position)
    target = q0 + np.array([0.15, 0, 0, 0, 0, 0, -0.1])
    station.GetInputPort("hand.position").FixValue(ctx, [0.02])
    while ctx.get_time() < 4.0:  # a 1 s ramp: the envelope refuses a step (a velocity demand)
        s = min(ctx.get_time(), 1.0)
        station.GetInputPort("panda.position").FixValue(ctx, (1 - s) * q0 + s * target)
        simulator.AdvanceTo(ctx.get_time() + 0.01)
    q = station.GetOutputPort("panda.position_measured").Eval(ctx)
    assert np.max(np.abs(q - target)) < 0.01, q - target
    assert station.GetOutputPort("hand.state").Eval(ctx)[0] == pytest.approx(0.02, abs=0.005)
    station.GetInputPort("hand.position").FixValue(ctx, [0.07])
    simulator.AdvanceTo(6.0)
    assert station.GetOutputPort("hand.state").Eval(ctx)[0] == pytest.approx(0.07, abs=0.005)
    assert np.allclose(station.GetOutputPort("dishwasher.state").Eval(ctx), 0.0)


@pytest.mark.slow
@pytest.mark.timeout(120)
def test_the_arm_follows_the_closed_loops_pick_plan_within_0_01_rad(franka_sim):
    """The closed loop's pick-and-place of a cup (approach, descent, pinch, lift, carry, place;
    up to 1.5 rad/s, with the velocity steps of its dense straight-line paths) streamed through
    the hardware station at the full dynamics factor, played as early as the driver's stream
    lags (`command_lead_s`, as the closed loop plays it): every joint within 0.01 rad of the
    plan at the same instant. Before the velocity streaming: 0.05-0.24 rad; played on time,
    0.045 rad (30 ms at 1.5 rad/s)."""
    from ttp_drake.hardware.franka import STREAM_PREVIEW_S, move_to
    from ttp_drake.hardware.station import make_envelope
    from ttp_drake.hardware.tracking import pick_plan, track
    from ttp_drake.scene import motions

    arm, gripper = franka_sim
    s = _hardware_scenario(relative_dynamics_factor=1.0, tracking_error_rad=0.1)
    s = dataclasses.replace(s, cameras=[], driver=dataclasses.replace(s.driver, realsense_serials=[]))
    plan = pick_plan(motions.arm_model(), np.array(motions.panda.HOME_Q))
    move_to(arm, make_envelope(s), plan[0].q, 1.0)
    r = track(s, arm, gripper, "pick and place a cup", plan)
    print(r)
    assert r.max_plan_speed_rad_s > 1.0  # a plan at the closed loop's speed
    assert r.lead_s == STREAM_PREVIEW_S
    assert r.max_error_rad <= 0.01, r
    # without the lead the same run lags the plan by the stream's preview
    assert r.max_error_unled_rad > 0.02, r


@pytest.mark.slow
def test_perception_reads_the_same_dishes_through_the_realsense_drivers(franka_sim):
    """Images the simulated cameras rendered, sent through librealsense software devices and
    the hardware station's drivers, give perception the same dishes."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.hardware.station import MakeHardwareStation
    from ttp_drake.systems.perception import add_perception

    sim_scenario, sim_station, sim_ctx = sim_station_at_rest()
    scenario = _hardware_scenario()
    cams = _software_cameras(scenario)

    arm, gripper = franka_sim
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeHardwareStation(scenario, arm, gripper, cams))
    perception = add_perception(builder, station, scenario.cameras)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    ctx = simulator.get_mutable_context()
    station.GetInputPort("panda.position").FixValue(
        station.GetMyMutableContextFromRoot(ctx), np.array(arm.current_joint_state.position))
    station.GetInputPort("hand.position").FixValue(station.GetMyMutableContextFromRoot(ctx), [0.04])
    for cam, cfg in zip(cams, sim_scenario.cameras):
        rgb = sim_station.GetOutputPort(f"{cfg.name}.rgb_image").Eval(sim_ctx).data
        depth = sim_station.GetOutputPort(f"{cfg.name}.depth_image").Eval(sim_ctx).data[:, :, 0]
        cam.push(rgb, depth)
    time.sleep(0.1)
    simulator.AdvanceTo(0.1)
    obs = perception.tokenizer.GetOutputPort("observation").Eval(
        perception.tokenizer.GetMyContextFromRoot(ctx)).observation
    assert sorted(o.category for o in obs.dishes) == sorted(d.category for d in sim_scenario.dishes)
    for o in obs.dishes:
        spawn = min(sim_scenario.dishes, key=lambda d: np.linalg.norm(
            d.X_WO.GetDeterministicValue().translation() - o.pose_W[:3]))
        assert spawn.category == o.category
        assert np.linalg.norm(spawn.X_WO.GetDeterministicValue().translation()[:2] - o.pose_W[:2]) < 0.01


@pytest.mark.slow
def test_the_closed_loop_drives_the_hardware_station(franka_sim):
    """The same closed-loop diagram on the hardware station: perception through the RealSense
    drivers, the planner's first decision (the door is open: pull the top rack out), its
    primitive streamed to the arm and hand through franky (franky-sim on 127.0.0.1), the arm
    going where the plan ends, the dishwasher's book-keeping updated. (franky-sim's robot
    stands on a pedestal of the layout's height.)"""
    from pydrake.systems.analysis import Simulator

    from ttp_drake.closed_loop import MakeClosedLoopDiagram, run_episode
    from ttp_drake.hardware.franka import move_to
    from ttp_drake.hardware.station import MakeHardwareStation, make_envelope
    from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
    from ttp_drake.task.preferences import Preference
    from ttp_drake.task.scenes import random_scene
    from ttp_drake.task.session import record_expert

    sim_scenario, sim_station, sim_ctx = sim_station_at_rest()
    # The plans move joints at up to 1.5 rad/s, and keep the default envelope's position margin
    # (the planner's inverse kinematics keeps it; the rack pull took joint 5 to 0.010 rad of its
    # stop before). The tracking bound is another test's.
    scenario = _hardware_scenario(relative_dynamics_factor=1.0, tracking_error_rad=0.5)
    scenario.dishwasher.door_rad = layout.DISHWASHER.door_open_rad
    cams = _software_cameras(scenario)
    for cam, cfg in zip(cams, sim_scenario.cameras):
        cam.push(sim_station.GetOutputPort(f"{cfg.name}.rgb_image").Eval(sim_ctx).data,
                 sim_station.GetOutputPort(f"{cfg.name}.depth_image").Eval(sim_ctx).data[:, :, 0])
    time.sleep(0.1)
    arm, gripper = franka_sim
    # As a lab starts (README): the arm moved to the scenario's start first.
    move_to(arm, make_envelope(scenario), scenario.panda.q0, 1.0)
    pref = Preference("cups", "top", ("cup",), ("big_bowl",))
    demo = record_expert(random_scene(np.random.default_rng(0), 8), pref, "full", np.random.default_rng(0))
    prompt = prompt_from_steps([s.state for s in demo.steps], demo.actions, pref)
    parts = MakeClosedLoopDiagram(scenario, ExpertPolicy(), prompt,
                                  station=MakeHardwareStation(scenario, arm, gripper, cams))
    simulator = Simulator(parts.diagram)
    simulator.set_target_realtime_rate(1.0)  # the arm driver keeps it at franky-sim's clock
    rep = run_episode(parts, simulator, max_steps=1, settle_s=0.5)
    assert [s.primitive for s in rep.steps] == ["pull out the top rack"] and rep.steps[0].ok, rep.steps
    assert rep.where == {} and rep.failure == "out of steps (1)"
    ctx = simulator.get_context()
    simulator.AdvanceTo(ctx.get_time() + 5.0)
    plan = parts.controller.plan(parts.controller.GetMyContextFromRoot(ctx))
    q = parts.diagram.GetOutputPort("panda.position_measured").Eval(ctx)
    # franky-sim 1.0.4 (libfranka 0.21) keeps the FR3's joint ranges: its joint 6 stops at
    # 0.5445 rad, where the plan (the Panda's ranges, as the scenario says) goes to 0.467
    goal = np.clip(plan.waypoints[-1].q, FR3.q_min, FR3.q_max)
    assert np.max(np.abs(q - goal)) < 0.05, (q - goal, goal)
    dw = parts.diagram.GetOutputPort("dishwasher.state").Eval(ctx)[:3]
    assert dw == pytest.approx([layout.DISHWASHER.door_open_rad, layout.rack("top").travel_m, 0.0])
