"""How closely the real-arm driver follows the closed loop's own plans: a plan streamed by
`PlanPlayer` through the hardware station, the arm's measured joints compared with
the plan at every period of the diagram.

The plans are the closed loop's primitives (`ttp_drake.manipulation.primitives`) planned from
the home posture as in an episode, played as the closed loop plays them: `command_lead_s`
early (the driver holds the arm to the target of `franka.STREAM_PREVIEW_S` before, its
velocity leading it; see `ttp_drake.hardware.franka`). The error reported per plan is the
largest over all joints and the whole plan of the measured joints against the plan at the
same instant; beside it, the same against the plan played without the lead (what the arm
would lag by without it). Used by benchmarks/hardware_tracking.py and tests/test_hardware.py
against franky-sim on 127.0.0.1.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np

from ttp_drake.scene import motions


@dataclass
class Tracking:
    plan: str
    duration_s: float
    max_error_rad: float  # measured against the plan at the same instant
    worst_joint: int  # 1-based
    worst_at_s: float  # time into the plan of the maximum
    lead_s: float  # how early the plan was played (PlanPlayer.lead_s)
    max_error_unled_rad: float  # measured against the plan `lead_s` later (as if played on time)
    max_plan_speed_rad_s: float
    robot_clock_rate: float  # the robot's clock against the wall clock during the plan


def pick_plan(model: motions.ArmModel, q_start) -> list[motions.Waypoint]:
    """The closed loop's pick-and-place of a cup from the counter into the pulled-out top rack
    (the grasp the selector chooses first)."""
    from ttp_drake.manipulation import grasps
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.actions import rack_target_W
    from ttp_drake.task import layout
    from ttp_drake.task.categories import category

    hz = category("cup").half_extents_m[2]
    pose = np.array([0.40, -0.82, layout.COUNTER_TOP_Z_M + hz, *layout.yaw_quaternion(0.0)])
    target = rack_target_W("top", layout.candidates("top", "cup")[3], layout.rack("top").travel_m)
    grasp = grasps.select_grasps(model, "cup", pose, q_start)[0]
    return P.pick_and_place(model, q_start, 0.0, grasp, "cup", pose, target)


def closed_loop_plans(model: motions.ArmModel, q_home) -> list[tuple[str, list[motions.Waypoint]]]:
    """A pick-and-place, the door's opening and the top rack's pull-out, from the home posture."""
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.task import layout

    door = P.open_door(model, q_home, 0.0)
    rack = P.move_rack(model, door[-1].q, 0.0, "top", 0.0, layout.rack("top").travel_m - 0.005)
    return [("pick and place a cup", pick_plan(model, q_home)), ("open the door", door),
            ("pull out the top rack", rack)]


def plan_speed(waypoints: list[motions.Waypoint], dt_s: float = 0.01) -> float:
    t = np.arange(waypoints[0].t_s, waypoints[-1].t_s, dt_s)
    traj = motions.trajectory(waypoints)
    q = np.array([motions.sample(traj, x)[0] for x in t])
    return float(np.max(np.abs(np.diff(q, axis=0)))) / dt_s


def track(scenario, robot, gripper, name: str, waypoints: list[motions.Waypoint],
          settle_s: float = 0.5) -> Tracking:
    """Streams `waypoints` (the arm already at their start) through a hardware station on
    `robot`/`gripper` and measures the errors; the driver is stopped at the end."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.hardware.station import MakeHardwareStation, arm_driver
    from ttp_drake.systems.plan_player import Plan, PlanPlayer, command_lead_s

    builder = DiagramBuilder()
    station = builder.AddSystem(MakeHardwareStation(scenario, robot, gripper, []))
    lead_s = command_lead_s(station)
    ctrl = builder.AddSystem(PlanPlayer(waypoints[0].q, waypoints[0].width_m, lead_s))
    for port in ("panda.position", "hand.position"):
        builder.Connect(ctrl.GetOutputPort(port), station.GetInputPort(port))
    diagram = builder.Build()
    sim = Simulator(diagram)  # the arm driver keeps the diagram at the robot's time
    ctx = sim.get_mutable_context()
    driver = arm_driver(station)
    try:
        sim.AdvanceTo(settle_s)
        t0 = ctx.get_time()
        shifted = [dataclasses.replace(w, t_s=w.t_s - waypoints[0].t_s + t0) for w in waypoints]
        plan = Plan(shifted, name)
        ctrl.set_plan(ctrl.GetMyMutableContextFromRoot(ctx), plan)
        now, unled = [], []
        rt0, w0 = robot.state.time.to_sec(), time.monotonic()
        while ctx.get_time() < shifted[-1].t_s + settle_s:
            sim.AdvanceTo(ctx.get_time() + scenario.driver.arm_period_s)
            # the arm as measured now, against the plan at the diagram's time the robot's clock
            # stands for (the driver ties the two)
            st = robot.state
            t = driver.diagram_time(st.time.to_sec())
            q = np.asarray(st.q)
            now.append(np.abs(q - motions.sample(plan.trajectory, t)[0]))
            unled.append(np.abs(q - motions.sample(plan.trajectory, t - lead_s)[0]))
        rate = (robot.state.time.to_sec() - rt0) / (time.monotonic() - w0)
    finally:
        driver.stop("the plan is done")
    now, unled = np.array(now), np.array(unled)
    k, j = np.unravel_index(int(np.argmax(now)), now.shape)
    return Tracking(name, float(shifted[-1].t_s - t0), float(now.max()), int(j) + 1,
                    float(k * scenario.driver.arm_period_s), lead_s, float(unled.max()),
                    plan_speed(waypoints), rate)
