"""Segmentation: support planes out, the rest clustered, clusters split and filtered.

- Support planes: in each work area, RANSAC (open3d `segment_plane`) finds the dominant
  plane; it is accepted as the support when it is horizontal (normal within
  `max_tilt_deg` of z) and lies within `max_offset_m` of the area's known support height
  (a big plate's flat base is a plane too, but not at the counter's height). Its inliers
  and everything below it (plus the threshold) are removed. Without an accepted plane the
  known height is used, and the result says so.
- Clustering: DBSCAN (open3d `cluster_dbscan`) on the remaining points of each colour label
  separately, so two touching dishes of different colours come out as two clusters.
  Neutral (furniture) points are not clustered.
- Splitting: a cluster longer than its category allows (same-colour dishes touching) is cut
  in two along its principal axis by 2-means, recursively.
- Filtering: a cluster with too few points or larger than any dish is rejected, with the
  reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ttp_drake.perception.classify import NEUTRAL, UNKNOWN, standing_extents_m
from ttp_drake.task.categories import CATEGORY_NAMES


@dataclass(frozen=True)
class SegmentationConfig:
    plane_threshold_m: float = 0.004
    plane_iterations: int = 200
    max_tilt_deg: float = 8.0
    max_offset_m: float = 0.02
    dbscan_eps_m: float = 0.012
    dbscan_min_points: int = 6
    min_points: int = 25
    max_extent_m: float = 0.30  # a piece longer than any dish (a big plate is 0.262 m)
    max_group_m: float = 0.80  # a cluster longer than three big plates is not dishes
    split_slack: float = 1.25  # split when longer than this times the category's length
    seed: int = 0


@dataclass
class PlaneResult:
    area: str
    support_z_m: float
    normal: np.ndarray | None  # None: no plane accepted, the known height was used
    removed: int


@dataclass
class Rejected:
    area: str
    points: int
    extent_m: float
    reason: str


@dataclass
class Cluster:
    """Indices into the cloud it came from, its colour label and its work area."""

    indices: np.ndarray
    label: int  # index into CATEGORY_NAMES, or UNKNOWN
    area: str
    support_z_m: float


@dataclass
class Segmentation:
    clusters: list[Cluster] = field(default_factory=list)
    rejected: list[Rejected] = field(default_factory=list)
    planes: list[PlaneResult] = field(default_factory=list)


def _o3d_cloud(xyz: np.ndarray):
    import open3d as o3d

    pc = o3d.geometry.PointCloud()
    pc.points = o3d.utility.Vector3dVector(np.ascontiguousarray(xyz, dtype=float))
    return pc


def fit_support_plane(xyz: np.ndarray, known_z_m: float, cfg: SegmentationConfig = SegmentationConfig()
                      ) -> tuple[np.ndarray, np.ndarray | None, float]:
    """RANSAC for the support plane near `known_z_m`.

    Returns (keep mask: points above the support, plane normal or None, support height)."""
    import open3d as o3d

    xyz = np.asarray(xyz, dtype=float).reshape(-1, 3)
    normal, z0 = None, known_z_m
    if len(xyz) >= 3:
        o3d.utility.random.seed(cfg.seed)
        # Only points near the known height vote, so a dish's flat base cannot win.
        near = np.abs(xyz[:, 2] - known_z_m) <= cfg.max_offset_m
        if near.sum() >= 50:
            (a, b, c, d), _inl = _o3d_cloud(xyz[near]).segment_plane(
                cfg.plane_threshold_m, 3, cfg.plane_iterations)
            scale = np.linalg.norm([a, b, c])
            n, d = np.array([a, b, c]) / scale, d / scale
            if n[2] < 0:
                n, d = -n, -d
            if n[2] >= np.cos(np.radians(cfg.max_tilt_deg)):
                centre = xyz[near].mean(axis=0)
                z_c = -(d + n[0] * centre[0] + n[1] * centre[1]) / n[2]  # plane height there
                if abs(z_c - known_z_m) <= cfg.max_offset_m:
                    height = xyz @ n + d  # signed distance above the plane
                    return height > cfg.plane_threshold_m, n, float(z_c)
    return xyz[:, 2] > z0 + cfg.plane_threshold_m, normal, z0


def dbscan(xyz: np.ndarray, eps_m: float, min_points: int) -> np.ndarray:
    """DBSCAN labels (N,) from open3d; -1 is noise."""
    if len(xyz) == 0:
        return np.zeros(0, dtype=np.int64)
    return np.asarray(_o3d_cloud(xyz).cluster_dbscan(eps_m, min_points, print_progress=False),
                      dtype=np.int64)


def principal_axes_xy(xy: np.ndarray) -> np.ndarray:
    """2x2 rotation whose columns are the major and minor axes of points (N, 2)."""
    xy = np.asarray(xy, dtype=float)
    if len(xy) < 3:
        return np.eye(2)
    w, v = np.linalg.eigh(np.cov((xy - xy.mean(axis=0)).T))
    major = v[:, np.argmax(w)]
    return np.array([[major[0], -major[1]], [major[1], major[0]]])


def extent_along_axes(xy: np.ndarray, R: np.ndarray, q: float = 1.0) -> np.ndarray:
    """Extents (2,) of points (N, 2) along R's columns, between the q-th and (100-q)-th
    percentiles (q = 0: the full range)."""
    local = np.asarray(xy) @ R
    lo, hi = np.percentile(local, [q, 100.0 - q], axis=0)
    return hi - lo


def grid_partition(xy: np.ndarray, n_long: int, n_wide: int) -> np.ndarray:
    """Labels (N,) cutting points (N, 2) into n_long x n_wide equal cells of their extent
    along the principal axes: same-category dishes touching in a row (or a block) have equal
    footprints, so equal cells put one dish in each (k-means on rings would not: a ring is not
    a blob, and its centre drifts towards the neighbours)."""
    xy = np.asarray(xy, dtype=float)
    local = (xy - xy.mean(axis=0)) @ principal_axes_xy(xy)
    lo, hi = local.min(axis=0), local.max(axis=0)
    span = np.maximum(hi - lo, 1e-9)
    i = np.clip(((local[:, 0] - lo[0]) / span[0] * n_long).astype(int), 0, n_long - 1)
    j = np.clip(((local[:, 1] - lo[1]) / span[1] * n_wide).astype(int), 0, n_wide - 1)
    return i * n_wide + j


def _footprint_m(label: int, in_rack: bool) -> tuple[float, float]:
    """(length, width) of a category's footprint as it stands; the largest dish's if unknown."""
    names = CATEGORY_NAMES if label < 0 else (CATEGORY_NAMES[label],)
    e = max((sorted(standing_extents_m(n, in_rack)[:2], reverse=True) for n in names), key=lambda e: e[0])
    return float(e[0]), float(e[1])


def split_oversized(xy: np.ndarray, label: int, in_rack: bool, slack: float) -> list[np.ndarray]:
    """Index arrays of the pieces of a cluster: one when it fits its category's footprint,
    else cut into as many equal cells as dishes the extents hold (same-colour dishes touching)."""
    idx = np.arange(len(xy))
    if len(xy) < 8:
        return [idx]
    length, width = extent_along_axes(xy, principal_axes_xy(xy), q=1.0)
    L, W = _footprint_m(label, in_rack)
    if length <= slack * L and width <= slack * max(W, 0.5 * L):
        return [idx]
    n_long = max(1, int(round(length / L)))
    n_wide = max(1, int(round(width / W))) if width > slack * W else 1
    if n_long * n_wide == 1:
        n_long = 2
    labels = grid_partition(xy, n_long, n_wide)
    return [idx[labels == k] for k in range(n_long * n_wide) if np.any(labels == k)]


def merge_nested(xy_parts: list[np.ndarray], margin_m: float = 0.01) -> list[list[int]]:
    """Groups of parts (each (N_i, 2) points) to merge: a part whose bounding box lies inside
    another's (plus a margin) belongs to it (a bowl's floor seen apart from its wall)."""
    boxes = [(p.min(axis=0), p.max(axis=0)) for p in xy_parts]
    order = sorted(range(len(xy_parts)), key=lambda i: -np.prod(boxes[i][1] - boxes[i][0]))
    owner: dict[int, int] = {}
    for rank, i in enumerate(order):
        for j in order[:rank]:
            if j in owner:
                continue
            lo, hi = boxes[j]
            if np.all(boxes[i][0] >= lo - margin_m) and np.all(boxes[i][1] <= hi + margin_m):
                owner[i] = j
                break
    groups: dict[int, list[int]] = {}
    for i in order:
        groups.setdefault(owner.get(i, i), []).append(i)
    return list(groups.values())


def _not_taller_than(label: int, in_rack: bool, z: np.ndarray, support_z_m: float) -> bool:
    """False when a cluster stands higher than its colour's category could: then it is not
    several such dishes touching, and the classifier's size check will flag it whole."""
    height = float(np.percentile(z, 99.0)) - support_z_m
    return height <= 1.15 * standing_extents_m(CATEGORY_NAMES[label], in_rack)[2] + 0.02


def segment(xyz: np.ndarray, rgb: np.ndarray, area_index: np.ndarray,
            areas: dict, area_names: tuple[str, ...], labeller,
            cfg: SegmentationConfig = SegmentationConfig()) -> Segmentation:
    """Planes out, clusters per colour label and area, nested parts merged, split, filter.

    xyz (N, 3) world points, rgb (N, 3), area_index (N,) index into `area_names`; `areas` maps
    a name to its `fusion.WorkArea`; `labeller(rgb) -> labels` (`classify.colour_labels`)
    labels the points left once the planes are out."""
    out = Segmentation()
    for ai, name in enumerate(area_names):
        sel = np.flatnonzero(area_index == ai)
        if name not in areas:
            continue
        keep, normal, z0 = fit_support_plane(xyz[sel], areas[name].support_z_m, cfg)
        out.planes.append(PlaneResult(name, z0, normal, int((~keep).sum())))
        sel = sel[keep]
        labels = labeller(rgb[sel])
        in_rack = name in ("top", "bottom")
        for lab in np.unique(labels):
            if lab == NEUTRAL:
                continue
            pts = sel[labels == lab]
            db = dbscan(xyz[pts], cfg.dbscan_eps_m, cfg.dbscan_min_points)
            parts = [pts[db == k] for k in range(int(db.max(initial=-1)) + 1)]
            groups = merge_nested([xyz[p, :2] for p in parts]) if lab != UNKNOWN else [[i] for i in range(len(parts))]
            for group in groups:
                members = np.concatenate([parts[i] for i in group])
                xy = xyz[members, :2]
                length = float(extent_along_axes(xy, principal_axes_xy(xy), q=0.0)[0]) if len(members) > 1 else 0.0
                if length > cfg.max_group_m:
                    out.rejected.append(Rejected(name, len(members), length,
                                                 f"too large ({length:.3f} m > {cfg.max_group_m} m)"))
                    continue
                pieces = [np.arange(len(members))]
                if lab == UNKNOWN or _not_taller_than(int(lab), in_rack, xyz[members, 2], z0):
                    pieces = split_oversized(xyz[members, :2], int(lab), in_rack, cfg.split_slack)
                for piece in pieces:
                    idx = members[piece]
                    xy = xyz[idx, :2]
                    ext = float(extent_along_axes(xy, principal_axes_xy(xy), q=0.0).max()) if len(idx) > 1 else 0.0
                    if len(idx) < cfg.min_points:
                        out.rejected.append(Rejected(name, len(idx), ext,
                                                     f"too few points ({len(idx)} < {cfg.min_points})"))
                    elif ext > cfg.max_extent_m:
                        out.rejected.append(Rejected(name, len(idx), ext,
                                                     f"too large ({ext:.3f} m > {cfg.max_extent_m} m)"))
                    else:
                        out.clusters.append(Cluster(idx, int(lab) if lab != UNKNOWN else UNKNOWN, name, z0))
    return out
