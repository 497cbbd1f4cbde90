"""Whether the open hand at a grasp, and on its way in from the pre-grasp, keeps clear of the
scene: of the points a camera sees and of the kitchen's static geometry.

The hand is what `scene.panda` builds, as boxes in the TCP frame G (z: approach, y: closing):
the palm and, on each side, a finger's root and pad with the pads' inner faces `width_m / 2`
from the TCP, and the flange of the arm's last link above the palm. Two checks:

- against a point cloud (`points_in_hand`): points inside a box inflated by a margin, the
  boxes stretched back along -z by the approach so the whole descent is covered;
- against the furniture (`StaticScene`): a SceneGraph signed-distance query between the
  same boxes on a free body and the shipped kitchen and dishwasher models, the door and
  racks at their measured joints, at the grasp and at poses along the approach.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from pydrake.geometry import Box, CollisionFilterDeclaration
from pydrake.math import RigidTransform
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, CoulombFriction
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.framework import DiagramBuilder

from ttp_drake.resources import model_path
from ttp_drake.scene import panda

OPEN_M = 2 * panda.FINGER_MAX_M  # the hand's full opening


@dataclass(frozen=True)
class HandBox:
    """A box of the hand: its centre in G and its half-extents (axes along G's)."""

    name: str
    center_G: np.ndarray
    half_m: np.ndarray


@cache
def hand_boxes_G(width_m: float = OPEN_M) -> tuple[HandBox, ...]:
    """The palm and both fingers' boxes (root and pad) in the TCP frame, fingers `width_m`
    apart, and the box around the last link's flange cylinder above the palm (wider than the
    palm: grasping a low dish, it passes at a tall neighbour's rim)."""
    out = []
    z_hand = -panda.TCP_M  # the hand frame's origin in G
    for p in panda.link_parts(7):
        if p.shape == "cylinder" and not any(p.rpy):  # along the flange's axis, the hand's z
            r, length = p.size
            # link 7's frame lies FLANGE_M behind the hand's (the hand's turn about z leaves a
            # cylinder's bounding box as it is)
            z = p.xyz[2] - panda.FLANGE_M + z_hand
            out.append(HandBox(f"link7_{p.name}", np.array([p.xyz[0], p.xyz[1], z]),
                               np.array([r, r, length / 2])))
    for p in panda.hand_parts():
        if p.shape == "box":
            c = np.array([p.xyz[0], p.xyz[1], p.xyz[2] + z_hand])
            out.append(HandBox(p.name, c, 0.5 * np.array(p.size)))
    for side, name in ((1, "left"), (-1, "right")):
        for p in panda.finger_parts(side):
            if not p.visual:  # the pad's contact grid: inside the pad's box
                continue
            if p.shape != "box" or any(p.rpy):
                raise ValueError(f"finger part {p.name}: only axis-aligned boxes are checked")
            c = np.array([p.xyz[0], p.xyz[1] + side * width_m / 2, p.xyz[2] + panda.PALM_HEIGHT_M + z_hand])
            out.append(HandBox(f"{name}_{p.name}", c, 0.5 * np.array(p.size)))
    return tuple(out)


def pad_span_G() -> tuple[float, float]:
    """The finger pads' extent along the approach axis (z of G): where they can touch."""
    pad = next(p for p in panda.finger_parts(1) if p.name == "pad")
    z0 = pad.xyz[2] + panda.PALM_HEIGHT_M - panda.TCP_M
    return z0 - pad.size[2] / 2, z0 + pad.size[2] / 2


def pad_half_width_m() -> float:
    """Half the pads' width across the closing plane (x of G)."""
    pad = next(p for p in panda.finger_parts(1) if p.name == "pad")
    return pad.size[0] / 2


def hand_bounds_G(width_m: float = OPEN_M, approach_m: float = 0.0, margin_m: float = 0.0
                  ) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi), each (boxes, 3): the hand's boxes in G inflated by `margin_m`, stretched back
    along -z by `approach_m` (the volume each sweeps on its straight way in)."""
    boxes = hand_boxes_G(width_m)
    lo = np.array([b.center_G - b.half_m for b in boxes]) - margin_m
    hi = np.array([b.center_G + b.half_m for b in boxes]) + margin_m
    lo[:, 2] -= approach_m
    return lo, hi


def points_in_hand(X_WG: RigidTransform, p_W: np.ndarray, width_m: float = OPEN_M,
                   approach_m: float = 0.0, margin_m: float = 0.003) -> np.ndarray:
    """Mask (N,) of the points `p_W` (N, 3) inside the hand at X_WG, or inside it anywhere on
    its straight way in from `approach_m` back along its approach axis."""
    p_W = np.asarray(p_W, float).reshape(-1, 3)
    lo, hi = hand_bounds_G(width_m, approach_m, margin_m)
    p_G = (p_W - X_WG.translation()) @ X_WG.rotation().matrix()
    hit = np.zeros(len(p_G), dtype=bool)
    # only the points inside the boxes' union's bounds are tested box by box
    cand = np.flatnonzero(np.all((p_G >= lo.min(axis=0)) & (p_G <= hi.max(axis=0)), axis=1))
    q = p_G[cand]
    inside = np.zeros(len(cand), dtype=bool)
    for b_lo, b_hi in zip(lo, hi):
        inside |= np.all((q >= b_lo) & (q <= b_hi), axis=1)
    hit[cand] = inside
    return hit


class StaticScene:
    """The kitchen and the dishwasher (the shipped models) with a free hand body, for
    signed-distance queries of the hand against the furniture.

    Built once per opening width (`static_scene`); `set_dishwasher` puts door and racks where
    they were measured."""

    def __init__(self, width_m: float = OPEN_M):
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        parser = Parser(plant)
        (kitchen,) = parser.AddModels(str(model_path("kitchen/kitchen.sdf")))
        (dishwasher,) = parser.AddModels(str(model_path("dishwasher/dishwasher.sdf")))
        hand_instance = plant.AddModelInstance("grasp_hand")
        body = plant.AddRigidBody("grasp_hand", hand_instance,
                                  SpatialInertia.SolidBoxWithMass(1.0, 0.1, 0.1, 0.1))
        ids = []
        for b in hand_boxes_G(width_m):
            ids.append(plant.RegisterCollisionGeometry(
                body, RigidTransform(b.center_G), Box(*(2 * b.half_m)), b.name, CoulombFriction(1.0, 1.0)))
        plant.Finalize()
        furniture = plant.CollectRegisteredGeometries(
            [plant.get_body(i) for inst in (kitchen, dishwasher) for i in plant.GetBodyIndices(inst)])
        scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeWithin(furniture))
        self._hand_id_set = set(ids)
        self._diagram = builder.Build()
        self._context = self._diagram.CreateDefaultContext()
        self._plant, self._sg, self._body = plant, scene_graph, body
        self._plant_ctx = plant.GetMyMutableContextFromRoot(self._context)
        self._sg_ctx = scene_graph.GetMyContextFromRoot(self._context)
        self._dishwasher = dishwasher
        self._inspector = scene_graph.model_inspector()

    def set_dishwasher(self, q: np.ndarray) -> None:
        """Door angle (rad), top and bottom rack slide (m), as `dishwasher.state` gives them."""
        door, top, bottom = (float(v) for v in np.asarray(q).reshape(-1)[:3])
        p, c, d = self._plant, self._plant_ctx, self._dishwasher
        p.GetJointByName("door_hinge", d).set_angle(c, door)
        p.GetJointByName("top_rack_slide", d).set_translation(c, top)
        p.GetJointByName("bottom_rack_slide", d).set_translation(c, bottom)

    def closest(self, X_WG: RigidTransform, margin_m: float = 0.005) -> tuple[float, str]:
        """(signed distance, furniture part) of the part nearest the hand at X_WG, when
        nearer than `margin_m`; (inf, "") otherwise."""
        self._plant.SetFreeBodyPose(self._plant_ctx, self._body, X_WG)
        query = self._sg.get_query_output_port().Eval(self._sg_ctx)
        best, name = np.inf, ""
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(margin_m):
            if pair.distance < best:
                other = pair.id_B if pair.id_A in self._hand_id_set else pair.id_A
                best, name = pair.distance, self._inspector.GetName(other)
        return best, name

    def clear(self, X_WG: RigidTransform, approach_m: float = 0.0, margin_m: float = 0.005,
              steps: int = 4) -> bool:
        """Whether the hand at X_WG, and at `steps` poses back along its approach axis up to
        `approach_m`, stays `margin_m` from the furniture."""
        R = X_WG.rotation()
        back = -R.matrix()[:, 2]
        for s in np.linspace(0.0, 1.0, steps + 1) if approach_m > 0 else (0.0,):
            X = RigidTransform(R, X_WG.translation() + s * approach_m * back)
            if self.closest(X, margin_m)[0] < margin_m:
                return False
        return True


@cache
def static_scene(width_m: float = OPEN_M) -> StaticScene:
    """One StaticScene per opening, built on first use (parsing the models takes ~0.1 s)."""
    return StaticScene(width_m)
