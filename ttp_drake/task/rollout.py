"""Closed-loop rollouts in the task domain: a policy's own actions change the state.

A policy is anything with `act(episode) -> Action | None` (None: it believes it is done).
An infeasible action ends the episode as a failure, reported in the trace, never fixed.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ttp_drake.task.episode import Episode
from ttp_drake.task.expert import expert_action
from ttp_drake.task.metrics import Trace, action_symbol
from ttp_drake.task.preferences import Preference
from ttp_drake.task.state import Action, InfeasibleAction, State


class Policy(Protocol):
    def act(self, episode: Episode) -> Action | None: ...


class ExpertPolicy:
    """The scripted expert as a policy: the upper bound."""

    def __init__(self, pref: Preference):
        self.pref = pref

    def act(self, episode: Episode) -> Action | None:
        return expert_action(episode.state, self.pref)


class RandomFeasiblePolicy:
    """Uniformly random among the feasible actions: the lower bound."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def act(self, episode: Episode) -> Action | None:
        if episode.done:
            return None
        options = episode.state.feasible_actions()
        return options[self.rng.integers(len(options))]


def rollout(policy: Policy, initial: State, setting: str, rng: np.random.Generator) -> Trace:
    """Run `policy` from `initial` until done, out of steps, or an infeasible action.

    `rng` draws the dynamic setting's order of appearance; pass equal generators to give the
    expert and a policy the same episode.
    """
    ep = Episode.start(initial, setting, rng)
    trace = Trace()
    while not ep.done:
        if ep.out_of_steps:
            trace.failure = f"out of steps ({ep.max_steps})"
            break
        a = policy.act(ep)
        if a is None:
            trace.failure = "stopped with the episode unfinished"
            break
        symbol = action_symbol(ep.state, a) if a.kind == "toggle" or _known(ep.state, a) else "?"
        try:
            ep.step(a)
        except InfeasibleAction as e:
            trace.failure = f"invalid action at step {ep.steps}: {a}: {e}"
            break
        trace.symbols.append(symbol)
    trace.final_state = ep.state
    return trace


def _known(state: State, a: Action) -> bool:
    return any(d.id == a.target for d in state.dishes)
