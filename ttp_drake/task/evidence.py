"""What a demonstration shows of its preference, and the preferences consistent with it.

A preference (docs/paper.md §1) is the rack loaded first and the *ordered* categories of each
rack, so the order within a rack is part of it, not the demonstrator's free choice. But a
demonstration shows that order only where the demonstrator had a choice: a dish of category
`a` placed in a rack while a dish of `b` waited on the counter (visible), `b` going to the
same rack later, shows "`a` before `b`". A category that was not on the counter at that moment
(the dynamic setting hands dishes over one at a time), that the demonstration never has
(6-dish prompts), or that it only drops in the sink (a rack the person called full) has no
shown order, and for small bowls and small plates no shown rack either.

`shown` reads that evidence from the recorded states and actions; `admits` says whether a
preference agrees with it. Both demonstrators of this package (`task.expert`, the person of
`task.demonstrations`) take, at every state, the first waiting category in their preference's
order, so their own preference always agrees with what they show. A person may contradict
themselves (the authors' `full_visibility/sess_1` places small plates both before and after
trays): an order shown both ways is not shown.

The evaluation's `consistent_inverse_edit_distance` (`ttp_drake.learning.evaluate`) scores a
policy against the closest expert plan among all preferences of the Table 1 space that agree
with the prompt; the paper's inverse edit distance scores it against the one preference the
prompt was recorded with, which a planner cannot tell apart from the others.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ttp_drake.task.metrics import action_symbol
from ttp_drake.task.preferences import Preference
from ttp_drake.task.session import record_expert
from ttp_drake.task.state import Action, State


@dataclass(frozen=True)
class Evidence:
    """What one demonstration shows: the rack of every category it placed in one rack only,
    the within-rack orders it showed one way only, and the first rack if it showed one."""

    racks: tuple[tuple[str, str], ...]  # (category, rack)
    before: frozenset[tuple[str, str]]  # (a, b): a before b in their (common) rack
    first_rack: str | None


def _one_way(pairs: set[tuple[str, str]]) -> frozenset[tuple[str, str]]:
    return frozenset((a, b) for a, b in pairs if (b, a) not in pairs)


def shown(states: Sequence[State], actions: Sequence[Action]) -> Evidence:
    """The evidence of the demonstration that took `actions[i]` in `states[i]`."""
    placed: list[tuple[int, str, str, set[str]]] = []  # step, category, rack, categories waiting
    for i, (s, a) in enumerate(zip(states, actions)):
        if a.kind == "place":
            cat = s.dish(int(a.target)).category
            placed.append((i, cat, a.rack, {d.category for d in s.counter_dishes()} - {cat}))
    racks_of: dict[str, set[str]] = {}
    for _i, cat, rack, _w in placed:
        racks_of.setdefault(cat, set()).add(rack)
    pairs: set[tuple[str, str]] = set()
    firsts: set[str] = set()
    for k, (_i, cat, rack, waiting) in enumerate(placed):
        later = {(c, r) for _j, c, r, _w in placed[k + 1:]}
        for other in waiting:
            if (other, rack) in later:
                pairs.add((cat, other))
            if any((other, r) in later for r in ("top", "bottom") if r != rack):
                firsts.add(rack)
    racks = tuple(sorted((c, next(iter(rs))) for c, rs in racks_of.items() if len(rs) == 1))
    return Evidence(racks, _one_way(pairs), next(iter(firsts)) if len(firsts) == 1 else None)


def admits(ev: Evidence, pref: Preference) -> bool:
    """Whether `pref` agrees with everything the demonstration shows."""
    if ev.first_rack is not None and pref.first_rack != ev.first_rack:
        return False
    if any(pref.rack_of(c) != r for c, r in ev.racks):
        return False
    for a, b in ev.before:
        rack = pref.rack_of(a)
        if rack is None or pref.rack_of(b) != rack:
            continue  # the rack check above already refused a shown rack; an unshown one is free
        order = pref.order(rack)
        if order.index(a) > order.index(b):
            return False
    return True


def consistent(ev: Evidence, space: Iterable[Preference]) -> list[Preference]:
    """The preferences of `space` that agree with the evidence."""
    return [p for p in space if admits(ev, p)]


def situation_key(pref: Preference, categories: set[str]) -> tuple:
    """What of `pref` the expert's plan on a scene of `categories` depends on: two preferences
    with the same key give the same plan there."""
    top = tuple(c for c in pref.top if c in categories)
    bottom = tuple(c for c in pref.bottom if c in categories)
    return (pref.first_rack if top and bottom else None, top, bottom)


def consistent_plans(ev: Evidence, situation: State, setting: str, appear_seed: int,
                     recorded: Preference, space: Iterable[Preference]) -> tuple[int, list[list[str]]]:
    """The number of preferences of `space` that agree with the evidence, and the expert's plans
    (edit-distance symbols) for them on `situation` (`setting`, the order of appearance drawn
    from `appear_seed`), one per distinct plan. Where none agrees (the demonstration
    contradicts the space, e.g. a cup in the bottom rack), the recorded preference's plan."""
    prefs = consistent(ev, space)
    cats = {d.category for d in situation.dishes}
    by_key = {situation_key(p, cats): p for p in (prefs or [recorded])}
    plans = []
    for p in by_key.values():
        s = record_expert(situation, p, setting, np.random.default_rng(appear_seed))
        plans.append([action_symbol(st.state, st.action) for st in s.steps])
    return len(prefs), plans
