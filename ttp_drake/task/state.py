"""The dishwasher world's state, its actions and the rules that say which are feasible.

Rules (docs/paper.md §1): a rack loads only when pulled out; racks move only with the door
open; the door closes only with both racks in; a rack holds at most 8 dishes and a placed
dish removes every candidate whose footprint overlaps it. An infeasible action raises
`InfeasibleAction`: nothing in the domain silently skips one.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from ttp_drake.task import layout
from ttp_drake.task.layout import MAX_DISHES_PER_RACK, RACKS, Candidate

Location = Literal["counter", "top", "bottom", "sink"]
TOGGLE_TARGETS: tuple[str, ...] = ("door", "top", "bottom")


class InfeasibleAction(ValueError):
    """An action the rules forbid in the current state."""


@dataclass
class Dish:
    id: int
    category: str
    location: Location = "counter"
    pose_counter: tuple[float, ...] = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)  # xyz + wxyz
    candidate: int | None = None  # index into layout.candidates(rack, category) once placed
    visible: bool = True

    def to_json(self) -> dict:
        return {
            "id": self.id,
            "category": self.category,
            "location": self.location,
            "pose_counter": list(self.pose_counter),
            "candidate": self.candidate,
            "visible": self.visible,
        }


@dataclass(frozen=True)
class Action:
    """toggle(door|top|bottom), place(dish, rack, candidate) or sink(dish)."""

    kind: Literal["toggle", "place", "sink"]
    target: str | int  # toggle target name, or dish id
    rack: str | None = None
    candidate: int | None = None

    def to_json(self) -> dict:
        d: dict = {"kind": self.kind, "target": self.target}
        if self.kind == "place":
            d.update(rack=self.rack, candidate=self.candidate)
        return d

    def __str__(self) -> str:
        if self.kind == "toggle":
            return f"toggle {self.target}"
        if self.kind == "place":
            return f"place dish {self.target} in {self.rack} rack at candidate {self.candidate}"
        return f"drop dish {self.target} in the sink"


@dataclass
class State:
    dishes: list[Dish] = field(default_factory=list)
    door_open: bool = False
    rack_out: dict[str, bool] = field(default_factory=lambda: {"top": False, "bottom": False})

    def copy(self) -> State:
        # Every field of a Dish is immutable (tuples, strings, numbers): a shallow copy of
        # each is a deep copy, at a tenth of copy.deepcopy's cost.
        return State([dataclasses.replace(d) for d in self.dishes], self.door_open, dict(self.rack_out))

    # --- queries -------------------------------------------------------------------
    def dish(self, dish_id: int) -> Dish:
        for d in self.dishes:
            if d.id == dish_id:
                return d
        raise InfeasibleAction(f"no dish with id {dish_id}")

    def counter_dishes(self) -> list[Dish]:
        return [d for d in self.dishes if d.location == "counter" and d.visible]

    def hidden_dishes(self) -> list[Dish]:
        return [d for d in self.dishes if not d.visible]

    def in_rack(self, rack_name: str) -> list[Dish]:
        return [d for d in self.dishes if d.location == rack_name]

    def remaining_candidates(
        self, rack_name: str, category_name: str, moving: int | None = None
    ) -> list[Candidate]:
        """Candidates of a category in a rack that no placed dish overlaps (empty when full).

        `moving`: the id of a dish being taken out of this rack, which frees its own place.
        """
        placed = [d for d in self.in_rack(rack_name) if d.id != moving]
        if len(placed) >= MAX_DISHES_PER_RACK:
            return []
        boxes = [layout.candidates(rack_name, d.category)[d.candidate].footprint for d in placed]
        return [
            c
            for c in layout.candidates(rack_name, category_name)
            if not any(layout.overlaps(c.footprint, b) for b in boxes)
        ]

    def dish_pose_W(self, d: Dish) -> np.ndarray:
        if d.location in RACKS:
            c = layout.candidates(d.location, d.category)[d.candidate]
            return layout.dish_in_rack_pose_W(c, self.rack_out[d.location])
        if d.location == "sink":
            return layout.sink_pose_W()
        return np.asarray(d.pose_counter, dtype=float)

    def is_done(self) -> bool:
        """Every dish is loaded or in the sink and the dishwasher is closed."""
        return (
            all(d.location != "counter" for d in self.dishes)
            and not self.door_open
            and not any(self.rack_out.values())
        )

    # --- rules -----------------------------------------------------------------------
    def check(self, a: Action) -> None:
        """Raise InfeasibleAction with the reason if `a` is not allowed now."""
        if a.kind == "toggle":
            if a.target == "door":
                if self.door_open and any(self.rack_out.values()):
                    raise InfeasibleAction("the door closes only with both racks in")
            elif a.target in RACKS:
                if not self.door_open:
                    raise InfeasibleAction(f"the {a.target} rack moves only with the door open")
            else:
                raise InfeasibleAction(f"unknown toggle target {a.target!r}")
            return
        if a.kind not in ("place", "sink"):
            raise InfeasibleAction(f"unknown action kind {a.kind!r}")
        d = self.dish(int(a.target))
        if not d.visible:
            raise InfeasibleAction(f"dish {d.id} is not visible yet")
        if d.location == "sink":
            raise InfeasibleAction(f"dish {d.id} is already in the sink")
        if d.location in RACKS and not self.rack_out[d.location]:
            # A person may take a dish back out of a pulled-out rack; never from a closed one.
            raise InfeasibleAction(f"dish {d.id} is in the {d.location} rack, which is pushed in")
        if a.kind == "sink":
            return
        if a.rack not in RACKS:
            raise InfeasibleAction(f"unknown rack {a.rack!r}")
        if not self.rack_out[a.rack]:
            raise InfeasibleAction(f"the {a.rack} rack is loaded only when pulled out")
        free = self.remaining_candidates(a.rack, d.category, moving=d.id)
        if not any(c.index == a.candidate for c in free):
            raise InfeasibleAction(
                f"candidate {a.candidate} of {d.category} in the {a.rack} rack is taken or full"
            )

    def apply(self, a: Action) -> None:
        """Carry out a feasible action in place; InfeasibleAction otherwise."""
        self.check(a)
        if a.kind == "toggle":
            if a.target == "door":
                self.door_open = not self.door_open
            else:
                self.rack_out[a.target] = not self.rack_out[a.target]
        elif a.kind == "sink":
            self.dish(int(a.target)).location = "sink"
        else:
            d = self.dish(int(a.target))
            d.location = a.rack
            d.candidate = a.candidate

    def feasible_actions(self) -> list[Action]:
        """Every feasible action: toggles, then per counter dish sink and each free candidate."""
        out = []
        for t in TOGGLE_TARGETS:
            a = Action("toggle", t)
            try:
                self.check(a)
                out.append(a)
            except InfeasibleAction:
                pass
        for d in self.counter_dishes():
            out.append(Action("sink", d.id))
            for r in RACKS:
                if self.rack_out[r]:
                    for c in self.remaining_candidates(r, d.category):
                        out.append(Action("place", d.id, r, c.index))
        return out

    def to_json(self) -> dict:
        return {
            "door_open": self.door_open,
            "rack_out": dict(self.rack_out),
            "dishes": [d.to_json() for d in self.dishes],
        }
