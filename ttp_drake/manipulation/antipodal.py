"""Antipodal grasps sampled on a dish's segmented points.

For a seed point p on the dish with its surface normal n (open3d `estimate_normals`), the
fingers close along n (G's y). The approach axis (G's z) is the direction perpendicular to
n nearest straight down, turned about n by a few angles, and p sits at a random depth along
the pads. The dish's points in the slab the pads sweep when they close (the pad's width
across, its length along the approach) that form one surface with p along the closing axis
are the contacts: their two outermost layers are the contact faces, which must be less than
the hand's opening (less a clearance) apart, with normals inside the friction cone around
the closing axis. On a thin wall (a 4 mm dish wall, seen as one or two layers of points)
the two faces are the wall's two sides. The TCP goes midway between the faces.

Each candidate is scored by its antipodal alignment, its top-down-ness, the distance from
its contacts to the dish's centre of mass (its category model's, at the perceived pose) and
that centre's lever about the closing axis (`grasp_sampler.turn_lever_m`); whether the hand
reaches it and keeps clear of the scene is for the selector to say.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from scipy.spatial import cKDTree

from ttp_drake.manipulation.grasp_sampler import (
    GraspCandidate,
    GraspRequest,
    ScoreWeights,
    grasp_score,
    turn_lever_m,
)
from ttp_drake.manipulation.hand_collision import OPEN_M, pad_half_width_m, pad_span_G
from ttp_drake.task.categories import category


@dataclass(frozen=True)
class AntipodalConfig:
    seeds: int = 200  # seed points drawn on the dish
    tilts_deg: tuple[float, ...] = (0.0, -25.0, 25.0)  # of the approach about the closing axis
    normal_radius_m: float = 0.012  # neighbourhood of open3d's normal estimate
    normal_max_nn: int = 30
    friction_mu: float = 0.5  # the cone's half angle is atan(mu); pads on glazed dishes are more
    clearance_m: float = 0.006  # each side, between an open pad and its contact face
    gap_m: float = 0.008  # a larger gap along the closing axis separates two surfaces
    face_m: float = 0.004  # points this close to the outermost ones form a contact face
    min_contacts: int = 4
    support_band_m: float = 0.005  # points this close above the support are the support
    weights: ScoreWeights = ScoreWeights()
    seed: int = 0


def estimate_normals(xyz: np.ndarray, radius_m: float, max_nn: int) -> np.ndarray:
    """Unit normals (N, 3) of points (N, 3) from open3d's local plane fit (unoriented: a
    closing axis has no sign)."""
    import open3d as o3d

    pc = o3d.geometry.PointCloud()
    pc.points = o3d.utility.Vector3dVector(np.ascontiguousarray(xyz, dtype=float))
    pc.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius_m, max_nn=max_nn))
    n = np.asarray(pc.normals, dtype=float)
    if len(n) != len(xyz):
        raise RuntimeError("open3d returned no normals")
    return n


def approach_frame(closing_W: np.ndarray, tilt_rad: float = 0.0) -> RotationMatrix | None:
    """R_WG with y along `closing_W` and z (approach) the direction perpendicular to it
    nearest straight down, turned by `tilt_rad` about y; None when the closing axis is
    near vertical (no downward approach: the hand would come in sideways under it)."""
    y = closing_W / np.linalg.norm(closing_W)
    down = np.array([0.0, 0.0, -1.0])
    z = down - (down @ y) * y
    if np.linalg.norm(z) < 0.2:  # closing within ~11 degrees of vertical
        return None
    z /= np.linalg.norm(z)
    x = _cross(y, z)
    c, s = math.cos(tilt_rad), math.sin(tilt_rad)
    z_t = c * z + s * x  # a turn about y
    x_t = _cross(y, z_t)
    return RotationMatrix(np.column_stack([x_t, y, z_t]))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b of two 3-vectors (numpy's `cross` costs more than the rest of a trial frame)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def trial_frames(normal_W: np.ndarray, tilts_deg: tuple[float, ...]) -> list[RotationMatrix]:
    """Hand orientations for a seed with this normal: closing along the normal, approaching
    as nearly down as that allows and tilted about the closing axis; and, where the normal
    is not vertical, straight down closing along its horizontal part (the pads are flat: on
    a steep rim or a bowl's wall that is inside the friction cone, and holds deeper)."""
    out = [R for t in tilts_deg if (R := approach_frame(normal_W, math.radians(t))) is not None]
    horizontal = np.array([normal_W[0], normal_W[1], 0.0])
    if np.linalg.norm(horizontal) > 0.2 and abs(normal_W[2]) > 0.05:
        R = approach_frame(horizontal)
        if R is not None:
            out.append(R)
    return out


@dataclass(frozen=True)
class Faces:
    """The two contact faces of a trial grasp, along its closing axis."""

    y_low: float
    y_high: float
    alignment: float  # the worse face's mean |normal . closing axis|
    contacts: int
    length_m: float  # the contacts' extent along the pads (the approach axis)


def contact_faces(q_G: np.ndarray, normals_G: np.ndarray, cfg: AntipodalConfig) -> Faces | None:
    """The contact faces, along the closing axis, of points (N, 3) in a trial hand frame
    whose y passes through the seed at y = 0: those of the surface the seed lies on, or None
    if the pads could not close on it."""
    lo_z, hi_z = pad_span_G()
    slab = (np.abs(q_G[:, 0]) <= pad_half_width_m()) & (q_G[:, 2] >= lo_z) & (q_G[:, 2] <= hi_z)
    slab &= np.abs(q_G[:, 1]) <= OPEN_M
    idx = np.flatnonzero(slab)
    if len(idx) < cfg.min_contacts:
        return None
    y = q_G[idx, 1]
    order = np.argsort(y)
    ys = y[order]
    k = int(np.argmin(np.abs(ys)))  # the seed (or the point nearest it)
    lo = k
    while lo > 0 and ys[lo] - ys[lo - 1] <= cfg.gap_m:
        lo -= 1
    hi = k
    while hi < len(ys) - 1 and ys[hi + 1] - ys[hi] <= cfg.gap_m:
        hi += 1
    if hi - lo + 1 < cfg.min_contacts:
        return None
    y_lo, y_hi = float(ys[lo]), float(ys[hi])
    if y_hi - y_lo > OPEN_M - 2 * cfg.clearance_m:
        return None
    members = idx[order[lo:hi + 1]]
    n_y = np.abs(normals_G[members, 1])
    y_m = q_G[members, 1]
    a_lo = float(np.mean(n_y[y_m <= y_lo + cfg.face_m]))
    a_hi = float(np.mean(n_y[y_m >= y_hi - cfg.face_m]))
    z_m = q_G[members, 2]
    return Faces(y_lo, y_hi, min(a_lo, a_hi), len(members), float(z_m.max() - z_m.min()))


class AntipodalSampler:
    """Antipodal grasps on the dish's points (the module docstring says how)."""

    name = "antipodal"

    def __init__(self, config: AntipodalConfig | None = None):
        self.config = config or AntipodalConfig()

    def sample(self, request: GraspRequest) -> list[GraspCandidate]:
        cfg = self.config
        xyz = np.asarray(request.dish_xyz_W, dtype=float)
        if len(xyz) < cfg.min_contacts:
            return []
        support = _support_z(request)
        normals = estimate_normals(xyz, cfg.normal_radius_m, cfg.normal_max_nn)
        rng = np.random.default_rng(cfg.seed)
        above = np.flatnonzero(xyz[:, 2] > support + cfg.support_band_m)
        if len(above) == 0:
            return []
        seeds = rng.choice(above, size=min(cfg.seeds, len(above)), replace=False)
        depths = rng.uniform(*_depth_range(), size=len(seeds))
        c_W = request.p_WScm
        r_dish = max(category(request.category).half_extents_m[:2])
        cos_cone = math.cos(math.atan(cfg.friction_mu))
        lo, hi = pad_span_G()
        pad_length = hi - lo
        tree = cKDTree(xyz)
        reach = math.sqrt(OPEN_M ** 2 + pad_half_width_m() ** 2 + max(lo, hi, key=abs) ** 2)  # the slab
        out = []
        for i, depth in zip(seeds, depths):
            # every trial frame's slab lies within `reach` of its origin, `depth` from the seed
            near = np.asarray(tree.query_ball_point(xyz[i], reach + abs(depth)), dtype=np.int64)
            for R in trial_frames(normals[i], cfg.tilts_deg):
                M = R.matrix()
                origin = xyz[i] - depth * M[:, 2]  # the seed at `depth` along the pads
                q_G = (xyz[near] - origin) @ M
                faces = contact_faces(q_G, normals[near] @ M, cfg)
                if faces is None or faces.alignment < cos_cone:
                    continue
                p_WG = origin + 0.5 * (faces.y_low + faces.y_high) * M[:, 1]
                mid = p_WG + depth * M[:, 2]
                com = float(np.linalg.norm(mid - c_W))
                top_down = float(-M[2, 2])
                X_WG = RigidTransform(R, p_WG)
                lever = turn_lever_m(X_WG, c_W)
                score = grasp_score(faces.alignment, top_down, com, r_dish, cfg.weights,
                                    faces.length_m / pad_length, lever)
                out.append(GraspCandidate(X_WG, self.name, faces.alignment, top_down, com,
                                          faces.y_high - faces.y_low, score, faces.length_m, lever))
        out.sort(key=lambda c: -c.score)
        return out


def _support_z(request: GraspRequest) -> float:
    if request.support_z_m is not None:
        return float(request.support_z_m)
    return float(request.pose_W[2]) - category(request.category).half_extents_m[2]


def _depth_range() -> tuple[float, float]:
    """Where along the pads (z of G) a seed may sit: inside them by 5 mm."""
    lo, hi = pad_span_G()
    return lo + 0.005, hi - 0.005
