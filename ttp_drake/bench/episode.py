"""Closed-loop episodes in physics: cameras -> planner -> arm, how far they load the dishwasher.

Without `--scenes`: one episode on a scenario and prompt (default: what `make demo` runs).
With `--scenes N`: N random scenes of `--dishes K` dishes from the generator, each with a
prompt the expert records for a different unseen-test preference on another random scene that
holds every category of this one (`prompt_session`), run `--workers W` at a time. A dish is
right when it rests at the end in the rack its preference gives it (or the sink where it says
so; dishes of one category are interchangeable) and the door is closed (`dish_success_rate`);
`dish_placed_rate` is the same without the door. The policy is the shipped TTP, or the
scripted expert (`--policy expert`, the planner's upper bound).
"""

from __future__ import annotations

import re
import time


def add_arguments(p) -> None:
    from ttp_drake.cli_types import SEED, int_in
    from ttp_drake.commands.demo import add_episode_arguments

    add_episode_arguments(p, prompt_help="prompt of the single episode (ignored with --scenes)")
    p.add_argument("--max-steps", type=int_in(1, 1000), default=60, metavar="N",
                   help="decisions per episode (default 60)")
    p.add_argument("--scenes", type=int_in(0, 1000), default=0, metavar="N",
                   help="random scenes to run (default: 0, one episode)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S",
                   help="seed of the scenes and prompts (default 0)")
    p.add_argument("--dishes", type=int_in(1, 18), default=6, metavar="K",
                   help="dishes per random scene (default 6)")
    p.add_argument("--workers", type=int_in(1, 64), default=1, metavar="W",
                   help="episodes run at a time (default 1)")


def _episode_row(rep, wall_s: float, policy_name: str) -> dict:
    import numpy as np

    errors = [s.error_m for s in rep.steps if s.ok and s.error_m is not None]
    out = {"policy": policy_name, "dishes": len(rep.where), **rep.summary(),
           "dishes_in_racks": sum(w in ("top", "bottom") for w in rep.where.values()),
           "dishes_in_sink": sum(w == "sink" for w in rep.where.values()),
           "dishes_left_on_counter": sum(w == "counter" for w in rep.where.values()),
           "missed_attempts": sum(not s.ok for s in rep.steps),
           "median_place_error_m": float(np.median(errors)) if errors else float("nan"),
           "wall_s": wall_s, "realtime_factor": rep.sim_time_s / wall_s,
           "steps": [vars(s) for s in rep.steps]}
    out.pop("dishes_where")
    return out


def scene_pref(seed: int, index: int):
    """Scene `index` of a seed: (its unseen-test preference, the seed of its random scene)."""
    from ttp_drake.task.preferences import unseen_test

    prefs = unseen_test()
    return prefs[(seed * 7919 + index) % len(prefs)], 1_000_003 * (seed + 1) + index


def scene_case(seed: int, index: int, dishes: int):
    """Scene `index` of a seed: (scenario, prompt, expected place of each station dish, the
    preference's name, each station dish's category)."""
    import numpy as np

    from ttp_drake.scenario import RandomDishes, load_scenario
    from ttp_drake.task.policy import prompt_from_session
    from ttp_drake.task.scenes import random_scene
    from ttp_drake.task.session import record_expert

    pref, scene_seed = scene_pref(seed, index)
    scenario = load_scenario(None, "default")
    scenario.dishes = []
    scenario.random_dishes = RandomDishes(count=dishes, seed=scene_seed)
    # The station spawns exactly this state (`station.dish_spawns`): the expert says where each goes.
    initial = random_scene(np.random.default_rng(scene_seed), dishes)
    session = prompt_session(pref, index, seed, {d.category for d in initial.dishes})
    prompt = prompt_from_session(session, f"scene {index} prompt")
    final = record_expert(initial, pref, "full", np.random.default_rng(0)).final_state
    by_id = sorted(final.dishes, key=lambda d: d.id)
    return scenario, prompt, [d.location for d in by_id], pref.canonical_name, [d.category for d in by_id]


PROMPT_DRAWS = 200  # sessions drawn at most for a prompt that shows every category of a scene


def prompt_session(pref, index: int, seed: int, categories: set[str]):
    """The prompt of scene `index`: the first of the preference's expert sessions (full
    visibility; `generate.make_session`, numbered from `index` on) whose dishes include every
    category of the scene. A category the demonstration never shows has no rack a planner
    could read from it (of 20 seed-1 scenes, 12 held one: 28 of 120 dishes)."""
    from ttp_drake.task.generate import make_session

    best, best_n = None, -1
    for k in range(PROMPT_DRAWS):
        session = make_session(pref, index + 1000 * k, "full", seed)
        n = len(categories & {d.category for d in session.initial_state.dishes})
        if n == len(categories):
            return session
        if n > best_n:
            best, best_n = session, n
    return best


def dishes_right(categories: list[str], expected: list[str], ended: list[str]) -> int:
    """How many dishes ended where the preference puts their category. Dishes of one category
    are interchangeable: where a rack holds only some of them (the rest to the sink), which ones
    go is the order of picks, not the preference (two small bowls, one to the rack and one to the
    sink, are right either way round)."""
    from collections import Counter

    right = 0
    for cat in set(categories):
        want = Counter(e for c, e in zip(categories, expected) if c == cat)
        got = Counter(w for c, w in zip(categories, ended) if c == cat)
        right += sum(min(n, got[place]) for place, n in want.items())
    return right


def run_scene(job: tuple) -> dict:
    """One random scene's episode (a worker's job)."""
    seed, index, dishes, policy_kind, checkpoint, max_steps = job
    from ttp_drake.closed_loop import run_closed_loop
    from ttp_drake.commands.demo import make_policy

    scenario, prompt, expected, pref_name, categories = scene_case(seed, index, dishes)
    policy = make_policy(policy_kind, checkpoint, prompt, f"scene {index} prompt")
    t0 = time.perf_counter()
    rep = run_closed_loop(scenario, policy, prompt, max_steps, progress=False)
    wall = time.perf_counter() - t0
    where = list(rep.where.values())  # station dishes, in spawn order
    placed = dishes_right(categories, expected, where)
    door_closed = rep.door_closed
    row = _episode_row(rep, wall, policy.name)
    row.update({"scene": index, "preference": pref_name, "categories": categories,
                "expected": expected, "ended": where,
                "dishes_right_ignoring_door": placed, "door_closed": door_closed,
                "dishes_right": placed if door_closed else 0})
    return row


def cause_of(reason: str) -> str:
    """A failure's cause, for counting: its first clause, numbers replaced by #."""
    return re.sub(r"[-+]?\d+(\.\d+)?", "#", reason.split(":")[0])[:80]


def _failure_causes(rows: list[dict]) -> dict[str, int]:
    causes: dict[str, int] = {}
    for r in rows:
        for s in r["steps"]:
            if not s["ok"]:
                c = cause_of(s["reason"])
                causes[c] = causes.get(c, 0) + 1
        if r["failure"]:
            c = "episode ended: " + re.sub(r"[-+]?\d+(\.\d+)?", "#", r["failure"].split(":")[-1].strip())[:70]
            causes[c] = causes.get(c, 0) + 1
    return dict(sorted(causes.items(), key=lambda kv: -kv[1]))


def run_scenes(args) -> dict:
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    jobs = [(args.seed, i, args.dishes, args.policy, args.checkpoint, args.max_steps)
            for i in range(args.scenes)]
    t0 = time.perf_counter()
    rows: list[dict] = []
    if args.workers == 1:
        for j in jobs:
            rows.append(run_scene(j))
            print(f"  scene {len(rows)}/{len(jobs)}: {rows[-1]['dishes_right_ignoring_door']}/{args.dishes} "
                  f"dishes placed right, door closed: {rows[-1]['door_closed']}", flush=True)
    else:
        with ProcessPoolExecutor(args.workers, mp_context=get_context("spawn")) as ex:
            for r in ex.map(run_scene, jobs):
                rows.append(r)
                print(f"  scene {len(rows)}/{len(jobs)}: {r['dishes_right_ignoring_door']}/{args.dishes} "
                      f"dishes placed right, door closed: {r['door_closed']}", flush=True)
    n = sum(len(r["expected"]) for r in rows)
    sim = sum(r["sim_time_s"] for r in rows)
    wall = sum(r["wall_s"] for r in rows)
    return {"policy": args.policy, "scenes": len(rows), "dishes_per_scene": args.dishes, "seed": args.seed,
            "dish_success_rate": sum(r["dishes_right"] for r in rows) / n,
            "dish_placed_rate": sum(r["dishes_right_ignoring_door"] for r in rows) / n,
            "episode_success_rate": sum(r["dishes_right"] == len(r["expected"]) for r in rows) / len(rows),
            "mean_wall_s": wall / len(rows), "realtime_factor": sim / wall,
            "total_wall_s": time.perf_counter() - t0, "failures": _failure_causes(rows), "rows": rows}


def run(args) -> dict:
    if args.scenes:
        return run_scenes(args)
    from ttp_drake.closed_loop import run_closed_loop
    from ttp_drake.commands.demo import make_policy
    from ttp_drake.perception.demo import load_prompt
    from ttp_drake.scenario import load_scenario

    prompt = load_prompt(args.prompt)
    policy = make_policy(args.policy, args.checkpoint, prompt, args.prompt, args.device)
    scenario = load_scenario(args.scenario, args.scenario_name)
    t0 = time.perf_counter()
    rep = run_closed_loop(scenario, policy, prompt, args.max_steps, progress=False)
    return _episode_row(rep, time.perf_counter() - t0, policy.name)
