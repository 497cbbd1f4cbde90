"""One closed-loop episode in physics: cameras -> TTP -> arm, how far it loads the dishwasher.

The default scenario and prompt (what `make demo` runs) or any others; the policy is the
shipped TTP (or the scripted expert, `--policy expert`, the planner's upper bound). Reports
the actions the arm carried out, where every dish ended (ground truth), the placement error
of the dishes set down in a rack, the failure that ended the episode, and the wall and
simulated time.
"""

from __future__ import annotations

import time


def add_arguments(p) -> None:
    from ttp_drake.commands.demo import DEFAULT_CHECKPOINT, DEFAULT_PROMPT

    p.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    p.add_argument("--scenario-name", default="default", metavar="NAME")
    p.add_argument("--prompt", default=str(DEFAULT_PROMPT), metavar="FILE")
    p.add_argument("--checkpoint", default=str(DEFAULT_CHECKPOINT), metavar="DIR")
    p.add_argument("--policy", choices=("ttp", "expert"), default="ttp")
    p.add_argument("--max-steps", type=int, default=40, metavar="N")


def run(args) -> dict:
    import numpy as np

    from ttp_drake.closed_loop import run_closed_loop
    from ttp_drake.commands.demo import make_policy
    from ttp_drake.perception.demo import load_prompt
    from ttp_drake.scenario import load_scenario

    prompt = load_prompt(args.prompt)
    policy = make_policy(args.policy, args.checkpoint, prompt, args.prompt)
    scenario = load_scenario(args.scenario, args.scenario_name)
    t0 = time.perf_counter()
    rep = run_closed_loop(scenario, policy, prompt, args.max_steps, progress=False)
    wall = time.perf_counter() - t0
    errors = [s.error_m for s in rep.steps if s.ok and s.error_m is not None]
    out = {"policy": policy.name, "dishes": len(rep.where), **rep.summary(),
           "dishes_in_racks": sum(w in ("top", "bottom") for w in rep.where.values()),
           "dishes_in_sink": sum(w == "sink" for w in rep.where.values()),
           "dishes_left_on_counter": sum(w == "counter" for w in rep.where.values()),
           "missed_attempts": sum(not s.ok for s in rep.steps),
           "median_place_error_m": float(np.median(errors)) if errors else float("nan"),
           "wall_s": wall, "realtime_factor": rep.sim_time_s / wall,
           "steps": [vars(s) for s in rep.steps]}
    out.pop("dishes_where")
    return out
