"""How closely the real-arm driver follows the closed loop's own plans, against franky-sim.

Streams the door-opening primitive and the top rack's pull-out (`ttp_drake.manipulation.
primitives`, planned from the home posture as in an episode) through `PickPlaceController`
into the hardware station (franky-sim on 127.0.0.1 in its own process), the diagram run at
the rate franky-sim's clock keeps (`sim_server.clock_rate`: below 1 on a loaded machine, so
the arm meets the plan as a real arm meets a diagram in real time), and reports per plan the
largest joint error of
  - `commanded`: franky's commanded position (q_d, what the streamed motions ask the
    robot's joint controller for) against the plan at the same instant of the diagram, and
  - `measured`: the measured position against the plan (adds franky-sim's own joint servo
    lag, which a real Franka's controller does not have),
and franky-sim's clock rate against the wall clock. franky-sim keeps the FR3's joint ranges
(joint 6 from 0.5445 rad) where the plans use the Panda's: the plan is clipped to them.
Usage, from the repository root:

    python benchmarks/hardware_tracking.py [--dynamics-factor F] [--json OUT]
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import numpy as np

DEBUG = False


def run(dynamics_factor: float) -> dict:
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.hardware.franka import connect, move_to
    from ttp_drake.hardware.limits import FR3
    from ttp_drake.hardware.sim_server import clock_rate, franky_sim_process
    from ttp_drake.hardware.station import MakeHardwareStation, arm_driver, make_envelope
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.resources import HARDWARE_SCENARIO
    from ttp_drake.scenario import load_scenario
    from ttp_drake.scene import motions
    from ttp_drake.systems.pick_place_controller import PickPlaceController, Plan
    from ttp_drake.task import layout

    s = load_scenario(HARDWARE_SCENARIO)
    # the plans go to 0.01 rad of joint 5's stop (the planner's IK uses the whole ranges)
    # and franky-sim, starved of CPU on a loaded machine, can miss 50 ms of its loop
    safety = dataclasses.replace(s.driver.safety, position_margin_rad=0.0, tracking_error_rad=1.0,
                                 fault_timeout_s=0.3)
    driver = dataclasses.replace(s.driver, franka_hostname="127.0.0.1", realtime=False,
                                 relative_dynamics_factor=dynamics_factor, realsense_serials=[],
                                 safety=safety)
    s = dataclasses.replace(s, cameras=[], driver=driver)
    model = motions.arm_model()
    out = {"dynamics_factor": dynamics_factor, "plans": []}
    with franky_sim_process():
        robot, gripper = connect("127.0.0.1", realtime=False)
        move_to(robot, make_envelope(s), s.panda.q0, 1.0)
        q_home = np.array(robot.current_joint_state.position)
        plans = [("open door", P.open_door(model, q_home, 0.0))]
        door_open = P.open_door(model, q_home, 0.0)[-1].q
        plans.append(("pull out the top rack",
                      P.move_rack(model, door_open, 0.0, "top", 0.0, layout.rack("top").travel_m - 0.005)))
        for name, waypoints in plans:
            move_to(robot, make_envelope(s), waypoints[0].q, 1.0)
            builder = DiagramBuilder()
            station = builder.AddSystem(MakeHardwareStation(s, robot, gripper, []))
            ctrl = builder.AddSystem(PickPlaceController(waypoints[0].q, s.panda.hand_width0_m))
            for port in ("panda.position", "hand.position"):
                builder.Connect(ctrl.GetOutputPort(port), station.GetInputPort(port))
            diagram = builder.Build()
            sim = Simulator(diagram)
            rate = clock_rate(robot)
            sim.set_target_realtime_rate(rate)
            ctx = sim.get_mutable_context()
            sim.AdvanceTo(0.2)
            t0 = ctx.get_time()
            shifted = [dataclasses.replace(w, t_s=w.t_s + t0) for w in waypoints]
            ctrl.set_plan(ctrl.GetMyMutableContextFromRoot(ctx), Plan(shifted, name))
            err_d, err_q, clock = [], [], []
            rt0, w0 = robot.state.time.to_sec(), time.monotonic()
            while ctx.get_time() < shifted[-1].t_s + 0.5:
                sim.AdvanceTo(ctx.get_time() + 0.01)
                plan_q, _ = motions.interpolate(shifted, ctx.get_time())
                # franky-sim keeps the FR3's joint ranges (joint 6 from 0.5445 rad), the plans
                # the Panda's: against what it can reach
                plan_q = np.clip(plan_q, FR3.q_min, FR3.q_max)
                st = robot.state
                err_d.append(float(np.max(np.abs(np.asarray(st.q_d) - plan_q))))
                err_q.append(float(np.max(np.abs(np.asarray(st.q) - plan_q))))
                if DEBUG and len(err_q) % 20 == 0:
                    print(f"{ctx.get_time() - t0:5.2f} q_d err {err_d[-1]:.3f} q err {err_q[-1]:.3f} robot t "
                          f"{robot.state.time.to_sec() - rt0:.2f} wall {time.monotonic() - w0:.2f}")
            clock = (robot.state.time.to_sec() - rt0) / (time.monotonic() - w0)  # during the plan
            arm_driver(station).stop("plan done")
            out["plans"].append({"plan": name, "duration_s": shifted[-1].t_s - t0,
                                 "max_commanded_error_rad": max(err_d), "max_measured_error_rad": max(err_q),
                                 "franky_sim_clock_rate": clock, "diagram_rate": rate})
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dynamics-factor", type=float, default=1.0)
    p.add_argument("--json", metavar="OUT")
    args = p.parse_args()
    report = run(args.dynamics_factor)
    for r in report["plans"]:
        print(f"{r['plan']:<24} {r['duration_s']:5.1f} s: commanded {r['max_commanded_error_rad']:.4f} rad, "
              f"measured {r['max_measured_error_rad']:.4f} rad "
              f"(franky-sim clock {r['franky_sim_clock_rate']:.2f}x, diagram at {r['diagram_rate']:.2f}x)")
    if args.json:
        from ttp_drake.io import write_json_atomic

        write_json_atomic(args.json, report)


if __name__ == "__main__":
    main()
