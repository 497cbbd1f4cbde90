"""The Franka Panda arm and hand as SDFormat, from Franka's published numbers (docs/platform.md §2).

Kinematics: Craig's modified DH parameters; a joint's frame sits at
Trans_x(a_{i-1}) Rot_x(alpha_{i-1}) Trans_z(d_i) of its parent, its axis is z. Limits (position,
velocity, effort) are Franka's; link masses are those identified by Gaz et al. (RA-L 2019);
centres of mass and inertias are computed from our collision primitives (uniform solids of
that mass), an approximation of the identified values. Collision geometry: capsules and
cylinders fitted around the links, a box palm and box finger pads (8 x 20 x 50 mm) with
friction 1.2. The hand opens 0 to 80 mm (each finger 0 to 40 mm).
"""

from __future__ import annotations

import math

import numpy as np

from ttp_drake.scene.sdf import Link, Part, _v, link_sdf, model_sdf

# (a_{i-1}, d_i, alpha_{i-1}) for joints 1..7.
DH = (
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -math.pi / 2),
    (0.0, 0.316, math.pi / 2),
    (0.0825, 0.0, math.pi / 2),
    (-0.0825, 0.384, -math.pi / 2),
    (0.0, 0.0, math.pi / 2),
    (0.088, 0.0, math.pi / 2),
)
FLANGE_M = 0.107
TCP_M = 0.1034  # hand TCP beyond the flange
HAND_YAW_RAD = -math.pi / 4
Q_MIN = (-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973)
Q_MAX = (2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973)
# Kept clear of each end of every joint's range: by the planner's postures (`motions.solve_ik`)
# and, by default, by the hardware's safety envelope, which refuses targets closer (so a plan
# is never one the real arm's envelope refuses).
JOINT_MARGIN_RAD = 0.05
V_MAX = (2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61)
TAU_MAX = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)
LINK_MASS_KG = (4.971, 0.647, 3.229, 3.588, 1.226, 1.667, 0.736)
BASE_MASS_KG = 2.8
HAND_MASS_KG = 0.73
FINGER_MASS_KG = 0.015
FINGER_MAX_M = 0.04
FINGER_EFFORT_N = 70.0  # Franka hand: 70 N continuous grasping force (each pad's squeeze)
FINGER_SPEED_M_S = 0.1
# Drive damping per finger (N s/m): squeezing 40 N a pad (80 N from the motor, two damped
# fingers) the fingers close at 0.1 m/s, as the real hand does; slow enough that a pad never
# steps through a 4 mm dish wall in one time step.
FINGER_DAMPING = 400.0
PAD_SIZE_M = (0.020, 0.008, 0.050)  # x (across the finger), y (thickness), z (along the finger)
# A pad touches through a grid of boxes: point contact gives one contact per pair of
# geometries, so a single box would hold a dish at one point, free to swing about the
# closing axis as the arm carries it; points spread over the pad's face resist that by
# friction, as a real pad's contact patch does.
PAD_GRID = (3, 3)  # boxes across (x) and along (z) the finger
PAD_MU = 1.2
PALM_HEIGHT_M = 0.0584  # finger roots below the flange-side face of the hand
HOME_Q = (0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4)

_WHITE = (0.92, 0.92, 0.92, 1.0)
_GREY = (0.35, 0.35, 0.38, 1.0)
_DARK = (0.12, 0.12, 0.12, 1.0)


def dh_origin(i: int) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """(xyz, rpy) of joint i's frame (1-based) in its parent link's frame."""
    a, d, alpha = DH[i - 1]
    return (a, -d * math.sin(alpha), d * math.cos(alpha)), (alpha, 0.0, 0.0)


def capsule(name: str, p_a, p_b, r: float, rgba=_WHITE) -> Part:
    """A capsule whose axis runs from p_a to p_b (both in the link frame)."""
    p_a, p_b = np.asarray(p_a, float), np.asarray(p_b, float)
    d = p_b - p_a
    length = float(np.linalg.norm(d))
    pitch = math.atan2(math.hypot(d[0], d[1]), d[2])
    yaw = math.atan2(d[1], d[0])
    mid = tuple(float(x) for x in 0.5 * (p_a + p_b))
    return Part(name, "capsule", (r, length), mid, (0.0, pitch, yaw), rgba=rgba)


def cylinder(name: str, center, axis: str, r: float, length: float, rgba=_WHITE) -> Part:
    rpy = {"x": (0.0, math.pi / 2, 0.0), "y": (math.pi / 2, 0.0, 0.0), "z": (0.0, 0.0, 0.0)}[axis]
    return Part(name, "cylinder", (r, length), tuple(center), rpy, rgba=rgba)


def _link_parts() -> list[list[Part]]:
    """Primitives of links 0..7 in their own frames (see the module docstring)."""
    return [
        [  # link0: the base
            cylinder("base", (0, 0, 0.07), "z", 0.075, 0.14),
            Part("foot", "box", (0.22, 0.16, 0.04), (-0.04, 0.0, 0.02), rgba=_GREY),
        ],
        [capsule("shoulder", (0, 0, -0.19), (0, 0, -0.03), 0.06)],  # link1
        [  # link2: J2 housing + upper arm (down link2's -y)
            cylinder("j2", (0, 0, 0), "z", 0.06, 0.12),
            capsule("upper_arm", (0, 0, 0), (0, -0.20, 0), 0.06),
        ],
        [  # link3: rest of the upper arm + elbow offset
            capsule("upper_arm", (0, 0, -0.12), (0, 0, -0.02), 0.055),
            capsule("elbow", (0, 0, 0), (0.0825, 0, 0), 0.055),
        ],
        [  # link4: J4 housing, elbow offset back, forearm along +y
            cylinder("j4", (0, 0, 0), "z", 0.06, 0.12, _GREY),
            capsule("elbow", (0, 0, 0), (-0.0825, 0, 0), 0.055),
            capsule("forearm", (-0.0825, 0.05, 0), (-0.0825, 0.26, 0), 0.05),
        ],
        [  # link5: lower forearm up to the wrist (along its own z, ending at the origin)
            capsule("forearm", (0, 0, -0.12), (0, 0, -0.03), 0.045),
            cylinder("j6", (0, 0, 0), "y", 0.05, 0.11, _GREY),
        ],
        [  # link6: wrist, offset to J7
            capsule("wrist", (0, 0, 0), (0.088, 0, 0), 0.045),
        ],
        [  # link7: up to the flange
            cylinder("flange", (0, 0, 0.05), "z", 0.045, 0.11, _GREY),
        ],
    ]


def link_parts(i: int) -> list[Part]:
    """The collision primitives of link i (0: the base, 7: the last, holding the flange) in its frame."""
    return _link_parts()[i]


def hand_parts() -> list[Part]:
    return [
        Part("palm", "box", (0.05, 0.20, PALM_HEIGHT_M - 0.01), (0, 0, 0.01 + (PALM_HEIGHT_M - 0.01) / 2),
             rgba=_WHITE),
        cylinder("mount", (0, 0, 0.005), "z", 0.04, 0.01, _DARK),
    ]


def finger_parts(side: int) -> list[Part]:
    """Finger in its own frame: inner pad face on y = 0, the finger on side `side` (+1 left)."""
    px, py, pz = PAD_SIZE_M
    return [
        Part("root", "box", (0.02, 0.016, 0.012), (0, side * (py + 0.008), 0.006), rgba=_DARK),
        Part("pad", "box", (px, py, pz), (0, side * py / 2, 0.005 + pz / 2), rgba=_DARK, collision=False),
        *(Part(f"pad_contact{i}{j}", "box", (px / PAD_GRID[0], py, pz / PAD_GRID[1]),
               (px * ((i + 0.5) / PAD_GRID[0] - 0.5), side * py / 2, 0.005 + pz * (j + 0.5) / PAD_GRID[1]),
               visual=False, massive=False, mu=PAD_MU)
          for i in range(PAD_GRID[0]) for j in range(PAD_GRID[1])),
    ]


def panda_arm_sdf() -> str:
    """Links 0..7 and joints 1..7; frame `panda_link8` is the flange."""
    links = [Link("panda_link0", _link_parts()[0], BASE_MASS_KG)]
    body = [_link_in("panda_link0", None, links[0])]
    joints = []
    for i in range(1, 8):
        xyz, rpy = dh_origin(i)
        link = Link(f"panda_link{i}", _link_parts()[i], LINK_MASS_KG[i - 1], xyz, rpy)
        body.append(_link_in(link.name, f"panda_link{i - 1}", link))
        joints.append(
            _joint(f"panda_joint{i}", "revolute", f"panda_link{i - 1}", link.name, "0 0 1",
                   Q_MIN[i - 1], Q_MAX[i - 1], TAU_MAX[i - 1], V_MAX[i - 1], damping=0.1)
        )
    frames = [
        f'    <frame name="panda_link8" attached_to="panda_link7"><pose>0 0 {FLANGE_M} 0 0 0'
        "</pose></frame>",
    ]
    return model_sdf(
        "panda",
        "\n".join(body + joints + frames),
        comment=(
            "Franka Panda arm: generated by ttp_drake/scene/panda.py from Franka's published "
            "kinematics and limits and Gaz et al. 2019 link masses. Primitives only; ours."
        ),
    )


def panda_hand_sdf() -> str:
    """The hand: its frame is the flange-side face (weld it to panda_link8 rotated by
    HAND_YAW_RAD about z); `panda_hand_tcp` lies between the fingertips."""
    hand = Link("panda_hand", hand_parts(), HAND_MASS_KG)
    body = [link_sdf(hand)]
    joints = []
    # As in the real hand, the fingers are coupled: one actuated joint (left), the right one
    # mimics it (a coupler constraint, solved by SAP). The actuator's force is split between
    # the two pads, so its limit is twice the squeeze.
    for side, name in ((1, "panda_leftfinger"), (-1, "panda_rightfinger")):
        f = Link(name, finger_parts(side), FINGER_MASS_KG, (0, 0, PALM_HEIGHT_M), (0, 0, 0))
        body.append(_link_in(name, "panda_hand", f))
        effort = 2 * FINGER_EFFORT_N if side > 0 else 0.0
        joint = _joint(f"{name.replace('finger', '_finger')}_joint", "prismatic", "panda_hand",
                       name, f"0 {side} 0", 0.0, FINGER_MAX_M, effort, FINGER_SPEED_M_S,
                       damping=FINGER_DAMPING)
        if side < 0:
            joint = joint.replace(
                "</joint>",
                '<drake:mimic joint="panda_left_finger_joint" multiplier="1" offset="0"/></joint>')
        joints.append(joint)
    frames = [
        f'    <frame name="panda_hand_tcp" attached_to="panda_hand"><pose>0 0 {TCP_M} 0 0 0'
        "</pose></frame>",
    ]
    return model_sdf(
        "panda_hand",
        "\n".join(body + joints + frames),
        comment=(
            "Franka hand: generated by ttp_drake/scene/panda.py (0.73 kg, 0-80 mm opening, box "
            "finger pads 8 x 20 x 50 mm, friction 1.2). Primitives only; ours."
        ),
    )


def _link_in(name: str, parent: str | None, link: Link) -> str:
    """`link_sdf` with the pose relative to the parent link (kinematic chain at q = 0)."""
    text = link_sdf(link)
    if parent is None:
        return text
    old = f"<pose>{_v(link.xyz)} {_v(link.rpy)}</pose>"
    new = f'<pose relative_to="{parent}">{_v(link.xyz)} {_v(link.rpy)}</pose>'
    return text.replace(old, new, 1)


def _joint(name, kind, parent, child, axis, lo, hi, effort, velocity, damping=0.0) -> str:
    return (
        f'    <joint name="{name}" type="{kind}"><parent>{parent}</parent><child>{child}</child>'
        f"<axis><xyz>{axis}</xyz><limit><lower>{lo:.6g}</lower><upper>{hi:.6g}</upper>"
        f"<effort>{effort:.6g}</effort><velocity>{velocity:.6g}</velocity></limit>"
        f"<dynamics><damping>{damping:.6g}</damping></dynamics></axis></joint>"
    )


def add_panda(plant):
    """Adds the shipped arm and hand to an unfinalized plant, the arm welded at the layout's
    base and the hand on its flange; returns (arm, hand) model instances."""
    from pydrake.math import RigidTransform, RotationMatrix
    from pydrake.multibody.parsing import Parser

    from ttp_drake.resources import model_path
    from ttp_drake.task import layout

    parser = Parser(plant)
    (arm,) = parser.AddModels(str(model_path("panda/panda_arm.sdf")))
    (hand,) = parser.AddModels(str(model_path("panda/panda_hand.sdf")))
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("panda_link0", arm),
                     RigidTransform(RotationMatrix.MakeZRotation(layout.ROBOT_BASE_YAW_RAD),
                                    list(layout.ROBOT_BASE_XYZ_M)))
    plant.WeldFrames(plant.GetFrameByName("panda_link8", arm),
                     plant.GetFrameByName("panda_hand", hand),
                     RigidTransform(RotationMatrix.MakeZRotation(HAND_YAW_RAD)))
    return arm, hand
