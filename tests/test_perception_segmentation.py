import numpy as np

from ttp_drake.perception import segmentation as seg
from ttp_drake.perception.classify import colour_labels
from ttp_drake.perception.fusion import WORK_AREA_NAMES, work_areas
from ttp_drake.perception.synthetic import SynthDish, plane_points, scene_cloud
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category, palette


def standing(name, x, y, support_z):
    return SynthDish(name, (x, y, support_z + category(name).half_extents_m[2]))


def test_support_plane_found_near_its_known_height_and_removed():
    rng = np.random.default_rng(0)
    floor = plane_points((0, 0.6), (0, 0.6), 0.453, 0.005) + rng.normal(0, 0.0005, (14400, 3)) * [0, 0, 1]
    dish = plane_points((0.2, 0.4), (0.2, 0.4), 0.47, 0.005)  # a flat plate base above it
    keep, normal, z = seg.fit_support_plane(np.vstack([floor, dish]), known_z_m=0.45)
    assert normal is not None and normal[2] > 0.999 and abs(z - 0.453) < 1e-3
    assert keep[len(floor):].all() and keep[:len(floor)].mean() < 0.01


def test_no_plane_near_the_known_height_falls_back_to_it():
    pts = plane_points((0, 0.3), (0, 0.3), 0.60, 0.005)
    keep, normal, z = seg.fit_support_plane(pts, known_z_m=0.45)
    assert normal is None and z == 0.45 and keep.all()


def test_dbscan_separates_blobs():
    a = plane_points((0, 0.05), (0, 0.05), 0.5, 0.004)
    labels = seg.dbscan(np.vstack([a, a + [0.2, 0, 0]]), 0.012, 5)
    assert len(set(labels[: len(a)])) == 1 and len(set(labels[len(a):])) == 1 and labels[0] != labels[-1]


def test_split_oversized_cuts_touching_same_colour_dishes():
    ring = lambda cx: np.stack([cx + 0.05 * np.cos(t), 0.05 * np.sin(t)], 1)  # noqa: E731
    t = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    xy = np.vstack([ring(0.0), ring(0.1), ring(0.2)])  # three glasses in a row, touching
    parts = seg.split_oversized(xy, CATEGORY_NAMES.index("glass"), in_rack=False, slack_m=0.03)
    centres = sorted(round(float(xy[p, 0].mean()), 2) for p in parts)
    assert len(parts) == 3 and centres == [0.0, 0.1, 0.2]
    assert len(seg.split_oversized(ring(0.0), CATEGORY_NAMES.index("glass"), False, 0.03)) == 1


def test_split_two_trays_side_by_side_across_their_short_axis():
    tray = plane_points((-0.101, 0.101), (-0.138, 0.138), 0, 0.005)[:, :2]
    xy = np.vstack([tray, tray + [0.203, 0.0]])  # 0.405 x 0.276: the long side is across
    parts = seg.split_oversized(xy, CATEGORY_NAMES.index("tray"), False, 0.03)
    assert len(parts) == 2 and all(abs(np.ptp(xy[p, 0]) - 0.2) < 0.01 for p in parts)


def test_merge_fragments_joins_a_floor_to_its_wall_and_a_handle_to_its_cup():
    t = np.linspace(0, 2 * np.pi, 100, endpoint=False)
    wall = np.stack([0.08 * np.cos(t), 0.08 * np.sin(t)], 1)
    floor = plane_points((-0.04, 0.04), (-0.04, 0.04), 0, 0.005)[:, :2]
    other = wall + [0.3, 0]
    groups = seg.merge_fragments([floor, wall, other], CATEGORY_NAMES.index("small_bowl"), False)
    assert sorted(sorted(g) for g in groups) == [[0, 1], [2]]
    body = np.stack([0.054 * np.cos(t), 0.054 * np.sin(t)], 1)
    handle = plane_points((0.07, 0.096), (-0.006, 0.006), 0, 0.003)[:, :2]
    neighbour = body + [0.0, 0.109]  # another cup touching: two cups do not fit one
    groups = seg.merge_fragments([body, handle, neighbour], CATEGORY_NAMES.index("cup"), False)
    assert sorted(sorted(g) for g in groups) == [[0, 1], [2]]


def test_small_and_large_clusters_are_rejected_with_a_reason():
    few = plane_points((0.0, 0.02), (0.5, 0.52), 0.48, 0.005)
    xyz = np.vstack([few, plane_points((-0.4, 0.6), (0.4, 0.5), 0.50, 0.004)])  # and a 1 m red sheet
    rgb = np.tile(palette()["cup"], (len(xyz), 1))
    area = np.zeros(len(xyz), np.int8)
    out = seg.segment(xyz, rgb, area, work_areas(), WORK_AREA_NAMES, colour_labels)
    kinds = sorted(r.kind for r in out.rejected)
    assert out.clusters == [] and kinds == [seg.TOO_FEW_POINTS, seg.TOO_LARGE]
    assert sorted(r.reason for r in out.rejected)[0].startswith(f"too few points ({len(few)} < ")


def test_segment_finds_every_dish_of_a_scene():
    x, y = layout.COUNTER.center
    rack_x = layout.rack("top").center_x_m(True)
    top = layout.rack("top").floor_z_m
    dishes = [standing("big_bowl", x, y, layout.COUNTER_TOP_Z_M),
              standing("small_bowl", x + 0.095 + 0.082, y, layout.COUNTER_TOP_Z_M),  # touching
              standing("glass", rack_x, -0.1, top), standing("glass", rack_x, 0.0, top)]
    assert all(layout.spawn_reachable(*d.p_WO[:2]) for d in dishes[:2])
    cloud = scene_cloud(dishes, spacing_m=0.005)
    out = seg.segment(cloud.xyz, cloud.rgb, cloud.area, work_areas(), WORK_AREA_NAMES, colour_labels)
    found = sorted(CATEGORY_NAMES[c.label] for c in out.clusters)
    assert found == ["big_bowl", "glass", "glass", "small_bowl"]
    assert {p.area: p.normal is not None for p in out.planes} == dict.fromkeys(WORK_AREA_NAMES, True)


def test_min_area_rect_of_a_turned_unevenly_sampled_rectangle():
    rng = np.random.default_rng(0)
    pts = rng.uniform([-0.138, -0.101], [0.138, 0.101], (3000, 2))
    pts = np.vstack([pts, pts[pts[:, 0] > 0.1].repeat(5, axis=0)])  # one end seen much more
    a = 0.5
    R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    rect_R, ext = seg.min_area_rect(pts @ R.T)
    assert np.allclose(ext, [0.276, 0.202], atol=0.003)
    assert abs(abs(rect_R[:, 0] @ R[:, 0]) - 1) < 1e-3  # long axis found


def test_split_two_trays_offset_from_each_other():
    tray = plane_points((-0.138, 0.138), (-0.101, 0.101), 0, 0.005)[:, :2]  # turned a quarter
    xy = np.vstack([tray + [0.308, 0.96], tray + [0.601, 1.015]])  # 1.7 cm apart, offset 5.5 cm
    parts = seg.split_oversized(xy, CATEGORY_NAMES.index("tray"), False, 0.03)
    centres = sorted(tuple(np.round(xy[p].mean(axis=0), 2)) for p in parts)
    assert len(parts) == 2 and np.allclose(centres, [(0.31, 0.96), (0.60, 1.02)], atol=0.011)


def test_kmeans_separates_blobs_deterministically():
    a = plane_points((0, 0.1), (0, 0.1), 0, 0.01)[:, :2]
    xy = np.vstack([a, a + [0.3, 0.0], a + [0.0, 0.3]])
    labels = seg.kmeans_xy(xy, 3)
    n = len(a)
    assert all(len(set(labels[i * n:(i + 1) * n])) == 1 for i in range(3)) and len(set(labels)) == 3
    assert np.array_equal(labels, seg.kmeans_xy(xy, 3))
