"""GraspSelector: from the samplers' candidates on the chosen dish to the grasps the arm can do.

The pipeline of the paper's hardware system (facts, the appendix's grasp stage): candidates
from a grasp generator on the cloud -> drop those the arm cannot reach (IK of the grasp and
of its pre-grasp) or whose hand would collide -> of the 5 best left, the most top-down ->
the pre-grasp on its approach axis. Here:

1. Each sampler in turn proposes candidates (`AntipodalSampler` on the dish's points first;
   the category pinches, `PinchSampler`, only if it leaves nothing).
2. Near-duplicates of a better candidate are dropped (within 1 cm and 20 degrees), so the
   few grasps kept differ and a retry after a miss tries something else.
3. The open hand, at the grasp and all along its straight approach from the pre-grasp, must
   hold none of the scene cloud's points (the dish's own and its neighbours'; the support's
   are the plant's counter), no point but the dish's may lie between its pads, and it must
   keep clear of the kitchen and the dishwasher (`hand_collision.StaticScene`, the door and
   racks where they were measured). Each candidate is first settled along its approach
   axis: the deepest of a few offsets where it is clear (more pad on the dish), or lifted a
   little off what a fingertip would touch.
4. A dish stood on edge where it goes must be held where the place turns it
   (`primitives.place_X_WO`: a tray by a short wall) from above (`on_edge_min_top_down`).
5. IK for the pre-grasp (seeded from where the arm is) and then the grasp (seeded from the
   pre-grasp), with the hand either way round about its approach axis (the fingers are
   symmetric), until `top_k` pass.
6. Returned: the most top-down of them first, then the rest by score (what a retry takes).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from scipy.spatial import cKDTree

from ttp_drake.manipulation import primitives
from ttp_drake.manipulation.antipodal import AntipodalSampler
from ttp_drake.manipulation.grasp_sampler import GraspCandidate, GraspRequest, GraspSampler
from ttp_drake.manipulation.grasps import PRE_GRASP_M, Grasp, PinchSampler
from ttp_drake.manipulation.hand_collision import (
    OPEN_M,
    hand_bounds_G,
    pad_half_width_m,
    pad_span_G,
    static_scene,
)
from ttp_drake.scene import motions
from ttp_drake.task import layout
from ttp_drake.task.categories import category

_FLIP = RotationMatrix.MakeZRotation(math.pi)  # the same grasp, the hand turned about its axis


@dataclass(frozen=True)
class SelectorConfig:
    top_k: int = 5
    max_ik: int = 40  # candidates tried by IK at most (each: two solves, maybe flipped)
    # IK failures in a row that end the search: the dish is out of the arm's reach, and each
    # failure costs a few restarts of the solver
    max_ik_failures: int = 8
    width_m: float = OPEN_M  # the opening the hand approaches with (the primitives open fully)
    point_margin_m: float = 0.002
    static_margin_m: float = 0.005
    support_band_m: float = 0.005  # points this close above the dish's support are the support
    near_m: float = 0.15  # points farther than this from the TCP cannot touch the hand
    duplicate_m: float = 0.01
    duplicate_deg: float = 20.0
    on_edge_min_top_down: float = math.cos(math.radians(25.0))
    # Along its approach axis a candidate goes to the deepest of these offsets (from where it
    # was sampled) at which the hand is clear: deeper, more of the pads hold the dish (it turns
    # less in the fingers); shallower, a fingertip that would touch the counter or the dish's
    # floor is lifted off it, keeping at least `min_contact_m` of contact.
    settle_m: tuple[float, ...] = (0.015, 0.012, 0.009, 0.006, 0.003, 0.0, -0.003, -0.006, -0.009)
    min_contact_m: float = 0.006
    # Points off the dish's cluster within this of it (a fragment segmentation left out, not
    # another detected dish) are the dish's own surface
    dish_slack_m: float = 0.006


@dataclass
class SelectionStats:
    """How many candidates each filter took out in the last selection (for reports and tests)."""

    proposed: int = 0
    duplicates: int = 0
    cloud: int = 0
    static: int = 0
    placement: int = 0
    ik: int = 0
    sampler: str = ""
    reasons: list[str] = field(default_factory=list)


class GraspSelector:
    """Chooses grasps on a perceived dish from its samplers' candidates (see the module docstring)."""

    def __init__(self, model: motions.ArmModel, samplers: Sequence[GraspSampler] | None = None,
                 config: SelectorConfig | None = None):
        self.model = model
        self.samplers = list(samplers) if samplers is not None else [AntipodalSampler(), PinchSampler()]
        self.config = config or SelectorConfig()
        self.stats = SelectionStats()

    def select(self, request: GraspRequest, q_seed) -> list[Grasp]:
        """Up to `top_k` grasps that pass every filter, the most top-down first; [] if none."""
        self.stats = SelectionStats()
        for sampler in self.samplers:
            found = self._select_from(sampler.sample(request), request, np.asarray(q_seed, float))
            if found:
                self.stats.sampler = sampler.name
                return found
        return []

    def _select_from(self, cands: list[GraspCandidate], request: GraspRequest, q_seed: np.ndarray
                     ) -> list[Grasp]:
        cfg, st = self.config, self.stats
        st.proposed += len(cands)
        obstacles, dish = _obstacle_points(request, cfg)
        tree = cKDTree(obstacles) if len(obstacles) else None
        scene = static_scene(cfg.width_m)
        scene.set_dishwasher(request.dishwasher_q)
        seen = _Seen(cfg)
        kept: list[tuple[GraspCandidate, Grasp]] = []
        tried = failed = 0
        for c in sorted(cands, key=lambda c: -c.score):
            if len(kept) == cfg.top_k or tried == cfg.max_ik or failed == cfg.max_ik_failures:
                break
            if seen.similar(c.X_WG):
                st.duplicates += 1
                continue
            seen.add(c.X_WG)
            settled, why = _settle(
                c, cfg, lambda X, d: clear_at_offsets(X, obstacles, dish, d, cfg, tree) if tree is not None
                else np.ones(len(d), dtype=bool),
                lambda X: scene.clear(X, PRE_GRASP_M, cfg.static_margin_m))
            if settled is None:
                setattr(st, why, getattr(st, why) + 1)
                continue
            c = settled
            if request.on_edge and not _turnable(c, request, cfg):
                st.placement += 1
                continue
            tried += 1
            g = self._ik(c, q_seed)
            if g is None:
                st.ik += 1
                failed += 1
                continue
            failed = 0
            kept.append((c, g))
        if not kept:
            return []
        # Top-down-ness to 1 %: among equally top-down grasps the better scored.
        best = max(range(len(kept)), key=lambda i: (round(kept[i][0].top_down, 2), kept[i][0].score))
        return [kept[best][1]] + [g for i, (_c, g) in enumerate(kept) if i != best]

    def _ik(self, c: GraspCandidate, q_seed: np.ndarray) -> Grasp | None:
        """Pre-grasp then grasp by IK, the hand turned whichever way about its approach axis is
        nearer its posture now (the other if that has none). The grasp keeps the turn the
        pre-grasp's solution has, so the descent does not turn the wrist."""
        R_now = motions.tcp_pose(self.model, q_seed).rotation()
        options = [c.X_WG, _flipped(c.X_WG)]
        options.sort(key=lambda X: _angle(X.rotation(), R_now))
        for X in options:
            try:
                q_pre = motions.solve_ik(self.model, Grasp(X, q_seed, q_seed).X_WPre, q_seed)
                X = _as_reached(X, motions.tcp_pose(self.model, q_pre))
                q = motions.solve_ik(self.model, X, q_pre)
            except motions.IkFailed:
                continue
            if _angle(motions.tcp_pose(self.model, q).rotation(), X.rotation()) > 0.1:
                continue  # solved for the hand turned the other way: the descent would turn it
            return Grasp(X, q, q_pre, c.sampler)
        return None


def _flipped(X: RigidTransform) -> RigidTransform:
    return RigidTransform(X.rotation() @ _FLIP, X.translation())


def _as_reached(X: RigidTransform, X_reached: RigidTransform) -> RigidTransform:
    """X or X turned half about its approach axis (the same grasp), whichever orientation the
    pose the IK reached has."""
    return min((X, _flipped(X)), key=lambda Y: _angle(Y.rotation(), X_reached.rotation()))


def _settle(c: GraspCandidate, cfg: SelectorConfig, clear_of_points, clear_of_furniture
            ) -> tuple[GraspCandidate | None, str]:
    """The candidate moved along its approach axis to the deepest of `cfg.settle_m` at which
    the hand is clear of the points (`clear_of_points(X, offsets) -> (K,) bools`) and of the
    furniture (`clear_of_furniture(X) -> bool`), keeping `min_contact_m` of contact; or (None,
    the check that failed at the sampled depth)."""
    offsets = np.array([d for d in cfg.settle_m if d >= 0.0 or c.contact_length_m + d >= cfg.min_contact_m])
    free = clear_of_points(c.X_WG, offsets)
    z = c.X_WG.rotation().matrix()[:, 2]
    for d in offsets[free]:
        X = RigidTransform(c.X_WG.rotation(), c.X_WG.translation() + d * z)
        if clear_of_furniture(X):
            return dataclasses.replace(c, X_WG=X, contact_length_m=c.contact_length_m + float(d)), ""
    return None, ("cloud" if not clear_of_points(c.X_WG, np.zeros(1))[0] else "static")


def _angle(R_a: RotationMatrix, R_b: RotationMatrix) -> float:
    return float(R_a.InvertAndCompose(R_b).ToAngleAxis().angle())


class _Seen:
    """The candidates looked at so far; one within `duplicate_m` with approach and closing
    axes within `duplicate_deg` (the closing axis either way) is a duplicate."""

    def __init__(self, cfg: SelectorConfig):
        self._cfg = cfg
        self._p: list[np.ndarray] = []
        self._z: list[np.ndarray] = []
        self._y: list[np.ndarray] = []

    def add(self, X: RigidTransform) -> None:
        R = X.rotation().matrix()
        self._p.append(X.translation())
        self._z.append(R[:, 2])
        self._y.append(R[:, 1])

    def similar(self, X: RigidTransform) -> bool:
        if not self._p:
            return False
        R = X.rotation().matrix()
        cos = math.cos(math.radians(self._cfg.duplicate_deg))
        near = np.linalg.norm(np.array(self._p) - X.translation(), axis=1) <= self._cfg.duplicate_m
        near &= np.array(self._z) @ R[:, 2] >= cos
        near &= np.abs(np.array(self._y) @ R[:, 1]) >= cos
        return bool(np.any(near))


def _obstacle_points(request: GraspRequest, cfg: SelectorConfig) -> tuple[np.ndarray, np.ndarray]:
    """(points (M, 3), mask (M,) of those on the dish): the scene cloud less its support. The
    dish is its cluster and the points, in no other dish's cluster, within `dish_slack_m` of
    it (its own surface that segmentation left out: a rim point shaded off its colour)."""
    xyz = np.asarray(request.scene_xyz_W, float)
    dish = np.zeros(len(xyz), dtype=bool)
    dish[np.asarray(request.dish_indices, dtype=np.int64)] = True
    support = request.support_z_m
    if support is None:
        support = float(request.pose_W[2]) - category(request.category).half_extents_m[2]
    loose = ~dish
    if request.others_indices is not None:
        loose[np.asarray(request.others_indices, dtype=np.int64)] = False
    if dish.any() and loose.any():
        d, _ = cKDTree(xyz[dish]).query(xyz[loose], distance_upper_bound=cfg.dish_slack_m)
        dish[np.flatnonzero(loose)[np.isfinite(d)]] = True
    keep = xyz[:, 2] > support + cfg.support_band_m
    return xyz[keep], dish[keep]


def hand_clear_of_points(X_WG: RigidTransform, xyz: np.ndarray, dish: np.ndarray,
                         cfg: SelectorConfig = SelectorConfig(), tree: cKDTree | None = None) -> bool:
    """No point of `xyz` (N, 3) inside the open hand along its approach, and none but the
    dish's (`dish`, mask (N,)) between its pads (where they close). `tree`: a KD-tree of xyz."""
    return bool(clear_at_offsets(X_WG, xyz, dish, np.zeros(1), cfg, tree)[0])


def clear_at_offsets(X_WG: RigidTransform, xyz: np.ndarray, dish: np.ndarray, offsets_m: np.ndarray,
                     cfg: SelectorConfig = SelectorConfig(), tree: cKDTree | None = None) -> np.ndarray:
    """`hand_clear_of_points` for the hand moved each of `offsets_m` (K,) along its approach
    axis (positive: deeper): (K,) bools, from one look at the points (a point constrains the
    offset only through its depth along the approach)."""
    offsets_m = np.asarray(offsets_m, float)
    reach = cfg.near_m + PRE_GRASP_M + float(np.max(np.abs(offsets_m)))
    # the hand's boxes, swept back by the approach, lie within this ball around the TCP
    ball = np.asarray((tree or cKDTree(xyz)).query_ball_point(X_WG.translation(), reach), dtype=np.int64)
    q = (xyz[ball] - X_WG.translation()) @ X_WG.rotation().matrix()
    on_dish = dish[ball]
    blocked = np.zeros(len(offsets_m), dtype=bool)
    lo, hi = hand_bounds_G(cfg.width_m, PRE_GRASP_M, cfg.point_margin_m)
    pad_lo, pad_hi = pad_span_G()
    between_lo = np.array([-pad_half_width_m(), -cfg.width_m / 2, pad_lo]) - cfg.point_margin_m
    between_hi = np.array([pad_half_width_m(), cfg.width_m / 2, pad_hi]) + cfg.point_margin_m
    regions = [(b_lo, b_hi, slice(None)) for b_lo, b_hi in zip(lo, hi)]
    regions.append((between_lo, between_hi, ~on_dish))  # only the dish between the pads
    for b_lo, b_hi, who in regions:
        p = q[who]
        p = p[np.all((p[:, :2] >= b_lo[:2]) & (p[:, :2] <= b_hi[:2]), axis=1)]
        if len(p):
            z = p[:, 2][:, None] - offsets_m[None, :]  # depth in the moved hand's frame
            blocked |= np.any((z >= b_lo[2]) & (z <= b_hi[2]), axis=0)
    return ~blocked


def _turnable(c: GraspCandidate, request: GraspRequest, cfg: SelectorConfig) -> bool:
    """Whether the place can stand the dish on edge from this grasp: from above, and where
    `primitives.place_X_WO` turns it (it refuses a tray held by a long wall)."""
    if c.top_down < cfg.on_edge_min_top_down:
        return False
    target = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])  # the turn does not depend on where
    try:
        primitives.place_X_WO(request.category, request.pose_W, c.X_WG, target)
    except primitives.CannotExecute:
        return False
    return True


def request_from_perception(perceived, ref: int, cloud, dishwasher_q, on_edge: bool | None = None,
                            action_rack: str | None = None) -> GraspRequest:
    """The `GraspRequest` of the perceived dish `ref` (`Perceived` from the ``observation``
    port) in the fused `cloud` it was detected in (`PointCloudFusion`'s ``cloud``, evaluated
    in the same context). `on_edge` defaults to: a plate or tray going into a rack
    (`action_rack` given)."""
    refs = [od.ref for od in perceived.observation.dishes]
    try:
        i = refs.index(ref)
    except ValueError:
        raise KeyError(f"no perceived dish with ref {ref}; refs: {refs}") from None
    od, det = perceived.observation.dishes[i], perceived.detections[i]
    if det.indices is None:
        raise ValueError(f"detection of dish {ref} carries no point indices")
    if on_edge is None:
        on_edge = action_rack is not None and od.category in layout.STAND_ON_EDGE
    others = [d.indices for j, d in enumerate(perceived.detections) if j != i and d.indices is not None]
    others += [d.indices for d, _why in perceived.left_out if d.indices is not None]
    return GraspRequest(od.category, np.asarray(od.pose_W, float), np.asarray(cloud.xyz, float),
                        np.asarray(det.indices), np.asarray(dishwasher_q, float).reshape(-1)[:3],
                        on_edge=on_edge,
                        others_indices=np.concatenate(others) if others else np.zeros(0, dtype=np.int64))


def select_grasp(model: motions.ArmModel, perceived, ref: int, cloud, q_now, dishwasher_q,
                 action_rack: str | None = None, selector: GraspSelector | None = None) -> list[Grasp]:
    """Grasps on the perceived dish `ref`, best first, for the closed loop at decision time.

    perceived: the Tokenizer's ``observation`` output (`Perceived`), unmasked (its detections
    and left-out detections are every object seen, so no other dish's points count as this
    one's); cloud: `PointCloudFusion`'s ``cloud`` evaluated in the same context (its
    `Detection.indices` index it; ``point_cloud``'s points are the same, in the same order);
    q_now: the arm's measured joints (IK seed); dishwasher_q: ``dishwasher.state`` (door, top,
    bottom first); action_rack: the rack the dish goes to (None for the sink), so plates and
    trays get a grasp the place can stand on edge. Each grasp's q and q_pre reach X_WG and
    X_WPre (the pre-grasp, `PRE_GRASP_M` back along the approach axis); the collision checks
    assume the hand approaches fully open (`SelectorConfig.width_m`, as the primitives do).
    [] when no candidate passes (the caller reports it; `selector.stats` says how many each
    filter took out)."""
    selector = selector or GraspSelector(model)
    return selector.select(request_from_perception(perceived, ref, cloud, dishwasher_q,
                                                   action_rack=action_rack), q_now)
