"""Fusion: each camera's depth and colour images to one coloured point cloud in the world.

A camera C follows Drake's convention (RgbdSensor, CameraInfo): +x right, +y down, +z along
the optical axis; pixel (u, v) at depth z (metres along +z) is the point
((u - cx) z / fx, (v - cy) z / fy, z) in C. Invalid depths (0, NaN, +inf, or outside the
camera's range) give no point. Each camera's points go to the world with its pose X_WC; the
clouds are merged, cropped to the work areas (boxes from `task.layout`), and voxel
downsampled (the mean position and colour of the points in each voxel, per work area).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ttp_drake.task import layout


@dataclass(frozen=True)
class Intrinsics:
    """A pinhole camera's image size and intrinsics in pixels (Drake's CameraInfo)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @staticmethod
    def from_camera_info(info) -> Intrinsics:
        return Intrinsics(info.width(), info.height(), info.focal_x(), info.focal_y(),
                          info.center_x(), info.center_y())

    @staticmethod
    def from_fov_y(width: int, height: int, fov_y_rad: float) -> Intrinsics:
        """Square pixels, principal point at the image centre (Drake's CameraInfo(w, h, fov_y))."""
        f = height / 2.0 / np.tan(fov_y_rad / 2.0)
        return Intrinsics(width, height, f, f, width / 2.0 - 0.5, height / 2.0 - 0.5)

    def project(self, p_C: np.ndarray) -> np.ndarray:
        """Pixel coordinates (N, 2) of points (N, 3) in the camera frame."""
        p_C = np.asarray(p_C, dtype=float).reshape(-1, 3)
        return np.stack([self.fx * p_C[:, 0] / p_C[:, 2] + self.cx,
                         self.fy * p_C[:, 1] / p_C[:, 2] + self.cy], axis=1)


@dataclass
class Cloud:
    """A coloured cloud: positions (N, 3) in the world, colours (N, 3) in [0, 1], and each
    point's work-area index into `WORK_AREA_NAMES` (-1: not cropped yet)."""

    xyz: np.ndarray
    rgb: np.ndarray
    area: np.ndarray

    def __len__(self) -> int:
        return len(self.xyz)

    @staticmethod
    def empty() -> Cloud:
        return Cloud(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0, dtype=np.int8))


def _valid_depth(depth: np.ndarray, K: Intrinsics, z_range_m: tuple[float, float],
                 stride: int) -> tuple[np.ndarray, np.ndarray]:
    """The strided depth image (H', W') and the mask of its usable pixels."""
    depth = np.asarray(depth, dtype=np.float32)
    if depth.ndim == 3:
        depth = depth[..., 0]
    if depth.shape != (K.height, K.width):
        raise ValueError(f"depth image is {depth.shape[1]}x{depth.shape[0]}, intrinsics say "
                         f"{K.width}x{K.height}")
    d = depth[::stride, ::stride]
    return d, np.isfinite(d) & (d > max(z_range_m[0], 0.0)) & (d < z_range_m[1])


def depth_to_points_C(depth: np.ndarray, K: Intrinsics, rgb: np.ndarray | None = None,
                      z_range_m: tuple[float, float] = (0.0, np.inf),
                      stride: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Back-project a depth image (H, W) in metres to points (N, 3) in the camera frame.

    rgb: (H, W, 3 or 4) uint8 or float image aligned with the depth image; the colours of the
    kept pixels come back in [0, 1] (zeros without an image). `stride` keeps every n-th
    row and column (a cheap downsample before the voxel grid).
    """
    d, ok = _valid_depth(depth, K, z_range_m, stride)
    v, u = np.mgrid[0:K.height:stride, 0:K.width:stride]
    z = d[ok].astype(float)
    x = (u[ok] - K.cx) * z / K.fx
    y = (v[ok] - K.cy) * z / K.fy
    p_C = np.stack([x, y, z], axis=1)
    if rgb is None:
        colours = np.zeros_like(p_C)
    else:
        rgb = np.asarray(rgb)
        if rgb.shape[:2] != depth.shape:
            raise ValueError(f"colour image {rgb.shape[:2]} and depth image {depth.shape} differ")
        c = rgb[::stride, ::stride, :3][ok]
        colours = c.astype(float) / 255.0 if rgb.dtype == np.uint8 else c.astype(float)
    return p_C, colours


def transform_points(X_AB: np.ndarray, p_B: np.ndarray) -> np.ndarray:
    """p_A = X_AB p_B for a 4x4 homogeneous transform (or a Drake RigidTransform)."""
    T = X_AB.GetAsMatrix4() if hasattr(X_AB, "GetAsMatrix4") else np.asarray(X_AB, dtype=float)
    # einsum, not `@`: a (N, 3) x (3, 3) product gains nothing from BLAS threads, and on a
    # busy machine their start-up costs more than the product.
    return np.einsum("ij,nj->ni", T[:3, :3], p_B) + T[:3, 3]


_RAYS: dict[tuple, np.ndarray] = {}


def rays_W(K: Intrinsics, X_WC, stride: int) -> np.ndarray:
    """(H', W', 3) world directions of the pixels' rays scaled to unit depth along the optical
    axis, so that p_W = p_WC + z * ray (cached per camera; the cameras do not move)."""
    T = X_WC.GetAsMatrix4() if hasattr(X_WC, "GetAsMatrix4") else np.asarray(X_WC, dtype=float)
    key = (K, stride, T.tobytes())
    if key not in _RAYS:
        if len(_RAYS) > 64:
            _RAYS.clear()
        v, u = np.mgrid[0:K.height:stride, 0:K.width:stride]
        d_C = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones(u.shape)], axis=-1)
        _RAYS[key] = np.einsum("ij,hwj->hwi", T[:3, :3], d_C).astype(np.float32)
    return _RAYS[key]


def camera_cloud_W(depth: np.ndarray, rgb: np.ndarray | None, K: Intrinsics, X_WC,
                   z_range_m: tuple[float, float] = (0.0, np.inf), stride: int = 1) -> Cloud:
    """One camera's images to a coloured cloud in the world frame (not cropped); the same
    points as `transform_points(X_WC, depth_to_points_C(...))`, from cached rays."""
    d, ok = _valid_depth(depth, K, z_range_m, stride)
    T = X_WC.GetAsMatrix4() if hasattr(X_WC, "GetAsMatrix4") else np.asarray(X_WC, dtype=float)
    # float32 until the crop: a camera's millimetres need no more, and it halves the traffic.
    p_W = rays_W(K, T, stride)[ok] * d[ok][:, None] + T[:3, 3].astype(np.float32)
    if rgb is None:
        colours = np.zeros_like(p_W)
    else:
        rgb = np.asarray(rgb)
        if rgb.shape[:2] != depth.shape:
            raise ValueError(f"colour image {rgb.shape[:2]} and depth image {depth.shape} differ")
        c = rgb[::stride, ::stride, :3][ok]
        colours = c.astype(np.float32) / np.float32(255.0) if rgb.dtype == np.uint8 else c.astype(np.float32)
    return Cloud(p_W, colours, np.full(len(p_W), -1, dtype=np.int8))


def merge(clouds: list[Cloud]) -> Cloud:
    if not clouds:
        return Cloud.empty()
    return Cloud(np.concatenate([c.xyz for c in clouds]), np.concatenate([c.rgb for c in clouds]),
                 np.concatenate([c.area for c in clouds]))


@dataclass(frozen=True)
class WorkArea:
    """An axis-aligned box of the world where dishes may stand, above a horizontal support."""

    name: str
    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    support_z_m: float  # height of the surface the dishes stand on

    def contains(self, xyz: np.ndarray) -> np.ndarray:
        xyz = np.asarray(xyz).reshape(-1, 3)
        m = (xyz[:, 0] >= self.lo[0]) & (xyz[:, 0] <= self.hi[0])
        m &= (xyz[:, 1] >= self.lo[1]) & (xyz[:, 1] <= self.hi[1])
        m &= (xyz[:, 2] >= self.lo[2]) & (xyz[:, 2] <= self.hi[2])
        return m


WORK_AREA_NAMES: tuple[str, ...] = ("counter", "top", "bottom", "sink")
_BELOW_M = 0.015  # the crop starts this far below the support, so RANSAC sees the plane
_RACK_ROOM_M = 0.285  # headroom of the bottom rack (a big plate on edge is 0.262 m tall)


def work_areas() -> dict[str, WorkArea]:
    """The four work areas of `task.layout`. A rack's box spans its travel (pushed in to
    pulled out), so one crop serves every dishwasher state."""
    c = layout.COUNTER
    out = {"counter": WorkArea("counter", (c.x_min, c.y_min, layout.COUNTER_TOP_Z_M - _BELOW_M),
                               (c.x_max, c.y_max, layout.COUNTER_TOP_Z_M + 0.30),
                               layout.COUNTER_TOP_Z_M)}
    for name in ("top", "bottom"):
        spec = layout.rack(name)
        depth, width = spec.inner_size_m
        x_lo = spec.center_x_m(True) - depth / 2
        x_hi = spec.center_x_m(False) + depth / 2
        top = spec.floor_z_m + (_RACK_ROOM_M if name == "bottom" else 0.30)
        out[name] = WorkArea(name, (x_lo, -width / 2, spec.floor_z_m - _BELOW_M),
                             (x_hi, width / 2, top), spec.floor_z_m)
    s = layout.SINK
    floor = layout.COUNTER_TOP_Z_M - layout.SINK_DEPTH_M
    out["sink"] = WorkArea("sink", (s.x_min, s.y_min, floor - _BELOW_M),
                           (s.x_max, s.y_max, layout.COUNTER_TOP_Z_M + 0.30), floor)
    return out


def crop_to_work_areas(cloud: Cloud, areas: dict[str, WorkArea] | None = None) -> Cloud:
    """The points inside some work area, each labelled with its area's index. Where boxes
    overlap (the racks' travel above the open door) the first area in
    `WORK_AREA_NAMES` order that contains a point claims it."""
    areas = areas or work_areas()
    lo = np.min([a.lo for a in areas.values()], axis=0)
    hi = np.max([a.hi for a in areas.values()], axis=0)
    near = np.flatnonzero(WorkArea("all", tuple(lo), tuple(hi), 0.0).contains(cloud.xyz))
    xyz = cloud.xyz[near]
    label = np.full(len(near), -1, dtype=np.int8)
    for i, name in enumerate(WORK_AREA_NAMES):
        if name in areas:
            label[(label < 0) & areas[name].contains(xyz)] = i
    keep = near[label >= 0]
    return Cloud(cloud.xyz[keep], cloud.rgb[keep], label[label >= 0])


def voxel_downsample(cloud: Cloud, voxel_m: float) -> Cloud:
    """One point per occupied voxel (and work area): the mean position and colour of its points."""
    if len(cloud) == 0:
        return cloud
    if voxel_m <= 0:
        raise ValueError(f"voxel size must be positive, got {voxel_m}")
    keys = np.floor(cloud.xyz / np.float32(voxel_m)).astype(np.int64)
    keys -= keys.min(axis=0)
    span = keys.max(axis=0) + 1
    flat = (keys[:, 0] * span[1] + keys[:, 1]) * span[2] + keys[:, 2]
    flat = flat * (len(WORK_AREA_NAMES) + 1) + (cloud.area.astype(np.int64) + 1)
    uniq, inverse, counts = np.unique(flat, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    n = len(uniq)
    xyz = np.column_stack([np.bincount(inverse, cloud.xyz[:, k], n) for k in range(3)]) / counts[:, None]
    rgb = np.column_stack([np.bincount(inverse, cloud.rgb[:, k], n) for k in range(3)]) / counts[:, None]
    area = (uniq % (len(WORK_AREA_NAMES) + 1) - 1).astype(np.int8)
    return Cloud(xyz, rgb, area)


@dataclass(frozen=True)
class CameraView:
    """What fusion needs of one camera: its intrinsics and its pose in the world."""

    K: Intrinsics
    X_WC: np.ndarray  # 4x4


def fuse(images: list[tuple[np.ndarray, np.ndarray | None]], cameras: list[CameraView],
         voxel_m: float = 0.005, areas: dict[str, WorkArea] | None = None,
         stride: int = 1, max_range_m: float = 4.0) -> Cloud:
    """(depth, rgb) per camera -> one cropped, downsampled, coloured world cloud."""
    if len(images) != len(cameras):
        raise ValueError(f"{len(images)} image pairs for {len(cameras)} cameras")
    clouds = []
    for (depth, rgb), cam in zip(images, cameras):
        c = camera_cloud_W(depth, rgb, cam.K, cam.X_WC, (0.0, max_range_m), stride)
        clouds.append(crop_to_work_areas(c, areas))
    return voxel_downsample(merge(clouds), voxel_m)
