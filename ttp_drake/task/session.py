"""Session records: one episode as versioned JSON (preference, initial scene, every action
with the state before it, the final state).

Loading validates every field, and replays the actions through the dishwasher's rules: a
recorded action that the rules forbid, or a recorded state the actions cannot produce, is
an error naming the file and the field. Dishes may become visible between steps (the
dynamic setting); nothing else may change but what the action does. Files are written
atomically (temporary file, then rename).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ttp_drake.errors import UserError, field_error, short
from ttp_drake.io import read_json, write_json_atomic
from ttp_drake.task import layout
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.categories import CATEGORY_NAMES
from ttp_drake.task.episode import MAX_STEPS, Episode
from ttp_drake.task.expert import expert_action
from ttp_drake.task.preferences import Preference
from ttp_drake.task.state import Action, Dish, InfeasibleAction, State
from ttp_drake.validate import integer_in, pose7

FORMAT = "ttp-drake/session"
VERSION = 1
# Bounds on a record (the scenes have 6-18 dishes, the episodes 35-50 steps at most): a
# larger one is not a session, and would take long to replay.
MAX_DISHES = 64
MAX_RECORDED_STEPS = 1000


@dataclass
class Step:
    state: State  # before the action
    action: Action


@dataclass
class Session:
    setting: str
    preference: Preference
    initial_state: State
    steps: list[Step] = field(default_factory=list)
    final_state: State | None = None
    seed: int | None = None
    source: str = "expert"
    dish_names: dict[int, str] = field(default_factory=dict)  # original object names, if imported

    @property
    def actions(self) -> list[Action]:
        return [s.action for s in self.steps]

    def to_json(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "setting": self.setting,
            "source": self.source,
            "seed": self.seed,
            "preference": self.preference.to_json(),
            "initial_state": self.initial_state.to_json(),
            "steps": [{"state": s.state.to_json(), "action": s.action.to_json()} for s in self.steps],
            "final_state": (self.final_state or self.initial_state).to_json(),
            "dish_names": {str(k): v for k, v in self.dish_names.items()},
        }

    def save(self, path: str | Path) -> Path:
        return write_json_atomic(path, self.to_json())

    @staticmethod
    def load(path: str | Path) -> Session:
        return from_json(read_json(path, "session"), str(path))


def _require(d: dict, key: str, types, where: str):
    if not isinstance(d, dict):
        raise UserError(f"{where}: expected an object, got {short(d)}")
    if key not in d:
        raise UserError(f"{where}: missing field {short(key)}")
    v = d[key]
    if not isinstance(v, types) or (isinstance(v, bool) and bool not in np.atleast_1d(types)):
        raise field_error(where, key, v, f"expected {getattr(types, '__name__', types)}")
    return v


def _state_from_json(d: object, where: str) -> State:
    if not isinstance(d, dict):
        raise UserError(f"{where}: expected a state object, got {short(d)}")
    door = _require(d, "door_open", bool, where)
    rack_out = _require(d, "rack_out", dict, where)
    for r in ("top", "bottom"):
        v = _require(rack_out, r, bool, f"{where}.rack_out")
        rack_out[r] = v
    dishes = []
    listed = _require(d, "dishes", list, where)
    if len(listed) > MAX_DISHES:
        raise field_error(where, "dishes", f"{len(listed)} dishes", f"at most {MAX_DISHES}")
    for i, dd in enumerate(listed):
        w = f"{where}.dishes[{i}]"
        cat = _require(dd, "category", str, w)
        if cat not in CATEGORY_NAMES:
            known = ", ".join(CATEGORY_NAMES)
            raise field_error(w, "category", cat, f"unknown category (known: {known})")
        loc = _require(dd, "location", str, w)
        if loc not in ("counter", "top", "bottom", "sink"):
            raise field_error(w, "location", loc, "must be counter, top, bottom or sink")
        pose = pose7(w, "pose_counter", _require(dd, "pose_counter", list, w))
        cand = dd.get("candidate")
        if loc in ("top", "bottom"):
            n = len(layout.candidates(loc, cat))
            if isinstance(cand, bool) or not isinstance(cand, int) or not 0 <= cand < n:
                raise field_error(w, "candidate", cand,
                                  f"a {cat} in the {loc} rack needs its candidate index, 0..{n - 1}")
        elif cand is not None:
            raise field_error(w, "candidate", cand, f"must be null for a dish on the {loc}")
        dishes.append(
            Dish(
                id=_require(dd, "id", int, w),
                category=cat,
                location=loc,
                pose_counter=pose,
                candidate=cand,
                visible=_require(dd, "visible", bool, w),
            )
        )
    ids = [d.id for d in dishes]
    if len(set(ids)) != len(ids):
        raise field_error(where, "dishes", ids, "dish ids must be unique")
    return State(dishes=dishes, door_open=door,
                 rack_out={"top": rack_out["top"], "bottom": rack_out["bottom"]})


def _action_from_json(d: object, where: str) -> Action:
    kind = _require(d, "kind", str, where)
    if kind == "toggle":
        t = _require(d, "target", str, where)
        if t not in ("door", "top", "bottom"):
            raise field_error(where, "target", t, "toggle target must be door, top or bottom")
        return Action("toggle", t)
    if kind == "sink":
        return Action("sink", _require(d, "target", int, where))
    if kind == "place":
        rack = _require(d, "rack", str, where)
        if rack not in ("top", "bottom"):
            raise field_error(where, "rack", rack, "must be top or bottom")
        return Action("place", _require(d, "target", int, where), rack, _require(d, "candidate", int, where))
    raise field_error(where, "kind", kind, "must be toggle, place or sink")


def _same_but_appearances(replayed: State, recorded: State) -> bool:
    """True if `recorded` equals `replayed` except for dishes that became visible."""
    a, b = replayed.to_json(), recorded.to_json()
    if a["door_open"] != b["door_open"] or a["rack_out"] != b["rack_out"]:
        return False
    if len(a["dishes"]) != len(b["dishes"]):
        return False
    for da, db in zip(a["dishes"], b["dishes"]):
        if {**da, "visible": True} != {**db, "visible": True} or (da["visible"] and not db["visible"]):
            return False
    return True


def from_json(data: object, where: str = "<session>") -> Session:
    fmt = _require(data, "format", str, where)
    if fmt != FORMAT:
        raise field_error(where, "format", fmt, f"not a session file (expected {FORMAT!r})")
    version = _require(data, "version", int, where)
    if version != VERSION:
        raise field_error(where, "version", version, f"unsupported version (this reads {VERSION})")
    setting = _require(data, "setting", str, where)
    if setting not in MAX_STEPS:
        raise field_error(where, "setting", setting, "must be full or dynamic")
    pref = prefs_mod.from_dict(_require(data, "preference", dict, where), f"{where}: preference")
    initial = _state_from_json(data.get("initial_state"), f"{where}: initial_state")
    steps = []
    recorded = _require(data, "steps", list, where)
    if len(recorded) > MAX_RECORDED_STEPS:
        raise field_error(where, "steps", f"{len(recorded)} steps", f"at most {MAX_RECORDED_STEPS}")
    for i, s in enumerate(recorded):
        w = f"{where}: steps[{i}]"
        steps.append(Step(_state_from_json(_require(s, "state", dict, w), f"{w}.state"),
                          _action_from_json(_require(s, "action", dict, w), f"{w}.action")))
    final = _state_from_json(data.get("final_state"), f"{where}: final_state")
    seed = data.get("seed")
    if seed is not None:
        integer_in(where, "seed", seed, 0, 2**63 - 1)
    source = data.get("source", "")
    if not isinstance(source, str):
        raise field_error(where, "source", source, "must be a string")
    names = data.get("dish_names") or {}
    ids = {d.id for d in initial.dishes}
    if not isinstance(names, dict) or not all(
            isinstance(v, str) and k.isdigit() and int(k) in ids for k, v in names.items()):
        raise field_error(where, "dish_names", names, "must map dish ids to names")
    names = {int(k): v for k, v in names.items()}
    session = Session(setting, pref, initial, steps, final, seed, source, names)
    _replay_check(session, where)
    return session


def _replay_check(session: Session, where: str) -> None:
    state = session.initial_state.copy()
    recorded = [s.state for s in session.steps] + [session.final_state]
    for i, (step, rec) in enumerate(zip(session.steps, recorded)):
        if not _same_but_appearances(state, rec):
            field = "steps[0].state" if i == 0 else f"steps[{i}].state"
            raise UserError(f"{where}: {field}: does not follow from the previous state and action")
        state = rec.copy()
        try:
            state.apply(step.action)
        except InfeasibleAction as e:
            raise field_error(where, f"steps[{i}].action", step.action.to_json(),
                              f"infeasible: {e}") from None
    if not _same_but_appearances(state, recorded[-1]):
        raise UserError(f"{where}: final_state: does not follow from the last action")


def record_policy(initial: State, pref: Preference, setting: str, rng: np.random.Generator,
                  act: Callable[[State], Action | None], seed: int | None = None,
                  source: str = "expert") -> Session:
    """Run a demonstrator (`act`: state -> next action, None when finished) on a scene and
    record every step. `rng` draws the order of appearance in `dynamic`. Raises if it leaves
    dishes behind."""
    ep = Episode.start(initial, setting, rng)
    session = Session(setting, pref, ep.state.copy(), seed=seed, source=source)
    while not ep.done:
        a = act(ep.state)
        if a is None or ep.out_of_steps:
            raise RuntimeError(f"{source} stopped after {ep.steps} steps with the episode unfinished")
        session.steps.append(Step(ep.state.copy(), a))
        ep.step(a)
    session.final_state = ep.state.copy()
    return session


def record_expert(initial: State, pref: Preference, setting: str, rng: np.random.Generator,
                  seed: int | None = None) -> Session:
    """Run the expert on a scene and record every step. Raises if it leaves dishes behind."""
    return record_policy(initial, pref, setting, rng, lambda s: expert_action(s, pref), seed)
