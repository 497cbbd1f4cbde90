"""Grasp candidates, placement poses, clearance checks and primitives, without a diagram."""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from ttp_drake.closed_loop import where_is
from ttp_drake.manipulation import clearance as C
from ttp_drake.manipulation import grasps as G
from ttp_drake.manipulation import primitives as P
from ttp_drake.manipulation.actions import rack_target_W
from ttp_drake.scene import motions
from ttp_drake.scene.dishes import WALL_M
from ttp_drake.task import layout
from ttp_drake.task.categories import category


def _pose(xyz, yaw=0.0):
    return np.array([*xyz, *layout.yaw_quaternion(yaw)])


def _first_place_plan(m, cat, pose, target, q0):
    """(plan, grasp, variant): the first grasp and place variant that plans, as the closed
    loop takes it."""
    for g in G.select_grasps(m, cat, pose, q0, top_k=12):
        for v in P.place_variants(cat):
            try:
                return P.pick_and_place(m, q0, 0.0, g, cat, pose, target, v), g, v
            except P.CannotExecute:
                pass
    raise AssertionError(f"no plan places the {cat}")


def test_pinches_of_a_glass_are_top_down_across_its_wall():
    hx, hy, hz = category("glass").half_extents_m
    pose = _pose([0.45, -0.85, layout.COUNTER_TOP_Z_M + hz])
    poses = G.pinch_poses("glass", pose)
    assert len(poses) == 8
    for X in poses:
        p, R = X.translation(), X.rotation().matrix()
        radial = p[:2] - pose[:2]
        assert np.linalg.norm(radial) == pytest.approx(min(hx, hy) - WALL_M / 2)
        assert p[2] == pytest.approx(pose[2] + hz - 0.03)
        assert R[:, 2] == pytest.approx([0, 0, -1], abs=1e-9), "pointing down"
        assert abs(R[:2, 1] @ radial / np.linalg.norm(radial)) == pytest.approx(1.0), "closing radially"


def test_pinches_of_a_cup_keep_clear_of_its_handle():
    hx, hy, hz = category("cup").half_extents_m
    yaw = math.pi / 2  # handle towards +y
    pose = _pose([0.45, -0.85, layout.COUNTER_TOP_Z_M + hz], yaw)
    axis = pose[:2] + (-hx + hy) * np.array([0.0, 1.0])
    for X in G.pinch_poses("cup", pose):
        d = X.translation()[:2] - axis
        angle_from_handle = math.acos(d @ [0, 1] / np.linalg.norm(d))
        assert angle_from_handle > math.pi / 3


def test_fingers_clear_rejects_a_pinch_whose_finger_lands_in_a_neighbour():
    X = RigidTransform(G.hand_down(np.array([0.0, 1.0, 0.0])), [0.45, -0.85, 0.5])
    neighbour = (np.array([0.45, -0.85 + G.FINGER_REACH_M, 0.48]), np.array([0.05, 0.05, 0.05]))
    far = (np.array([0.95, -0.85, 0.48]), np.array([0.05, 0.05, 0.05]))
    assert not G.fingers_clear(X, [neighbour])
    assert G.fingers_clear(X, [far])


def test_a_cup_is_set_down_with_its_handle_along_the_rack_x():
    pose = _pose([0.45, -0.85, 0.5], math.radians(100))
    X = G.pinch_poses("cup", pose)[0]
    target = layout.dish_in_rack_pose_W(layout.candidates("top", "cup")[0], True)
    X_WO = P.place_X_WO("cup", pose, X, target)
    assert X_WO.translation() == pytest.approx(target[:3])
    yaw = RotationMatrix(X_WO.rotation()).ToRollPitchYaw().yaw_angle()
    assert min(abs(math.remainder(yaw, math.pi)), 0.0) == pytest.approx(0.0, abs=1e-9)
    assert abs(math.remainder(yaw - math.pi, 2 * math.pi)) < 1e-9  # 100 deg is nearer 180 than 0


@pytest.mark.parametrize("cat", ["small_plate", "big_plate", "tray"])
def test_an_on_edge_dish_turns_so_the_pinch_ends_on_top(cat):
    hz = category(cat).half_extents_m[2]
    pose = _pose([0.45, -0.85, layout.COUNTER_TOP_Z_M + hz])
    cand = layout.candidates("top", cat)[0]
    target = layout.dish_in_rack_pose_W(cand, True)
    poses = G.pinch_poses(cat, pose)
    if cat == "tray":  # only its short walls: standing, its long side is up
        with pytest.raises(P.CannotExecute, match="short wall"):
            P.place_X_WO(cat, pose, poses[0], target)
        poses = poses[2:]
    for X in poses:
        X_OG = P._X_WO(pose).inverse() @ X
        X_WO = P.place_X_WO(cat, pose, X, target)
        X_WG = X_WO @ X_OG
        # the dish's face normal (body z) is horizontal along y, as the candidate stands
        assert abs(X_WO.rotation().matrix()[1, 2]) == pytest.approx(1.0, abs=1e-9)
        # the pinch is on top of the standing dish, the hand pointing along +y
        assert X_WG.translation()[2] > target[2] + cand.half_extents_m[2] - 0.03
        assert X_WG.rotation().matrix()[:, 2] == pytest.approx([0, 1, 0], abs=1e-9)


def test_the_hand_under_the_tubs_top_edge_is_not_clear():
    d = layout.DISHWASHER
    down = motions.R_WG_DOWN_Y
    under_edge = RigidTransform(down, [d.front_x_m + 0.02, 0.0, d.height_m - 0.01])
    in_front = RigidTransform(down, [d.front_x_m - 0.15, 0.0, d.height_m - 0.01])
    assert not C.holding_clear(under_edge, None, None, 0.08)
    assert C.holding_clear(in_front, None, None, 0.08)
    # holding a big bowl whose far side reaches under the edge
    X_GO = RigidTransform([0.0, 0.09, 0.05])
    assert not C.holding_clear(RigidTransform(down, [d.front_x_m - 0.07, 0.0, d.height_m + 0.01]),
                               X_GO, "big_bowl", 0.0)


def test_selected_grasps_put_the_hand_on_the_pinch():
    m = motions.arm_model()
    hz = category("big_bowl").half_extents_m[2]
    pose = _pose([0.28, -1.05, layout.COUNTER_TOP_Z_M + hz])
    q0 = np.array(motions.panda.HOME_Q)
    found = G.select_grasps(m, "big_bowl", pose, q0)
    assert 1 <= len(found) <= 5
    dist = [float(np.linalg.norm(g.q_pre - q0)) for g in found]
    assert dist == sorted(dist), "nearest the arm's joints first"
    for g in found:
        assert motions.tcp_pose(m, g.q).translation() == pytest.approx(g.X_WG.translation(), abs=2e-3)
        assert motions.tcp_pose(m, g.q_pre).translation() == pytest.approx(g.X_WPre.translation(), abs=2e-3)


def test_pick_and_place_plan_ends_open_above_the_target():
    m = motions.arm_model()
    hz = category("cup").half_extents_m[2]
    pose = _pose([0.40, -0.82, layout.COUNTER_TOP_Z_M + hz])
    q0 = np.array(motions.panda.HOME_Q)
    cand = layout.candidates("top", "cup")[3]
    target = rack_target_W("top", cand, layout.rack("top").travel_m)
    g = G.select_grasps(m, "cup", pose, q0)[0]
    plan = P.pick_and_place(m, q0, 2.0, g, "cup", pose, target)
    times = [w.t_s for w in plan]
    assert times[0] == 2.0 and times == sorted(times)
    closed = [w for w in plan if w.width_m == 0.0]
    assert motions.tcp_pose(m, closed[0].q).translation() == pytest.approx(g.X_WG.translation(), abs=3e-3)
    X_release = motions.tcp_pose(m, closed[-1].q)
    X_OG = P._X_WO(pose).inverse() @ g.X_WG
    held = X_release @ X_OG.inverse()
    assert held.translation() == pytest.approx(target[:3] + [0, 0, P.PLACE_DROP_M], abs=3e-3)
    assert plan[-1].width_m == P.OPEN_M
    # its keyframes, in order, where the fingers close on the cup and open at its place, also
    # once the plan is slowed down (`motions.retime`)
    for played in (plan, motions.retime(plan, 0.2)):
        names = ["pregrasp", "grasp", P.PINCH, "pinched", "lifted", "over the target", P.RELEASE, "opened",
                 "clear"]
        t = [motions.keyframe(played, n).t_s for n in names]
        assert t == sorted(t) and t[0] > 2.0
        k_pinch, k_release = (next(k for k, w in enumerate(played) if w.keyframe == n)
                              for n in (P.PINCH, P.RELEASE))
        assert played[k_pinch - 1].width_m == P.OPEN_M and played[k_pinch].width_m == 0.0
        assert all(w.width_m == 0.0 for w in played[k_pinch:k_release + 1])
        assert played[k_release + 1].width_m == P.OPEN_M
    assert motions.keyframe(plan, P.RELEASE).q == pytest.approx(closed[-1].q)


def test_rack_targets_follow_the_measured_slide():
    cand = layout.candidates("bottom", "big_bowl")[0]
    full = layout.dish_in_rack_pose_W(cand, True)
    short = rack_target_W("bottom", cand, layout.rack("bottom").travel_m - 0.04)
    assert short[0] - full[0] == pytest.approx(0.04)
    assert short[1:3] == pytest.approx(full[1:3])


def test_where_a_dish_is():
    c = layout.dish_in_rack_pose_W(layout.candidates("top", "glass")[0], True)
    assert where_is(c[:3]) == "top"
    assert where_is(np.array([0.45, -0.85, layout.COUNTER_TOP_Z_M + 0.05])) == "counter"
    assert where_is(np.array([*layout.SINK.center, layout.COUNTER_TOP_Z_M - 0.15])) == "sink"
    assert where_is(np.array([0.3, 1.6, 0.02])) == "floor"


def test_door_plans_grip_its_handle_on_both_ends_of_the_swing():
    """Opening pinches the bar on the shut door's top edge; closing the same bar, now at the
    open door's free end; both plans are collision-free for the arm (a Workcell check)."""
    from ttp_drake.manipulation.reach import Workcell

    cell = Workcell()
    open_rad = layout.DISHWASHER.door_open_rad
    opening = P.open_door(cell.bind((0.0, 0.0, 0.0), hand_may_touch=True, moved="door"),
                          motions.panda.HOME_Q, 0.0)
    closing = P.close_door(cell.bind((open_rad, 0.0, 0.0), hand_may_touch=True, moved="door"),
                           motions.panda.HOME_Q, 0.0, open_rad)
    m = motions.arm_model()
    bar_shut = P.door_handle_pose(0.0).translation()
    bar_open = P.door_lift_pose(open_rad).translation()
    assert min(np.linalg.norm(motions.tcp_pose(m, w.q).translation() - bar_shut) for w in opening) < 2e-3
    assert min(np.linalg.norm(motions.tcp_pose(m, w.q).translation() - bar_open) for w in closing) < 2e-3
    assert bar_open[2] > 0.1, "the open door's handle is above the floor, where the hand takes it"
    # The push ends past the shut door's outer face.
    end = motions.tcp_pose(m, closing[-1].q).translation()
    assert end[0] < layout.DISHWASHER.front_x_m - layout.DISHWASHER.door_thickness_m


@pytest.mark.parametrize("cat", ["small_plate", "big_plate"])
def test_a_plate_pinched_at_its_rim_is_expected_to_hang_by_its_rims_lean(cat):
    """With upright pads on a rim that leans outwards, the plate turns in the hand until the rim
    lies along the pads: its centre goes down (along the approach) by the lean, so placing it
    uses that pose, not the one it had on the counter."""
    from ttp_drake.scene.dishes import wall_flare_rad

    pose = _pose([0.40, -0.90, layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2]], 0.3)
    X = G.pinch_poses(cat, pose)[0]
    naive = (P._X_WO(pose).inverse() @ X).inverse()
    held = P.held_X_OG(cat, pose, X).inverse()
    r = float(np.linalg.norm(naive.translation()[:2]))
    drop_m = held.translation()[2] - naive.translation()[2]
    assert drop_m == pytest.approx(r * math.sin(wall_flare_rad(cat)) + P.HELD_SLIP_M[cat], abs=3e-3)
    tilt = math.acos(float(held.rotation().matrix()[:, 2] @ naive.rotation().matrix()[:, 2]))
    assert tilt == pytest.approx(wall_flare_rad(cat), abs=1e-6)


def test_a_bowl_is_pinched_with_the_pads_along_its_wall_and_held_as_it_was():
    from ttp_drake.scene.dishes import wall_flare_rad

    pose = _pose([0.40, -0.90, layout.COUNTER_TOP_Z_M + category("small_bowl").half_extents_m[2]])
    X = G.pinch_poses("small_bowl", pose)[0]
    approach = X.rotation().matrix()[:, 2]
    assert math.acos(-approach[2]) == pytest.approx(wall_flare_rad("small_bowl"), abs=1e-6)
    inwards = np.asarray(pose[:2]) - X.translation()[:2]
    assert approach[:2] @ inwards > 0  # the fingertips point down the wall, towards the centre
    naive = P._X_WO(pose).inverse() @ X
    assert P.held_X_OG("small_bowl", pose, X).IsNearlyEqualTo(naive, 1e-9)


def test_a_rack_is_pushed_in_from_anywhere_along_its_travel_with_closed_fingertips():
    """From any slide, the push reaches the bar's pushed-in place (not past it: pressed on,
    the fingertips slid over the bar) and the fingers never open (opened against the bar,
    they closed round it and pulled the rack out again as the hand backed off)."""
    from ttp_drake.manipulation.reach import Workcell

    cell = Workcell()
    m = motions.arm_model()
    X_in, _ = P.rack_handle_poses("bottom", 0.0, pulling=False)
    for out in (0.15, 0.30, 0.45, P.RACK_PULL_M):
        plan = P.move_rack(cell.bind((layout.DISHWASHER.door_open_rad, 0.0, out), hand_may_touch=True,
                                     moved="bottom_rack"), motions.panda.HOME_Q, 0.0, "bottom", out, 0.0)
        assert all(w.width_m == 0.0 for w in plan), out
        x_max = max(motions.tcp_pose(m, w.q).translation()[0] for w in plan)
        assert x_max == pytest.approx(X_in.translation()[0], abs=3e-3), out


def test_the_way_to_a_rack_handle_keeps_the_robot_clear_of_that_rack():
    """From where the arm let go of a tray in the pulled-out bottom rack (episode benchmark
    seed 2, scene 0), the move to the handle keeps the whole robot clear of the rack until it
    is in front of the bar: a straight joint move, which the push's own checks allowed (the
    hand may touch the rack it moves), came down onto the bar and pressed on it."""
    from ttp_drake.manipulation.reach import Workcell

    cell = Workcell()
    dw = (layout.DISHWASHER.door_open_rad, 0.0, P.RACK_PULL_M)
    q_start = np.array([-1.17, 0.86, -0.60, -1.71, -0.02, 0.90, -1.24])
    plan = P.move_rack(cell.bind(dw, hand_may_touch=True, moved="bottom_rack"), q_start, 0.0,
                       "bottom", P.RACK_PULL_M, 0.0)
    names = [w.keyframe for w in plan]
    upto = names.index("before the handle")
    qs = [q_start] + [w.q for w in plan[:upto + 1]]
    assert all(cell.edge_free(a, b, 0.0, dw) for a, b in zip(qs, qs[1:]))
    assert not cell.edge_free(q_start, plan[upto].q, 0.0, dw), "the straight move hits the rack"


def test_every_primitive_plan_keeps_the_joints_within_their_speed_limits():
    """The door's pull rides a dense arc and plates go down dense straight paths; near a
    wrist singularity two points 2 cm apart are up to half a radian apart, which their
    nominal timing turned into 12-14 rad/s. `plan_action` retimes every plan."""
    from ttp_drake.manipulation.actions import plan_action
    from ttp_drake.manipulation.reach import Workcell
    from ttp_drake.task.state import Action

    cell = Workcell()
    home = np.array(motions.panda.HOME_Q)
    limit = motions.PLAN_SPEED_FRACTION * np.asarray(motions.panda.V_MAX) + 1e-6
    shut = np.zeros(3)
    name, plan = plan_action(cell.bind(shut, hand_may_touch=True, moved="door"),
                             Action("toggle", "door"), None, home, shut, 0.0)
    assert name == "open door"
    assert np.all(motions.plan_speed_rad_s(plan) <= limit), motions.plan_speed_rad_s(plan)
    # The raw door plan is faster than that: the retiming is what keeps it within the limits.
    raw = P.open_door(cell.bind(shut, hand_may_touch=True, moved="door"), home, 0.0)
    assert np.any(motions.plan_speed_rad_s(raw) > limit)
    times = [w.t_s for w in plan]
    assert times == sorted(times) and times[-1] >= raw[-1].t_s


@pytest.mark.parametrize("cat, rack, cand", [("big_plate", "bottom", 2), ("tray", "bottom", 23),
                                             ("big_bowl", "bottom", 0), ("cup", "top", 2)])
def test_a_dish_comes_down_over_its_place_from_above_every_dish_its_rack_may_hold(cat, rack, cand):
    """The third big plate of the bottom rack (behind the first in its slot's row), a tray at
    the front row, a big bowl beside two plates, a cup in the top rack: the arm's carry ends
    high over the place, the dish's lowest point above the tallest dish a rack holds, and the
    dish comes straight down from there. Arriving at the top of the approach directly, in
    physics the plate ran into the first plate's top, the tray, still turning, caught the
    pulled-out rack's handle bar, the bowl's foot met the rack and pushed it 8 cm in, and the
    cup was let go leaning 40 degrees on a tine."""
    m = motions.arm_model()
    pose = _pose([0.05, -0.90, layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2]])
    out = P.RACK_PULL_M
    target = rack_target_W(rack, layout.candidates(rack, cat)[cand], out)
    q0 = np.array(motions.panda.HOME_Q)
    plan, g, v = _first_place_plan(m, cat, pose, target, q0)
    X_place, X_OG = P.place_pose(cat, pose, g.X_WG, target, v)
    top = P.place_approach(X_place, X_OG.inverse(), cat, P.PLACE_ABOVE_M)[0] @ X_OG.inverse()
    pts = C.dish_points_O(cat).T
    floor = layout.rack(rack).floor_z_m
    held = [motions.tcp_pose(m, w.q) @ X_OG.inverse() for w in plan if w.width_m == 0.0]
    over = [X for X in held if np.linalg.norm(X.translation()[:2] - top.translation()[:2]) < 0.005]
    lowest = float(np.min(over[0].multiply(pts)[2]))
    assert lowest > floor + P._tallest_in_rack_m() + P.ARRIVE_CLEAR_M - 0.003
    assert min(np.linalg.norm(X.translation() - top.translation()) for X in over) < 0.003  # straight down


def test_a_plate_set_down_again_is_lifted_off_what_it_sits_on_moved_across_and_let_go_lower():
    """`reseat` from a hand stopped 6 cm above its release: up SEAT_LIFT_M from where it
    stands, across by dy only, straight down to the release shifted by dy, still closed;
    then the fingers open there."""
    m = motions.arm_model()
    cat = "big_plate"
    pose = _pose([0.30, -0.98, layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2]])
    target = rack_target_W("bottom", layout.candidates("bottom", cat)[1], P.RACK_PULL_M)
    q0 = np.array(motions.panda.HOME_Q)
    placed, _, _ = _first_place_plan(m, cat, pose, target, q0)
    q_held = motions.keyframe(placed, P.RELEASE).q
    X_place = motions.tcp_pose(m, q_held)
    X_stuck = RigidTransform(X_place.rotation(), X_place.translation() + [0, 0, 0.06])
    q_stuck = motions.solve_ik(m, X_stuck, q_held)
    plan = P.reseat(m, q_held, q_stuck, 10.0, X_place, -0.008)
    assert plan[0].t_s == 10.0 and np.allclose(plan[0].q, q_held)
    closed = [w for w in plan if w.width_m == 0.0]
    p = np.array([motions.tcp_pose(m, w.q).translation() for w in closed])
    assert p[:, 2].max() == pytest.approx(X_stuck.translation()[2] + P.SEAT_LIFT_M, abs=0.002)
    want = X_place.translation() + [0, -0.008, 0]
    assert np.allclose(p[-1], want, atol=0.002)
    assert np.allclose(p[:, 0], X_place.translation()[0], atol=0.002)  # never along the slot
    assert plan[len(closed)].width_m == P.OPEN_M  # let go where it came down


def test_a_plate_that_will_not_go_down_into_its_slot_is_put_back_where_it_was_picked():
    """`put_back` from a hand stopped 6 cm above its release: straight up out of the rack,
    still closed, then down over the pinch, where the fingers open with the plate as it was
    picked (flat on the counter, PLACE_DROP_M up), and up again."""
    m = motions.arm_model()
    cat = "big_plate"
    pose = _pose([0.30, -0.98, layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2]])
    target = rack_target_W("bottom", layout.candidates("bottom", cat)[1], P.RACK_PULL_M)
    placed, _, _ = _first_place_plan(m, cat, pose, target, np.array(motions.panda.HOME_Q))
    q_held = motions.keyframe(placed, P.RELEASE).q
    q_pinch = motions.keyframe(placed, P.PINCH).q
    X_place = motions.tcp_pose(m, q_held)
    X_stuck = RigidTransform(X_place.rotation(), X_place.translation() + [0, 0, 0.06])
    q_stuck = motions.solve_ik(m, X_stuck, q_held)
    plan = P.put_back(m, q_stuck, 10.0, cat, pose, q_pinch)
    assert plan[0].t_s == 10.0 and np.allclose(plan[0].q, q_stuck)
    k_open = next(k for k, w in enumerate(plan) if w.width_m > 0.01)
    assert all(w.width_m == 0.0 for w in plan[:k_open]) and plan[-1].width_m == P.OPEN_M
    # first straight up out of the rack, by PLACE_ABOVE_M + SEAT_LIFT_M
    p_first = np.array([motions.tcp_pose(m, w.q).translation() for w in plan if w.t_s <= 11.2 + 1e-9])
    assert np.allclose(p_first[:, :2], X_stuck.translation()[:2], atol=0.002)
    z_out = X_stuck.translation()[2] + P.PLACE_ABOVE_M + P.SEAT_LIFT_M
    assert p_first[-1, 2] == pytest.approx(z_out, abs=0.002)
    # let go over the pinch, the plate back as it was picked
    X_release = motions.tcp_pose(m, plan[k_open].q)
    X_pinch = motions.tcp_pose(m, q_pinch)
    assert np.allclose(X_release.translation(), X_pinch.translation() + [0, 0, P.PLACE_DROP_M], atol=0.002)
    assert np.allclose(X_release.rotation().matrix(), X_pinch.rotation().matrix(), atol=0.02)  # IK: 1 degree
    assert motions.tcp_pose(m, plan[-1].q).translation()[2] > X_release.translation()[2] + 0.05


def test_a_carried_dish_is_kept_upright_on_its_way():
    """`kept_upright`: a posture or a joint move that tilts the held dish past the bound is not
    clear; turning the hand about its own axis (the last joint) keeps it upright."""
    from ttp_drake.scene import panda

    m = motions.arm_model()
    X_GO = RigidTransform(RotationMatrix.MakeXRotation(math.pi), [0.0, 0.0, 0.05])  # upright, hand down
    home = np.asarray(panda.HOME_Q, float)
    assert P.tilt_rad(motions.tcp_pose(m, home) @ X_GO) < math.radians(5)
    kept = P.kept_upright(m, X_GO, math.radians(30))
    pitched, turned = home.copy(), home.copy()
    pitched[5] += 1.2
    turned[6] -= 1.5
    assert kept.clear(home) and kept.clear(turned) and kept.edge_clear(home, turned)
    assert not kept.clear(pitched) and not kept.edge_clear(home, pitched)
    # back from the pitched posture: tilted at first, refused though it ends upright
    assert not kept.edge_clear(pitched, home)


def test_the_palm_keeps_clear_of_the_dishes_beside_a_place():
    """`palm_clear`: the palm, 10 cm each side of the TCP across the closing axis, hits a tray
    standing 12 cm beside the TCP and clears one 16 cm away; a place whose release puts the
    palm into the tray has no approach; a tilted hand that would sweep its palm into a dish
    as it backs off along its axis backs off straight up (`back_off_direction`)."""
    X_down = RigidTransform(RotationMatrix.MakeXRotation(math.pi), [0.5, 0.0, 0.3])
    near = (np.array([0.5, 0.12, 0.3]), np.array([0.05, 0.03, 0.1]))
    far = (np.array([0.5, 0.16, 0.3]), np.array([0.05, 0.03, 0.1]))
    assert not C.palm_clear(X_down, [far, near]) and C.palm_clear(X_down, [far]) and C.palm_clear(X_down, [])
    X_GO = RigidTransform([0.0, 0.0, 0.03])
    with pytest.raises(P.CannotExecute, match="beside"):
        P.place_approach(X_down, X_GO, "small_bowl", 0.1, [near])
    assert P.place_approach(X_down, X_GO, "small_bowl", 0.1, [far])[-1].IsExactlyEqualTo(X_down)
    R_tilted = RotationMatrix.MakeXRotation(math.pi) @ RotationMatrix.MakeYRotation(math.pi / 4)
    X_tilted = RigidTransform(R_tilted, [0.5, 0.0, 0.3])
    back = -X_tilted.rotation().matrix()[:, 2]
    assert P.back_off_direction(X_tilted) == pytest.approx(back)
    palm_after = X_tilted.translation() + 0.10 * back + X_tilted.rotation() @ np.array([0.0, 0.0, -0.069])
    in_the_way = (palm_after, np.array([0.02, 0.02, 0.02]))
    assert C.palm_clear(X_tilted, [in_the_way])
    assert P.back_off_direction(X_tilted, [in_the_way]) == pytest.approx([0.0, 0.0, 1.0])


def test_an_fr3_is_planned_within_its_own_joint_ranges():
    """The FR3's joint 6 starts at 0.5445 rad, the Panda's at -0.0175: a hand pose the Panda
    reaches with joint 6 at 0.3 rad is solved for an FR3 within its range (or not at all), so
    its hardware envelope never has to refuse the plan."""
    from ttp_drake.hardware.limits import FR3
    from ttp_drake.manipulation.joint_planner import rrt_connect

    panda_arm = motions.arm_model()
    fr3 = motions.arm_model(*motions.joint_range(FR3.q_min, FR3.q_max))
    assert fr3.q_min[5] == FR3.q_min[5] and fr3.q_max[3] == FR3.q_max[3]
    assert fr3.q_max[5] == motions.panda.Q_MAX[5]  # within the simulated Panda's stops
    q = np.array(motions.panda.HOME_Q, float)
    q[5] = 0.3
    X = motions.tcp_pose(panda_arm, q)
    assert motions.solve_ik(panda_arm, X, q)[5] == pytest.approx(0.3, abs=0.05)
    try:
        q_fr3 = motions.solve_ik(fr3, X, q)
    except motions.IkFailed:
        q_fr3 = None
    if q_fr3 is not None:
        assert np.all(q_fr3 >= np.asarray(fr3.q_min) - 1e-6) and np.all(q_fr3 <= np.asarray(fr3.q_max) + 1e-6)
        assert motions.tcp_pose(fr3, q_fr3).translation() == pytest.approx(X.translation(), abs=2e-3)
    # sampled joint moves keep to the range too (short straight moves only: it must sample)
    a = np.array(motions.panda.HOME_Q, float)
    b = a + [1.2, 0.0, 0.0, 0.0, 0.0, 0.6, 0.0]
    path = rrt_connect(a, b, lambda q: True, lambda q0, q1: float(np.max(np.abs(q1 - q0))) < 0.5,
                       q_min=fr3.q_min, q_max=fr3.q_max)
    assert path is not None and len(path) > 2
    inner = np.array(path[1:-1])
    assert np.all(inner >= np.asarray(fr3.q_min)) and np.all(inner <= np.asarray(fr3.q_max))
    # and a plan's margin is measured against the robot's range
    margin = P.joint_margin_rad([motions.Waypoint(0.0, q, 0.0)], fr3.q_min, fr3.q_max)
    assert margin == pytest.approx(0.3 - 0.5445)


@pytest.mark.parametrize("cat", ["big_bowl", "small_plate"])
def test_a_dish_is_lifted_above_the_tallest_dish_the_counter_may_hold_before_it_is_carried(cat):
    """The lift ends with the dish's lowest point LIFT_CLEAR_M over a glass's top: lifted
    PLACE_ABOVE_M over its pinch, a big bowl carried off hung 3 mm below the top of a glass
    beside it and knocked it over (in physics)."""
    m = motions.arm_model()
    hz = category(cat).half_extents_m[2]
    pose = _pose([0.30, -0.95, layout.COUNTER_TOP_Z_M + hz])
    target = rack_target_W("bottom", layout.candidates("bottom", cat)[0], P.RACK_PULL_M)
    plan, g, _ = _first_place_plan(m, cat, pose, target, np.array(motions.panda.HOME_Q))
    lifted = motions.tcp_pose(m, motions.keyframe(plan, "lifted").q).translation()[2]
    lowest = lifted - (g.X_WG.translation()[2] - (pose[2] - hz))
    glass_top = layout.COUNTER_TOP_Z_M + 2 * category("glass").half_extents_m[2]
    assert lowest >= glass_top + P.LIFT_CLEAR_M - 2e-3, (lowest, glass_top)  # the line's IK: 1 mm
