"""Segmentation: support planes out, the rest clustered, clusters split and filtered.

- Support planes: in each work area, RANSAC (`ransac_plane`, seeded numpy: open3d's
  `segment_plane` gave another plane from run to run on the same cloud, whatever the seed
  and the threads, and with it other points above the plane) finds the dominant
  plane, refitted to its inliers; it is accepted as the support when it is horizontal (normal within
  `max_tilt_deg` of z) and lies within `max_offset_m` of the area's known support height
  (a big plate's flat base is a plane too, but not at the counter's height). Its inliers
  and everything below it (plus the threshold) are removed. Without an accepted plane the
  known height is used, and the result says so.
- Clustering: DBSCAN (open3d `cluster_dbscan`) on the remaining points of each colour label
  separately, so two touching dishes of different colours come out as two clusters.
  Neutral (furniture) points are not clustered.
- Splitting: a cluster larger than its category allows (same-colour dishes touching) is cut
  into the partition (equal cells or k-means) whose pieces best fit one footprint each.
- Merging: then pieces of one colour close together that still fit one dish are one dish (a
  bowl's floor seen apart from its wall, a cup's handle apart from its body, a tray's wall
  apart from the rest of it).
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
    plane_max_voters: int = 5000
    max_tilt_deg: float = 8.0
    max_offset_m: float = 0.02
    dbscan_eps_m: float = 0.012
    dbscan_min_points: int = 6
    min_points: int = 60  # a dish at 5 mm voxels has hundreds; fewer is a stray fragment
    max_extent_m: float = 0.34  # a piece longer than any dish (a tray is 0.276 m) and its slack
    max_group_m: float = 0.80  # a cluster longer than three big plates is not dishes
    split_slack_m: float = 0.03  # split when longer than the category's footprint plus this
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
    kind: str  # TOO_LARGE or TOO_FEW_POINTS
    reason: str  # the kind with its figures, for a person


TOO_LARGE = "too large"
TOO_FEW_POINTS = "too few points"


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


def ransac_plane(xyz: np.ndarray, threshold_m: float, iterations: int, rng: np.random.Generator
                 ) -> tuple[np.ndarray, float, np.ndarray]:
    """(unit normal n, offset d, inlier mask) of the plane n.p + d = 0 with the most points
    within `threshold_m`: `iterations` planes through 3 random points (ties: the first),
    then the least-squares plane of its inliers, twice. Deterministic for a given `rng` state."""
    xyz = np.asarray(xyz, dtype=float).reshape(-1, 3)
    tri = xyz[rng.integers(0, len(xyz), size=(iterations, 3))]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-12  # three points on a line span no plane
    n, tri = n[ok] / norm[ok, None], tri[ok]
    if len(n) == 0:
        return np.array([0.0, 0.0, 1.0]), -float(np.median(xyz[:, 2])), np.zeros(len(xyz), bool)
    d = -np.einsum("ij,ij->i", n, tri[:, 0])
    counts = (np.abs(xyz @ n.T + d) <= threshold_m).sum(axis=0)
    best = int(np.argmax(counts))
    inliers = np.abs(xyz @ n[best] + d[best]) <= threshold_m
    normal, offset = n[best], float(d[best])
    for _ in range(2):  # refit: the normal is the direction of least spread of the inliers
        pts = xyz[inliers]
        if len(pts) < 3:
            break
        centre = pts.mean(axis=0)
        normal = np.linalg.svd(pts - centre, full_matrices=False)[2][-1]
        offset = -float(normal @ centre)
        inliers = np.abs(xyz @ normal + offset) <= threshold_m
    return normal, offset, inliers


def fit_support_plane(xyz: np.ndarray, known_z_m: float, cfg: SegmentationConfig = SegmentationConfig()
                      ) -> tuple[np.ndarray, np.ndarray | None, float]:
    """RANSAC for the support plane near `known_z_m`.

    Returns (keep mask: points above the support, plane normal or None, support height)."""
    xyz = np.asarray(xyz, dtype=float).reshape(-1, 3)
    normal, z0 = None, known_z_m
    if len(xyz) >= 3:
        # Only points near the known height vote, so a dish's flat base cannot win.
        near = np.abs(xyz[:, 2] - known_z_m) <= cfg.max_offset_m
        if near.sum() >= 50:
            voters = xyz[near]
            rng = np.random.default_rng(cfg.seed)
            if len(voters) > cfg.plane_max_voters:  # a plane needs few points; RANSAC time grows with them
                voters = voters[rng.choice(len(voters), cfg.plane_max_voters, replace=False)]
            n, d, _inl = ransac_plane(voters, cfg.plane_threshold_m, cfg.plane_iterations, rng)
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


def min_area_rect(xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The smallest-area rectangle around points (N, 2) (rotating calipers over the convex
    hull's edges): (R 2x2, columns its long and short axes; extents (2,), long then short).
    Unlike principal axes, it does not turn when one side of a dish is seen more than another."""
    from scipy.spatial import ConvexHull, QhullError

    xy = np.asarray(xy, dtype=float)
    if len(xy) < 3:
        return np.eye(2), np.ptp(xy, axis=0) if len(xy) else np.zeros(2)
    try:
        hull = xy[ConvexHull(xy).vertices]
    except QhullError:  # collinear points
        hull = xy
    edges = np.diff(np.vstack([hull, hull[:1]]), axis=0)
    angles = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), np.pi / 2))
    c, s_ = np.cos(angles), np.sin(angles)
    u = hull @ np.stack([c, s_])  # (H, A): coordinates along each candidate axis
    v = hull @ np.stack([-s_, c])
    eu, ev = np.ptp(u, axis=0), np.ptp(v, axis=0)
    k = int(np.argmin(eu * ev))
    R = np.array([[c[k], -s_[k]], [s_[k], c[k]]])
    if ev[k] > eu[k]:
        R = R[:, ::-1] * np.array([1.0, -1.0])  # long axis first, still a rotation
        return R, np.array([ev[k], eu[k]])
    return R, np.array([eu[k], ev[k]])


def grid_partition(xy: np.ndarray, n_long: int, n_wide: int) -> np.ndarray:
    """Labels (N,) cutting points (N, 2) into n_long x n_wide equal cells of their smallest
    bounding rectangle: same-category dishes touching in a row (or a block) have equal
    footprints, so equal cells put one dish in each (k-means on rings would not: a ring is not
    a blob, and its centre drifts towards the neighbours)."""
    xy = np.asarray(xy, dtype=float)
    local = (xy - xy.mean(axis=0)) @ min_area_rect(xy)[0]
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


def kmeans_xy(xy: np.ndarray, k: int, iterations: int = 25) -> np.ndarray:
    """k-means labels (N,) of points (N, 2), started from k farthest points (deterministic)."""
    xy = np.asarray(xy, dtype=float)
    centres = [xy[np.argmax(np.sum((xy - xy.mean(axis=0)) ** 2, axis=1))]]
    for _ in range(1, k):
        d = np.min([np.sum((xy - c) ** 2, axis=1) for c in centres], axis=0)
        centres.append(xy[np.argmax(d)])
    centres = np.array(centres)
    labels = np.zeros(len(xy), dtype=np.int64)
    for it in range(iterations):
        new = np.argmin(np.sum((xy[:, None, :] - centres[None]) ** 2, axis=-1), axis=1)
        if it and np.array_equal(new, labels):
            break
        labels = new
        for j in range(k):
            if np.any(labels == j):
                centres[j] = xy[labels == j].mean(axis=0)
    return labels


def _fit_cost(xy: np.ndarray, pieces: list[np.ndarray], L: float, W: float) -> float:
    """Mean over pieces of how far each piece's smallest rectangle is from one dish's footprint.
    Crumbs (under 5 % of the points: an empty cell of an L-shaped block) do not count; they are
    rejected later for their size."""
    real = [p for p in pieces if len(p) >= max(3, 0.05 * len(xy))]
    if not real:
        return np.inf
    return float(np.mean([np.abs(min_area_rect(xy[p])[1] - [L, W]).sum() for p in real]))


def split_oversized(xy: np.ndarray, label: int, in_rack: bool, slack_m: float) -> list[np.ndarray]:
    """Index arrays of the pieces of a cluster: one when it fits its category's footprint
    (plus `slack_m`); else, of the partitions into as many dishes as its extents hold (either
    orientation of the footprint), the one whose pieces best fit one footprint each: equal
    cells of its bounding rectangle (dishes touching in a row or a block; right for rings,
    where k-means drifts) or k-means (dishes touching offset from each other)."""
    idx = np.arange(len(xy))
    if len(xy) < 8:
        return [idx]
    length, width = min_area_rect(xy)[1]
    L, W = _footprint_m(label, in_rack)
    if length <= L + slack_m and width <= max(W, 0.5 * L) + slack_m:
        return [idx]
    best_cost, best = np.inf, [idx]
    for a, b in ((L, W), (W, L)):
        n_a = max(1, int(round(length / a)))
        n_b = max(1, int(round(width / b)))
        if n_a * n_b == 1:
            n_a = 2
        options = [(grid_partition(xy, n_a, n_b), n_a * n_b), (kmeans_xy(xy, n_a * n_b), n_a * n_b)]
        if n_a * n_b > 2:  # a block with a dish missing (an L)
            options.append((kmeans_xy(xy, n_a * n_b - 1), n_a * n_b - 1))
        for labels, k in options:
            pieces = [idx[labels == j] for j in range(k) if np.any(labels == j)]
            cost = _fit_cost(xy, pieces, L, W)
            if cost < best_cost:
                best_cost, best = cost, pieces
    return best


def merge_fragments(xy_parts: list[np.ndarray], label: int, in_rack: bool, gap_m: float = 0.03,
                    slack_m: float = 0.03) -> list[list[int]]:
    """Groups of parts (each (N_i, 2) points) of one colour to merge: two groups join when
    their boxes are within `gap_m` of each other and together they still fit one dish of the
    category, until no pair does (a bowl's floor seen apart from its wall, a cup's handle apart
    from its body, a tray's walls with the pieces of its floor). Two dishes touching do not
    fit one dish, so they stay apart."""
    L, W = _footprint_m(label, in_rack)
    groups = [[i] for i in sorted(range(len(xy_parts)), key=lambda i: -len(xy_parts[i]))]
    pts = [xy_parts[g[0]] for g in groups]
    boxes = [(p.min(axis=0), p.max(axis=0)) for p in pts]
    merged = True
    while merged:
        merged = False
        for a in range(len(groups)):
            for b in range(a + 1, len(groups)):
                (alo, ahi), (blo, bhi) = boxes[a], boxes[b]
                gap = np.maximum(np.maximum(alo - bhi, blo - ahi), 0.0)
                if np.linalg.norm(gap) > gap_m:
                    continue
                if np.any(np.maximum(ahi, bhi) - np.minimum(alo, blo) > np.hypot(L, W) + slack_m):
                    continue  # wider than the dish's diagonal in an axis: cannot fit, skip the hull
                union = np.vstack([pts[a], pts[b]])
                length, width = min_area_rect(union)[1]
                if length <= L + slack_m and width <= W + slack_m:
                    groups[a] += groups.pop(b)
                    pts[a] = union
                    pts.pop(b)
                    boxes[a] = (np.minimum(alo, blo), np.maximum(ahi, bhi))
                    boxes.pop(b)
                    merged = True
                    break
            if merged:
                break
    return groups


def _not_taller_than(label: int, in_rack: bool, z: np.ndarray, support_z_m: float) -> bool:
    """False when a cluster stands higher than its colour's category could: then it is not
    several such dishes touching, and the classifier's size check will flag it whole."""
    height = float(np.percentile(z, 99.0)) - support_z_m
    return height <= 1.15 * standing_extents_m(CATEGORY_NAMES[label], in_rack)[2] + 0.02


def segment(xyz: np.ndarray, rgb: np.ndarray, area_index: np.ndarray,
            areas: dict, area_names: tuple[str, ...], labeller,
            cfg: SegmentationConfig = SegmentationConfig()) -> Segmentation:
    """Planes out, clusters per colour label and area, fragments merged, split, filter.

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
            # Split what holds several dishes first, then merge the fragments into the pieces:
            # a wall seen apart from its tray then joins that tray, not a crumb of its own.
            pieces = []
            for k in range(int(db.max(initial=-1)) + 1):
                members = pts[db == k]
                length = float(min_area_rect(xyz[members, :2])[1][0])
                if length > cfg.max_group_m:
                    out.rejected.append(Rejected(name, len(members), length, TOO_LARGE,
                                                 f"too large ({length:.3f} m > {cfg.max_group_m} m)"))
                    continue
                if lab == UNKNOWN or _not_taller_than(int(lab), in_rack, xyz[members, 2], z0):
                    pieces += [members[p] for p in
                               split_oversized(xyz[members, :2], int(lab), in_rack, cfg.split_slack_m)]
                else:
                    pieces.append(members)
            groups = (merge_fragments([xyz[p, :2] for p in pieces], int(lab), in_rack) if lab != UNKNOWN
                      else [[i] for i in range(len(pieces))])
            for group in groups:
                idx = np.concatenate([pieces[i] for i in group])
                ext = float(min_area_rect(xyz[idx, :2])[1][0])
                if len(idx) < cfg.min_points:
                    out.rejected.append(Rejected(name, len(idx), ext, TOO_FEW_POINTS,
                                                 f"too few points ({len(idx)} < {cfg.min_points})"))
                elif ext > cfg.max_extent_m:
                    out.rejected.append(Rejected(name, len(idx), ext, TOO_LARGE,
                                                 f"too large ({ext:.3f} m > {cfg.max_extent_m} m)"))
                else:
                    out.clusters.append(Cluster(idx, int(lab), name, z0))
    return out
