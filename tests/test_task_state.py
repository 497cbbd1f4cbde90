import pytest

from ttp_drake.task import layout
from ttp_drake.task.state import Action, Dish, InfeasibleAction, State


def _state(*cats):
    return State(dishes=[Dish(i, c) for i, c in enumerate(cats)])


def test_racks_move_only_with_the_door_open():
    s = _state("cup")
    with pytest.raises(InfeasibleAction, match="door open"):
        s.apply(Action("toggle", "top"))
    s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "top"))
    assert s.rack_out["top"]


def test_door_closes_only_with_both_racks_in():
    s = _state("cup")
    s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "bottom"))
    with pytest.raises(InfeasibleAction, match="both racks in"):
        s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "bottom"))
    s.apply(Action("toggle", "door"))
    assert not s.door_open


def test_a_rack_loads_only_when_pulled_out():
    s = _state("cup")
    s.apply(Action("toggle", "door"))
    with pytest.raises(InfeasibleAction, match="pulled out"):
        s.apply(Action("place", 0, "top", 0))


def test_a_placed_dish_removes_overlapping_candidates():
    s = _state("big_bowl", "big_bowl")
    s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "bottom"))
    before = {c.index for c in s.remaining_candidates("bottom", "big_bowl")}
    s.apply(Action("place", 0, "bottom", 0))
    after = {c.index for c in s.remaining_candidates("bottom", "big_bowl")}
    first = layout.candidates("bottom", "big_bowl")[0].footprint
    removed = before - after
    assert 0 in removed and len(removed) > 1
    assert all(layout.overlaps(first, layout.candidates("bottom", "big_bowl")[i].footprint) for i in removed)
    with pytest.raises(InfeasibleAction, match="taken or full"):
        s.apply(Action("place", 1, "bottom", 0))


def test_a_rack_holds_at_most_eight_dishes():
    s = _state(*["glass"] * 9)
    s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "top"))
    for i in range(8):
        s.apply(Action("place", i, "top", s.remaining_candidates("top", "glass")[0].index))
    assert s.remaining_candidates("top", "glass") == []
    with pytest.raises(InfeasibleAction):
        s.apply(Action("place", 8, "top", 35))
    s.apply(Action("sink", 8))  # the sink always takes a dish
    assert s.dish(8).location == "sink"


def test_hidden_and_already_placed_dishes_cannot_be_picked():
    s = _state("cup", "cup")
    s.dishes[1].visible = False
    with pytest.raises(InfeasibleAction, match="not visible"):
        s.apply(Action("sink", 1))
    s.apply(Action("sink", 0))
    with pytest.raises(InfeasibleAction, match="already in the sink"):
        s.apply(Action("sink", 0))


def test_feasible_actions_are_all_feasible_and_complete():
    s = _state("cup", "tray")
    s.apply(Action("toggle", "door"))
    s.apply(Action("toggle", "top"))
    acts = s.feasible_actions()
    for a in acts:
        s.copy().apply(a)
    assert Action("toggle", "door") not in acts  # the top rack is out
    n_place = sum(a.kind == "place" for a in acts)
    assert n_place == len(layout.candidates("top", "cup")) + len(layout.candidates("top", "tray"))
