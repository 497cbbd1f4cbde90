"""Closed-loop rollouts in the task domain: a policy's own actions change the state.

Any policy of `ttp_drake.task.policy` (learned, expert, random-feasible) is driven the same
way, many episodes at once with one batched `act` call per step. An infeasible action ends
its episode as a failure, reported in the trace, never repaired; so does running out of steps.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ttp_drake.task import metrics as M
from ttp_drake.task.episode import Episode
from ttp_drake.task.policy import History, Prompt
from ttp_drake.task.state import Action, InfeasibleAction, State


@dataclass
class EpisodeResult:
    trace: M.Trace
    actions: list[Action] = field(default_factory=list)
    invalid: bool = False


def rollout_batch(policy, prompts: Sequence[Prompt], initials: Sequence[State], setting: str,
                  appear_seeds: Sequence[int]) -> list[EpisodeResult]:
    """Roll a policy out closed loop in many episodes at once; one `act` call per step."""
    eps = [Episode.start(s, setting, np.random.default_rng(seed)) for s, seed in zip(initials, appear_seeds)]
    res = [EpisodeResult(M.Trace()) for _ in eps]
    before: list[State | None] = [None] * len(eps)  # each episode's state before its last action
    active = list(range(len(eps)))
    while active:
        still = []
        for i in active:
            if eps[i].done:
                continue
            if eps[i].out_of_steps:
                res[i].trace.failure = f"out of steps ({eps[i].max_steps})"
                continue
            still.append(i)
        active = still
        if not active:
            break
        decisions = policy.act([prompts[i] for i in active],
                               [History(eps[i].state, eps[i].steps, res[i].actions, before[i])
                                for i in active])
        for i, d in zip(active, decisions):
            ep, r = eps[i], res[i]
            symbol = M.action_symbol(ep.state, d.action)
            before[i] = ep.state.copy()
            try:
                ep.step(d.action)
            except InfeasibleAction as e:
                r.trace.failure = f"invalid action at step {ep.steps}: {d.action}: {e}"
                r.invalid = True
                continue
            r.trace.symbols.append(symbol)
            r.actions.append(d.action)
        active = [i for i in active if res[i].trace.failure is None]
    for e, r in zip(eps, res):
        r.trace.final_state = e.state
    return res
