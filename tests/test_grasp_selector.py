"""Grasps from the point cloud: the antipodal sampler, the category pinches behind the same
interface, the hand's collision checks and the selector, on clouds sampled from the dish
models' own geometry (every face of their boxes and cylinders, voxel downsampled as fusion
does), and a sweep over the poses the scene generator makes."""

import dataclasses
import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from ttp_drake.closed_loop import rack_target_W
from ttp_drake.manipulation import antipodal as A
from ttp_drake.manipulation import grasp_selector as GS
from ttp_drake.manipulation import hand_collision as H
from ttp_drake.manipulation import primitives as P
from ttp_drake.manipulation.grasp_sampler import GraspRequest
from ttp_drake.manipulation.grasps import PRE_GRASP_M, PinchSampler, pinch_poses
from ttp_drake.perception.fusion import Cloud, voxel_downsample
from ttp_drake.scene import motions, panda
from ttp_drake.scene.dishes import dish_parts
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category
from ttp_drake.task.scenes import random_scene

OPEN_DOOR = np.array([layout.DISHWASHER.door_open_rad, 0.0, 0.0])


def _face_grid(size, spacing):
    """Points on the six faces of a box of `size` centred at the origin."""
    out = []
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        u = np.linspace(-size[others[0]] / 2, size[others[0]] / 2, max(2, int(size[others[0]] / spacing) + 1))
        v = np.linspace(-size[others[1]] / 2, size[others[1]] / 2, max(2, int(size[others[1]] / spacing) + 1))
        uu, vv = np.meshgrid(u, v)
        for s in (-1, 1):
            p = np.zeros((uu.size, 3))
            p[:, others[0]], p[:, others[1]], p[:, axis] = uu.ravel(), vv.ravel(), s * size[axis] / 2
            out.append(p)
    return np.vstack(out)


def _cylinder_surface(r, length, spacing):
    n = max(12, int(2 * math.pi * r / spacing))
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    zs = np.linspace(-length / 2, length / 2, max(2, int(length / spacing) + 1))
    aa, zz = np.meshgrid(a, zs)
    side = np.stack([r * np.cos(aa).ravel(), r * np.sin(aa).ravel(), zz.ravel()], 1)
    g = np.arange(-r, r + 1e-9, spacing)
    x, y = np.meshgrid(g, g)
    keep = x ** 2 + y ** 2 <= r ** 2
    caps = [np.stack([x[keep], y[keep], np.full(keep.sum(), s * length / 2)], 1) for s in (-1, 1)]
    return np.vstack([side, *caps])


def model_points_O(name: str, spacing: float = 0.003) -> np.ndarray:
    """Points on every surface of a dish model's parts (`scene.dishes`), in its body frame."""
    out = []
    for p in dish_parts(name):
        if p.shape == "box":
            pts = _face_grid(p.size, spacing)
        elif p.shape == "cylinder":
            pts = _cylinder_surface(p.size[0], p.size[1], spacing)
        else:
            continue  # the feet: under the dish, never seen
        X = RigidTransform(RollPitchYaw(*p.rpy), list(p.xyz))
        out.append(pts @ X.rotation().matrix().T + X.translation())
    return np.vstack(out)


def scene_of(dishes, voxel_m: float = 0.005, counter: bool = True):
    """(xyz (N, 3), [indices of each dish]) of dishes (category, pose_W) on the counter top."""
    xyz, owner = [], []
    for k, (name, pose) in enumerate(dishes):
        R = RotationMatrix(RollPitchYaw(0, 0, 2 * math.atan2(pose[6], pose[3])))
        p = model_points_O(name) @ R.matrix().T + np.asarray(pose[:3])
        xyz.append(p)
        owner.append(np.full(len(p), k))
    if counter:
        c = layout.COUNTER
        g = np.meshgrid(np.arange(c.x_min, c.x_max, 0.005), np.arange(c.y_min, c.y_max, 0.005))
        plane = np.stack([g[0].ravel(), g[1].ravel(), np.full(g[0].size, layout.COUNTER_TOP_Z_M)], 1)
        xyz.append(plane)
        owner.append(np.full(len(plane), -1))
    xyz, owner = np.vstack(xyz), np.concatenate(owner)
    # voxel per owner (fusion averages per voxel; keeping owners apart keeps the truth exact)
    out_xyz, out_idx = [], []
    n = 0
    for k in range(-1, len(dishes)):
        v = voxel_downsample(Cloud(xyz[owner == k], np.zeros(((owner == k).sum(), 3)),
                                   np.zeros((owner == k).sum(), dtype=np.int8)), voxel_m).xyz
        out_xyz.append(v)
        out_idx.append(np.arange(n, n + len(v)))
        n += len(v)
    return np.vstack(out_xyz), out_idx[1:]


def _near_spot(margin_m: float = 0.22) -> tuple[float, float]:
    """The counter point nearest the robot's base, `margin_m` inside the counter's edges
    (from the layout: the base may move)."""
    c, (bx, by, _) = layout.COUNTER, layout.ROBOT_BASE_XYZ_M
    return (float(np.clip(bx, c.x_min + margin_m, c.x_max - margin_m)),
            float(np.clip(by, c.y_min + margin_m, c.y_max - margin_m)))


def _at(cat, dx=0.0, dy=0.0, yaw=0.0):
    """A dish resting on the counter, (dx, dy) from `_near_spot`."""
    x0, y0 = _near_spot()
    return _pose(cat, x0 + dx, y0 + dy, yaw)


def _pose(cat, x, y, yaw=0.0):
    z = layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2]
    return np.array([x, y, z, *layout.yaw_quaternion(yaw)])


@pytest.fixture(scope="module")
def model():
    return motions.arm_model()


# --- plain functions ---------------------------------------------------------------------

def test_approach_frame_closes_along_the_normal_and_comes_in_as_nearly_down_as_it_can():
    n = np.array([1.0, 0.0, -0.3])  # a bowl's wall, leaning out
    R = A.approach_frame(n).matrix()
    assert R[:, 1] == pytest.approx(n / np.linalg.norm(n))
    assert R[:, 2] @ R[:, 1] == pytest.approx(0.0, abs=1e-12)
    assert R[2, 2] < -0.95  # down, as far as perpendicular to the closing axis allows
    assert np.linalg.det(R) == pytest.approx(1.0)
    tilted = A.approach_frame(n, math.radians(25)).matrix()
    assert tilted[:, 1] == pytest.approx(R[:, 1])
    assert tilted[:, 2] @ R[:, 2] == pytest.approx(math.cos(math.radians(25)))
    assert A.approach_frame(np.array([0.0, 0.05, 1.0])) is None  # a face up: no top-down pinch
    frames = A.trial_frames(n, (0.0,))
    assert len(frames) == 2 and frames[1].matrix()[:, 2] == pytest.approx([0, 0, -1])


def test_normals_of_a_wall_are_across_it():
    y, z = np.meshgrid(np.arange(0, 0.1, 0.005), np.arange(0, 0.05, 0.005))
    wall = np.stack([np.full(y.size, 0.3), y.ravel(), z.ravel()], 1)
    n = A.estimate_normals(wall, 0.012, 30)
    assert np.all(np.abs(n[:, 0]) > 0.99)


def _slab(y_layers, normal_x=1.0, normal_y=0.0):
    """Points of walls at the given G-frame y (metres), 10 mm across, over the pads' length."""
    lo, hi = H.pad_span_G()
    xs, zs = np.meshgrid(np.linspace(-0.008, 0.008, 5), np.linspace(lo + 0.002, hi - 0.002, 9))
    pts = np.vstack([np.stack([xs.ravel(), np.full(xs.size, yl), zs.ravel()], 1) for yl in y_layers])
    normals = np.tile([normal_x, normal_y, 0.0], (len(pts), 1))
    return pts, normals / np.linalg.norm(normals[0])


def test_contact_faces_of_a_thin_wall_are_its_two_sides():
    pts, _ = _slab([0.0, 0.004])
    normals = np.tile([0.0, 1.0, 0.0], (len(pts), 1))
    f = A.contact_faces(pts, normals, A.AntipodalConfig())
    assert (f.y_low, f.y_high) == pytest.approx((0.0, 0.004))
    assert f.alignment == pytest.approx(1.0)
    assert f.length_m == pytest.approx(H.pad_span_G()[1] - H.pad_span_G()[0] - 0.004)


def test_contact_faces_reject_what_is_wider_than_the_opening_and_ignore_a_far_surface():
    normals = lambda p: np.tile([0.0, 1.0, 0.0], (len(p), 1))  # noqa: E731
    solid, _ = _slab(np.arange(-0.04, 0.0401, 0.004))  # an 80 mm block, points every 4 mm
    assert A.contact_faces(solid, normals(solid), A.AntipodalConfig()) is None
    two, _ = _slab([0.0, 0.004, 0.05])  # a wall, and another surface 5 cm away
    f = A.contact_faces(two, normals(two), A.AntipodalConfig())
    assert f.y_high == pytest.approx(0.004)


def test_a_face_outside_the_friction_cone_has_low_alignment():
    pts, _ = _slab([0.0, 0.004])
    slanted = np.tile([0.0, math.cos(math.radians(50)), math.sin(math.radians(50))], (len(pts), 1))
    f = A.contact_faces(pts, slanted, A.AntipodalConfig())
    assert f.alignment == pytest.approx(math.cos(math.radians(50)))
    assert f.alignment < math.cos(math.atan(A.AntipodalConfig().friction_mu))


def test_hand_boxes_follow_the_panda_model():
    boxes = {b.name: b for b in H.hand_boxes_G(0.06)}
    pad_l, pad_r = boxes["left_pad"], boxes["right_pad"]
    assert pad_l.center_G[1] - pad_l.half_m[1] == pytest.approx(0.03)  # inner faces 60 mm apart
    assert pad_r.center_G[1] + pad_r.half_m[1] == pytest.approx(-0.03)
    lo, hi = H.pad_span_G()
    assert hi == pytest.approx(panda.PALM_HEIGHT_M + 0.005 + panda.PAD_SIZE_M[2] - panda.TCP_M)
    assert hi - lo == pytest.approx(panda.PAD_SIZE_M[2])
    assert boxes["palm"].center_G[2] + boxes["palm"].half_m[2] < lo  # the palm is behind the pads


def test_points_in_the_hand_and_on_its_way_in():
    X = RigidTransform(motions.R_WG_DOWN_Y, [0.3, 0.5, 0.6])
    between = X @ np.array([0.0, 0.0, 0.0])
    in_pad = X @ np.array([0.0, 0.042, -0.01])
    in_palm = X @ np.array([0.0, 0.05, -0.07])
    above = X @ np.array([0.0, 0.055, -0.12])  # where the left finger passes on the way down
    by_flange = X @ np.array([0.04, 0.0, -0.15])  # beside the palm, at the last link's flange
    hit = H.points_in_hand(X, np.array([between, in_pad, in_palm, above, by_flange]))
    assert hit.tolist() == [False, True, True, False, True]
    assert H.points_in_hand(X, np.array([above]), approach_m=PRE_GRASP_M).tolist() == [True]


def test_clear_at_offsets_is_the_hand_moved_along_its_approach():
    rng = np.random.default_rng(3)
    X = RigidTransform(RotationMatrix(A.approach_frame(np.array([1.0, 0.2, -0.3]))), [0.3, 0.5, 0.6])
    pts = X @ (rng.uniform([-0.05, -0.12, -0.3], [0.05, 0.12, 0.06], (3000, 3)).T)
    pts = pts.T
    on_dish = np.ones(len(pts), dtype=bool)  # only the hand's own boxes count then
    offsets = np.array([0.015, 0.006, 0.0, -0.009])
    cfg = GS.SelectorConfig()
    assert not GS.clear_at_offsets(X, pts, on_dish, offsets, cfg).any()  # 3000 points fill the hand
    z = X.rotation().matrix()[:, 2]
    outcomes = set()
    for _ in range(40):
        keep = rng.random(len(pts)) < 0.002  # a few points: some offsets free, some not
        got = GS.clear_at_offsets(X, pts[keep], on_dish[keep], offsets, cfg)
        for d, ok in zip(offsets, got):
            moved = RigidTransform(X.rotation(), X.translation() + d * z)
            hit = H.points_in_hand(moved, pts[keep], cfg.width_m, PRE_GRASP_M, cfg.point_margin_m)
            assert ok == (not hit.any())
            outcomes.add(bool(ok))
    assert outcomes == {True, False}
    # a point between the pads is fine on the dish and not otherwise
    mid = X @ np.array([0.0, 0.0, -0.01])
    assert GS.clear_at_offsets(X, mid[None], np.array([True]), np.zeros(1), cfg)[0]
    assert not GS.clear_at_offsets(X, mid[None], np.array([False]), np.zeros(1), cfg)[0]


def test_static_scene_sees_the_counter_and_the_door():
    s = H.StaticScene()
    s.set_dishwasher(OPEN_DOOR)
    top = layout.COUNTER_TOP_Z_M
    tip = H.pad_span_G()[1]
    x0, y0 = _near_spot()
    assert not s.clear(RigidTransform(motions.R_WG_DOWN_Y, [x0, y0, top + tip + 0.002]))
    assert s.clear(RigidTransform(motions.R_WG_DOWN_Y, [x0, y0, top + tip + 0.02]))
    # just above the open door, lying flat; the same pose is free with the door closed
    d = layout.DISHWASHER
    X = RigidTransform(motions.R_WG_DOWN_Y, [d.front_x_m - 0.3, 0.0, d.hinge_z_m + tip + 0.002])
    assert not s.clear(X)
    s.set_dishwasher(np.zeros(3))
    assert s.clear(X)


def test_the_pinch_sampler_proposes_the_category_pinches():
    pose = _pose("glass", 0.3, 0.5)
    req = GraspRequest("glass", pose, np.zeros((1, 3)), np.zeros(0, dtype=int))
    got = PinchSampler().sample(req)
    want = pinch_poses("glass", pose)
    assert len(got) == len(want)
    assert {tuple(np.round(c.X_WG.translation(), 6)) for c in got} == \
        {tuple(np.round(X.translation(), 6)) for X in want}
    assert all(c.top_down == pytest.approx(1.0) for c in got)


def test_the_pre_grasp_lies_back_along_the_approach_axis():
    R = RotationMatrix(A.approach_frame(np.array([1.0, 0.0, -0.4])))
    g = GS.Grasp(RigidTransform(R, [0.3, 0.5, 0.5]), np.zeros(7), np.zeros(7))
    d = g.X_WPre.translation() - g.X_WG.translation()
    assert d == pytest.approx(-PRE_GRASP_M * R.matrix()[:, 2])


def test_a_grasp_settles_as_deep_as_stays_clear():
    from ttp_drake.manipulation.grasp_sampler import GraspCandidate

    c = GraspCandidate(RigidTransform(motions.R_WG_DOWN_Y, [0.3, 0.5, 0.5]), "antipodal", 1.0, 1.0, 0.05,
                       0.004, 1.0, 0.015)
    cfg = GS.SelectorConfig()
    free = lambda X: True  # noqa: E731

    def points_above(z_min):  # the hand is clear of the points while its TCP stays above z_min
        return lambda X, d: X.translation()[2] - np.asarray(d) > z_min

    def all_free(X, d):
        return np.ones(len(d), dtype=bool)

    deeper, _ = GS._settle(c, cfg, points_above(0.489), free)
    assert deeper.X_WG.translation()[2] == pytest.approx(0.491)  # down along the approach axis
    assert deeper.contact_length_m == pytest.approx(0.024)
    lifted, _ = GS._settle(c, cfg, all_free, lambda X: X.translation()[2] > 0.503)
    assert lifted.X_WG.translation()[2] == pytest.approx(0.506)  # off what it would touch
    short = dataclasses.replace(c, contact_length_m=0.01)  # lifted 6 mm, 4 mm would be left
    assert GS._settle(short, cfg, all_free, lambda X: X.translation()[2] > 0.503)[0] is None
    assert GS._settle(c, cfg, all_free, lambda X: X.translation()[2] > 0.52) == (None, "static")
    assert GS._settle(c, cfg, lambda X, d: np.zeros(len(d), dtype=bool), free) == (None, "cloud")


# --- the sampler and the selector on model clouds ----------------------------------------

def _assert_ik(model, g):
    """The grasp's joints put the hand at the grasp, and its pre-grasp joints at the pre-grasp."""
    for q, X in ((g.q, g.X_WG), (g.q_pre, g.X_WPre)):
        X_q = motions.tcp_pose(model, q)
        assert X_q.translation() == pytest.approx(X.translation(), abs=2e-3)
        assert X_q.rotation().matrix() == pytest.approx(X.rotation().matrix(), abs=0.02)


def _request(dishes, k, on_edge=False, dw=OPEN_DOOR):
    xyz, idx = scene_of(dishes)
    name, pose = dishes[k]
    return GraspRequest(name, pose, xyz, idx[k], dw, on_edge=on_edge), xyz, idx


def test_antipodal_grasps_on_a_glass_pinch_its_wall(model):
    dishes = [("glass", _at("glass"))]
    req, _, _ = _request(dishes, 0)
    cands = A.AntipodalSampler().sample(req)
    assert len(cands) > 50
    best = cands[0]
    hx, _, hz = category("glass").half_extents_m
    r = np.linalg.norm(best.X_WG.translation()[:2] - dishes[0][1][:2])
    assert r == pytest.approx(hx - 0.002, abs=0.004)  # the TCP on the 4 mm wall
    assert best.contact_width_m == pytest.approx(0.004, abs=0.003)
    assert best.alignment > 0.95 and best.top_down > 0.99
    grasps = GS.GraspSelector(model).select(req, panda.HOME_Q)
    assert 1 <= len(grasps) <= 5 and all(g.sampler == "antipodal" for g in grasps)
    for g in grasps:
        _assert_ik(model, g)
    again = GS.GraspSelector(model).select(req, panda.HOME_Q)
    assert [g.X_WG.GetAsMatrix4().tolist() for g in again] == [g.X_WG.GetAsMatrix4().tolist() for g in grasps]
    top_downs = [-g.X_WG.rotation().matrix()[2, 2] for g in grasps]
    assert round(top_downs[0], 2) == round(max(top_downs), 2), "the most top-down of the best first"


def test_a_neighbour_between_the_fingers_or_under_a_pad_is_avoided(model):
    # two glasses touching along x: no grasp may put a finger into the other one
    dishes = [("glass", _at("glass", -0.05)), ("glass", _at("glass", 0.05))]
    req, xyz, idx = _request(dishes, 0)
    grasps = GS.GraspSelector(model).select(req, panda.HOME_Q)
    assert grasps
    other = xyz[idx[1]]
    for g in grasps:
        assert not np.any(H.points_in_hand(g.X_WG, other, approach_m=PRE_GRASP_M))
        assert g.X_WG.translation()[0] < _near_spot()[0], "not on the side where the neighbour touches"


def test_a_tray_going_on_edge_is_held_by_a_short_wall_either_way(model):
    for yaw in (0.0, math.pi / 2):
        dishes = [("tray", _at("tray", yaw=yaw))]
        req, _, _ = _request(dishes, 0, on_edge=True)
        grasps = GS.GraspSelector(model).select(req, panda.HOME_Q)
        assert grasps
        target = layout.dish_in_rack_pose_W(layout.candidates("top", "tray")[0], True)
        for g in grasps:
            n_O = RotationMatrix.MakeZRotation(-yaw) @ (g.X_WG.translation() - dishes[0][1][:3])
            assert abs(n_O[1]) > abs(n_O[0]), "on a short wall (the tray's y ends)"
            for side in (1.0, -1.0):  # turned on edge towards either side
                X_WO = P.place_X_WO("tray", dishes[0][1], g.X_WG, target, side)
                X_WG = X_WO @ (P._X_WO(dishes[0][1]).inverse() @ g.X_WG)
                assert X_WG.translation()[2] > target[2], "the held wall ends on top"


def test_unreachable_dish_gets_no_grasp_quickly(model):
    bx, by, _ = layout.ROBOT_BASE_XYZ_M
    far = [("glass", _pose("glass", bx - 1.5, by))]  # 1.5 m from the base, in the air
    req, _, _ = _request(far, 0)
    sel = GS.GraspSelector(model)
    assert sel.select(req, panda.HOME_Q) == []
    assert sel.stats.ik <= 2 * sel.config.max_ik_failures  # antipodal, then the pinches


@pytest.mark.parametrize("cat,rack", [("cup", "top"), ("big_bowl", "bottom"), ("small_plate", "bottom"),
                                      ("tray", "top")])
def test_an_antipodal_grasp_places_the_dish_on_its_candidate(model, cat, rack):
    pose = _at(cat, yaw=math.radians(30) if cat == "cup" else 0.0)
    req, _, _ = _request([(cat, pose)], 0, on_edge=cat in layout.STAND_ON_EDGE)
    grasps = GS.GraspSelector(model).select(req, panda.HOME_Q)
    assert grasps and grasps[0].sampler == "antipodal"
    out = layout.rack(rack).travel_m
    placed = 0
    cands = layout.candidates(rack, cat)
    for cand in cands[::max(1, len(cands) // 4)][:4]:  # across the rack, back to front
        target = rack_target_W(rack, cand, out)
        plan = next((p for g in grasps for p in [_try_plan(model, g, cat, pose, target)] if p), None)
        if plan is None:
            continue
        g, plan = plan
        closed = [w for w in plan if w.width_m == 0.0]
        held = motions.tcp_pose(model, closed[-1].q) @ P.held_X_OG(cat, pose, g.X_WG).inverse()
        assert held.translation() == pytest.approx(target[:3] + [0, 0, P.PLACE_DROP_M], abs=4e-3)
        if cat in layout.STAND_ON_EDGE:
            assert abs(held.rotation().matrix()[1, 2]) == pytest.approx(1.0, abs=1e-3), "face normal along y"
        placed += 1
    assert placed >= 2


def _try_plan(model, g, cat, pose, target):
    """The pick and place plan with grasp g, the hand on either side of a dish stood on edge
    (as `actions.plan_action` tries them); None if neither works."""
    for side in (1.0, -1.0) if cat in layout.STAND_ON_EDGE else (1.0,):
        try:
            return g, P.pick_and_place(model, panda.HOME_Q, 0.0, g, cat, pose, target,
                                      P.PlaceVariant(side))
        except P.CannotExecute as e:
            _WHY.append(str(e))
    return None


_WHY: list[str] = []


# --- the sweep ---------------------------------------------------------------------------

def _check(model, sel, dishes, k, xyz, idx):
    cat, pose = dishes[k]
    req = GraspRequest(cat, pose, xyz, idx[k], OPEN_DOOR, on_edge=cat in layout.STAND_ON_EDGE)
    grasps = sel.select(req, panda.HOME_Q)
    if not grasps:
        return f"{cat} at {np.round(pose[:2], 2).tolist()} yaw {_yaw_deg(pose)}: {sel.stats}"
    others = np.vstack([xyz[i] for j, i in enumerate(idx) if j != k] or [np.zeros((0, 3))])
    g = grasps[0]
    hit = H.points_in_hand(g.X_WG, others, approach_m=PRE_GRASP_M, margin_m=0.0)
    assert not np.any(hit), f"{cat}: into a neighbour at {others[hit][:3]}"
    assert H.static_scene().clear(g.X_WG, PRE_GRASP_M)
    _assert_ik(model, g)
    if cat in layout.STAND_ON_EDGE:
        P.place_X_WO(cat, pose, g.X_WG, np.array([0, 0, 0, 1.0, 0, 0, 0]))  # the place can turn it
    return None


def _yaw_deg(pose) -> int:
    return int(round(math.degrees(2 * math.atan2(pose[6], pose[3])))) % 360


def test_sweep_every_category_at_every_yaw_between_touching_neighbours(model):
    """Each category at each of the generator's yaws, with a dish touching it on either side
    (boxes touching, as the generator packs them at margin 0): a grasp that passes IK and the
    collision checks, and for plates and trays one the place turns on edge."""
    x0, y0 = _near_spot()
    sel = GS.GraspSelector(model)
    failures = []
    for n, cat in enumerate(CATEGORY_NAMES):
        for turn in range(4):
            yaw = turn * math.pi / 2
            hx, hy = category(cat).footprint_half_m
            if turn % 2:
                hx, hy = hy, hx
            left, right = CATEGORY_NAMES[(n + 1) % 7], CATEGORY_NAMES[(n + 3 + turn) % 7]
            lx, rx = category(left).footprint_half_m[0], category(right).footprint_half_m[0]
            dishes = [(cat, _pose(cat, x0, y0, yaw)), (left, _pose(left, x0 - hx - lx, y0)),
                      (right, _pose(right, x0 + hx + rx, y0))]
            xyz, idx = scene_of(dishes)
            why = _check(model, sel, dishes, 0, xyz, idx)
            if why:
                failures.append(why)
    assert not failures, failures


def test_sweep_dishes_of_generated_scenes_get_a_grasp(model):
    """Every dish of scenes from the generator (where it spawns: the counter the arm reaches;
    yaws of 90 degrees; at margin 0 packed touching, up to 10 dishes) gets a grasp."""
    rng = np.random.default_rng(7)
    sel = GS.GraspSelector(model)
    failures, checked = [], 0
    for n, m in ((6, 0.0), (10, 0.0), (6, 0.01)):
        dishes = [(d.category, np.asarray(d.pose_counter)) for d in random_scene(rng, n, margin_m=m).dishes]
        xyz, idx = scene_of(dishes)
        for k in range(len(dishes)):
            checked += 1
            why = _check(model, sel, dishes, k, xyz, idx)
            if why:
                failures.append(why)
    assert not failures, f"{len(failures)} of {checked}: {failures}"


# --- the whole chain, rendered and in physics ---------------------------------------------

def _scenario_with(spec):
    """The default scenario with these counter dishes ((category, x, y, yaw_deg), resting) only."""
    from pydrake.common.schema import Transform

    from ttp_drake.scenario import DishSpawn, RandomDishes, load_scenario, replace

    spawns = []
    for c, x, y, yaw in spec:
        t = Transform()
        t.translation = [x, y, layout.COUNTER_TOP_Z_M + category(c).half_extents_m[2]]
        t.set_rotation_rpy_deg([0.0, 0.0, yaw])
        spawns.append(DishSpawn(category=c, X_WO=t))
    return replace(load_scenario(), dishes=spawns, random_dishes=RandomDishes())


@pytest.mark.slow
def test_grasps_on_the_rendered_cloud_carry_each_dish_to_the_sink(model):
    """Station cameras -> fusion -> segmentation (each detection's points) -> select_grasp ->
    pick and drop in the sink, in physics: a cup turned 30 degrees, a tray turned 90 and a
    small plate, each taken by its grasp from the point cloud, end in the sink."""
    from ttp_drake.bench.grasps import in_sink, look, station_with_perception
    from ttp_drake.scene.motions import run_waypoints
    from ttp_drake.station import dish_poses

    x0, y0 = _near_spot()
    spec = [("cup", x0 - 0.26, y0, 30.0), ("tray", x0, y0 + 0.02, 90.0), ("small_plate", x0 + 0.24, y0, 0.0)]
    sim, station, perception = station_with_perception(_scenario_with(spec), 0.3)
    ctx = sim.get_mutable_context()
    for cat, *_ in spec:
        perceived, cloud, q, dw = look(sim, station, perception)
        od = next((o for o in perceived.observation.dishes if o.category == cat), None)
        assert od is not None, (cat, perceived.left_out)
        grasps = GS.select_grasp(model, perceived, od.ref, cloud, q, dw)
        assert grasps and grasps[0].sampler == "antipodal", cat
        truth = dish_poses(station, ctx)
        name = min(truth, key=lambda n: np.linalg.norm(truth[n].translation() - od.pose_W[:3]))
        plan = P.pick_and_drop_in_sink(model, q, ctx.get_time(), grasps[0], cat, od.pose_W)
        t_open = [w for w in plan if w.width_m == 0.0][-1].t_s
        run_waypoints(sim, station, [w for w in plan if w.t_s <= t_open])
        held_z = dish_poses(station, ctx)[name].translation()[2]
        assert held_z > layout.COUNTER_TOP_Z_M + 0.05, (cat, "not carried over the sink")
        run_waypoints(sim, station, [w for w in plan if w.t_s >= t_open])
        sim.AdvanceTo(ctx.get_time() + 1.0)
        p = dish_poses(station, ctx)[name].translation()
        assert in_sink(p) and p[2] < held_z - 0.05, (cat, p)  # let go, it fell into the basin


def test_bench_grasps_counts_outcomes_per_sampler():
    from ttp_drake.bench import grasps as B
    from ttp_drake.cli import parser

    args = parser().parse_args(["bench", "grasps", "--scenes", "2", "--dishes", "4", "--sampler", "pinch"])
    assert (args.scenes, args.dishes, args.sampler) == (2, 4, "pinch")
    rows = [{"sampler": "antipodal", "outcome": o, "select_ms": ms}
            for o, ms in (("sink", 100.0), ("sink", 300.0), ("missed", 200.0), ("no_grasp", 50.0))]
    rows += [{"sampler": "antipodal", "outcome": "scene", "dishes": 3, "in_sink": 2},
             {"sampler": "pinch", "outcome": "sink", "select_ms": 10.0},
             {"sampler": "pinch", "outcome": "scene", "dishes": 1, "in_sink": 1}]
    s = B.summary(rows, "antipodal")
    counts = (s["antipodal_dishes"], s["antipodal_in_sink"], s["antipodal_picks"], s["antipodal_picks_sink"],
              s["antipodal_picks_missed"], s["antipodal_picks_no_grasp"])
    assert counts == (3, 2, 4, 2, 1, 1)
    assert s["antipodal_success_rate"] == pytest.approx(2 / 3) and s["antipodal_select_ms"] == 150.0


@pytest.mark.slow
def test_grasp_selector_system_grasps_the_dish_the_planner_picks():
    """In the perception-to-decision diagram: the fused cloud, the observation and the
    decision in, the grasps on the decided dish out, computed once per decision; a toggle
    has none."""
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.planning import add_planner
    from ttp_drake.scenario import DishwasherInit, load_scenario, replace
    from ttp_drake.station import MakeStation, fix_commands
    from ttp_drake.systems.grasp_selector import GraspSelectorSystem
    from ttp_drake.task import preferences
    from ttp_drake.task.policy import ExpertPolicy, prompt_from_steps
    from ttp_drake.task.session import record_expert

    pref = preferences.make("top", ["small_bowl", "glass", "cup"],
                            ["big_bowl", "tray", "big_plate", "small_plate"])
    rng = np.random.default_rng(0)
    s = record_expert(random_scene(rng, 8), pref, "full", rng)
    prompt = prompt_from_steps([st.state for st in s.steps], s.actions, pref)
    for door, dish_expected in ((0.0, False), (layout.DISHWASHER.door_open_rad, True)):
        top_out = DishwasherInit(door_rad=door, top_rack_m=layout.rack("top").travel_m if door else 0.0)
        sc = replace(load_scenario(), dishwasher=top_out)
        b = DiagramBuilder()
        station = b.AddNamedSystem("station", MakeStation(sc))
        perception, planner = add_planner(b, station, sc, ExpertPolicy(), prompt)
        gs = b.AddSystem(GraspSelectorSystem())
        b.Connect(perception.fusion.GetOutputPort("point_cloud"), gs.GetInputPort("point_cloud"))
        b.Connect(perception.tokenizer.GetOutputPort("observation"), gs.GetInputPort("observation"))
        b.Connect(planner.GetOutputPort("decision"), gs.GetInputPort("decision"))
        for name in ("dishwasher.state", "panda.position_measured"):
            b.Connect(station.GetOutputPort(name), gs.GetInputPort(name))
        d = b.Build()
        ctx = d.CreateDefaultContext()
        fix_commands(station, station.GetMyContextFromRoot(ctx), sc)
        d.GetInputPort("timestep").FixValue(ctx, [0])
        gctx = gs.GetMyContextFromRoot(ctx)
        grasps = gs.GetOutputPort("grasps").Eval(gctx)
        action = d.GetOutputPort("decision").Eval(ctx).action
        assert (action.kind != "toggle") == dish_expected, action
        if not dish_expected:
            assert grasps == [] and gs.calls == 0
            continue
        od = next(o for o in d.GetOutputPort("observation").Eval(ctx).observation.dishes
                  if o.ref == int(action.target))
        r = max(category(od.category).half_extents_m[:2])
        assert grasps and np.linalg.norm(grasps[0].X_WG.translation()[:2] - od.pose_W[:2]) < r + 0.01
        gs.GetOutputPort("grasps").Eval(gctx)
        assert gs.calls == 1, "computed once per decision"


def test_a_cup_is_pinched_where_its_weight_does_not_swing_it_about_the_fingers(model):
    """Pads on a thin wall resist little torque about their normal: the best cup grasps close
    on the line through its centre of mass (the handle's line), not beside the handle."""
    from ttp_drake.manipulation.grasp_sampler import turn_lever_m
    from ttp_drake.scene.dishes import com_O

    yaw = math.radians(30)
    dishes = [("cup", _at("cup", yaw=yaw))]
    req, _, _ = _request(dishes, 0)
    p_cm = req.p_WScm
    assert p_cm == pytest.approx(dishes[0][1][:3] + RotationMatrix.MakeZRotation(yaw) @ com_O("cup"))
    assert com_O("cup")[0] < -0.01  # the handle is on +x, the body's centre towards -x
    handle_W = RotationMatrix.MakeZRotation(yaw) @ np.array([1.0, 0.0, 0.0])
    beside = [c for c in PinchSampler().sample(req)
              if abs(float((c.X_WG.translation() - p_cm)[:2] @ handle_W[:2])) < 0.01]
    assert beside and min(c.turn_lever_m for c in beside) > 0.004
    for sampler, n in ((A.AntipodalSampler(), 5), (PinchSampler(), 1)):  # the pinches: 5 in all
        best = sampler.sample(req)[:n]
        assert len(best) == n
        for c in best:
            assert c.turn_lever_m == pytest.approx(turn_lever_m(c.X_WG, p_cm))
            assert c.turn_lever_m < 0.003, (sampler.name, c.turn_lever_m)
    from ttp_drake.manipulation.grasps import select_grasps
    first = select_grasps(model, "cup", dishes[0][1], panda.HOME_Q)[0]  # what the closed loop tries first
    assert turn_lever_m(first.X_WG, p_cm) < 0.001
