"""The policy interface every planner implements: `act(prompts, histories) -> decisions`.

Torch-free on purpose: the expert and the random-feasible bounds implement it too, and the
rollout code drives all of them the same way.

A decision step is a pick over the pick tokens of the current observation (a counter dish,
or the door / top rack / bottom rack, which toggles it), then, if a dish was picked, a place
over the place tokens (free candidates in pulled-out racks, then the sink). A policy
returns a `Decision` holding the task-domain action, the chosen token indices and the
probabilities it gave every token. It never repairs its own choice: choosing a toggle the
rules forbid is returned as is, and the rollout reports the episode as failed. A learned
policy does keep to one rule of its own: it never toggles a part straight back to the scene it
saw before its last action (`returning_toggles`), and its `Decision.pick_probs` are those it
chose from.

Batched: `act` takes a list of prompts and a list of histories of the same length (one
episode each) and returns one decision per episode.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from ttp_drake.errors import UserError
from ttp_drake.task.preferences import Preference
from ttp_drake.task.state import TOGGLE_TARGETS, Action, InfeasibleAction, State
from ttp_drake.task.tokens import (
    Tokens,
    action_pick_ref,
    observe,
    pick_tokens,
    place_options,
    place_tokens,
)

if TYPE_CHECKING:
    from ttp_drake.task.session import Session


@dataclass
class DemoStep:
    """One decision step of a demonstration: the pick tokens and the chosen index, and for a
    dish, the place tokens and the chosen index (None for a toggle)."""

    pick: Tokens
    pick_index: int
    place: Tokens | None = None
    place_index: int | None = None


@dataclass
class Prompt:
    """One demonstration of a preference. `preference` is the ground truth, for the bounds
    (expert) and the one-hot GNN baseline only; the TTP model reads `steps` alone."""

    steps: list[DemoStep]
    preference: Preference | None = None


@dataclass
class History:
    """One episode so far: the current task-domain state, the timestep (decisions taken), the
    actions taken and, where it is kept, the state before the last action. Learned policies
    read the state only through `tokens.observe`."""

    state: State
    timestep: int = 0
    actions: list[Action] = field(default_factory=list)
    before_last: State | None = None


def arrangement(state: State, leave_out: str | None = None) -> tuple:
    """What actions change, without the poses: the door, the racks, and where each visible
    dish is, by category (dishes of one category are interchangeable). Dishes in a pushed-in
    rack, which the cameras do not see, and in the rack `leave_out` are not counted."""
    dishes = sorted((d.category, d.location, -1 if d.candidate is None else d.candidate)
                    for d in state.dishes
                    if d.visible and state.rack_out.get(d.location, True) and d.location != leave_out)
    return state.door_open, tuple(sorted(state.rack_out.items())), tuple(dishes)


def returning_toggles(h: History) -> set[str]:
    """The parts whose toggle would put the scene back as it was before the last action (a
    rack pushed in and pulled straight out again, nothing placed or come into view between).
    A policy that decides on the state alone would then face the decision it took there
    again and take it again: a loop (the shipped TTP made up to 17 toggles in one episode that undid
    the one before, prompted by one of the authors' partial-visibility sessions; docs/prompts.md).
    A rack's own dishes are not compared: a rack pushed in hides them from the cameras, and
    toggling it moves none of them."""
    if h.before_last is None:
        return set()
    out = set()
    for part in TOGGLE_TARGETS:
        s = h.state.copy()
        try:
            s.apply(Action("toggle", part))
        except InfeasibleAction:
            continue
        rack = part if part in s.rack_out else None
        if arrangement(s, rack) == arrangement(h.before_last, rack):
            out.add(part)
    return out


def without_refs(probs: np.ndarray, tokens: Tokens, refs: set) -> np.ndarray:
    """`probs` over `tokens` with the tokens of `refs` at zero, the rest renormalised; as it
    was if nothing else is left to choose."""
    drop = np.array([r in refs for r in tokens.refs[: len(probs)]], bool)
    rest = float(probs[~drop].sum())
    if not drop.any() or rest <= 0.0:
        return probs
    out = np.where(drop, 0.0, probs)
    return out / rest


@dataclass
class Decision:
    action: Action
    pick: Tokens
    pick_index: int
    pick_probs: np.ndarray  # (len(pick),), zero where not choosable
    place: Tokens | None = None
    place_index: int | None = None
    place_probs: np.ndarray | None = None


class Policy(Protocol):
    name: str

    def act(self, prompts: Sequence[Prompt], histories: Sequence[History]) -> list[Decision]:
        ...


def demo_step(state: State, action: Action, timestep: int) -> DemoStep:
    """Tokens of one recorded decision and the indices the action chose.

    Raises `InfeasibleAction` with the reason if the rules forbid the action in `state`, or if
    it picks something the cameras cannot see; every action the rules allow has its tokens
    (the place options are the rules' own: `tokens.place_options`)."""
    state.check(action)
    pt = pick_tokens(observe(state), timestep)
    ref = action_pick_ref(action)
    if ref not in pt.refs:
        raise InfeasibleAction(f"it picks {ref!r}, which the cameras do not see")
    pi = pt.refs.index(ref)
    if action.kind == "toggle":
        return DemoStep(pt, pi)
    opts = place_options(state, int(action.target))
    cat = state.dish(int(action.target)).category
    qt = place_tokens(cat, opts, timestep)
    matches = [i for i, (a, _pose) in enumerate(opts) if a == action]
    if not matches:  # place_options and State.check disagree: a bug, not a user's mistake
        raise RuntimeError(f"action {action} is allowed by the rules but not among the place options")
    return DemoStep(pt, pi, qt, matches[0])


def prompt_from_steps(states: Sequence[State], actions: Sequence[Action],
                      preference: Preference | None = None, where: str = "<demonstration>") -> Prompt:
    """A prompt from a recorded demonstration (states before each action, and the actions).

    A step that cannot be used is a `UserError` naming `where`, the step and why."""
    steps = []
    for t, (s, a) in enumerate(zip(states, actions)):
        try:
            steps.append(demo_step(s, a, t))
        except InfeasibleAction as e:
            raise UserError(f"{where}: steps[{t}]: {a}: cannot be a prompt step: {e}") from None
    return Prompt(steps, preference)


def prompt_from_session(session: Session, where: str = "<session>") -> Prompt:
    """The prompt a recorded session demonstrates (with its preference, for the bounds)."""
    return prompt_from_steps([st.state for st in session.steps], session.actions, session.preference, where)


def place_choices(state: State, dish_id: int, timestep: int) -> tuple[Tokens, list[Action]]:
    """Place tokens for a picked dish and the action each token stands for."""
    opts = place_options(state, dish_id)
    return place_tokens(state.dish(dish_id).category, opts, timestep), [a for a, _p in opts]


class ExpertPolicy:
    """The scripted expert as a policy (the upper bound): reads the state and the prompt's
    ground-truth preference. Probabilities are one-hot."""

    name = "expert"

    def act(self, prompts: Sequence[Prompt], histories: Sequence[History]) -> list[Decision]:
        from ttp_drake.task.expert import expert_action

        out = []
        for p, h in zip(prompts, histories):
            if p.preference is None:
                raise ValueError("the expert policy needs the prompt's preference")
            a = expert_action(h.state, p.preference)
            if a is None:
                raise RuntimeError("the expert has no action in an unfinished episode")
            out.append(_decision_of(h, a, lambda n, i: _onehot(n, i)))
        return out


class RandomFeasiblePolicy:
    """Uniformly random among the feasible actions (the lower bound): a random choosable
    pick token whose action the rules allow, then a random place token."""

    name = "random"

    def __init__(self, seed: int = 0):
        self.rng = np.random.default_rng(seed)

    def act(self, prompts: Sequence[Prompt], histories: Sequence[History]) -> list[Decision]:
        out = []
        for h in histories:
            pt = pick_tokens(observe(h.state), h.timestep)
            ok = []
            for i, ref in enumerate(pt.refs):
                if not pt.pickable[i]:
                    continue
                if isinstance(ref, str):
                    try:
                        h.state.check(Action("toggle", ref))
                    except InfeasibleAction:
                        continue
                ok.append(i)
            pi = int(self.rng.choice(ok))
            probs = np.zeros(len(pt))
            probs[ok] = 1.0 / len(ok)
            ref = pt.refs[pi]
            if isinstance(ref, str):
                out.append(Decision(Action("toggle", ref), pt, pi, probs))
                continue
            qt, acts = place_choices(h.state, int(ref), h.timestep)
            qi = int(self.rng.integers(len(acts)))
            qprobs = np.zeros(len(qt))
            qprobs[: len(acts)] = 1.0 / len(acts)
            out.append(Decision(acts[qi], pt, pi, probs, qt, qi, qprobs))
        return out


def _onehot(n: int, i: int) -> np.ndarray:
    v = np.zeros(n)
    v[i] = 1.0
    return v


def _decision_of(h: History, a: Action, probs_fn) -> Decision:
    pt = pick_tokens(observe(h.state), h.timestep)
    pi = pt.refs.index(action_pick_ref(a))
    if a.kind == "toggle":
        return Decision(a, pt, pi, probs_fn(len(pt), pi))
    qt, acts = place_choices(h.state, int(a.target), h.timestep)
    qi = acts.index(a)
    return Decision(a, pt, pi, probs_fn(len(pt), pi), qt, qi, probs_fn(len(qt), qi))
