import math

import numpy as np
import pytest

from ttp_drake.perception import observation as obs_mod
from ttp_drake.perception.classify import UNKNOWN_CATEGORY
from ttp_drake.perception.objects import Detection
from ttp_drake.perception.real2sim import Real2SimMaps, WorkAreaMap
from ttp_drake.task import layout
from ttp_drake.task.state import Action, Dish, State
from ttp_drake.task.tokens import MARKER_OBJECT, MARKER_PLACE, observe, pick_tokens, place_options


def det(category, pose, area):
    return Detection(category, np.asarray(pose, float), area, 100, np.zeros(3), np.zeros(3), np.zeros(3))


def scene_state():
    s = State([Dish(0, "cup", "counter", (0.1, 0.6, 0.505, 1, 0, 0, 0)),
               Dish(1, "big_plate", "counter", (-0.2, 0.8, 0.463, 1, 0, 0, 0)),
               Dish(2, "glass", "top", candidate=3), Dish(3, "tray", "bottom", candidate=1)],
              door_open=True, rack_out={"top": True, "bottom": True})
    return s


def detections_of(state, jitter=0.004):
    """What a perfect-category, slightly-off-position perception would report."""
    out = []
    for d in state.dishes:
        p = state.dish_pose_W(d).copy()
        p[:2] += jitter
        out.append(det(d.category, p, d.location))
    return out


def test_dishwasher_flags_from_joint_positions():
    open_ = obs_mod.dishwasher_state([layout.DISHWASHER.door_open_rad, 0.45, 0.0])
    assert open_.door_open and open_.rack_out == {"top": True, "bottom": False}
    assert not obs_mod.dishwasher_state([0.1, 0, 0]).door_open
    with pytest.raises(ValueError):
        obs_mod.dishwasher_state([0, 0])


def test_tokens_from_perception_equal_the_task_domains_tokens():
    state = scene_state()
    dw = obs_mod.DishwasherState(True, state.rack_out)
    p = obs_mod.observation_from_detections(detections_of(state), dw)
    got = obs_mod.perceived_pick_tokens(p, timestep=4)
    want = pick_tokens(observe(state), timestep=4)
    assert len(got) == len(want)
    assert np.allclose(got.extents, want.extents) and np.array_equal(got.marker, want.marker)
    assert np.array_equal(got.pickable, want.pickable) and np.all(got.timestep == 4)
    # counter dishes keep the measured position; rack dishes sit exactly on their candidate
    assert np.allclose(got.pose[:2, :3], want.pose[:2, :3], atol=0.006)
    assert np.allclose(got.pose[2:], want.pose[2:], atol=1e-6)
    assert p.candidates == {2: 3, 3: 1}


def test_place_tokens_follow_the_rules_of_the_rebuilt_state():
    state = scene_state()
    dw = obs_mod.DishwasherState(True, state.rack_out)
    p = obs_mod.observation_from_detections(detections_of(state), dw)
    tokens, actions = obs_mod.perceived_place_tokens(p, ref=0, timestep=2)
    want = place_options(state, 0)
    assert actions == [a for a, _ in want]
    assert np.all(tokens.marker[:-1] == MARKER_PLACE) and actions[-1] == Action("sink", 0)


def test_hidden_sink_and_unknown_detections_are_left_out_with_a_reason():
    dets = [det("cup", [0.1, 0.6, 0.5, 1, 0, 0, 0], "counter"),
            det("glass", [0.6, 0.0, 0.47, 1, 0, 0, 0], "top"),
            det("glass", [0.4, -0.6, 0.3, 1, 0, 0, 0], "sink"),
            det(UNKNOWN_CATEGORY, [0.2, 0.9, 0.5, 1, 0, 0, 0], "counter")]
    dw = obs_mod.DishwasherState(True, {"top": False, "bottom": False})
    p = obs_mod.observation_from_detections(dets, dw)
    assert [d.ref for d in p.observation.dishes] == [0]
    reasons = [r for _d, r in p.left_out]
    assert any("pushed in" in r for r in reasons) and any("sink" in r for r in reasons)
    assert any("unknown" in r for r in reasons)
    t = obs_mod.perceived_pick_tokens(p, 0)
    assert t.refs == [0, "door", "top", "bottom", "act"] and t.marker[0] == MARKER_OBJECT


def test_real2sim_map_moves_counter_dishes():
    maps = Real2SimMaps({"counter": WorkAreaMap(np.array([[1, 0, 0.05], [0, 1, -0.02], [0, 0, 1.0]]))})
    dw = obs_mod.DishwasherState(False, {"top": False, "bottom": False})
    p = obs_mod.observation_from_detections([det("cup", [0.1, 0.6, 0.5, 1, 0, 0, 0], "counter")], dw, maps)
    assert np.allclose(p.observation.dishes[0].pose_W[:3], [0.15, 0.58, 0.5])
    assert math.isclose(p.observation.dishes[0].pose_W[3], 1.0)


@pytest.mark.parametrize("rack", layout.RACKS)
def test_a_dish_in_a_rack_short_of_its_travel_is_seen_on_the_candidate_it_stands_on(rack):
    """A placement nudges a pulled-out rack in a few centimetres and the rack carries its
    dishes with it: each is matched to its candidate in the rack's frame, from the measured
    slide, not to the candidate a row behind it."""
    travel = layout.rack(rack).travel_m
    for cat in ("big_bowl", "cup", "big_plate"):
        c = layout.candidates(rack, cat)[0]
        for short_m in (0.0, 0.06, 0.10):
            p = layout.dish_in_rack_pose_W(c, True)
            p[0] += short_m  # the rack (and the dish on it) that much further in
            q = [layout.DISHWASHER.door_open_rad, 0.0, 0.0]
            q[1 if rack == "top" else 2] = travel - short_m
            seen = obs_mod.observation_from_detections([det(cat, p, rack)], obs_mod.dishwasher_state(q))
            assert seen.candidates == {0: c.index}, (cat, short_m)


def test_a_placed_dish_the_cameras_do_not_see_is_remembered_on_its_candidate():
    state = scene_state()
    dw = obs_mod.DishwasherState(True, state.rack_out)
    seen = obs_mod.observation_from_detections(detections_of(state), dw)
    # the arm also placed a small plate at bottom candidate 2, hidden behind the tray
    placed = [obs_mod.PlacedDish("tray", "bottom", 1), obs_mod.PlacedDish("small_plate", "bottom", 2)]
    p = obs_mod.with_remembered(seen, placed)
    assert len(p.observation.dishes) == len(seen.observation.dishes) + 1  # the tray is seen: not added
    added = p.observation.dishes[-1]
    assert (added.category, added.on_counter) == ("small_plate", False)
    assert added.ref not in {od.ref for od in seen.observation.dishes}
    want = layout.dish_in_rack_pose_W(layout.candidates("bottom", "small_plate")[2], True)
    assert np.allclose(added.pose_W, want)
    assert p.detections[-1].points == 0 and p.detections[-1].reason == obs_mod.REMEMBERED
    # the planner's state keeps it there: its footprint is no longer free
    s = obs_mod.state_from_observation(p)
    assert s.dish(added.ref).location == "bottom" and s.dish(added.ref).candidate == 2
    assert 2 not in [c.index for c in s.remaining_candidates("bottom", "small_plate")]


def test_a_remembered_dish_seen_elsewhere_in_its_rack_or_in_a_pushed_in_rack_is_not_added():
    state = scene_state()
    # the glass placed at top candidate 5 fell over: the cameras see it at candidate 3
    placed = [obs_mod.PlacedDish("glass", "top", 5)]
    dw = obs_mod.DishwasherState(True, state.rack_out)
    p = obs_mod.with_remembered(obs_mod.observation_from_detections(detections_of(state), dw), placed)
    assert [od.category for od in p.observation.dishes].count("glass") == 1
    assert p.candidates[[od.ref for od in p.observation.dishes if od.category == "glass"][0]] == 3
    closed = obs_mod.DishwasherState(True, {"top": False, "bottom": True})
    p = obs_mod.with_remembered(obs_mod.observation_from_detections([], closed),
                                [obs_mod.PlacedDish("cup", "top", 0)])
    assert p.observation.dishes == []


def test_a_masked_dish_pushed_off_its_mask_stays_masked():
    """Two touching glasses, both masked: each pushed 6 cm by misses on the other is still the
    masked dish (`followed`), a third glass 30 cm away is not, and a mask whose dish is still
    at it does not move."""
    glass_z = 0.519
    def seen(*xys):
        dets = [det("glass", (x, y, glass_z, 1, 0, 0, 0), "counter") for x, y in xys]
        return obs_mod.observation_from_detections(dets, obs_mod.DishwasherState(True, {"top": True,
                                                                                       "bottom": True}))
    masks = [obs_mod.DishMask("glass", (0.50, -0.80), "3 grasps missed"),
             obs_mod.DishMask("glass", (0.58, -0.80), "3 grasps missed")]
    now = seen((0.50, -0.86), (0.58, -0.80), (0.50, -0.50))
    moved = obs_mod.followed(now, masks)
    assert moved[0].xy_m == pytest.approx((0.50, -0.86)) and moved[1] == masks[1]
    left = obs_mod.without_masked(now, moved).observation.dishes
    assert [tuple(np.round(od.pose_W[:2], 2)) for od in left] == [(0.50, -0.50)]
    assert len(obs_mod.without_masked(now, masks).observation.dishes) == 2  # unfollowed: tried again
