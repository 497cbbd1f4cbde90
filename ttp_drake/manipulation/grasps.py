"""The grasp a primitive executes, and the category pinches: grasps from a dish's category and
perceived pose alone, a sampler (`PinchSampler`) behind the same interface as the antipodal
one (`grasp_selector` chooses among either's candidates).

A dish is taken with a top-down pinch across its wall (cup, glass, bowls: one finger inside,
one outside) or its rim (plates), or across a tray's wall. Candidates come from the dish's
category and its perceived pose only (what perception gives the planner), around the dish
every 45 degrees; the choice keeps those the arm reaches (grasp and pre-grasp by IK) whose
fingers stay clear of the neighbouring dishes, ranks them by how well they hold the dish (pads
along a flared wall; no lever for its weight about the fingers, `grasp_sampler.turn_lever_m`)
and then by how far the arm must turn from where it is, and returns the best few.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from ttp_drake.manipulation.grasp_sampler import (
    GraspCandidate,
    GraspRequest,
    ScoreWeights,
    grasp_score,
    turn_lever_m,
)
from ttp_drake.manipulation.hand_collision import pad_span_G
from ttp_drake.scene import motions
from ttp_drake.scene.dishes import WALL_M, com_O, pinched_wall, wall_flare_rad
from ttp_drake.task.categories import category

PRE_GRASP_M = 0.12  # straight above the grasp, where the descent starts
FINGER_REACH_M = 0.03  # how far past the TCP, along the closing axis, a finger pad extends
ANGLES = tuple(k * math.pi / 4 for k in range(8))


@dataclass(frozen=True)
class Grasp:
    X_WG: RigidTransform  # the hand's TCP at the pinch
    q: np.ndarray  # arm joints at the pinch
    q_pre: np.ndarray  # arm joints at the pre-grasp, PRE_GRASP_M back along the approach axis
    sampler: str = "pinch"  # which sampler proposed it

    @property
    def X_WPre(self) -> RigidTransform:
        """The pre-grasp: the grasp moved back along its approach axis (G's z), so the descent
        to the grasp is straight along that axis (straight down for a top-down grasp)."""
        R = self.X_WG.rotation()
        return RigidTransform(R, self.X_WG.translation() - PRE_GRASP_M * R.matrix()[:, 2])


def rotation_of(pose_W: Sequence[float]) -> RotationMatrix:
    """The rotation of a pose (xyz + wxyz quaternion, normalised here)."""
    from pydrake.common.eigen_geometry import Quaternion

    q = np.asarray(pose_W[3:7], float)
    return RotationMatrix(Quaternion(q / np.linalg.norm(q)))


def yaw_of(pose_W: Sequence[float]) -> float:
    return float(RollPitchYaw(rotation_of(pose_W)).yaw_angle())


def hand_down(closing_dir_W: np.ndarray) -> RotationMatrix:
    """Hand pointing down, fingers closing along the horizontal `closing_dir_W`."""
    a = math.atan2(closing_dir_W[1], closing_dir_W[0]) - math.pi / 2
    a = math.remainder(a, math.pi)  # the fingers are symmetric: keep the wrist near its middle
    return RotationMatrix.MakeZRotation(a) @ motions.R_WG_DOWN_Y


def pinch_poses(category_name: str, pose_W: Sequence[float]) -> list[RigidTransform]:
    """TCP poses of the top-down pinches on a dish standing upright (or lying flat, for a plate)
    at `pose_W` (xyz + wxyz, the centre of the category's box)."""
    hx, hy, hz = category(category_name).half_extents_m
    c = np.asarray(pose_W[:3], float)
    yaw = yaw_of(pose_W)
    R_yaw = RotationMatrix.MakeZRotation(yaw)
    along: list[RigidTransform] = []  # pinches tilted along a flared wall, tried first
    if category_name == "tray":
        # the middle of each wall, fingers across it
        out = []
        for ux, uy, half in ((1, 0, hx), (-1, 0, hx), (0, 1, hy), (0, -1, hy)):
            n = R_yaw @ np.array([ux, uy, 0.0])
            p = c + (half - WALL_M / 2) * n
            out.append(RigidTransform(hand_down(n), [p[0], p[1], c[2] + hz - 0.02]))
        return out
    if category_name == "cup":
        axis = c + R_yaw @ np.array([-hx + hy, 0.0, 0.0])  # the round body's axis (handle on +x)
        r, z = hy - WALL_M / 2, c[2] + hz - 0.03
        angles = [a for a in ANGLES if abs(math.remainder(a, 2 * math.pi)) > math.pi / 3]  # not the handle
    elif category_name == "glass":
        axis, r, z = c, min(hx, hy) - WALL_M / 2, c[2] + hz - 0.03
        angles = list(ANGLES)
    elif category_name in ("small_bowl", "big_bowl"):
        # The flared wall, the pads along it; then upright pads at the rim, for where the tilted
        # hand cannot go (the dish then turns in the hand as the wall comes to lie along them).
        along = [_along_wall(category_name, c, R_yaw @ np.array([math.cos(a), math.sin(a), 0.0]), hz - 0.02)
                 for a in ANGLES]
        axis, r, z = c, min(hx, hy) - WALL_M / 2, c[2] + hz - 0.02
        angles = list(ANGLES)
    else:  # plates: the rim, fingertips above the plate's base (a tilted hand's open finger
        # would reach down to the counter)
        axis, r, z = c, min(hx, hy) - WALL_M / 2 - 0.002, c[2] - hz + 0.016
        angles = list(ANGLES)
    out = list(along)
    for a in angles:
        n = R_yaw @ np.array([math.cos(a), math.sin(a), 0.0])
        p = axis + r * n
        out.append(RigidTransform(hand_down(n), [p[0], p[1], z]))
    return out


def _along_wall(category_name: str, c: np.ndarray, n: np.ndarray, z_O: float) -> RigidTransform:
    """The pinch across a flared wall at height z_O (body frame) on the side `n` (outwards):
    fingertips on the wall's mid-surface, the hand tilted by the wall's lean so the pads lie
    along the wall. Held with upright pads, such a dish turns in the hand under its weight
    until its wall lies along them (a pad's contact with a leaning wall is at one edge)."""
    r_bot, r_top, z_bot, z_top = pinched_wall(category_name)
    r = r_bot + (r_top - r_bot) * (z_O - z_bot) / (z_top - z_bot) + WALL_M / 2
    lean = wall_flare_rad(category_name)
    R = hand_down(n)
    # Of the two turns about the hand's x (the wall's tangent), the one that points the
    # fingertips down the wall, inwards.
    R = max((R @ RotationMatrix.MakeXRotation(s * lean) for s in (1.0, -1.0)),
            key=lambda Rt: -float(Rt.matrix()[:, 2] @ n))
    p = c + r * n
    return RigidTransform(R, [p[0], p[1], c[2] + z_O])


def fingers_clear(X_WG: RigidTransform, obstacles: Sequence[tuple[np.ndarray, np.ndarray]],
                  margin_m: float = 0.01) -> bool:
    """Whether both finger pads, FINGER_REACH_M each side of the TCP along the closing axis,
    stay `margin_m` outside every obstacle box (centre, half-extents; axis-aligned)."""
    y = X_WG.rotation().matrix()[:, 1]
    for s in (-1.0, 1.0):
        tip = X_WG.translation() + s * FINGER_REACH_M * y
        for c, h in obstacles:
            if np.all(np.abs(tip[:2] - c[:2]) < h[:2] + margin_m) and tip[2] < c[2] + h[2] + margin_m:
                return False
    return True


def select_grasps(model: motions.ArmModel, category_name: str, pose_W: Sequence[float], q_seed,
                  obstacles: Sequence[tuple[np.ndarray, np.ndarray]] = (), top_k: int = 5
                  ) -> list[Grasp]:
    """The reachable, collision-free pinches of a dish: those that hold it best first, then
    nearest the arm's joints."""
    found = []
    for X in pinch_poses(category_name, pose_W):
        if not fingers_clear(X, obstacles):
            continue
        X_pre = Grasp(X, None, None).X_WPre
        try:
            q_pre = motions.solve_ik(model, X_pre, q_seed)
            q = motions.solve_ik(model, X, q_pre)
        except motions.IkFailed:
            continue
        found.append(Grasp(X, q, q_pre))
    # Pads along the dish's wall (a tilted hand) first: the dish does not turn in the hand;
    # then those its weight does not swing about the fingers (a cup on its handle's line).
    p_cm = np.asarray(pose_W[:3], float) + rotation_of(pose_W) @ com_O(category_name)
    found.sort(key=lambda g: (round(-float(g.X_WG.rotation().matrix()[2, 2]), 3),
                              round(turn_lever_m(g.X_WG, p_cm), 3),
                              float(np.linalg.norm(g.q_pre - np.asarray(q_seed)))))
    return found[:top_k]


class PinchSampler:
    """The category pinches (`pinch_poses`) as a `GraspSampler`: they read the category and
    the perceived pose, not the points. Each is across a wall by the category's model, so its
    alignment is 1 and, top-down, so is its top-down-ness; the nearer the dish's centre, the
    better (a tray's wall middles before its corners), and the less its weight turns it (a cup
    opposite its handle first: `grasp_sampler.turn_lever_m`)."""

    name = "pinch"

    def __init__(self, weights: ScoreWeights | None = None):
        self.weights = weights or ScoreWeights()

    def sample(self, request: GraspRequest) -> list[GraspCandidate]:
        c = np.asarray(request.pose_W[:3], float)
        p_cm = request.p_WScm
        hx, hy, hz = category(request.category).half_extents_m
        lo, hi = pad_span_G()
        out = []
        for X in pinch_poses(request.category, request.pose_W):
            d = float(np.linalg.norm(X.translation() - c))
            top_down = float(-X.rotation().matrix()[2, 2])
            # how much of the pads (tips `hi` below the TCP, roots `-lo` above) the dish's height meets
            z = X.translation()[2]
            overlap = max(0.0, min(c[2] + hz, z - lo) - max(c[2] - hz, z - hi)) / (hi - lo)
            lever = turn_lever_m(X, p_cm)
            score = grasp_score(1.0, top_down, d, max(hx, hy), self.weights, overlap, lever)
            out.append(GraspCandidate(X, self.name, 1.0, top_down, d, WALL_M, score,
                                      overlap * (hi - lo), lever))
        out.sort(key=lambda g: -g.score)
        return out
