"""The shipped models: in sync with their generators, parseable, at the task domain's sizes."""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import DiscreteContactApproximation, MultibodyPlant

from ttp_drake.resources import MODELS_DIR
from ttp_drake.scene import panda
from ttp_drake.scene.dishes import dish_parts
from ttp_drake.scene.models import model_texts
from ttp_drake.scene.motions import arm_model, tcp_pose
from ttp_drake.scene.sdf import Part, composite_inertia
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category


def test_shipped_models_match_the_generators():
    for rel, text in model_texts().items():
        path = MODELS_DIR / rel
        assert path.is_file(), f"{path} missing: run python -m ttp_drake.scene.models"
        assert path.read_text() == text, f"{path} is stale: run python -m ttp_drake.scene.models"


@pytest.mark.parametrize("rel", sorted(model_texts()))
def test_every_model_parses(rel):
    plant = MultibodyPlant(0.001)
    Parser(plant).AddModels(str(MODELS_DIR / rel))
    plant.Finalize()
    assert plant.num_bodies() > 1


def _part_corners(p: Part) -> np.ndarray:
    if p.shape == "box":
        h = np.array(p.size) / 2
    elif p.shape == "cylinder":
        h = np.array([p.size[0], p.size[0], p.size[1] / 2])
    elif p.shape == "sphere":
        h = np.array([p.size[0]] * 3)
    else:
        raise AssertionError(p.shape)
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
    X = RigidTransform(RollPitchYaw(*p.rpy), list(p.xyz))
    return np.array([X @ c for c in corners])


@pytest.mark.parametrize("name", CATEGORY_NAMES)
def test_dish_fills_its_category_box(name):
    """The dish's geometry spans the category's bounding box (within 2 mm) and no more."""
    pts = np.vstack([_part_corners(p) for p in dish_parts(name)])
    half = np.array(category(name).half_extents_m)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    # Rings of flat boxes circumscribe the circle at the corners by a hair.
    assert np.all(hi <= half + 0.002) and np.all(lo >= -half - 0.002), (lo, hi, half)
    # Round dishes use the smaller of the two footprint half-extents (the table's are near equal).
    slack = np.array([abs(half[0] - half[1])] * 2 + [0.0]) + 0.003
    assert np.all(hi >= half - slack) and np.all(lo <= -half + slack), (lo, hi, half)
    assert lo[2] == pytest.approx(-half[2], abs=1e-4), "the dish must rest on its box's bottom"


@pytest.mark.parametrize("name", CATEGORY_NAMES)
def test_dish_mass_and_inertia(name):
    plant = MultibodyPlant(0.001)
    (inst,) = Parser(plant).AddModels(str(MODELS_DIR / f"dishes/{name}.sdf"))
    plant.Finalize()
    body = plant.GetBodyByName("body", inst)
    M = body.default_spatial_inertia()
    assert M.get_mass() == pytest.approx(category(name).mass_kg)
    assert M.IsPhysicallyValid()
    # A hollow dish: the centre of mass lies inside its box, below the middle or near it.
    assert np.all(np.abs(M.get_com()) <= np.array(category(name).half_extents_m))


def test_composite_inertia_of_one_box_is_the_box():
    p_cm, I = composite_inertia([Part("b", "box", (0.1, 0.2, 0.3), (1.0, 2.0, 3.0))], 2.0)
    assert np.allclose(p_cm, [1, 2, 3])
    assert np.allclose(np.diag(I), 2.0 / 12 * np.array([0.2**2 + 0.3**2, 0.1**2 + 0.3**2,
                                                         0.1**2 + 0.2**2]))


def test_panda_kinematics_match_franka():
    m = arm_model()
    # q = 0: the flange 0.088 forward and 0.333 + 0.316 + 0.384 - 0.107 up from the base.
    X = tcp_pose(m, np.zeros(7))
    X_WB = RigidTransform(RotationMatrix.MakeZRotation(layout.ROBOT_BASE_YAW_RAD), layout.ROBOT_BASE_XYZ_M)
    assert np.allclose(X_WB.inverse() @ X.translation(), [0.088, 0, 0.926 - panda.TCP_M], atol=1e-6)
    # The home pose puts the TCP 0.307 m forward, pointing straight down.
    X = tcp_pose(m, panda.HOME_Q)
    assert np.allclose(X_WB.inverse() @ X.translation(), [0.30689, 0, 0.48688], atol=1e-4)
    assert X.rotation().matrix()[:, 2] @ [0, 0, -1] == pytest.approx(1.0, abs=1e-6)


def test_panda_limits_and_masses():
    plant = MultibodyPlant(0.001)
    (arm,) = Parser(plant).AddModels(str(MODELS_DIR / "panda/panda_arm.sdf"))
    (hand,) = Parser(plant).AddModels(str(MODELS_DIR / "panda/panda_hand.sdf"))
    plant.Finalize()
    for j in range(7):
        joint = plant.GetJointByName(f"panda_joint{j + 1}", arm)
        assert joint.position_lower_limits()[0] == pytest.approx(panda.Q_MIN[j])
        assert joint.position_upper_limits()[0] == pytest.approx(panda.Q_MAX[j])
        assert joint.velocity_upper_limits()[0] == pytest.approx(panda.V_MAX[j])
        act = plant.GetJointActuatorByName(f"panda_joint{j + 1}", arm)
        assert act.effort_limit() == pytest.approx(panda.TAU_MAX[j])
        body = plant.GetBodyByName(f"panda_link{j + 1}", arm)
        assert body.default_mass() == pytest.approx(panda.LINK_MASS_KG[j])
    for name in ("panda_left_finger_joint", "panda_right_finger_joint"):
        joint = plant.GetJointByName(name, hand)
        assert joint.position_lower_limits()[0] == 0.0
        assert joint.position_upper_limits()[0] == pytest.approx(0.04)  # 80 mm opening


def test_dishwasher_joints_follow_the_layout():
    plant = MultibodyPlant(0.001)
    (dw,) = Parser(plant).AddModels(str(MODELS_DIR / "dishwasher/dishwasher.sdf"))
    plant.Finalize()
    ctx = plant.CreateDefaultContext()
    door = plant.GetJointByName("door_hinge", dw)
    assert door.position_upper_limits()[0] == pytest.approx(layout.DISHWASHER.door_open_rad)
    for rack in layout.RACKS:
        joint = plant.GetJointByName(f"{rack}_rack_slide", dw)
        assert joint.position_upper_limits()[0] == pytest.approx(layout.rack(rack).travel_m)
        for out in (False, True):
            joint.set_translation(ctx, layout.rack(rack).travel_m if out else 0.0)
            X = plant.GetBodyByName(f"{rack}_rack", dw).EvalPoseInWorld(ctx)
            assert np.allclose(X.translation(), layout.rack_pose_W(rack, out)[:3], atol=1e-9)
    for is_open in (False, True):
        door.set_angle(ctx, layout.DISHWASHER.door_open_rad if is_open else 0.0)
        X = plant.GetBodyByName("door", dw).EvalPoseInWorld(ctx)
        want = layout.door_pose_W(is_open)
        assert np.allclose(X.translation(), want[:3], atol=1e-9)
        q = X.rotation().ToQuaternion()
        assert abs(np.dot([q.w(), q.x(), q.y(), q.z()], want[3:])) == pytest.approx(1.0, abs=1e-9)
    # The open door lies flat: its inner face is the hinge height, pointing up.
    door.set_angle(ctx, layout.DISHWASHER.door_open_rad)
    R = plant.GetBodyByName("door", dw).EvalPoseInWorld(ctx).rotation().matrix()
    assert np.allclose(R[:, 0], [0, 0, 1], atol=1e-9) and math.isclose(R[2, 2], 0, abs_tol=1e-9)


def test_fingers_are_coupled_like_the_real_hand():
    plant = MultibodyPlant(0.001)
    plant.set_discrete_contact_approximation(DiscreteContactApproximation.kLagged)
    (hand,) = Parser(plant).AddModels(str(MODELS_DIR / "panda/panda_hand.sdf"))
    plant.Finalize()
    assert plant.num_actuators() == 1, "one motor drives both fingers"
    assert plant.num_constraints() == 1, "the right finger mimics the left (coupler)"
