"""The grasp sampler interface: what perception gives the grasp stage, and what a sampler
proposes from it.

A `GraspSampler` turns a `GraspRequest` (the chosen dish's segmented points and perceived
pose, the rest of the fused cloud, the dishwasher's measured joints) into hand poses at the
dish, each with the measures the selector ranks by. It only proposes: reachability (IK) and
collisions are the selector's (`grasp_selector.GraspSelector`), so an antipodal sampler, the
category pinches or a learned grasp network drop in behind the same seam, as any planner
does behind `task.policy.Policy`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from pydrake.math import RigidTransform


@dataclass(frozen=True)
class GraspRequest:
    """Everything a grasp on one perceived dish may be computed from.

    `scene_xyz_W` is the whole fused cloud (`PointCloudFusion`'s ``cloud``, or its
    ``point_cloud`` as (N, 3)), `dish_indices` the chosen dish's points in it (its
    `Detection.indices`). `support_z_m` is the height of the surface the dish stands on
    (points within `support_band_m` above it are the support, whose geometry the plant
    holds). `others_indices`: the points of the other objects perceived. `dishwasher_q` is
    (door rad, top rack m, bottom rack m) as measured. `on_edge`: the dish will be stood on
    edge where it goes (plates and trays into a rack), so the grasp must be one the place
    turns (a rim, or a tray's short wall)."""

    category: str
    pose_W: np.ndarray  # (7,) xyz + wxyz, the category's box centre as perceived
    scene_xyz_W: np.ndarray  # (N, 3)
    dish_indices: np.ndarray  # (K,) into scene_xyz_W
    dishwasher_q: np.ndarray = field(default_factory=lambda: np.zeros(3))
    support_z_m: float | None = None  # None: the pose's height less the category's half height
    on_edge: bool = False
    # the other detected objects' points (None: unknown, every point near the dish may be its own)
    others_indices: np.ndarray | None = None

    @property
    def dish_xyz_W(self) -> np.ndarray:
        return self.scene_xyz_W[self.dish_indices]

    @property
    def p_WScm(self) -> np.ndarray:
        """The dish's centre of mass, from its category's model at the perceived pose (off the
        box centre for a cup: its handle on one side, its heavier base below)."""
        from ttp_drake.manipulation.grasps import rotation_of
        from ttp_drake.scene.dishes import com_O

        return np.asarray(self.pose_W[:3], float) + rotation_of(self.pose_W) @ com_O(self.category)


@dataclass(frozen=True)
class GraspCandidate:
    """A proposed hand pose (TCP frame G: z approach, y closing) and what it was scored on."""

    X_WG: RigidTransform
    sampler: str
    alignment: float  # 1: both contacts' normals along the closing axis; 0: across it
    top_down: float  # cosine between the approach axis and straight down
    com_distance_m: float  # from the contacts' middle to the dish's centre of mass
    contact_width_m: float  # how far apart the two contacts are along the closing axis
    score: float = 0.0
    contact_length_m: float = 0.0  # the contacts' extent along the pads: what resists a turn
    turn_lever_m: float = 0.0  # the weight's lever about the closing axis (`turn_lever_m`)


@dataclass(frozen=True)
class ScoreWeights:
    """How a candidate's measures add up to its score (higher is better)."""

    alignment: float = 1.0
    top_down: float = 1.0
    com: float = 0.5  # per dish radius of distance from the contacts to the centre of mass
    contact: float = 0.5  # per pad length of contact along the pads
    turn: float = 2.0  # per dish radius of the weight's lever about the closing axis


def turn_lever_m(X_WG: RigidTransform, p_WScm: np.ndarray) -> float:
    """How far the centre of mass lies to the side of the closing axis through the TCP, seen
    along gravity: the lever of the dish's weight about that axis. Pads pinching a thin wall
    touch it in a small patch that resists little torque about their normal, so a dish held
    with such a lever swings about the pinch as the arm moves (a cup pinched beside its
    handle swung 110 degrees on its way to the rack and fell); on the line through the centre
    of mass, its weight has none."""
    y = X_WG.rotation().matrix()[:, 1]
    side = np.cross([0.0, 0.0, 1.0], y)
    return abs(float((np.asarray(p_WScm, float) - X_WG.translation()) @ side))


def grasp_score(alignment: float, top_down: float, com_distance_m: float, dish_radius_m: float,
                w: ScoreWeights = ScoreWeights(), contact_fraction: float = 0.0,
                turn_lever_m: float = 0.0) -> float:
    """Antipodal alignment, top-down-ness and the pads' contact up; distance to the centre of
    mass and the weight's lever about the closing axis down (the held dish's weight then turns
    it less in the fingers)."""
    return (w.alignment * alignment + w.top_down * top_down - w.com * com_distance_m / dish_radius_m
            + w.contact * contact_fraction - w.turn * turn_lever_m / dish_radius_m)


class GraspSampler(Protocol):
    """Proposes grasps on the dish of a request, best first (by its own score)."""

    name: str

    def sample(self, request: GraspRequest) -> list[GraspCandidate]:
        ...
