"""Whether the cameras see through the space a dish would fill: free space from depth images.

A depth camera that measures a surface beyond a point, along the ray through that point, sees
the point empty. A dish the detector does not find at its place (hidden behind a bigger dish,
or not there at all) is told apart so: points on the dish's surface, at the pose it should
have, each checked in every camera. To allow for a dish standing a little off that pose, a
camera sees past a point only where every pixel within POSE_SLACK_M of it (at its depth) lies
SEE_PAST_M beyond it; a point that something hides from every camera says nothing.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from ttp_drake.perception.fusion import CameraView

SEE_PAST_M = 0.03  # a depth this far beyond a point sees past it
POSE_SLACK_M = 0.02  # a dish this far from the pose checked still fills the space checked
EMPTY_FRACTION = 0.5  # of a dish's points seen empty: the dish is not there


def dish_points_O(category_name: str) -> np.ndarray:
    """Points on the surface of a category's model, in its body frame: the centres of its
    visible parts (wall and rim segments, base, a tray's floor and walls, a cup's handle)."""
    return _points_O(category_name).copy()


@functools.cache
def _points_O(category_name: str) -> np.ndarray:
    from ttp_drake.scene.dishes import dish_parts

    return np.array([p.xyz for p in dish_parts(category_name) if p.visual], float)


def seen_past(p_W: np.ndarray, depth: np.ndarray, view: CameraView,
              slack_m: float = POSE_SLACK_M, past_m: float = SEE_PAST_M) -> np.ndarray:
    """Per point (N, 3): whether the camera sees past it (every valid depth within `slack_m`
    of its pixel lies `past_m` beyond it; a point outside the image or behind the camera, or
    whose window holds no valid depth, is not seen past)."""
    X_CW = np.linalg.inv(np.asarray(view.X_WC, float))
    p_C = np.asarray(p_W, float).reshape(-1, 3) @ X_CW[:3, :3].T + X_CW[:3, 3]
    h, w = depth.shape[:2]
    out = np.zeros(len(p_C), bool)
    for k, (x, y, z) in enumerate(p_C):
        if z <= 0.05:
            continue
        u, v = view.K.fx * x / z + view.K.cx, view.K.fy * y / z + view.K.cy
        r_u, r_v = math.ceil(view.K.fx * slack_m / z), math.ceil(view.K.fy * slack_m / z)
        u0, u1 = max(0, math.floor(u) - r_u), min(w, math.floor(u) + r_u + 1)
        v0, v1 = max(0, math.floor(v) - r_v), min(h, math.floor(v) + r_v + 1)
        if u0 >= u1 or v0 >= v1 or not (0 <= u < w and 0 <= v < h):
            continue
        win = np.asarray(depth[v0:v1, u0:u1], float)
        win = win[np.isfinite(win) & (win > 0)]
        out[k] = len(win) > 0 and float(win.min()) > z + past_m
    return out


def empty_fraction(category_name: str, X_WO: np.ndarray, views: Sequence[tuple[np.ndarray, CameraView]]
                   ) -> float:
    """The fraction of the dish's surface points (at pose X_WO, 4x4) that some camera sees
    past: near 0 where the dish stands (or is hidden), near 1 where it is not."""
    X = np.asarray(X_WO, float)
    p_W = dish_points_O(category_name) @ X[:3, :3].T + X[:3, 3]
    seen = np.zeros(len(p_W), bool)
    for depth, view in views:
        seen |= seen_past(p_W, depth, view)
    return float(seen.mean())
