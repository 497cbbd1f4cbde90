"""Instance tokens: the one function that turns what is seen into the planner's input.

Every instance (a dish, the door, a rack, a placement candidate, the `<act>` query) is one
token: category as bounding-box extents (3), pose (7: xyz + wxyz quaternion, world frame),
a reality marker, the timestep of the state it belongs to, and a bookkeeping reference
that is never fed to a network. The learned planner is trained on these tokens, and
perception builds the same `Observation` from camera images, so nothing here may read
simulator-only information: only what a camera could see.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, extents_m
from ttp_drake.task.episode import MAX_STEPS
from ttp_drake.task.layout import RACKS
from ttp_drake.task.state import Action, State

MARKER_PAD, MARKER_OBJECT, MARKER_PLACE, MARKER_ACT = 0, 1, 2, 3
# In a prompt only: a dish coming into view (every dish at the first step in full visibility;
# one at a time when they are handed over), so the encoder knows what the person chose among.
MARKER_SEEN = 4
DISHWASHER_PARTS: tuple[str, ...] = ("door", "top", "bottom")


@dataclass(frozen=True)
class TokenSpec:
    """What a network reading these tokens is given: the width of each attribute, the
    number of markers, the longest episode, and the bounding boxes that occur (every
    category's, then the door's and a rack's), for a model that labels them."""

    extents_dim: int
    pose_dim: int
    num_markers: int
    max_steps: int
    known_extents: tuple[tuple[float, ...], ...]


def token_spec() -> TokenSpec:
    known = [tuple(float(v) for v in extents_m(c)) for c in CATEGORY_NAMES]
    known += [tuple(layout.DOOR_EXTENTS_M), tuple(layout.RACK_EXTENTS_M)]
    return TokenSpec(extents_dim=3, pose_dim=7, num_markers=5, max_steps=max(MAX_STEPS.values()),
                     known_extents=tuple(known))


@dataclass
class ObservedDish:
    ref: int  # dish id (the tracker's id on hardware)
    category: str
    pose_W: np.ndarray  # (7,)
    on_counter: bool  # pickable; False for a dish already in a rack


@dataclass
class Observation:
    """What the cameras show: visible dishes and the dishwasher's articulation."""

    dishes: list[ObservedDish]
    door_open: bool
    rack_out: dict[str, bool]


@dataclass
class Tokens:
    extents: np.ndarray  # (n, 3) float32, metres
    pose: np.ndarray  # (n, 7) float32
    marker: np.ndarray  # (n,) int64
    timestep: np.ndarray  # (n,) int64
    pickable: np.ndarray  # (n,) bool: may be chosen at this decision
    refs: list = field(default_factory=list)  # bookkeeping, not for the network

    def __len__(self) -> int:
        return len(self.refs)

    @staticmethod
    def build(rows: list[tuple], timestep: int) -> Tokens:
        """rows: (ref, extents(3), pose(7), marker, pickable); an `<act>` token is appended."""
        rows = rows + [("act", np.zeros(3), np.zeros(7), MARKER_ACT, False)]
        return Tokens(
            extents=np.array([r[1] for r in rows], dtype=np.float32).reshape(-1, 3),
            pose=np.array([r[2] for r in rows], dtype=np.float32).reshape(-1, 7),
            marker=np.array([r[3] for r in rows], dtype=np.int64),
            timestep=np.full(len(rows), timestep, dtype=np.int64),
            pickable=np.array([r[4] for r in rows], dtype=bool),
            refs=[r[0] for r in rows],
        )


def observe(state: State) -> Observation:
    """The camera's view of a task-domain state: visible dishes on the counter and in racks
    that are pulled out (a pushed-in rack's contents are hidden; the sink's are gone)."""
    dishes = []
    for d in state.dishes:
        if not d.visible or d.location == "sink":
            continue
        if d.location in RACKS and not state.rack_out[d.location]:
            continue
        dishes.append(ObservedDish(d.id, d.category, state.dish_pose_W(d), d.location == "counter"))
    return Observation(dishes, state.door_open, dict(state.rack_out))


def dishwasher_rows(obs: Observation) -> list[tuple]:
    return [
        ("door", np.array(layout.DOOR_EXTENTS_M), layout.door_pose_W(obs.door_open), MARKER_OBJECT, True),
        *[
            (r, np.array(layout.RACK_EXTENTS_M), layout.rack_pose_W(r, obs.rack_out[r]), MARKER_OBJECT, True)
            for r in DISHWASHER_PARTS[1:]
        ],
    ]


def pick_tokens(obs: Observation, timestep: int) -> Tokens:
    """Tokens for a pick decision: dishes, door and racks, then `<act>`."""
    rows = [(d.ref, extents_m(d.category), d.pose_W, MARKER_OBJECT, d.on_counter) for d in obs.dishes]
    return Tokens.build(rows + dishwasher_rows(obs), timestep)


def place_options(state: State, dish_id: int) -> list[tuple[Action, np.ndarray]]:
    """Where a picked dish may go: free candidates in pulled-out racks, then the sink.

    Exactly the places `State.check` allows: a dish taken back out of a pulled-out rack
    frees its own place (`moving`), as a person re-placing a dish does."""
    d = state.dish(dish_id)
    out = []
    for r in RACKS:
        if state.rack_out[r]:
            for c in state.remaining_candidates(r, d.category, moving=dish_id):
                out.append((Action("place", dish_id, r, c.index), layout.dish_in_rack_pose_W(c, True)))
    out.append((Action("sink", dish_id), layout.sink_pose_W()))
    return out


def place_tokens(category_name: str, options: list[tuple[Action, np.ndarray]], timestep: int) -> Tokens:
    """Tokens for a place decision: one candidate token per option (the dish's extents at the
    candidate's pose), then `<act>`."""
    ext = extents_m(category_name)
    rows = [(a, ext, pose, MARKER_PLACE, True) for a, pose in options]
    return Tokens.build(rows, timestep)


def action_pick_ref(a: Action) -> int | str:
    """The pick-token reference an action chooses: the dish id, or the toggled part."""
    return a.target
