"""`ttp-drake demo`: the main job, end to end with what the project has.

The expert demonstrates a preference once (the prompt) in one scene; a policy then loads a
different scene; the summary shows what went where, the metrics against the expert, and
where the session files were written.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser("demo", help="the main job: load a dishwasher from a one-shot prompt",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--out", default="out/demo", metavar="DIR", help="where files go")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--preference", default=None, metavar="NAME",
                   help="canonical preference name (default: the first unseen-test preference)")
    p.set_defaults(run=run)


def run(args) -> int:
    import numpy as np

    from ttp_drake.task import preferences
    from ttp_drake.task.generate import make_session
    from ttp_drake.task.metrics import episode_metrics
    from ttp_drake.task.rollout import ExpertPolicy, rollout
    from ttp_drake.task.scenes import random_scene

    out = Path(args.out)
    pref = preferences.by_name(args.preference) if args.preference else preferences.unseen_test()[0]
    prompt = make_session(pref, 0, "full", args.seed)
    prompt_path = prompt.save(out / "prompt.json")
    rng = np.random.default_rng(args.seed + 1)
    scene = random_scene(rng, 10)
    expert = rollout(ExpertPolicy(pref), scene, "full", np.random.default_rng(args.seed))
    policy_name, policy = "expert", ExpertPolicy(pref)
    trace = rollout(policy, scene, "full", np.random.default_rng(args.seed))
    m = episode_metrics(pref, expert, trace)
    final = trace.final_state
    print(f"preference  {pref.name}: first {pref.first_rack}; top {list(pref.top)}; "
          f"bottom {list(pref.bottom)}")
    print(f"prompt      {len(prompt.steps)} actions in a scene of {len(prompt.initial_state.dishes)} dishes")
    print(f"situation   {len(scene.dishes)} dishes, loaded by the {policy_name} in "
          f"{trace.num_actions} actions ({'done' if trace.failure is None else trace.failure})")
    for where in ("top", "bottom", "sink"):
        cats = sorted(d.category for d in final.dishes if d.location == where)
        print(f"  {where:7s} {len(cats):2d}: {', '.join(cats)}")
    print("metrics     " + ", ".join(f"{k} {v:.3f}" for k, v in m.items()))
    print(f"files       prompt session: {prompt_path}")
    return 0 if trace.failure is None else 1
