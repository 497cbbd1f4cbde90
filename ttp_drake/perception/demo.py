"""A prompt from a demonstration: a recorded session file, or a sequence of snapshots.

A *snapshot* is what perception saw at one high-level step of a person's loading (the
paper records cloud sequences of a person loading and cuts them by hand into pick-and-place
segments, docs/paper.md §4): the dishes seen (category, pose, work area) and the dishwasher's
state. Between two consecutive snapshots exactly one thing happened, and it is inferred:
- the door or a rack changed: a toggle;
- a dish left the counter and one of its category appeared in a pulled-out rack: a place,
  on the candidate nearest where it was seen;
- a dish left the counter and appeared nowhere (or in the sink): a drop in the sink.
Dishes are matched between snapshots by category and nearest position. Dishes in a pushed-in
rack are not seen, so the demonstration keeps track of what it placed there.

The result is the same `Prompt` that `learning.policy.prompt_from_steps` makes from a session,
built from task-domain states through the rules, so an impossible demonstration (a dish
placed in a closed rack) is an error naming the file and the snapshot.

File format (JSON, written by `save_snapshots`):
  {"format": "ttp-drake/snapshots", "version": 1, "snapshots": [
     {"door_open": false, "rack_out": {"top": false, "bottom": false},
      "dishes": [{"category": "cup", "pose_W": [x, y, z, qw, qx, qy, qz], "area": "counter"}]}]}
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ttp_drake.errors import UserError, field_error
from ttp_drake.io import read_json, write_json_atomic
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES
from ttp_drake.task.layout import RACKS
from ttp_drake.task.session import MAX_DISHES, MAX_RECORDED_STEPS
from ttp_drake.task.state import Action, Dish, InfeasibleAction, State
from ttp_drake.validate import pose7

FORMAT = "ttp-drake/snapshots"
VERSION = 1
MATCH_M = 0.03  # a counter dish that moved less than this is the same dish, not moved


@dataclass
class SeenDish:
    category: str
    pose_W: np.ndarray
    area: str  # counter, top, bottom, sink


@dataclass
class Snapshot:
    door_open: bool
    rack_out: dict
    dishes: list[SeenDish]


def snapshot_from_state(state: State) -> Snapshot:
    """What cameras would see of a task-domain state (dishes in pushed-in racks hidden)."""
    seen = []
    for d in state.dishes:
        if not d.visible or d.location == "sink":
            continue
        if d.location in RACKS and not state.rack_out[d.location]:
            continue
        seen.append(SeenDish(d.category, np.asarray(state.dish_pose_W(d), dtype=float), d.location))
    return Snapshot(state.door_open, dict(state.rack_out), seen)


def snapshot_from_perceived(perceived) -> Snapshot:
    """A snapshot from the Tokenizer's `observation` output (`observation.Perceived`)."""
    seen = []
    for od, det in zip(perceived.observation.dishes, perceived.detections):
        seen.append(SeenDish(od.category, np.asarray(od.pose_W, dtype=float), det.area))
    o = perceived.observation
    return Snapshot(o.door_open, dict(o.rack_out), seen)


def save_snapshots(path: str | Path, snapshots: list[Snapshot]) -> Path:
    return write_json_atomic(path, {"format": FORMAT, "version": VERSION, "snapshots": [
        {"door_open": s.door_open, "rack_out": dict(s.rack_out),
         "dishes": [{"category": d.category, "pose_W": [float(v) for v in d.pose_W], "area": d.area}
                    for d in s.dishes]} for s in snapshots]})


def load_snapshots(path: str | Path, min_count: int = 2) -> list[Snapshot]:
    path = Path(path)
    data = read_json(path, "snapshots")
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise field_error(path, "format", data.get("format") if isinstance(data, dict) else data,
                          f"not a snapshots file (expected {FORMAT!r})")
    if data.get("version") != VERSION:
        raise field_error(path, "version", data.get("version"), f"unsupported (this reads {VERSION})")
    snaps = data.get("snapshots")
    if not isinstance(snaps, list) or len(snaps) < min_count:
        shown = snaps if not isinstance(snaps, list) else f"{len(snaps)} entries"
        raise field_error(path, "snapshots", shown,
                          f"need a list of {min_count} or more snapshots")
    if len(snaps) > MAX_RECORDED_STEPS + 1:
        raise field_error(path, "snapshots", f"{len(snaps)} entries", f"at most {MAX_RECORDED_STEPS + 1}")
    out = []
    for i, s in enumerate(snaps):
        w = f"snapshots[{i}]"
        if not isinstance(s, dict):
            raise field_error(path, w, s, "expected an object")
        unknown = set(s) - {"door_open", "rack_out", "dishes"}
        if unknown:
            raise field_error(path, w, sorted(unknown), "unknown keys")
        if not isinstance(s.get("door_open"), bool):
            raise field_error(path, f"{w}.door_open", s.get("door_open"), "must be true or false")
        ro = s.get("rack_out")
        if not isinstance(ro, dict) or set(ro) != set(RACKS) or \
                not all(isinstance(v, bool) for v in ro.values()):
            raise field_error(path, f"{w}.rack_out", ro, "must be {top: bool, bottom: bool}")
        if not isinstance(s.get("dishes", []), list):
            raise field_error(path, f"{w}.dishes", s.get("dishes"), "must be a list of dishes")
        dishes = []
        if len(s.get("dishes", [])) > MAX_DISHES:
            raise field_error(path, f"{w}.dishes", f"{len(s['dishes'])} dishes", f"at most {MAX_DISHES}")
        for j, d in enumerate(s.get("dishes", [])):
            wd = f"{w}.dishes[{j}]"
            if not isinstance(d, dict) or d.get("category") not in CATEGORY_NAMES:
                raise field_error(path, f"{wd}.category", d.get("category") if isinstance(d, dict) else d,
                                  f"unknown category (known: {', '.join(CATEGORY_NAMES)})")
            pose = pose7(path, f"{wd}.pose_W", d.get("pose_W"))
            if d.get("area") not in ("counter", "top", "bottom", "sink"):
                raise field_error(path, f"{wd}.area", d.get("area"), "must be counter, top, bottom or sink")
            dishes.append(SeenDish(d["category"], np.asarray(pose, dtype=float), d["area"]))
        out.append(Snapshot(s["door_open"], dict(ro), dishes))
    return out


def _match(prev: list[tuple[int, SeenDish]], now: list[SeenDish]) -> tuple[list[int], list[SeenDish]]:
    """Counter dishes of `prev` (id, seen) not found again on the counter in `now`, and the
    dishes of `now` in racks or the sink that are new (greedy nearest, by category)."""
    now_counter = [d for d in now if d.area == "counter"]
    taken = set()
    gone = []
    for did, d in prev:
        best, best_d = None, MATCH_M
        for k, n in enumerate(now_counter):
            if k in taken or n.category != d.category:
                continue
            dist = float(np.linalg.norm(n.pose_W[:3] - d.pose_W[:3]))
            if dist < best_d:
                best, best_d = k, dist
        if best is None:
            gone.append(did)
        else:
            taken.add(best)
    return gone, [n for k, n in enumerate(now_counter) if k not in taken]


def steps_from_snapshots(snaps: list[Snapshot], where: str = "<snapshots>"
                         ) -> tuple[list[State], list[Action]]:
    """The task-domain states before each inferred action, and the actions.

    Dishes that appear on the counter between two snapshots (a demonstration in the dynamic
    setting: someone hands the person dishes) join the state after that step's action; a
    snapshot that shows no change (perception run twice) adds nothing."""
    first = snaps[0]
    dishes = [Dish(i, d.category, "counter", tuple(float(v) for v in d.pose_W))
              for i, d in enumerate(x for x in first.dishes if x.area == "counter")]
    state = State(dishes, first.door_open, dict(first.rack_out))
    states, actions = [], []
    for i in range(1, len(snaps)):
        s = snaps[i]
        w = f"{where}: snapshots[{i}]"
        a = None
        if s.door_open != state.door_open:
            a = Action("toggle", "door")
        else:
            for r in RACKS:
                if s.rack_out[r] != state.rack_out[r]:
                    a = Action("toggle", r)
                    break
        prev = [(d.id, SeenDish(d.category, np.asarray(d.pose_counter), "counter"))
                for d in state.counter_dishes()]
        gone, appeared = _match(prev, s.dishes)
        if a is not None and gone:
            raise UserError(f"{w}: the {'door' if a.target == 'door' else a.target + ' rack'} moved and "
                            f"{len(gone)} dish(es) left the counter since the last snapshot; a "
                            "demonstration step does one thing")
        if a is None and len(gone) > 1:
            raise UserError(f"{w}: {len(gone)} dishes left the counter since the last snapshot; "
                            "a demonstration step moves one")
        if a is None and gone:
            a = _place_of(state, state.dish(gone[0]), s)
        if a is not None:
            try:
                state.check(a)
            except InfeasibleAction as e:
                raise UserError(f"{w}: inferred '{a}' breaks the dishwasher's rules: {e}") from None
            states.append(state.copy())
            actions.append(a)
            state.apply(a)
        for n in appeared:
            state.dishes.append(Dish(len(state.dishes), n.category, "counter",
                                     tuple(float(v) for v in n.pose_W)))
    if not actions:
        raise UserError(f"{where}: snapshots: no step of a demonstration between the {len(snaps)} "
                        "snapshots (nothing changed)")
    return states, actions


def _place_of(state: State, dish: Dish, s: Snapshot) -> Action:
    """Where `dish` went: the dish of its category seen in a pulled-out rack farthest from
    those placed earlier (a new one), on the free candidate nearest where it was seen; the
    sink if every such dish is one placed earlier. Perception's poses are a few millimetres
    off, so the nearest candidate may overlap a neighbour by the clearance: the nearest free
    one is taken."""
    best, best_d = None, MATCH_M
    for seen in s.dishes:
        if seen.category != dish.category or seen.area not in RACKS or not state.rack_out[seen.area]:
            continue
        earlier = [state.dish_pose_W(d)[:2] for d in state.in_rack(seen.area) if d.category == dish.category]
        dist = min((float(np.linalg.norm(seen.pose_W[:2] - p)) for p in earlier), default=np.inf)
        if dist > best_d:
            best, best_d = seen, dist
    if best is not None:
        free = state.remaining_candidates(best.area, dish.category, moving=dish.id)
        if free:
            c = min(free, key=lambda f: _distance(f, best.pose_W))
            return Action("place", dish.id, best.area, c.index)
    return Action("sink", dish.id)


def _distance(c: layout.Candidate, p_W: np.ndarray) -> float:
    return float(np.hypot(*(layout.dish_in_rack_pose_W(c, True)[:2] - np.asarray(p_W)[:2])))


def load_prompt(path: str | Path):
    """A `task.policy.Prompt` from a session file or a snapshots file (told apart by their
    `format` field). Whatever cannot be used is one `UserError` line naming the file, the
    step and why."""
    from ttp_drake.task.policy import prompt_from_session, prompt_from_steps
    from ttp_drake.task.session import Session

    path = Path(path)
    data = read_json(path, "session or snapshots")
    if isinstance(data, dict) and data.get("format") == FORMAT:
        states, actions = steps_from_snapshots(load_snapshots(path), str(path))
        return prompt_from_steps(states, actions, where=str(path))
    return prompt_from_session(Session.load(path), str(path))
