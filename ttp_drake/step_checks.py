"""Whether a step of the episode did what it was for, from what a robot measures.

The door and the racks by the dishwasher's joints; a pick by the cameras (the dish no longer
seen where it was on the counter); a placement by the cameras (the dish seen new at its
candidate in the rack) or, for a dish they cannot see there, by the fingers (the dish in the
hand until they opened) and the depth images (not seen through where it would stand). The
closed loop (`closed_loop.run_episode`) turns a failed check into a failed step with its cause;
none of these reads the plant's ground truth.
"""

from __future__ import annotations

import numpy as np

from ttp_drake.manipulation import primitives as P
from ttp_drake.perception.free_space import EMPTY_FRACTION
from ttp_drake.perception.objects import Detection, DetectionResult
from ttp_drake.perception.observation import Perceived
from ttp_drake.perception.segmentation import TOO_LARGE, Rejected
from ttp_drake.task import layout
from ttp_drake.task.categories import category
from ttp_drake.task.state import Action

DOOR_TOLERANCE_RAD = 0.15
SLIDE_TOLERANCE_M = 0.02
PLACE_SEEN_M = 0.06  # a placed dish must be seen this close to its candidate
SAME_CLUSTER_M = 0.03  # a cluster seen this close to one seen before is that one
HELD_WIDTH_M = 0.002  # closed fingers at least this far apart hold something (a dish's wall: 4 mm)


def toggle_check(a: Action, dw: np.ndarray, was_open: bool) -> str:
    """'' when the door or rack is where the toggle was for (the dishwasher's measured joints
    `dw`: door, top and bottom rack), else why not."""
    if a.target == "door":
        goal = 0.0 if was_open else layout.DISHWASHER.door_open_rad
        if abs(float(dw[0]) - goal) <= DOOR_TOLERANCE_RAD:
            return ""
        return f"the door is at {np.degrees(float(dw[0])):.0f} deg, not {np.degrees(goal):.0f} deg"
    i = 1 if a.target == "top" else 2
    goal = 0.0 if was_open else P.RACK_PULL_M
    if abs(float(dw[i]) - goal) <= SLIDE_TOLERANCE_M:
        return ""
    return f"the {a.target} rack is {float(dw[i]):.2f} m out, not {goal:.2f} m"


def seen_near(perceived: Perceived, category_name: str, p_W, radius_m: float, on_counter: bool) -> bool:
    """Whether a dish of the category is seen within radius_m of p_W (on the counter, or not)."""
    return any(od.category == category_name and od.on_counter == on_counter
               and float(np.linalg.norm(np.asarray(od.pose_W[:2]) - np.asarray(p_W[:2]))) <= radius_m
               for od in perceived.observation.dishes)


def lumps_on_counter(result: DetectionResult) -> list[Rejected]:
    """Clusters on the counter that the detector rejected as too large for one dish: dishes it
    could not tell apart (one leaning on another), which the planner does not see."""
    return [r for r in result.rejected if r.area == "counter" and r.kind == TOO_LARGE]


def rack_candidates(perceived: Perceived, rack_name: str, category_name: str) -> list[int]:
    """The candidates the dishes of a category seen in a rack stand on (perception puts each
    on its nearest)."""
    seen = zip(perceived.observation.dishes, perceived.detections)
    return [perceived.candidates[od.ref] for od, det in seen
            if not od.on_counter and od.category == category_name and det.area == rack_name]


def seen_fallen_at_place(before: Perceived, after: Perceived, category_name: str,
                         a: Action) -> Detection | None:
    """A cluster the colour of the category that its size rules out (the dish fallen over),
    seen in the rack after and not before, within the dish's reach of its place."""
    goal = layout.dish_in_rack_pose_W(layout.candidates(a.rack, category_name)[a.candidate], True)
    reach_m = max(category(category_name).half_extents_m)

    def misshapen(p: Perceived):
        return [d for d, _ in p.left_out if d.colour_says == category_name and d.area == a.rack]

    old = [d.mean_W[:2] for d in misshapen(before)]
    for d in misshapen(after):
        near = float(np.hypot(*(d.mean_W[:2] - goal[:2])))
        if near <= reach_m and not any(np.hypot(*(d.mean_W[:2] - o)) < SAME_CLUSTER_M for o in old):
            return d
    return None


def placement_check(before: Perceived, after: Perceived, category_name: str, a: Action,
                    held_m: float | None, empty: float | None = None) -> tuple[str, str]:
    """(why the placement failed or '', a note) from what the cameras saw before and after,
    the fingers' width when they opened over the rack and the fraction of the space the dish
    would fill at its place that the cameras see through (`empty`, `perception.free_space`;
    None: not looked at).

    The placed dish is what the cameras see in the rack after and did not see before (the
    dishes of its category there, by candidate): it must stand within PLACE_SEEN_M of its
    candidate, so a neighbour seen near the place does not pass for it. A cluster of its colour
    seen new near the place that its size rules out is the dish fallen over. A dish not detected
    at all may be hidden there (behind a bigger dish, under the other rack): it was placed if
    it was in the hand when the fingers opened and the cameras do not see through where it
    would stand (a cup that swung out of the fingers on the way, a plate that toppled off the
    tines, leave that space empty)."""
    new = list(rack_candidates(after, a.rack, category_name))
    for c in rack_candidates(before, a.rack, category_name):
        if c in new:
            new.remove(c)
    goal = layout.dish_in_rack_pose_W(layout.candidates(a.rack, category_name)[a.candidate], True)
    off = [float(np.hypot(*(layout.dish_in_rack_pose_W(layout.candidates(a.rack, category_name)[c], True)[:2]
                            - goal[:2]))) for c in new]
    if off and min(off) <= PLACE_SEEN_M:
        return "", ""
    if off:
        return f"the {category_name} is seen in the {a.rack} rack {100 * min(off):.0f} cm from its place", ""
    fallen = seen_fallen_at_place(before, after, category_name, a)
    if fallen is not None:
        long_m, short_m, high_m = (100 * v for v in fallen.extents_m)
        return (f"the {category_name} is seen at its place in the {a.rack} rack but not standing as it "
                f"should: {long_m:.0f} x {short_m:.0f} cm across, {high_m:.0f} cm high"), ""
    if held_m is not None and held_m < HELD_WIDTH_M:
        return (f"the {category_name} is not seen at its place in the {a.rack} rack and was not in the "
                f"hand when it opened ({1000 * held_m:.1f} mm between the fingers)"), ""
    if empty is not None and empty > EMPTY_FRACTION:
        return (f"the {category_name} is not at its place in the {a.rack} rack: the cameras see through "
                f"{100 * empty:.0f}% of where it would stand"), ""
    seen = "" if empty is None else f", {100 * empty:.0f}% of where it stands seen through"
    return "", (f"not seen at its place (hidden from the cameras{seen}); it was in the hand until "
                "released there")
