"""Grasps from the point cloud, in physics: each dish of generated scenes picked and dropped in the sink.

Scenes: `random_scene` (seeded) with `--dishes` dishes on the counter, as the station spawns
them. For each scene and each sampler (`--sampler`: antipodal, pinch, or both on the same
scenes), a fresh station: the cameras look, perception segments the cloud, and for the
perceived counter dishes one at a time (nearest the arm's base first) `select_grasp` chooses a
grasp (the sampler alone: no fall-back to the other) and `pick_and_drop_in_sink` carries the
dish to the sink, by contact only; then the cameras look again.

Per pick: `sink` (it fell into the sink's basin), `missed` (within 3 cm of where it was),
`dropped` (elsewhere: the counter, the floor; seen there, it is tried again), `no_grasp` (no
candidate passed the filters), or `cannot_execute` (the primitive found no motion for any of
the grasps returned: they are tried in order, as the closed loop does). `disturbed` counts
the other dishes (not those in the sink already) a pick moved more than 2 cm: knocked by the
arm or the hand. Per scene: how many of its dishes ended in the sink (`success_rate`). Both
are read from the plant's ground truth (the report's only use of it). `select_ms` is the
median time of one selection (sampling, filters, IK).
"""

from __future__ import annotations

import time

import numpy as np

from ttp_drake.cli_types import COUNT, SEED, int_in

SAMPLERS = ("antipodal", "pinch")
DISTURBED_M = 0.02  # another dish moved this far by a pick was disturbed
MISSED_M = 0.03  # a picked dish this close to where it was is a missed grasp


def add_arguments(p) -> None:
    p.add_argument("--scenes", type=COUNT, default=3, metavar="N", help="random scenes (default 3)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S", help="seed of the random scenes")
    p.add_argument("--dishes", type=int_in(1, 18), default=6, metavar="K",
                   help="dishes per scene (default 6)")
    p.add_argument("--sampler", choices=(*SAMPLERS, "both"), default="both",
                   help="grasps from the cloud's antipodal pairs, from the category's pinches, or both "
                        "on the same scenes")


def _scenario(seed: int, dishes: int):
    """The default scenario with `dishes` random counter dishes (seeded) instead of its own."""
    from ttp_drake.scenario import RandomDishes, load_scenario, replace

    return replace(load_scenario(), dishes=[], random_dishes=RandomDishes(count=dishes, seed=seed))


def station_with_perception(scenario, settle_s: float = 0.5):
    """(simulator, station, perception systems): the scenario's station and the perception
    chain on its cameras, the arm commanded to hold its initial posture, settled `settle_s`."""
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.station import MakeStation, fix_commands
    from ttp_drake.systems.perception import add_perception

    b = DiagramBuilder()
    station = b.AddSystem(MakeStation(scenario))
    perception = add_perception(b, station, scenario.cameras)
    sim = Simulator(b.Build())
    fix_commands(station, station.GetMyContextFromRoot(sim.get_mutable_context()), scenario)
    sim.AdvanceTo(settle_s)
    return sim, station, perception


def look(sim, station, perception):
    """What the grasp stage is given at a decision: (Perceived, the fused cloud it was
    segmented from, the arm's measured joints, the dishwasher's joints)."""
    ctx = sim.get_mutable_context()
    perceived = perception.tokenizer.GetOutputPort("observation").Eval(
        perception.tokenizer.GetMyContextFromRoot(ctx))
    cloud = perception.fusion.GetOutputPort("cloud").Eval(perception.fusion.GetMyContextFromRoot(ctx))
    sctx = station.GetMyContextFromRoot(ctx)
    return (perceived, cloud, station.GetOutputPort("panda.position_measured").Eval(sctx),
            station.GetOutputPort("dishwasher.state").Eval(sctx))


def run_scene(seed: int, dishes: int, sampler_name: str) -> list[dict]:
    """One scene with one sampler: a row per pick tried (see the module docstring), and a last
    row (`outcome` "scene") with how many of the scene's dishes ended in the sink."""
    from ttp_drake.closed_loop import where_is
    from ttp_drake.manipulation import grasp_selector as GS
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.antipodal import AntipodalSampler
    from ttp_drake.manipulation.grasps import PinchSampler
    from ttp_drake.scene import motions
    from ttp_drake.station import dish_poses
    from ttp_drake.task import layout

    sim, station, perception = station_with_perception(_scenario(seed, dishes))
    ctx = sim.get_mutable_context()
    model = motions.arm_model()
    sampler = AntipodalSampler() if sampler_name == "antipodal" else PinchSampler()
    selector = GS.GraspSelector(model, [sampler])
    base = np.asarray(layout.ROBOT_BASE_XYZ_M[:2])
    rows, tried = [], set()
    for _ in range(2 * dishes):  # a dish moved by a pick that failed is seen, and tried, again
        perceived, cloud, q, dw = look(sim, station, perception)
        left = [od for od in perceived.observation.dishes
                if od.on_counter and _key(od) not in tried]
        if not left:
            break
        od = min(left, key=lambda o: float(np.linalg.norm(np.asarray(o.pose_W[:2]) - base)))
        tried.add(_key(od))
        truth = dish_poses(station, ctx)
        name = min(truth, key=lambda n: float(np.linalg.norm(truth[n].translation() - od.pose_W[:3])))
        t0 = time.perf_counter()
        grasps = GS.select_grasp(model, perceived, od.ref, cloud, q, dw, selector=selector)
        row = {"scene_seed": seed, "sampler": sampler_name, "category": od.category,
               "select_ms": 1000.0 * (time.perf_counter() - t0), "candidates": selector.stats.proposed,
               "rejected": {k: getattr(selector.stats, k) for k in ("duplicates", "cloud", "static", "ik")},
               "pose_W": [round(float(v), 4) for v in od.pose_W[:3]]}
        if not grasps:
            rows.append({**row, "outcome": "no_grasp"})
            continue
        plan, why = None, ""
        for g in grasps:  # as the closed loop does: the first grasp the primitive can carry out
            try:
                plan = P.pick_and_drop_in_sink(model, q, ctx.get_time(), g, od.category, od.pose_W)
                break
            except P.CannotExecute as e:
                why = str(e)
        if plan is None:
            rows.append({**row, "outcome": "cannot_execute", "reason": why})
            continue
        motions.run_waypoints(sim, station, plan)
        sim.AdvanceTo(ctx.get_time() + 1.0)
        after = dish_poses(station, ctx)
        p = after[name].translation()
        where = where_is(p)
        stayed = float(np.linalg.norm(p - truth[name].translation())) < MISSED_M
        outcome = "sink" if in_sink(p) else "missed" if stayed else "dropped"
        moved = sum(float(np.linalg.norm(after[n].translation() - truth[n].translation())) > DISTURBED_M
                    for n in truth if n != name and not in_sink(truth[n].translation()))
        rows.append({**row, "outcome": outcome, "ended_in": where, "grasp_index": grasps.index(g),
                     "disturbed": int(moved)})
    final = dish_poses(station, ctx)
    rows.append({"scene_seed": seed, "sampler": sampler_name, "outcome": "scene", "dishes": len(final),
                 "in_sink": sum(in_sink(X.translation()) for X in final.values())})
    return rows


def in_sink(p_W) -> bool:
    """Whether a dish let go over the sink fell into its basin: inside its footprint, below
    the drop height (on the sink's floor, or on dishes dropped before it, whose pile may reach
    above the counter top)."""
    from ttp_drake.task import layout

    s = layout.SINK
    return bool(s.x_min < p_W[0] < s.x_max and s.y_min < p_W[1] < s.y_max
                and p_W[2] < layout.SINK_DROP_XYZ_M[2] - 0.05)


def _key(od) -> tuple:
    """A perceived dish across looks (perception renumbers them): category and 2 cm cell."""
    return (od.category, *np.round(np.asarray(od.pose_W[:2]) / 0.02).astype(int).tolist())


def summary(rows: list[dict], sampler_name: str) -> dict:
    """Per sampler: the scenes' dishes and how many ended in the sink (success rate), and
    the picks tried by outcome."""
    scenes = [r for r in rows if r["sampler"] == sampler_name and r["outcome"] == "scene"]
    picks = [r for r in rows if r["sampler"] == sampler_name and r["outcome"] != "scene"]
    dishes = sum(r["dishes"] for r in scenes)
    out = {f"{sampler_name}_dishes": dishes, f"{sampler_name}_in_sink": sum(r["in_sink"] for r in scenes),
           f"{sampler_name}_picks": len(picks)}
    out[f"{sampler_name}_success_rate"] = out[f"{sampler_name}_in_sink"] / dishes if dishes else 0.0
    for outcome in ("sink", "missed", "dropped", "no_grasp", "cannot_execute"):
        out[f"{sampler_name}_picks_{outcome}"] = sum(r["outcome"] == outcome for r in picks)
    out[f"{sampler_name}_select_ms"] = float(np.median([r["select_ms"] for r in picks])) if picks else 0.0
    out[f"{sampler_name}_disturbed"] = sum(r.get("disturbed", 0) for r in picks)
    return out


def run(args) -> dict:
    names = SAMPLERS if args.sampler == "both" else (args.sampler,)
    rows = []
    t0 = time.perf_counter()
    for i in range(args.scenes):
        for name in names:
            rows += run_scene(args.seed + i, args.dishes, name)
    report = {"scenes": args.scenes, "dishes_per_scene": args.dishes, "wall_s": time.perf_counter() - t0}
    for name in names:
        report.update(summary(rows, name))
    report["rows"] = rows
    return report
