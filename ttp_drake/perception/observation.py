"""Detections + the dishwasher's state -> the task domain's `Observation` -> instance tokens.

The tokens come from `ttp_drake.task.tokens`, the very function the planner was trained on.
What perception adds:
- positions go through the real-to-sim map of their work area (the identity in simulation);
- a dish seen in a rack is put on the nearest placement candidate of its category (as the
  paper does for visible dishes already placed, docs/paper.md §4), so its token is the one the
  planner saw in training;
- what the task domain's `observe` hides is dropped here too: dishes in a pushed-in rack and
  in the sink; detections of unknown category are left out of the tokens (and reported);
- a task-domain `State` is rebuilt from the observation, so the placement candidates left
  free (`tokens.place_options`) follow the same rules as in training.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ttp_drake.perception.classify import UNKNOWN_CATEGORY
from ttp_drake.perception.objects import Detection
from ttp_drake.perception.real2sim import Real2SimMaps, identity_maps
from ttp_drake.task import layout
from ttp_drake.task.layout import RACKS
from ttp_drake.task.state import Dish, State
from ttp_drake.task.tokens import Observation, ObservedDish, Tokens, pick_tokens, place_options, place_tokens


@dataclass(frozen=True)
class DishwasherState:
    door_open: bool
    rack_out: dict
    rack_out_m: dict = field(default_factory=dict)  # each rack's measured slide, m


def dishwasher_state(q: np.ndarray) -> DishwasherState:
    """Joint positions (door hinge rad, top rack slide m, bottom rack slide m) -> flags: open
    or out past half of its travel."""
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.size != 3:
        raise ValueError(f"dishwasher state needs 3 joint positions (door, top, bottom), got {q.size}")
    return DishwasherState(
        door_open=bool(q[0] > 0.5 * layout.DISHWASHER.door_open_rad),
        rack_out={"top": bool(q[1] > 0.5 * layout.rack("top").travel_m),
                  "bottom": bool(q[2] > 0.5 * layout.rack("bottom").travel_m)},
        rack_out_m={"top": float(q[1]), "bottom": float(q[2])},
    )


def nearest_candidate(rack_name: str, category_name: str, p_W: np.ndarray) -> layout.Candidate:
    """The candidate of a category in a pulled-out rack nearest a world position (horizontal)."""
    best, best_d = None, np.inf
    for c in layout.candidates(rack_name, category_name):
        pose = layout.dish_in_rack_pose_W(c, True)
        d = float(np.hypot(*(pose[:2] - np.asarray(p_W)[:2])))
        if d < best_d:
            best, best_d = c, d
    return best


@dataclass
class Perceived:
    """An observation with its bookkeeping: for each observed dish the detection it came from."""

    observation: Observation
    detections: list[Detection]  # aligned with observation.dishes
    candidates: dict[int, int] = field(default_factory=dict)  # ref -> candidate index (rack dishes)
    left_out: list[tuple[Detection, str]] = field(default_factory=list)


def observation_from_detections(detections: list[Detection], dishwasher: DishwasherState,
                                maps: Real2SimMaps | None = None) -> Perceived:
    """What the planner may see of the detections (refs are indices into `detections`)."""
    maps = maps or identity_maps()
    dishes, used, cands, left = [], [], {}, []
    for i, d in enumerate(detections):
        if d.category == UNKNOWN_CATEGORY:
            left.append((d, f"unknown category: {d.reason}"))
            continue
        if d.area == "sink":
            left.append((d, "in the sink"))
            continue
        pose = maps.pose_to_sim(d.pose_W, d.area)
        if d.area in RACKS:
            if not dishwasher.rack_out[d.area]:
                left.append((d, f"in the {d.area} rack, which is pushed in"))
                continue
            # Candidates are where they are with the rack fully out; a rack short of that (a
            # placement nudged it in) carries its dishes with it, so the match is in the rack's
            # frame: it had snapped them to the candidate a row behind.
            travel = layout.rack(d.area).travel_m
            in_rack = np.asarray(pose, float).copy()
            in_rack[0] -= travel - dishwasher.rack_out_m.get(d.area, travel)
            c = nearest_candidate(d.area, d.category, in_rack)
            pose = layout.dish_in_rack_pose_W(c, True)
            cands[i] = c.index
        dishes.append(ObservedDish(i, d.category, pose, d.area == "counter"))
        used.append(d)
    obs = Observation(dishes, dishwasher.door_open, dict(dishwasher.rack_out))
    return Perceived(obs, used, cands, left)


MASK_RADIUS_M = 0.04  # a masked dish is the perceived counter dish of its category this close


@dataclass(frozen=True)
class DishMask:
    """A counter dish the arm could not move, by what perception sees of it (perception
    renumbers dishes at every look): its category and where it stands."""

    category: str
    xy_m: tuple[float, float]
    reason: str = ""

    def matches(self, od: ObservedDish) -> bool:
        return (od.on_counter and od.category == self.category
                and float(np.hypot(*(np.asarray(od.pose_W[:2]) - self.xy_m))) <= MASK_RADIUS_M)


MASK_FOLLOW_M = 0.12  # a masked dish no longer seen at its mask is the nearest of its category this close


def followed(p: Perceived, masks: list[DishMask]) -> list[DishMask]:
    """The masks moved to where their dishes are seen now. A masked dish is not picked again,
    but the fingers missing a neighbour push it: seen past MASK_RADIUS_M from its mask, it
    looked like a new dish and was tried again (two touching glasses, each pushed out of its
    mask by the misses on the other, 33 misses in one episode of the 10-dish benchmark). A
    mask with no dish of its category at it takes the nearest one within MASK_FOLLOW_M that
    no other mask holds; one with none stays where it is."""
    counter = [od for od in p.observation.dishes if od.on_counter]
    held = {id(od) for m in masks for od in counter if m.matches(od)}
    out = []
    for m in masks:
        def dist(od: ObservedDish, m=m) -> float:
            return float(np.hypot(*(np.asarray(od.pose_W[:2]) - m.xy_m)))

        free = [od for od in counter if od.category == m.category and id(od) not in held
                and dist(od) <= MASK_FOLLOW_M]
        if any(m.matches(od) for od in counter) or not free:
            out.append(m)
            continue
        od = min(free, key=dist)
        held.add(id(od))
        out.append(DishMask(m.category, (float(od.pose_W[0]), float(od.pose_W[1])), m.reason))
    return out


def without_masked(p: Perceived, masks: list[DishMask]) -> Perceived:
    """The observation less the masked counter dishes: the planner plans the others, as the
    original sessions' `feasiblePick` hides a dish the robot cannot pick."""
    if not masks:
        return p
    keep = [i for i, od in enumerate(p.observation.dishes) if not any(m.matches(od) for m in masks)]
    obs = Observation([p.observation.dishes[i] for i in keep], p.observation.door_open,
                      dict(p.observation.rack_out))
    refs = {p.observation.dishes[i].ref for i in keep}
    return Perceived(obs, [p.detections[i] for i in keep],
                     {r: c for r, c in p.candidates.items() if r in refs}, list(p.left_out))


@dataclass(frozen=True)
class PlacedDish:
    """A dish the arm set down in a rack, its check passed or seen fallen over at its place:
    the episode remembers it there, for the cameras may not see it (a small plate behind a big
    one, under the other rack) or may not see it as a dish (fallen over)."""

    category: str
    rack: str
    candidate: int


REMEMBERED = "not seen now: remembered where the arm placed it"


def with_remembered(p: Perceived, placed: list[PlacedDish]) -> Perceived:
    """The observation plus the placed dishes it lacks, at their candidates: per rack and
    category, as many as were placed less those seen there (a dish seen away from its
    candidate is that dish seen: none is added for it; one fallen over is not seen as a dish).
    Only pulled-out racks, as the observation shows no other. The added dishes' detections
    have no points."""
    if not placed:
        return p
    seen: dict[tuple[str, str], list[int]] = {}
    for od, det in zip(p.observation.dishes, p.detections):
        if not od.on_counter:
            seen.setdefault((det.area, od.category), []).append(p.candidates[od.ref])
    next_ref = max([od.ref for od in p.observation.dishes] + [len(p.detections) - 1]) + 1
    dishes, dets, cands = list(p.observation.dishes), list(p.detections), dict(p.candidates)
    for (rack, cat) in dict.fromkeys((d.rack, d.category) for d in placed):
        if not p.observation.rack_out.get(rack, False):
            continue
        here = [d.candidate for d in placed if (d.rack, d.category) == (rack, cat)]
        seen_here = seen.get((rack, cat), [])
        missing = [c for c in here if c not in seen_here][:max(0, len(here) - len(seen_here))]
        for c in missing:
            pose = layout.dish_in_rack_pose_W(layout.candidates(rack, cat)[c], True)
            dishes.append(ObservedDish(next_ref, cat, pose, False))
            dets.append(Detection(cat, pose, rack, 0, np.zeros(3), np.zeros(3), pose[:3], REMEMBERED))
            cands[next_ref] = c
            next_ref += 1
    obs = Observation(dishes, p.observation.door_open, dict(p.observation.rack_out))
    return Perceived(obs, dets, cands, list(p.left_out))


def state_from_observation(p: Perceived) -> State:
    """A task-domain state with the observed dishes (ids = refs), for the placement rules."""
    dishes = []
    for od in p.observation.dishes:
        if od.on_counter:
            dishes.append(Dish(od.ref, od.category, "counter", tuple(float(v) for v in od.pose_W)))
        else:
            dishes.append(Dish(od.ref, od.category, _rack_of(p, od.ref), candidate=p.candidates[od.ref]))
    return State(dishes, p.observation.door_open, dict(p.observation.rack_out))


def _rack_of(p: Perceived, ref: int) -> str:
    for od, d in zip(p.observation.dishes, p.detections):
        if od.ref == ref:
            return d.area
    raise KeyError(ref)


def perceived_pick_tokens(p: Perceived, timestep: int) -> Tokens:
    return pick_tokens(p.observation, timestep)


def perceived_place_tokens(p: Perceived, ref: int, timestep: int) -> tuple[Tokens, list]:
    """Place tokens for the dish with reference `ref` and the action each token stands for."""
    state = state_from_observation(p)
    opts = place_options(state, ref)
    return place_tokens(state.dish(ref).category, opts, timestep), [a for a, _ in opts]
