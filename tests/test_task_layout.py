import numpy as np
import pytest

from ttp_drake.task import layout
from ttp_drake.task.categories import BY_NAME, CATEGORY_NAMES, extents_m, palette


def test_sizes_are_the_papers_converted_to_z_up():
    # docs/paper.md §1: big_plate half-extents x, y(up), z = 0.125, 0.013, 0.131
    assert BY_NAME["big_plate"].half_extents_m == (0.125, 0.131, 0.013)
    assert BY_NAME["glass"].height_m == pytest.approx(0.138)
    assert np.allclose(extents_m("cup"), [0.15, 0.108, 0.11])


def test_palette_colours_are_distinct():
    cols = np.array(list(palette().values()))
    d = np.linalg.norm(cols[:, None] - cols[None], axis=-1)
    assert d[~np.eye(len(cols), dtype=bool)].min() > 0.3


@pytest.mark.parametrize("rack", layout.RACKS)
@pytest.mark.parametrize("cat", CATEGORY_NAMES)
def test_candidates_lie_inside_the_rack(rack, cat):
    spec = layout.rack(rack)
    cands = layout.candidates(rack, cat)
    assert len(cands) >= 4
    for c in cands:
        f = c.footprint
        assert -spec.inner_size_m[0] / 2 - 1e-9 <= f.x_min and f.x_max <= spec.inner_size_m[0] / 2 + 1e-9
        assert -spec.inner_size_m[1] / 2 - 1e-9 <= f.y_min and f.y_max <= spec.inner_size_m[1] / 2 + 1e-9


@pytest.mark.parametrize("rack", layout.RACKS)
def test_a_tray_on_edge_keeps_clear_of_the_racks_side_wall(rack):
    # A tray that came down 8 mm off towards the wall, with 2.2 mm of room, landed on the
    # wall's top and tipped (the episode benchmark, traced).
    wall_y = -layout.rack(rack).inner_size_m[1] / 2
    gaps = [c.footprint.y_min - wall_y for c in layout.candidates(rack, "tray")]
    assert min(gaps) >= layout.ON_EDGE_WALL_CLEARANCE_M >= 0.015


def test_candidates_overlap_their_neighbours():
    # no fixed slots: placing a dish removes more candidates than its own
    cands = layout.candidates("top", "cup")
    assert sum(layout.overlaps(cands[0].footprint, c.footprint) for c in cands) > 2


def test_bottom_rack_dishes_clear_the_top_rack():
    for cat in CATEGORY_NAMES:
        c = layout.candidates("bottom", cat)[0]
        top_of_dish = layout.rack("bottom").floor_z_m + 2 * c.half_extents_m[2]
        assert top_of_dish < layout.rack("top").floor_z_m, cat


def test_pulled_out_rack_moves_its_dish_towards_the_robot():
    c = layout.candidates("bottom", "big_bowl")[0]
    p_in, p_out = layout.dish_in_rack_pose_W(c, False), layout.dish_in_rack_pose_W(c, True)
    assert p_in[0] - p_out[0] == pytest.approx(layout.rack("bottom").travel_m)
    assert p_out[2] == pytest.approx(layout.rack("bottom").floor_z_m + 0.050)


@pytest.mark.parametrize("rack", layout.RACKS)
def test_plates_stand_between_tine_rows_and_the_rest_clear_of_them(rack):
    rows = layout.tine_rows_y(rack)
    zone = layout.tine_zone(rack)
    for cat in CATEGORY_NAMES:
        for c in layout.candidates(rack, cat):
            f = c.footprint
            if cat in layout.IN_TINES:
                below = max(y for y in rows if y < c.xy_m[1])
                above = min(y for y in rows if y > c.xy_m[1])
                assert f.y_min - below >= layout.TINE_WIDTH_M / 2 + 0.002, (cat, c)
                assert above - f.y_max >= layout.TINE_WIDTH_M / 2 + 0.002, (cat, c)
            else:
                assert f.y_max + layout.TINE_WIDTH_M / 2 <= zone.y_min, (cat, c)


@pytest.mark.parametrize("cat,count", [("cup", 8), ("small_bowl", 4), ("big_bowl", 4),
                                       ("big_plate", 4), ("small_plate", 8), ("tray", 8)])
def test_a_rack_packs_a_realistic_number_of_one_category(cat, count):
    from ttp_drake.task.state import Action, Dish, State

    s = State(dishes=[Dish(i, cat) for i in range(12)], door_open=True,
              rack_out={"top": True, "bottom": False})
    placed = 0
    while free := s.remaining_candidates("top", cat):
        s.apply(Action("place", placed, "top", free[0].index))
        placed += 1
    assert placed == count


@pytest.mark.parametrize("rack", layout.RACKS)
def test_tine_slots_are_one_pitch_wide_the_last_against_the_side_wall(rack):
    rows = np.array(layout.tine_rows_y(rack))
    assert np.allclose(np.diff(rows), layout.TINE_PITCH_M)
    assert rows[-1] + layout.TINE_WIDTH_M / 2 == pytest.approx(layout.rack(rack).inner_size_m[1] / 2)
    slots = np.array(layout.tine_slots_y(rack))
    assert np.allclose(slots, rows[:-1] + layout.TINE_PITCH_M / 2)


@pytest.mark.parametrize("cat", layout.IN_TINES)
def test_the_expert_fills_tine_slots_so_the_hands_side_of_each_plate_is_free(cat):
    # The hand sets a plate down from the slot on its -y side (the arm's): that slot must be empty
    # where the plate stands when it is placed, so the slots fill from +y.
    from ttp_drake.task.state import Action, Dish, State

    s = State(dishes=[Dish(i, cat) for i in range(12)], door_open=True,
              rack_out={"top": False, "bottom": True})
    placed: list[layout.Candidate] = []
    while free := s.remaining_candidates("bottom", cat):
        c = free[0]
        hand_side = layout.Box2(c.footprint.x_min, c.footprint.x_max,
                                c.xy_m[1] - layout.TINE_PITCH_M - 0.01, c.footprint.y_min)
        assert not any(layout.overlaps(hand_side, p.footprint, 0.0) for p in placed), (c, placed)
        s.apply(Action("place", len(placed), "bottom", c.index))
        placed.append(c)
    assert len(placed) == {"big_plate": 4, "small_plate": 8}[cat]
