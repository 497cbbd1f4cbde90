"""How closely the real-arm driver follows the closed loop's own plans, against franky-sim.

Streams a pick-and-place of a cup, the door's opening and the top rack's pull-out
(`ttp_drake.hardware.tracking.closed_loop_plans`, planned from the home posture as in an
episode) through `PlanPlayer` into the hardware station, franky-sim on 127.0.0.1 in
a process of its own, at the full dynamics factor (the plans move joints at up to 1.5 rad/s),
played 30 ms early as the closed loop plays it (`PlanPlayer(lead_s=...)`: the driver holds the
arm to the target of its 30 ms preview before), and reports per plan the largest joint error of
the measured position against the plan at the same instant, which joint and when, the same
against the plan as if played on time (the lag the lead takes away), and how fast franky-sim's
clock ran (the driver keeps the diagram at the robot's time).
franky-sim is an FR3 (joint 6 from 0.5445 rad): a plan outside the FR3's joint ranges is
reported, not run. Usage, from the repository root:

    python benchmarks/hardware_tracking.py [--json OUT]
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np


def run() -> list[dict]:
    from ttp_drake.hardware.franka import connect, move_to
    from ttp_drake.hardware.limits import FR3
    from ttp_drake.hardware.sim_server import franky_sim_process
    from ttp_drake.hardware.station import make_envelope
    from ttp_drake.hardware.tracking import closed_loop_plans, track
    from ttp_drake.resources import HARDWARE_SCENARIO
    from ttp_drake.scenario import load_scenario
    from ttp_drake.scene import motions, panda

    s = load_scenario(HARDWARE_SCENARIO)
    # franky-sim starved of CPU on a loaded machine can miss 50 ms of its loop
    safety = dataclasses.replace(s.driver.safety, fault_timeout_s=0.3)
    driver = dataclasses.replace(s.driver, franka_hostname="127.0.0.1", realtime=False,
                                 relative_dynamics_factor=1.0, realsense_serials=[], safety=safety)
    s = dataclasses.replace(s, cameras=[], driver=driver)
    out = []
    with franky_sim_process():
        robot, gripper = connect("127.0.0.1", realtime=False)
        for name, waypoints in closed_loop_plans(motions.arm_model(), np.array(panda.HOME_Q)):
            q = np.array([w.q for w in waypoints])
            outside = np.flatnonzero((q.min(0) < FR3.q_min) | (q.max(0) > FR3.q_max))
            if outside.size:
                j = int(outside[0])
                out.append({"plan": name, "skipped": f"joint {j + 1} goes to [{q[:, j].min():.3f}, "
                            f"{q[:, j].max():.3f}] rad, outside franky-sim's (the FR3's) range"})
                continue
            move_to(robot, make_envelope(s), waypoints[0].q, 1.0)
            out.append(dataclasses.asdict(track(s, robot, gripper, name, waypoints)))
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--json", metavar="OUT")
    args = p.parse_args()
    report = run()
    for r in report:
        if "skipped" in r:
            print(f"{r['plan']:<22} not run: {r['skipped']}")
            continue
        print(f"{r['plan']:<22} {r['duration_s']:5.1f} s, up to {r['max_plan_speed_rad_s']:.2f} rad/s: "
              f"max error {r['max_error_rad']:.4f} rad against the plan at the same instant "
              f"(joint {r['worst_joint']} at {r['worst_at_s']:.2f} s; played {1000 * r['lead_s']:.0f} ms "
              f"early, {r['max_error_unled_rad']:.4f} rad against it on time); "
              f"franky-sim's clock {r['robot_clock_rate']:.2f}x")
    if args.json:
        from ttp_drake.io import write_json_atomic

        write_json_atomic(args.json, {"plans": report})


if __name__ == "__main__":
    main()
