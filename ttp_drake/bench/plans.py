"""Arm plans for the expert's actions on the episode benchmark's scenes, without physics.

The scenes and preferences are those of `bench episode --scenes N --seed S --dishes K`. For each
scene, the expert's actions are played in the task domain from the initial state; before each
one, `plan_action` (the closed loop's own planner: grasps, primitives, IK, the workcell's
collision checks with the dishwasher's joints as the action finds them) is asked for its joint
plan, from the home posture, on the true dish poses. An action for which no plan exists
(`CannotExecute`) is counted with its cause. This separates what the arm cannot reach from
what physics, perception and grasping lose in `bench episode`; `plan_s` is the median time of
one dish's plan. `--robot fr3` plans within the FR3's joint ranges; `plans_inside_margin_of_stops`
counts, per robot, the plans that come closer to its stops than the hardware envelope's default
margin (which would refuse them on that robot).
"""

from __future__ import annotations

import time

import numpy as np

from ttp_drake.cli_types import COUNT, SEED, int_in


def add_arguments(p) -> None:
    p.add_argument("--scenes", type=COUNT, default=20, metavar="N", help="random scenes (default 20)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S",
                   help="seed of the scenes, as `bench episode` takes it (default 0)")
    p.add_argument("--dishes", type=int_in(1, 18), default=6, metavar="K",
                   help="dishes per scene (default 6)")
    p.add_argument("--robot", choices=("panda", "fr3"), default="panda",
                   help="plan within this arm's joint ranges (default panda, the simulated arm's)")


def plan_scene(cell, seed: int, index: int, dishes: int) -> dict:
    """One scene's row: each expert action, whether the arm has a plan for it, and why not."""
    from ttp_drake.bench.episode import scene_pref
    from ttp_drake.hardware.limits import ROBOTS
    from ttp_drake.manipulation import primitives as P
    from ttp_drake.manipulation.actions import action_model, plan_action
    from ttp_drake.perception.objects import Detection
    from ttp_drake.perception.observation import Perceived
    from ttp_drake.scene import panda
    from ttp_drake.task import layout
    from ttp_drake.task.expert import expert_action
    from ttp_drake.task.scenes import random_scene
    from ttp_drake.task.tokens import observe

    pref, scene_seed = scene_pref(seed, index)
    state = random_scene(np.random.default_rng(scene_seed), dishes)
    steps, plan_s = [], []
    while (a := expert_action(state, pref)) is not None:
        dw = np.array([layout.DISHWASHER.door_open_rad if state.door_open else 0.0,
                       *(P.RACK_PULL_M if state.rack_out[r] else 0.0 for r in layout.RACKS)])
        obs = observe(state)
        # As the cameras report them: each dish with the area it is seen in (the dishes
        # in a rack are what a placing hand keeps clear of, `actions.in_rack`).
        perceived = Perceived(obs, [Detection(od.category, od.pose_W, state.dish(od.ref).location, 0,
                                              np.zeros(3), np.zeros(3), np.asarray(od.pose_W[:3]))
                                    for od in obs.dishes])
        model = action_model(cell, a, perceived, dw)
        t0 = time.monotonic()
        margins = {}
        try:
            _, plan = plan_action(model, a, perceived, np.asarray(panda.HOME_Q), dw, 0.0)
            why = ""
            # how close each robot's stops the plan comes (its envelope refuses less than its margin)
            margins = {r.name: round(P.joint_margin_rad(plan, r.q_min, r.q_max), 4) for r in ROBOTS.values()}
        except P.CannotExecute as e:
            why = str(e)
        step = {"action": str(a), "planned": not why, "why": why, "joint_margin_rad": margins}
        if a.kind != "toggle":
            d = state.dish(int(a.target))
            step["category"] = d.category
            step["xy_m"] = [round(float(v), 3) for v in state.dish_pose_W(d)[:2]]
            plan_s.append(time.monotonic() - t0)
        steps.append(step)
        state.apply(a)
    return {"scene": index, "preference": pref.canonical_name, "steps": steps, "plan_s": plan_s}


def run(args) -> dict:
    from tqdm import tqdm

    from ttp_drake.bench.episode import cause_of
    from ttp_drake.hardware.limits import ROBOTS, robot_limits
    from ttp_drake.manipulation.reach import Workcell
    from ttp_drake.scene import motions, panda

    limits = robot_limits(args.robot)
    cell = Workcell(*motions.joint_range(limits.q_min, limits.q_max))
    rows = [plan_scene(cell, args.seed, i, args.dishes)
            for i in tqdm(range(args.scenes), desc="planning scenes", unit="scene")]
    dish_steps = [s for r in rows for s in r["steps"] if "category" in s]
    toggles = [s for r in rows for s in r["steps"] if "category" not in s]
    failures: dict[str, int] = {}
    for s in dish_steps + toggles:
        if not s["planned"]:
            failures[cause_of(s["why"])] = failures.get(cause_of(s["why"]), 0) + 1
    times = [t for r in rows for t in r.pop("plan_s")]
    planned = [s for s in dish_steps + toggles if s["planned"]]
    # plans a hardware envelope with the default margin would refuse, per robot
    refused = {name: sum(s["joint_margin_rad"][name] < panda.JOINT_MARGIN_RAD - 1e-3 for s in planned)
               for name in ROBOTS}
    return {"scenes": len(rows), "dishes_per_scene": args.dishes, "seed": args.seed, "robot": args.robot,
            "dish_planned_rate": float(np.mean([s["planned"] for s in dish_steps])),
            "toggle_planned_rate": float(np.mean([s["planned"] for s in toggles])),
            "plans": len(planned), "plans_inside_margin_of_stops": refused,
            "median_plan_s": float(np.median(times)) if times else float("nan"),
            "failures": failures, "rows": rows}
