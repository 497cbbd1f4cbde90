import math

import numpy as np
import pytest

from ttp_drake.perception import objects
from ttp_drake.perception.classify import UNKNOWN_CATEGORY
from ttp_drake.perception.fusion import voxel_downsample
from ttp_drake.perception.synthetic import SynthDish, dish_cloud_W, scene_cloud
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category

Z = layout.COUNTER_TOP_Z_M
C = layout.COUNTER
X0, Y0 = C.center  # a reachable spot in the middle of the counter


def on_counter(name, x, y, yaw=0.0, **kw):
    return SynthDish(name, (x, y, Z + category(name).half_extents_m[2]), yaw, **kw)


def in_rack(name, rack, dx, dy):
    """A dish standing in a pulled-out rack, (dx, dy) from the rack's floor centre."""
    c = layout.candidates(rack, name)[0]
    p = layout.dish_in_rack_pose_W(c, True)
    x0, y0 = layout.rack_pose_W(rack, True)[:2]
    return SynthDish(name, (x0 + dx, y0 + dy, p[2]), on_edge=c.on_edge)


def area_of(t):
    """The work area a truth dish stands in, from the layout."""
    x, y, z = t.p_WO
    if C.x_min <= x <= C.x_max and C.y_min <= y <= C.y_max:
        return "counter"
    return "top" if z > layout.rack("top").floor_z_m else "bottom"


def match(dets, truth):
    """Each truth dish to the nearest detection (xy); returns (truth, detection) pairs."""
    out = []
    for t in truth:
        d = min(dets, key=lambda d: np.hypot(*(d.pose_W[:2] - np.asarray(t.p_WO[:2]))))
        out.append((t, d))
    return out


def test_every_category_on_the_counter_and_in_the_racks_with_touching_neighbours():
    # Two rows along the counter, a front row (by the arm) and a back row, where dishes spawn.
    x, front, back = C.x_min + 0.35, C.y_max - 0.145, C.y_min + 0.15
    counter = [
        on_counter("big_plate", x, front),
        on_counter("small_plate", x + 0.125 + 0.075, front),  # touching the big plate
        on_counter("cup", x + 0.40, front + 0.05, math.pi / 2),
        on_counter("glass", x + 0.65, front), on_counter("glass", x + 0.75, front),  # touching
        on_counter("tray", x, back), on_counter("big_bowl", x + 0.35, back),
        on_counter("small_bowl", x + 0.65, back - 0.05),
    ]
    assert all(layout.spawn_reachable(*t.p_WO[:2]) for t in counter)
    truth = counter + [
        in_rack("big_plate", "bottom", 0.08, -0.15), in_rack("tray", "bottom", 0.08, 0.10),
        in_rack("cup", "top", 0.13, -0.15), in_rack("small_bowl", "top", 0.15, 0.12),
    ]
    cloud = voxel_downsample(scene_cloud(truth, spacing_m=0.004, seed=1), 0.004)
    res = objects.detect(cloud)
    assert len(res.detections) == len(truth)
    for t, d in match(res.detections, truth):
        assert d.category == t.category, (t, d.category, d.reason)
        assert np.linalg.norm(d.pose_W[:3] - t.p_WO) < 0.005, (t, d.pose_W)
        assert d.area == area_of(t)
        if t.on_edge:
            assert np.allclose(d.pose_W[3:], objects.ON_EDGE_Q)


@pytest.mark.parametrize("yaw", [0.0, math.pi / 2, math.pi, -math.pi / 2, 0.4])
def test_cup_yaw_from_its_handle(yaw):
    rng = np.random.default_rng(0)
    t = on_counter("cup", X0, Y0, yaw)
    p, _ = dish_cloud_W(t, 0.004, rng)
    est = objects.estimate_yaw("cup", p[:, :2])
    assert abs(math.remainder(est - yaw, 2 * math.pi)) < math.radians(5)
    pose, ext = objects.estimate_pose("cup", p, Z, in_rack=False)
    assert np.linalg.norm(pose[:3] - t.p_WO) < 0.004


@pytest.mark.parametrize("yaw", [0.0, math.pi / 2, 0.3])
def test_tray_yaw_up_to_a_half_turn(yaw):
    p, _ = dish_cloud_W(on_counter("tray", X0, Y0, yaw), 0.004, np.random.default_rng(0))
    est = objects.estimate_yaw("tray", p[:, :2])
    assert abs(math.remainder(est - yaw, math.pi)) < math.radians(3)


def test_midrange_beats_the_mean_when_one_side_is_seen_more():
    # a bowl whose -x side (the side a camera there sees) has four times the points of the far side
    rng = np.random.default_rng(0)
    t = on_counter("big_bowl", X0, Y0)
    p, _ = dish_cloud_W(t, 0.002, rng)
    near = p[:, 0] < X0
    p = np.vstack([p[near], p[~near][::4]])
    pose, _ = objects.estimate_pose("big_bowl", p, Z, in_rack=False)
    err_mid = np.linalg.norm(pose[:2] - t.p_WO[:2])
    err_mean = np.linalg.norm(p.mean(axis=0)[:2] - t.p_WO[:2])
    assert err_mid < 0.002 < err_mean


def test_height_from_support_and_category_not_from_the_rim():
    p, _ = dish_cloud_W(on_counter("glass", X0, Y0), 0.004, np.random.default_rng(0))
    top_only = p[p[:, 2] > Z + 0.1]  # only the top of the glass seen
    pose, _ = objects.estimate_pose("glass", top_only, Z, in_rack=False)
    assert pose[2] == pytest.approx(Z + category("glass").half_extents_m[2])


def test_colour_off_the_palette_is_reported_unknown():
    d = on_counter("small_bowl", X0, Y0, rgb=(0.5, 0.1, 0.9))
    res = objects.detect(voxel_downsample(scene_cloud([d]), 0.004))
    assert [x.category for x in res.detections] == [UNKNOWN_CATEGORY]
    assert "palette" in res.detections[0].reason
    assert np.hypot(*(res.detections[0].pose_W[:2] - [X0, Y0])) < 0.005


def test_colour_contradicted_by_size_is_unknown_with_the_reason():
    # a big bowl painted in the small plate's colour: 0.1 m tall, a small plate is 0.02 m
    d = on_counter("big_bowl", X0, Y0, rgb=category("small_plate").rgb)
    res = objects.detect(voxel_downsample(scene_cloud([d]), 0.004))
    assert [x.category for x in res.detections] == [UNKNOWN_CATEGORY]
    why = res.detections[0].reason
    assert "small_plate" in why and "height" in why and "nearest a big_bowl" in why
    assert res.detections[0].colour_says == "small_plate"  # what a placement check asks of it


def test_empty_scene_has_no_detections():
    res = objects.detect(voxel_downsample(scene_cloud([]), 0.004))
    assert res.detections == [] and len(res.planes) == 4


@pytest.mark.parametrize("seed", range(3))
def test_random_counter_scenes_with_noise(seed):
    from ttp_drake.task.scenes import random_scene

    state = random_scene(np.random.default_rng(seed), 8)
    truth = []
    for d in state.dishes:
        x, y, z, qw, qx, qy, qz = d.pose_counter
        truth.append(SynthDish(d.category, (x, y, z), 2 * math.atan2(qz, qw)))
    cloud = voxel_downsample(scene_cloud(truth, spacing_m=0.004, seed=seed, noise_m=0.001), 0.004)
    res = objects.detect(cloud)
    assert len(res.detections) == len(truth)
    for t, d in match(res.detections, truth):
        assert d.category == t.category
        assert np.linalg.norm(d.pose_W[:3] - t.p_WO) < 0.006
    assert set(CATEGORY_NAMES) >= {d.category for d in res.detections}
