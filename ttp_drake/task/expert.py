"""The scripted expert: loads the dishwasher exactly as a preference says, from any state.

Stateless: the next action is a function of the state and the preference, so the same
expert serves full visibility, the dynamic setting (dishes appearing one per step) and
teacher forcing from states a policy reached. The procedure:

1. The current rack is the first rack, in the preference's rack order, for which a dish of
   one of its categories waits on the counter.
2. Its highest-priority category present on the counter is next; of those dishes, the one
   nearest the dishwasher's front is picked.
3. If the rack has room for it, the expert opens the door, pushes the other rack in, pulls
   the current rack out (whichever of these is needed) and places the dish at the first
   free candidate in raster order; if the rack has no room, the dish goes to the sink.
4. With no rack dish left, dishes of categories in neither list go to the sink; then the
   racks go in and the door closes.
"""

from __future__ import annotations

import math

from ttp_drake.task import layout
from ttp_drake.task.preferences import Preference
from ttp_drake.task.state import Action, Dish, State

_FRONT_XY = (layout.DISHWASHER.front_x_m, 0.0)


def _distance_to_dishwasher(d: Dish) -> float:
    return math.hypot(d.pose_counter[0] - _FRONT_XY[0], d.pose_counter[1] - _FRONT_XY[1])


def nearest_dish(dishes: list[Dish]) -> Dish:
    return min(dishes, key=lambda d: (_distance_to_dishwasher(d), d.id))


def expert_action(state: State, pref: Preference) -> Action | None:
    """The expert's next action, or None when the episode is complete."""
    counter = state.counter_dishes()
    for rack_name in pref.rack_order:
        for cat in pref.order(rack_name):
            waiting = [d for d in counter if d.category == cat]
            if not waiting:
                continue
            d = nearest_dish(waiting)
            free = state.remaining_candidates(rack_name, cat)
            if not free:
                return Action("sink", d.id)
            if not state.door_open:
                return Action("toggle", "door")
            other = "top" if rack_name == "bottom" else "bottom"
            if state.rack_out[other]:
                return Action("toggle", other)
            if not state.rack_out[rack_name]:
                return Action("toggle", rack_name)
            return Action("place", d.id, rack_name, free[0].index)
    if counter:
        return Action("sink", nearest_dish(counter).id)
    for rack_name in ("top", "bottom"):
        if state.rack_out[rack_name]:
            return Action("toggle", rack_name)
    if state.door_open and state.hidden_dishes() == []:
        return Action("toggle", "door")
    return None
