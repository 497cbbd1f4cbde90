"""Free space from depth images: whether the cameras see through where a dish would stand."""

import numpy as np
import pytest

from ttp_drake.perception.free_space import dish_points_O, empty_fraction, seen_past
from ttp_drake.perception.fusion import CameraView, Intrinsics
from ttp_drake.task.categories import category

K = Intrinsics.from_fov_y(320, 240, np.radians(60))


def _looking_down(height_m: float) -> CameraView:
    """A camera `height_m` above the origin, looking straight down (+z of C along -z of W)."""
    X_WC = np.eye(4)
    X_WC[:3, :3] = np.diag([1.0, -1.0, -1.0])
    X_WC[2, 3] = height_m
    return CameraView(K, X_WC)


def _depth_of_plane(view: CameraView, z_W: float) -> np.ndarray:
    return np.full((K.height, K.width), view.X_WC[2, 3] - z_W, np.float32)


def _depth_with_dish(view: CameraView, cat: str, X_WO: np.ndarray, floor_z: float) -> np.ndarray:
    """The floor, and the dish's surface points splatted as 15 x 15 pixel patches."""
    depth = _depth_of_plane(view, floor_z)
    p_W = dish_points_O(cat) @ X_WO[:3, :3].T + X_WO[:3, 3]
    for x, y, z in p_W:
        zc = view.X_WC[2, 3] - z
        u, v = int(K.fx * x / zc + K.cx), int(K.fy * -y / zc + K.cy)
        patch = (slice(max(0, v - 7), v + 8), slice(max(0, u - 7), u + 8))
        depth[patch] = np.minimum(depth[patch], zc)
    return depth


@pytest.mark.parametrize("cat", ["cup", "big_plate", "tray"])
def test_every_category_has_surface_points_within_its_box(cat):
    p = dish_points_O(cat)
    assert len(p) >= 5
    assert np.all(np.abs(p) <= np.asarray(category(cat).half_extents_m) + 1e-9)


def test_a_point_is_seen_past_only_where_the_depth_lies_beyond_it():
    view = _looking_down(1.5)
    p = np.array([[0.0, 0.0, 0.5], [0.1, 0.05, 0.5]])
    assert seen_past(p, _depth_of_plane(view, 0.0), view).tolist() == [True, True]  # floor 0.5 m below
    assert seen_past(p, _depth_of_plane(view, 0.49), view).tolist() == [False, False]  # a surface there
    assert seen_past(p, _depth_of_plane(view, 0.8), view).tolist() == [False, False]  # something in front
    far = np.array([[5.0, 0.0, 0.5], [0.0, 0.0, 2.0]])  # out of the image; behind the camera
    assert seen_past(far, _depth_of_plane(view, 0.0), view).tolist() == [False, False]


def test_a_dish_absent_from_its_place_leaves_it_empty_and_one_there_or_hidden_does_not():
    view = _looking_down(1.4)
    X_WO = np.eye(4)
    X_WO[:3, 3] = [0.05, -0.03, 0.5]
    floor = _depth_of_plane(view, 0.0)
    assert empty_fraction("big_bowl", X_WO, [(floor, view)]) == 1.0
    there = _depth_with_dish(view, "big_bowl", X_WO, 0.0)
    assert empty_fraction("big_bowl", X_WO, [(there, view)]) == 0.0
    # 1 cm off the pose checked: still there
    off = X_WO.copy()
    off[0, 3] += 0.01
    assert empty_fraction("big_bowl", X_WO, [(_depth_with_dish(view, "big_bowl", off, 0.0), view)]) < 0.5
    # hidden under something nearer the camera: nothing seen past
    assert empty_fraction("big_bowl", X_WO, [(_depth_of_plane(view, 0.9), view)]) == 0.0
    # one camera seeing past is enough
    assert empty_fraction("big_bowl", X_WO, [(_depth_of_plane(view, 0.9), view), (floor, view)]) == 1.0
