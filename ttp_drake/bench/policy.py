"""Learned-planner latency: ms per decision (pick + place) with a 30-step prompt, one core."""

from __future__ import annotations

import time

from ttp_drake.cli_types import COUNT, THREADS, int_in
from ttp_drake.resources import TTP_CHECKPOINT


def add_arguments(p) -> None:
    p.add_argument("--checkpoint", default=str(TTP_CHECKPOINT), help="checkpoint directory")
    p.add_argument("--prompt-steps", type=int_in(1, 1000), default=30,
                   help="steps of the prompt demonstration")
    p.add_argument("--decisions", type=COUNT, default=200, help="decisions to time")
    p.add_argument("--threads", type=THREADS, default=1, help="torch threads")


def run(args) -> dict:
    import numpy as np
    import torch

    from ttp_drake.learning.evaluate import LearnedPolicy
    from ttp_drake.task import preferences
    from ttp_drake.task.policy import History, Prompt, prompt_from_steps
    from ttp_drake.task.scenes import random_scene
    from ttp_drake.task.session import record_expert

    torch.set_num_threads(args.threads)
    pol = LearnedPolicy.load(args.checkpoint)
    rng = np.random.default_rng(0)
    pref = preferences.unseen_test()[0]
    demo = None
    # The first demonstration with enough steps: the dynamic setting (dishes appearing one per
    # step) makes long ones, ~40 steps for 14 dishes. At most 18 dishes: the workcell's counter
    # holds 19 only sometimes.
    for _ in range(100):
        demo = record_expert(random_scene(rng, int(rng.integers(10, 19))), pref, "dynamic", rng)
        if len(demo.steps) >= args.prompt_steps:
            break
    else:
        raise RuntimeError(f"no demonstration with {args.prompt_steps} steps found")
    steps = demo.steps[: args.prompt_steps]
    prompt = prompt_from_steps([s.state for s in steps], [s.action for s in steps], pref)
    situation = record_expert(random_scene(rng, 12), pref, "full", rng)
    # Each decision with the scene its last action was decided in, as an episode plays them.
    states = [History(s.state, t, before_last=situation.steps[t - 1].state if t else None)
              for t, s in enumerate(situation.steps)]

    def one(i: int, fresh_prompt: bool) -> float:
        p = Prompt(prompt.steps, prompt.preference) if fresh_prompt else prompt
        t0 = time.perf_counter()
        pol.act([p], [states[i % len(states)]])
        return time.perf_counter() - t0

    for i in range(10):
        one(i, False)
    cached = [one(i, False) for i in range(args.decisions)]
    fresh = [one(i, True) for i in range(max(20, args.decisions // 4))]
    n_place = sum(s.action.kind != "toggle" for s in situation.steps)
    return {
        "ms_per_decision": 1000 * float(np.median(cached)),
        "ms_per_decision_p90": 1000 * float(np.percentile(cached, 90)),
        "ms_per_decision_with_prompt_encoding": 1000 * float(np.median(fresh)),
        "prompt_steps": len(prompt.steps),
        "prompt_tokens": sum(1 + (s.place is not None) for s in prompt.steps),
        "decisions_timed": len(cached),
        "share_of_decisions_with_a_place": n_place / len(situation.steps),
        "threads": args.threads,
        "parameters": sum(p.numel() for p in pol.model.parameters()),
        "checkpoint": args.checkpoint,
    }
