"""Station real-time factor: default scenario, arm on a scripted path, cameras at decisions."""

from __future__ import annotations

import time

from ttp_drake.cli_types import SECONDS


def add_arguments(p) -> None:
    p.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    p.add_argument("--scenario-name", default="default", metavar="NAME", help="which scenario of the file")
    p.add_argument("--duration", type=SECONDS, default=10.0, metavar="S", help="simulated seconds")
    p.add_argument("--decision-period", type=SECONDS, default=1.0, metavar="S",
                   help="render every camera once per this many simulated seconds")


def scripted_targets() -> list[tuple[float, float, float]]:
    """Hand positions from the layout: over the counter's middle, over the sink, and where
    the pulled-out top rack's two sides are (in front of the dishwasher), all high enough to
    pass over the dishes. In this order the joint moves between them, and back to the start
    posture, keep the arm clear of the kitchen and the closed dishwasher."""
    from ttp_drake.task import layout

    above_counter = layout.COUNTER_TOP_Z_M + 0.30
    top = layout.rack("top")
    x_rack, above_rack = top.center_x_m(True), top.floor_z_m + top.wall_height_m + 0.20
    side = top.inner_size_m[1] / 2 - 0.08
    return [(*layout.COUNTER.center, above_counter), (*layout.SINK.center, above_counter),
            (x_rack, -side, above_rack), (x_rack, side, above_rack)]


def scripted_path(model, q0):
    """The arm's postures at `scripted_targets` (hand pointing down), each from the last (IK)."""
    import numpy as np
    from pydrake.math import RigidTransform

    from ttp_drake.scene import motions

    qs, q = [], np.asarray(q0, float)
    for p in scripted_targets():
        q = motions.solve_ik(model, RigidTransform(motions.R_WG_DOWN_Y, list(p)), q)
        qs.append(q)
    return qs


def run(args) -> dict:
    import numpy as np
    from pydrake.systems.analysis import Simulator

    from ttp_drake.errors import UserError
    from ttp_drake.scenario import load_scenario
    from ttp_drake.scene import motions
    from ttp_drake.station import MakeStation, dish_poses, fix_commands

    if args.duration <= 0 or args.decision_period <= 0:
        raise UserError("--duration and --decision-period must be > 0")
    scenario = load_scenario(args.scenario, args.scenario_name)
    t0 = time.perf_counter()
    station = MakeStation(scenario)
    sim = Simulator(station)
    ctx = sim.get_mutable_context()
    fix_commands(station, ctx, scenario)
    sim.Initialize()
    build_s = time.perf_counter() - t0

    q0 = np.asarray(scenario.panda.q0)
    qs = scripted_path(motions.arm_model(), q0)
    waypoints, t = [motions.Waypoint(0.0, q0, 0.08)], 0.0
    while t < args.duration:
        for q in qs + [q0]:
            t += 2.0
            waypoints.append(motions.Waypoint(t, q, 0.08))
    cams = [c.name for c in scenario.cameras]
    # First render (VTK/EGL start-up) is a one-off cost, reported apart.
    t1 = time.perf_counter()
    for c in cams:
        station.GetOutputPort(f"{c}.rgb_image").Eval(ctx)
        station.GetOutputPort(f"{c}.depth_image").Eval(ctx)
    first_render_s = time.perf_counter() - t1

    renders = [0]
    next_decision = [args.decision_period]

    def at_decisions(c):
        if c.get_time() + 1e-9 >= next_decision[0]:
            for name in cams:
                station.GetOutputPort(f"{name}.rgb_image").Eval(c)
                station.GetOutputPort(f"{name}.depth_image").Eval(c)
            renders[0] += 1
            next_decision[0] += args.decision_period

    start = dish_poses(station, ctx)
    t2 = time.perf_counter()
    last = motions.Waypoint(args.duration, *motions.sample(motions.trajectory(waypoints), args.duration))
    motions.run_waypoints(sim, station, [w for w in waypoints if w.t_s <= args.duration] + [last],
                          monitor=at_decisions)
    wall_s = time.perf_counter() - t2
    sim_s = ctx.get_time()
    end = dish_poses(station, ctx)
    drift = max(np.linalg.norm(end[k].translation() - start[k].translation()) for k in start)
    return {
        "realtime_factor": sim_s / wall_s,
        "build_s": build_s,
        "first_render_s": first_render_s,
        "simulated_s": sim_s,
        "wall_s": wall_s,
        "decisions_rendered": renders[0],
        "cameras": len(cams),
        "dishes": len(start),
        "max_dish_drift_m": float(drift),
        "time_step_s": scenario.plant.time_step,
    }
