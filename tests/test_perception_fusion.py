import math

import numpy as np
import pytest

from ttp_drake.perception import fusion
from ttp_drake.perception.fusion import Cloud, Intrinsics
from ttp_drake.task import layout


def look_at(p_WC, target):
    """X_WC (4x4) of a Drake camera (+z forward, +y down) at p_WC looking at target."""
    z = np.asarray(target, float) - p_WC
    z /= np.linalg.norm(z)
    x = np.cross(z, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, z])
    T[:3, 3] = p_WC
    return T


def render_patch(K, X_WC, z_W, x_lim, y_lim, rgb):
    """Depth and colour images of a horizontal rectangle at height z_W (ray casting)."""
    v, u = np.mgrid[0:K.height, 0:K.width]
    d_C = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones(u.shape)], -1)  # depth-1 rays
    R, p = X_WC[:3, :3], X_WC[:3, 3]
    d_W = d_C @ R.T
    t = (z_W - p[2]) / d_W[..., 2]  # camera depth of the hit, since d_C has z = 1
    hit = p + t[..., None] * d_W
    inside = (t > 0) & (np.abs(hit[..., 0] - np.mean(x_lim)) <= np.ptp(x_lim) / 2) \
        & (np.abs(hit[..., 1] - np.mean(y_lim)) <= np.ptp(y_lim) / 2)
    depth = np.where(inside, t, np.inf).astype(np.float32)
    img = np.zeros((K.height, K.width, 4), np.uint8)
    img[inside, :3] = rgb
    return depth, img


def test_back_projection_inverts_projection():
    K = Intrinsics.from_fov_y(64, 48, math.radians(45))
    rng = np.random.default_rng(0)
    depth = rng.uniform(0.5, 2.0, (48, 64)).astype(np.float32)
    p_C, _ = fusion.depth_to_points_C(depth, K)
    uv = K.project(p_C)
    v, u = np.mgrid[0:48, 0:64]
    assert np.allclose(uv, np.stack([u.ravel(), v.ravel()], 1), atol=1e-4)
    assert np.allclose(p_C[:, 2], depth.ravel())


def test_invalid_depths_give_no_points_and_colours_follow():
    K = Intrinsics(4, 2, 2.0, 2.0, 1.5, 0.5)
    depth = np.array([[1.0, 0.0, np.inf, np.nan], [2.0, 5.0, 1.5, 1.0]], np.float32)
    rgb = np.zeros((2, 4, 4), np.uint8)
    rgb[1, 2, :3] = (255, 0, 51)
    p, c = fusion.depth_to_points_C(depth, K, rgb, z_range_m=(0.1, 4.0))
    assert len(p) == 4  # 0, inf, nan and 5 m (beyond range) dropped
    assert np.allclose(c[2], [1.0, 0.0, 0.2])
    assert np.allclose(p[2], [(2 - 1.5) * 1.5 / 2, (1 - 0.5) * 1.5 / 2, 1.5])


def test_image_size_mismatch_is_an_error():
    with pytest.raises(ValueError, match="intrinsics say"):
        fusion.depth_to_points_C(np.ones((10, 10)), Intrinsics(20, 10, 1, 1, 0, 0))


def test_two_cameras_fuse_points_back_to_the_world():
    K = Intrinsics.from_fov_y(320, 240, math.radians(50))
    # a coloured 10 cm square patch on the counter, seen from two sides
    x, y = layout.COUNTER.center
    z = layout.COUNTER_TOP_Z_M
    cams = [fusion.CameraView(K, look_at(np.array([x, y, z]) + off, [x, y, z]))
            for off in ([-0.6, 0.0, 0.85], [0.4, -0.7, 0.75])]
    images = [render_patch(c.K, c.X_WC, z + 0.05, (x - 0.05, x + 0.05), (y - 0.05, y + 0.05),
                           (200, 30, 30)) for c in cams]
    cloud = fusion.fuse(images, cams, voxel_m=0.004)
    assert len(cloud) > 100
    assert np.all(cloud.area == fusion.WORK_AREA_NAMES.index("counter"))
    # every fused point lies on the patch (a point and its voxel mean stay within a voxel)
    assert np.abs(cloud.xyz[:, 2] - (z + 0.05)).max() < 1e-5
    assert np.all(np.abs(cloud.xyz[:, 0] - x) <= 0.0501) and np.all(np.abs(cloud.xyz[:, 1] - y) <= 0.0501)
    assert np.allclose(cloud.rgb, [200 / 255, 30 / 255, 30 / 255])


def test_crop_labels_each_work_area_and_drops_the_rest():
    areas = fusion.work_areas()
    pts = np.array([[*np.mean([areas[n].lo, areas[n].hi], axis=0)] for n in fusion.WORK_AREA_NAMES]
                   + [[0.0, 0.0, 1.5], [0.0, 0.0, 0.0]])
    c = fusion.crop_to_work_areas(Cloud(pts, np.zeros_like(pts), np.full(len(pts), -1, np.int8)))
    assert list(c.area) == [0, 1, 2, 3]


def test_rack_crop_spans_the_travel():
    top = fusion.work_areas()["top"]
    for out in (True, False):
        p = layout.rack_pose_W("top", out)[:3] + [0, 0, 0.05]
        assert top.contains(p)[0]


def test_voxel_downsample_averages_per_voxel_and_area():
    xyz = np.array([[0.001, 0.001, 0.001], [0.003, 0.003, 0.003], [0.011, 0.0, 0.0], [0.002, 0.002, 0.002]])
    rgb = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [1.0, 1.0, 1.0]])
    c = fusion.voxel_downsample(Cloud(xyz, rgb, np.array([0, 0, 0, 1], np.int8)), 0.01)
    assert len(c) == 3
    i = int(np.flatnonzero((c.area == 0) & (c.xyz[:, 0] < 0.01))[0])
    assert np.allclose(c.xyz[i], [0.002, 0.002, 0.002]) and np.allclose(c.rgb[i], [0.5, 0.5, 0])
    with pytest.raises(ValueError):
        fusion.voxel_downsample(c, 0.0)


@pytest.mark.parametrize("stride", [1, 3])
def test_cached_rays_give_the_back_projected_points(stride):
    K = Intrinsics.from_fov_y(40, 30, math.radians(50))
    X_WC = look_at(np.array([0.3, -0.2, 1.2]), [0.0, 0.5, 0.45])
    rng = np.random.default_rng(1)
    depth = rng.uniform(0.5, 2.0, (30, 40)).astype(np.float32)
    depth[3, 4] = np.inf
    rgb = rng.integers(0, 255, (30, 40, 4), dtype=np.uint8)
    for _ in range(2):  # the second call reads the cache
        c = fusion.camera_cloud_W(depth, rgb, K, X_WC, stride=stride)
        p_C, col = fusion.depth_to_points_C(depth, K, rgb, stride=stride)
        assert np.allclose(c.xyz, fusion.transform_points(X_WC, p_C), atol=1e-6)  # float32: a micrometre
        assert np.allclose(c.rgb, col)
