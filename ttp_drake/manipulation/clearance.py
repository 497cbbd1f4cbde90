"""Whether the hand, and the dish it holds, stay clear of the dishwasher's tub.

The arm's IK knows nothing of the kitchen; the hand's last few centimetres are what come
near the tub (lowering a dish into the back of a pulled-out rack, under the tub's top edge).
So a pose of the hand is checked by points sampled on the palm, the two fingers and the
held dish's box against the tub's boxes (`scene.dishwasher.tub_parts`, the model's own
geometry), inflated by a margin.
"""

from __future__ import annotations

import numpy as np
from pydrake.math import RigidTransform

from ttp_drake.scene.dishwasher import tub_parts
from ttp_drake.task.categories import category

MARGIN_M = 0.005


SPACING_M = 0.01  # of the sampled points: finer than the tub's 2 cm walls


def _grid(lo, hi) -> np.ndarray:
    axes = [np.linspace(a, b, int(np.ceil((b - a) / SPACING_M)) + 1) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)


def palm_points_G() -> np.ndarray:
    """Points on the palm (20 cm across the closing axis) in the TCP frame G."""
    return _grid((-0.025, -0.10, -0.093), (0.025, 0.10, -0.045))


def hand_points_G(width_m: float) -> np.ndarray:
    """Points on the palm and the fingers in the TCP frame G (z: approach, y: closing)."""
    palm = palm_points_G()
    fingers = [_grid((-0.01, min(s * width_m / 2, s * (width_m / 2 + 0.02)), -0.05),
                     (0.01, max(s * width_m / 2, s * (width_m / 2 + 0.02)), 0.005)) for s in (-1.0, 1.0)]
    return np.vstack([palm, *fingers])


ROUND = ("glass", "small_bowl", "big_bowl", "small_plate", "big_plate")


def dish_points_O(category_name: str) -> np.ndarray:
    """Points filling a dish's box (its cylinder, for a round dish), in its frame."""
    h = np.asarray(category(category_name).half_extents_m)
    pts = _grid(-h, h)
    if category_name in ROUND:
        r = min(h[0], h[1])
        pts = pts[np.hypot(pts[:, 0], pts[:, 1]) <= r + 1e-9]
    return pts


def tub_boxes() -> list[tuple[np.ndarray, np.ndarray]]:
    return [(np.asarray(p.xyz), 0.5 * np.asarray(p.size)) for p in tub_parts()]


def hits_boxes(points_W: np.ndarray, boxes, margin_m: float = MARGIN_M) -> bool:
    """Whether a point lies within `margin_m` of a box (centre, half-extents; axis-aligned)."""
    for c, h in boxes:
        if np.any(np.all(np.abs(points_W - np.asarray(c)) < np.asarray(h) + margin_m, axis=1)):
            return True
    return False


def hits_tub(points_W: np.ndarray, margin_m: float = MARGIN_M) -> bool:
    return hits_boxes(points_W, tub_boxes(), margin_m)


def palm_clear(X_WG: RigidTransform, boxes) -> bool:
    """Whether the palm of the hand at X_WG keeps clear of `boxes`: the dishes beside a place
    in the rack. The fingers and the dish they hold may come near their neighbours there (the
    candidates are spaced for them); the palm, 20 cm across, reaches over them: a hand that
    lowered a small bowl beside a tray standing on edge pushed the tray over with it (in
    physics, episode benchmark scene 1)."""
    return not boxes or not hits_boxes(_apply(X_WG, palm_points_G()), boxes)


def held_dish_clear(X_WG: RigidTransform, X_GO: RigidTransform, category_name: str, boxes,
                    margin_m: float = MARGIN_M) -> bool:
    """Whether the dish held at X_WG X_GO keeps `margin_m` from `boxes` (centre, half-extents)."""
    return not boxes or not hits_boxes(_apply(X_WG @ X_GO, dish_points_O(category_name)), boxes, margin_m)


def _apply(X: RigidTransform, p: np.ndarray) -> np.ndarray:
    return (X.rotation().matrix() @ p.T).T + X.translation()


def holding_clear(X_WG: RigidTransform, X_GO: RigidTransform | None, category_name: str | None,
                  width_m: float) -> bool:
    """Whether the hand at X_WG (and the dish at X_WG X_GO, if one is held) clears the tub."""
    pts = [_apply(X_WG, hand_points_G(width_m))]
    if X_GO is not None and category_name is not None:
        pts.append(_apply(X_WG @ X_GO, dish_points_O(category_name)))
    return not hits_tub(np.vstack(pts))
