import types

import numpy as np

from ttp_drake.bench import perception as bench
from ttp_drake.task import layout


def test_touching_pairs_counts_footprints_within_the_gap():
    z = layout.COUNTER_TOP_Z_M
    q0 = [1.0, 0.0, 0.0, 0.0]
    dishes = [("glass", np.array([0.0, 0.6, z, *q0]), "counter"),
              ("glass", np.array([0.101, 0.6, z, *q0]), "counter"),  # 1 mm apart
              ("glass", np.array([0.4, 0.6, z, *q0]), "counter"),
              ("glass", np.array([0.4, 0.6, 0.5, *q0]), "top")]  # racks do not count
    assert bench.touching_pairs(dishes) == 1


def test_noise_model_drops_edges_and_perturbs_with_depth():
    rng = np.random.default_rng(0)
    depth = np.full((60, 80), 1.0, np.float32)
    depth[:, 40:] = 2.0  # a depth edge at column 40
    noisy = bench.noisy_depth(depth, rng)
    lost = ~np.isfinite(noisy)
    assert lost[:, 39:41].mean() > 0.3 and lost[:, :30].mean() < 0.02
    ok = np.isfinite(noisy)
    near = (noisy - depth)[:, :30][ok[:, :30]]
    far = (noisy - depth)[:, 50:][ok[:, 50:]]
    assert 0.001 < near.std() < 0.002 and 0.005 < far.std() < 0.007  # 1.5 mm x z^2


def test_match_is_one_to_one_and_nearest_first():
    det = [types.SimpleNamespace(pose_W=np.array([0.0, 0.0, 0.5, 1, 0, 0, 0])),
           types.SimpleNamespace(pose_W=np.array([0.03, 0.0, 0.5, 1, 0, 0, 0]))]
    truth = [("cup", np.array([0.02, 0.0, 0.5, 1, 0, 0, 0]), "counter"),
             ("cup", np.array([0.5, 0.0, 0.5, 1, 0, 0, 0]), "counter")]
    assert bench.match(det, truth) == [(1, 0)]


def test_random_scenes_put_dishes_where_a_camera_frames_them():
    from ttp_drake.perception.classify import standing_extents_m
    from ttp_drake.scenario import load_scenario
    from ttp_drake.systems.point_cloud_fusion import camera_views

    views = camera_views(load_scenario().cameras)
    rng = np.random.default_rng(0)
    for _ in range(5):
        q, dishes = bench.random_scene(rng, 12, views)
        assert 1 <= len(dishes) <= 12
        for name, pose, where in dishes:
            assert where in ("counter", "top", "bottom")
            if where != "counter":
                assert q[0] > 1.0 and q[1 if where == "top" else 2] > 0.4
            e = standing_extents_m(name, where != "counter")
            if where == "counter" and abs(np.sin(2 * np.arctan2(pose[6], pose[3]))) > 0.5:  # quarter turn
                e = e[[1, 0, 2]]
            assert bench.in_view(views, pose[:3] - e / 2, pose[:3] + e / 2), (name, pose)
