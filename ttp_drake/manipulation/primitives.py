"""The arm's primitives as joint-space plans: pick and place, drop in the sink, pull or push a
rack by its handle, open the door by its handle.

Each primitive is a plain function from where the arm is (`q_start`, at `t0_s`) and what
perception and the dishwasher's joints say to a list of `motions.Waypoint`s (the joints and
hand width to reach at each time) that `PlanPlayer` plays as a Drake trajectory. It is built
as named keyframes (`keyframes.Keyframes`: the pre-grasp, the pinch, the release, ...), each
reached a set time after the one before. Cartesian segments that must stay straight
(descents, lifts, pulls) are dense IK paths; free moves are rest-to-rest cubics between IK
solutions. A primitive the arm cannot do raises `CannotExecute`
saying why, so the caller reports it instead of pretending.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from ttp_drake.manipulation.clearance import held_dish_clear, holding_clear, palm_clear
from ttp_drake.manipulation.grasps import Grasp, yaw_of
from ttp_drake.manipulation.joint_planner import rrt_connect
from ttp_drake.manipulation.keyframes import PINCH, RELEASE, CannotExecute, Keyframes
from ttp_drake.scene import motions, panda
from ttp_drake.scene.dishes import wall_flare_rad
from ttp_drake.scene.dishwasher import DOOR_HANDLE_GAP_M, HANDLE_BAR_M, RACK_HANDLE_GAP_M, RACK_WIRE_M
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category

W = motions.Waypoint
OPEN_M = 0.08
BAR_OPEN_M = 0.03  # the hand's opening around a 12 mm handle bar
# A dish comes down onto its candidate from this far above it: its bottom passes 4 cm over
# the tines, a rack's highest part.
PLACE_ABOVE_M = layout.TINE_HEIGHT_M + 0.04
PLACE_DROP_M = 0.01  # a placed dish is let go this far above its resting height
# A tray on edge lands on its wall's edge, 6.6 cm across: let go 1 cm up it slid 10-14 mm
# across its row as it landed (measured in physics, into a neighbour 5 mm away); from 3 mm,
# 3-5 mm.
ON_EDGE_DROP_M = 0.003
# A rack is pulled out all but 5 mm of its travel: the back of the top rack is under the tub's
# top edge until the rack is fully out.
RACK_PULL_M = layout.rack("top").travel_m - 0.005
# Hand pointing forward (+x) with the fingers closing vertically: across a horizontal bar.
R_WG_FORWARD_BAR = RotationMatrix(np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]]))


def _ik(model, X: RigidTransform, q_seed, what: str) -> np.ndarray:
    try:
        return motions.solve_ik(model, X, q_seed)
    except motions.IkFailed as e:
        raise CannotExecute(f"{what}: {e}") from None


def _line(model, X0, X1, q_seed, t0, t1, width, what: str) -> list[motions.Waypoint]:
    try:
        return motions.straight_line(model, X0, X1, q_seed, t0, t1, width)[1:]
    except motions.IkFailed as e:
        raise CannotExecute(f"{what}: {e}") from None


def _move_s(q_a, q_b, speed_rad_s: float = 1.0, min_s: float = 0.6) -> float:
    return max(min_s, float(np.max(np.abs(np.asarray(q_b) - np.asarray(q_a)))) / speed_rad_s)


def _free_move(model, k: Keyframes, name: str, q_goal, width_m: float, speed_rad_s: float = 1.0,
               min_s: float = 0.6, what: str = "free move") -> None:
    """Append a rest-to-rest joint move from the plan's last posture to `q_goal` (keyframe
    `name`): straight in joint space when that keeps the arm clear of the kitchen
    (`model.edge_clear`), else through the home posture (in front of the arm, above
    everything), else along the postures a seeded RRT-Connect finds."""
    q_a, q_goal = np.asarray(k.q, float), np.asarray(q_goal, float)
    vias = [q_goal]
    if model.edge_clear is not None and not model.edge_clear(q_a, q_goal):
        home = np.asarray(panda.HOME_Q)
        if model.edge_clear(q_a, home) and model.edge_clear(home, q_goal):
            vias = [home, q_goal]
        else:
            path = rrt_connect(q_a, q_goal, model.clear, model.edge_clear,
                               q_min=model.q_min, q_max=model.q_max)
            if path is None:
                raise CannotExecute(f"{what}: no collision-free joint move (straight, through home "
                                    "or sampled)")
            vias = path[1:]
    moves, t, q_prev = [], k.t_s, q_a
    for q in vias:
        t += _move_s(q_prev, q, speed_rad_s, min_s)
        moves.append(W(t, q, width_m))
        q_prev = q
    k.reach(name, moves)


def _approach(model, k: Keyframes, name: str, q_goal, width_m: float, what: str) -> None:
    """`_free_move` to a posture in front of a handle or a face the hand is about to push,
    the robot kept clear of the part it moves (`model.untouched`): with the hand allowed to
    touch it on the way, a move to the bottom rack's handle came down onto the bar, pressed on
    it with 150 N and pushed the rack only part-way in. Where no such move exists (the goal
    within the checker's padding of the part) the move that may touch it."""
    if model.untouched is not None:
        try:
            return _free_move(model.untouched(), k, name, q_goal, width_m, what=what)
        except CannotExecute:
            pass
    _free_move(model, k, name, q_goal, width_m, what=what)


def _X_WO(pose_W) -> RigidTransform:
    """A perceived dish's frame: its position and yaw (the perceived tilt of a resting dish is
    noise)."""
    return RigidTransform(RotationMatrix.MakeZRotation(yaw_of(pose_W)), np.asarray(pose_W[:3], float))


# A plate in the tines may be let go this high above its slot, already between the tines:
# the hand, across the plate's top rim, then clears the tines in front of the slot (towards
# the arm), which it would hit lower down.
IN_TINES_DROP_M = 0.05


# How far a plate may be turned in its own plane, the least first: the pinch's closing axis
# runs through the plate's centre, and the plate's turn about it in the fingers (a degree or
# two, as it is carried) moves the plate's lowest point across its slot by R sin(roll) per
# radian, 9 cm at 45 degrees: 3.6 mm of a big plate's 4.5 mm play between the tines.
IN_TINES_ROLLS_DEG = (0.0, 15.0, -15.0, 30.0, -30.0, 45.0, -45.0)


@dataclass(frozen=True)
class PlaceVariant:
    """One way `place_X_WO` may stand a dish in a rack: `side`, `roll_rad` (see there) and the
    height above its resting pose where the hand lets it go."""

    side: float = 1.0
    roll_rad: float = 0.0
    drop_m: float = PLACE_DROP_M


def place_variants(category_name: str) -> list[PlaceVariant]:
    """Each way to place a dish, the plain one first. On edge, the hand ends on the dish's -y
    side (pointing +y) or its +y side; a round plate may also be turned in its own plane (the
    pinch then not at its top but up to 45 degrees round the rim) and let go inside the tines:
    beside the arm's base only some of these are within its reach."""
    if category_name not in layout.STAND_ON_EDGE:
        return [PlaceVariant()]
    if category_name not in layout.IN_TINES:
        return [PlaceVariant(side, drop_m=ON_EDGE_DROP_M) for side in (1.0, -1.0)]
    return [PlaceVariant(side, math.radians(roll), drop) for drop in (PLACE_DROP_M, IN_TINES_DROP_M)
            for roll in IN_TINES_ROLLS_DEG for side in (1.0, -1.0)]


# How far a plate slides down between the pads (along the approach) as it is lifted and
# carried, measured in physics (tests/test_station.py): with it, the plate arrives over its
# slot within 2 mm of where the placement puts it; without it 5-10 mm off across the slot,
# which has 4.5 mm of play.
HELD_SLIP_M = {"big_plate": 0.0055, "small_plate": 0.008}
# Plates are carried at this fraction of the joints' speed limits (`motions.retime`), not
# motions.PLAN_SPEED_FRACTION: a plate held by its rim turns in the pads about the closing
# axis as the arm swings, and a slot leaves a plate 2 degrees of twist at the height of the
# tines (4.5 mm of play each side over the plate's 22 cm chord there); more and it comes down
# on their tops. Measured with `ttp-drake bench placements` (the closed loop's planner and
# plan player, `--category big_plate --dishes 2 --speed-fraction F`): with plates arriving from
# above (ARRIVE_CLEAR_M), 8 of 8 stood in their slots at 0.6 and at 0.3 alike, turned at most
# 2.7 and 3.1 degrees; before that, one of 8 twisted 3 degrees at 0.6 and fell. 0.3 stays
# until an episode benchmark at 0.6 says otherwise.
CARRY_SPEED_FRACTION = {"big_plate": 0.3, "small_plate": 0.3}


def carry_speed_fraction(category_name: str) -> float:
    """Of the joints' speed limits, how fast a plan that carries this dish may be played."""
    return CARRY_SPEED_FRACTION.get(category_name, motions.PLAN_SPEED_FRACTION)


def held_X_OG(category_name: str, pose_W, X_WG: RigidTransform) -> RigidTransform:
    """The hand's TCP in the frame of the dish it lifted, pinched at X_WG on its perceived pose.
    With the pads upright on a wall that leans outwards (a plate's rim, a bowl's wall), the
    dish turns in the hand as it is lifted until its wall lies along the pads: by the wall's
    lean, about the pads' horizontal axis, its centre going down (`scene.dishes`); a plate
    also slides down between the pads by HELD_SLIP_M."""
    X_GO = X_WG.inverse() @ _X_WO(pose_W)
    lean = wall_flare_rad(category_name)
    if lean == 0.0 or abs(X_WG.rotation().matrix()[2, 2]) < math.cos(math.radians(2.0)):
        return X_GO.inverse()
    y = float(X_GO.translation()[1])  # the dish's centre lies along the closing axis
    slid = RigidTransform([0.0, 0.0, HELD_SLIP_M.get(category_name, 0.0)])
    return (slid @ RigidTransform(RotationMatrix.MakeXRotation(math.copysign(lean, y))) @ X_GO).inverse()


def place_pose(category_name: str, pose_W, X_WG: RigidTransform, target_W, variant: PlaceVariant
               ) -> tuple[RigidTransform, RigidTransform]:
    """(X_WG at the release, X_OG) for the dish perceived at `pose_W`, pinched at X_WG and
    placed at the candidate pose `target_W` as `variant` says."""
    X_OG = held_X_OG(category_name, pose_W, X_WG)
    X_WO_t = place_X_WO(category_name, pose_W, X_WG, target_W, variant.side, variant.roll_rad)
    X_place = RigidTransform(X_WO_t.rotation(), X_WO_t.translation() + [0, 0, variant.drop_m]) @ X_OG
    return X_place, X_OG


def place_X_WO(category_name: str, pose_W, X_WG: RigidTransform, target_W, side: float = 1.0,
               roll_rad: float = 0.0) -> RigidTransform:
    """Where the dish held by the pinch `X_WG` is set down at the candidate pose `target_W`.

    Upright: a round dish keeps its yaw; a cup turns to the nearer of the two yaws whose
    footprint the candidate assumes (handle along the rack's x). On edge (plates, trays): the
    dish and the hand turn together, first about the vertical so the pinch faces -y, then
    -90 degrees about x, so the pinched rim (or wall) ends at the top and the dish's face
    normal along y, as the candidate stands (a tray must be pinched on a short wall for its
    long side to stand up). `side` +1 turns the pinch to +y: the hand ends on the dish's -y
    side, pointing +y, which the arm reaches over the racks' tine zones (on their +y side).
    `roll_rad` turns an on-edge dish in its own plane about its centre."""
    X_WO = _X_WO(pose_W)
    p_t = np.asarray(target_W[:3], float)
    if category_name not in layout.STAND_ON_EDGE:
        yaw = yaw_of(pose_W)
        if category_name == "cup":
            yaw = min((0.0, math.pi), key=lambda a: abs(math.remainder(yaw - a, 2 * math.pi)))
        return RigidTransform(RotationMatrix.MakeZRotation(yaw), p_t)
    n = X_WG.translation()[:2] - X_WO.translation()[:2]
    if category_name == "tray":
        n_O = X_WO.rotation().inverse() @ np.array([n[0], n[1], 0.0])
        if abs(n_O[1]) < abs(n_O[0]):
            raise CannotExecute("a tray stands on edge with its long side up: pinch a short wall")
    beta = side * math.pi / 2 - math.atan2(n[1], n[0])
    M = RotationMatrix.MakeYRotation(roll_rad) @ RotationMatrix.MakeXRotation(side * math.pi / 2) \
        @ RotationMatrix.MakeZRotation(beta)
    return RigidTransform(M @ X_WO.rotation(), p_t)


FAR_RAD = 1.0
MAX_BRANCHES = 6  # IK solutions tried at the free start of a chain of straight segments


def _branches(model, X: RigidTransform, q_first):
    """IK postures of the hand at X: `q_first`, then others the arm has there (each from
    another start of the solver), so a chain of straight segments that leaves its IK branch
    from one may be followed from another."""
    yield np.asarray(q_first, float)
    found = [np.asarray(q_first, float)]
    faced = motions.facing(motions.RESTARTS, X.translation())
    for seed in (*faced, *motions.swivelled(faced)):
        if len(found) >= MAX_BRANCHES:
            return
        try:
            q = motions.solve_ik(model, X, seed)
        except motions.IkFailed:
            continue
        if all(float(np.max(np.abs(q - f))) > 0.1 for f in found):
            found.append(q)
            yield q


def _first_branch(model, X: RigidTransform, q_first, build):
    """`build(q)` from the first posture at X (`_branches`) for which it works."""
    errors: list[CannotExecute] = []
    for q in _branches(model, X, q_first):
        try:
            return build(q)
        except CannotExecute as e:
            errors.append(e)
    raise errors[0]


def _pick(model, q_start, t0_s: float, grasp: Grasp, X_lift: RigidTransform) -> Keyframes:
    """To the pre-grasp (through the home posture when the arm is far from it: a straight joint
    move from a folded pose, after a rack or the door, can sweep the hand through the
    dishes), keeping clear of the other counter dishes (`model.reaching`), straight down,
    pinch, straight up to X_lift."""
    reaching = model.reaching() if model.reaching else model

    def build(q_pre):
        k = Keyframes(q_start, OPEN_M, t0_s)
        if float(np.max(np.abs(q_pre - np.asarray(q_start)))) > FAR_RAD:
            _free_move(reaching, k, "home", panda.HOME_Q, OPEN_M, what="to the home posture")
        _free_move(reaching, k, "pregrasp", q_pre, OPEN_M, what="to the pre-grasp")
        k.line("grasp", model, grasp.X_WPre, grasp.X_WG, 1.0, OPEN_M, "grasp descent")
        k.hold(PINCH, 0.6, 0.0).hold("pinched", 0.4)
        return k.line("lifted", model, grasp.X_WG, X_lift, 1.2, 0.0, "lift")

    return _first_branch(model, grasp.X_WPre, grasp.q_pre, build)


# A carried dish tilts no more than this past the more tilted of its two ends (lifted, and
# let go): a straight joint move between them can turn it upside down halfway. A small bowl
# so carried 1.2 m high came down still tilted into the rack, pushed it in 8 cm and knocked
# a tray over (in physics, episode benchmark scene 1).
CARRY_TILT_SLACK_RAD = math.radians(30.0)
TILT_STEP_RAD = 0.05  # of the largest joint's travel, between the postures a move's tilt is checked at


def tilt_rad(X_WO: RigidTransform) -> float:
    """The angle of a dish's axis (its frame's z) from the vertical."""
    return float(np.arccos(np.clip(X_WO.rotation().matrix()[2, 2], -1.0, 1.0)))


def kept_upright(model, X_GO: RigidTransform, max_tilt_rad: float):
    """The model with `clear` and `edge_clear` also keeping the dish held at X_GO (its frame in
    the hand's TCP frame) within max_tilt_rad of upright (`tilt_rad`), at every posture a
    joint move passes, checked every TILT_STEP_RAD."""
    base_clear, base_edge = model.clear, model.edge_clear

    def upright(q) -> bool:
        return tilt_rad(motions.tcp_pose(model, q) @ X_GO) <= max_tilt_rad

    def clear(q) -> bool:
        return upright(q) and (base_clear is None or base_clear(q))

    def edge_clear(q_a, q_b) -> bool:
        q_a, q_b = np.asarray(q_a, float), np.asarray(q_b, float)
        n = max(1, int(np.ceil(np.max(np.abs(q_b - q_a)) / TILT_STEP_RAD)))
        if not all(upright((1 - s) * q_a + s * q_b) for s in np.linspace(0.0, 1.0, n + 1)[1:]):
            return False
        return base_edge is None or base_edge(q_a, q_b)

    return replace(model, clear=clear, edge_clear=edge_clear, holding=None, reaching=None)


# A big bowl lifted PLACE_ABOVE_M over its pinch and carried off hung 3 mm lower than the top
# of a glass standing 11 cm away and knocked it over (in physics, episode benchmark --seed 4
# scene 13): the carry's checks keep the held dish's box HELD_SHRINK_M inside the dish, so a
# carry that starts that close to a neighbour's top is not seen to graze it.
LIFT_CLEAR_M = 0.02


def _tallest_on_counter_m() -> float:
    """Height of the tallest dish standing on the counter as the scenes put them."""
    return max(2.0 * category(name).half_extents_m[2] for name in CATEGORY_NAMES)


def pick_and_place(model, q_start, t0_s: float, grasp: Grasp, category_name: str, pose_W,
                   target_W, variant: PlaceVariant = PlaceVariant(),
                   beside: Sequence[tuple[np.ndarray, np.ndarray]] = ()) -> list[motions.Waypoint]:
    """Approach over the grasp, descend, pinch, lift straight up, carry (turning the dish as
    `place_X_WO` and `variant` say) over the target, descend to the release, open, back off;
    the palm keeps clear of the dishes `beside` the place (boxes: centre, half-extents) on
    the way down and back."""
    X_place, X_OG = place_pose(category_name, pose_W, grasp.X_WG, target_W, variant)
    above_m = PLACE_ABOVE_M
    lift_z = max(grasp.X_WG.translation()[2], X_place.translation()[2]) + above_m
    # The dish's lowest point rises LIFT_CLEAR_M above the tallest dish the counter may hold.
    below_m = grasp.X_WG.translation()[2] - (float(pose_W[2]) - category(category_name).half_extents_m[2])
    lift_z = max(lift_z, layout.COUNTER_TOP_Z_M + _tallest_on_counter_m() + LIFT_CLEAR_M + below_m)
    X_lift = RigidTransform(grasp.X_WG.rotation(), [*grasp.X_WG.translation()[:2], lift_z])
    approach = place_approach(X_place, X_OG.inverse(), category_name, above_m, beside)
    picked = _pick(model, q_start, t0_s, grasp, X_lift)

    X_GO = X_OG.inverse()
    carrying = kept_upright(model.holding(category_name, X_GO) if model.holding else model, X_GO,
                            max(tilt_rad(X_lift @ X_GO), tilt_rad(X_place @ X_GO)) + CARRY_TILT_SLACK_RAD)

    def build(q_above):
        k = Keyframes.after(picked.waypoints)
        # The dish's lowest point at the top of the approach is above_m + the drop over the floor.
        arrive = _arrive_from_above(model, q_above, approach[0], X_OG.inverse(), category_name,
                                    -(above_m + variant.drop_m), beside)
        q_arrive = arrive[0].q if arrive else q_above
        _free_move(carrying, k, "over the target", q_arrive, 0.0, 0.8, 1.5, "carrying over the target")
        k.then("above the release", arrive[1:])
        for i, (X_a, X_b) in enumerate(zip(approach, approach[1:])):
            k.line(RELEASE if i == len(approach) - 2 else "", model, X_a, X_b, 1.2, 0.0, "placing")
        return let_go(model, X_place, k, beside)

    q_above = _ik(model, approach[0], picked.q, "over the target")
    return _first_branch(model, approach[0], q_above, build)


def back_off_direction(X_place: RigidTransform, beside: Sequence[tuple[np.ndarray, np.ndarray]] = ()
                       ) -> np.ndarray:
    """Where the opened hand backs off from a release: out along its axis, or straight up
    where that axis (a tilted hand) sweeps the palm into a dish `beside` the place."""
    back = -X_place.rotation().matrix()[:, 2]
    for d in (back, np.array([0.0, 0.0, 1.0])):
        if all(palm_clear(RigidTransform(X_place.rotation(), X_place.translation() + u * d), beside)
               for u in np.linspace(0.0, 0.10, 6)):
            return d
    return back


def let_go(model, X_place: RigidTransform, k: Keyframes,
           beside: Sequence[tuple[np.ndarray, np.ndarray]] = ()) -> list[motions.Waypoint]:
    """From the release pose (where plan `k` ends): open the fingers, back off
    (`back_off_direction`), then up; the whole plan."""
    k.hold("opened", 0.5, OPEN_M).hold("", 0.2)
    back = back_off_direction(X_place, beside)
    X_off = RigidTransform(X_place.rotation(), X_place.translation() + 0.10 * back)
    k.line("backed off", model, X_place, X_off, 0.8, OPEN_M, "backing off")
    X_up = RigidTransform(X_place.rotation(), X_off.translation() + [0, 0, 0.10])
    return k.line("clear", model, X_off, X_up, 0.6, OPEN_M, "up").waypoints


# A plate that comes down on a tine's top instead of between two rows stops the hand above
# where it was sent: the arm's position control yields (in physics, the second big plate of
# a bottom-rack slot pair, pinched 45 degrees round its rim, sat 7.6 cm high, 5.5 mm across
# its 35 mm slot from where the plan put it, and fell over when let go). The closed loop
# measures that from the arm's joints at the release and sets the plate down again a little
# to either side (`reseat`) before it lets go.
SEAT_STALL_M = 0.012  # the hand this much higher than sent at the release: the dish sits on something
SEAT_SHIFTS_M = (0.008, -0.008)  # across the slot (along y), tried in turn; the slot's play is 4.5 mm
SEAT_LIFT_M = 0.03


def reseat(model, q_held, q_measured, t0_s: float, X_place: RigidTransform, dy_m: float
           ) -> list[motions.Waypoint]:
    """The plan that lifts a held dish stuck above its release
    pose `X_place` by SEAT_LIFT_M from where it is (`q_measured`; the controller holds
    `q_held`), moves it `dy_m` along y and comes straight down to the shifted release, still
    closed; then lets go (`let_go`)."""
    X_now = motions.tcp_pose(model, q_measured)
    R = X_place.rotation()
    X_lift = RigidTransform(R, X_now.translation() + [0.0, 0.0, SEAT_LIFT_M])
    X_shift = RigidTransform(R, [*(X_place.translation()[:2] + [0.0, dy_m]), X_lift.translation()[2]])
    X_goal = RigidTransform(R, X_place.translation() + [0.0, dy_m, 0.0])
    k = Keyframes(q_held, 0.0, t0_s)
    k.line("lifted", model, motions.tcp_pose(model, q_held), X_lift, 0.8, 0.0,
           "lifting the dish off what it sits on")
    k.line("across", model, X_lift, X_shift, 0.5, 0.0, "across the slot")
    k.line(RELEASE, model, X_shift, X_goal, 1.2, 0.0, "down again")
    return let_go(model, X_goal, k)


def put_back(model, q_measured, t0_s: float, category_name: str, pose_W, q_pinch) -> list[motions.Waypoint]:
    """The plan that takes a held dish that would not go down into its slot back to where it
    was picked (perceived at `pose_W`, pinched at the joints `q_pinch`), still closed: straight
    up out of the rack from where it is (`q_measured`), carried (kept as upright as at either
    end) over its counter spot, down to PLACE_DROP_M above the pinch, let go, straight up.
    Let go on a tine's top instead, a plate toppled off the rack."""
    X_now = motions.tcp_pose(model, q_measured)
    X_pinch = motions.tcp_pose(model, q_pinch)
    X_out = RigidTransform(X_now.rotation(), X_now.translation() + [0.0, 0.0, PLACE_ABOVE_M + SEAT_LIFT_M])
    X_over = RigidTransform(X_pinch.rotation(), X_pinch.translation() + [0.0, 0.0, PLACE_ABOVE_M])
    X_down = RigidTransform(X_pinch.rotation(), X_pinch.translation() + [0.0, 0.0, PLACE_DROP_M])
    X_GO = held_X_OG(category_name, pose_W, X_pinch).inverse()
    carrying = kept_upright(model.holding(category_name, X_GO) if model.holding else model, X_GO,
                            max(tilt_rad(X_now @ X_GO), tilt_rad(X_pinch @ X_GO)) + CARRY_TILT_SLACK_RAD)
    k = Keyframes(q_measured, 0.0, t0_s)
    k.line("out of the rack", model, X_now, X_out, 1.2, 0.0, "out of the rack")
    _free_move(carrying, k, "over the pick", _ik(model, X_over, q_pinch, "over where it was picked"), 0.0,
               0.8, 1.5, "carrying it back")
    k.line(RELEASE, model, X_over, X_down, 1.0, 0.0, "setting it down")
    k.hold("opened", 0.5, OPEN_M).hold("", 0.2)
    return k.line("clear", model, X_down, X_over, 0.8, OPEN_M, "up again").waypoints


# A dish is carried to above every dish its rack may hold before it comes down over its
# place: the arm's free move ends at the top of the approach (PLACE_ABOVE_M over the release,
# below the tops of dishes already standing in the rack and of the rack's walls), and its
# last stretch, checked with the held box 1 cm inside the dish, comes down at a slant into the
# rack. Seen in physics: a plate arriving along its slot's row ran into the top of the plate
# standing in the same row (`ttp-drake bench placements --dishes 3`: the third big plate of
# the bottom rack, at both yaws). In the episode benchmark (`--seed 4`): a tray still turning
# as that move ended caught the pulled-out bottom rack's handle bar with its lower corner and
# lay across the rack (scene 13); a big bowl's foot met the bottom rack and pushed it 8 cm in,
# knocking a plate over (scene 2); a cup was let go leaning 40 degrees on a tine (scene 0).
# The dish's lowest point arrives ARRIVE_CLEAR_M above the tallest dish a rack holds, already
# turned, and comes straight down.
ARRIVE_CLEAR_M = 0.02


def _tallest_in_rack_m() -> float:
    """Height above a rack's floor of the tallest dish a rack holds, standing as it stands."""
    def height(name: str) -> float:
        hx, hy, hz = category(name).half_extents_m
        return 2.0 * max(hx, hy) if name in layout.STAND_ON_EDGE else 2.0 * hz
    return max(height(name) for name in CATEGORY_NAMES)


# A tray hangs from a pinch on its top wall and leans in the pads as the arm turns it on edge:
# 1.4 to 4.3 degrees when it came down straight beside a tray standing 5 mm away (in
# physics, tests/test_station.py), its bottom edge 7-20 mm to the side, onto that tray's top.
# Plates stand between tines, which keep them apart; the other dishes (bowls, cups, glasses:
# their lean not measured) are kept as far from their neighbours as trays.
LEAN_SWING_M = 0.015


def _arrive_from_above(model, q_above, X_above: RigidTransform, X_GO: RigidTransform, category_name: str,
                       floor_below_m: float, beside: Sequence[tuple[np.ndarray, np.ndarray]] = ()
                       ) -> list[motions.Waypoint]:
    """Waypoints (times from 0) from high over the target straight down to X_above: at first
    the held dish's lowest point ARRIVE_CLEAR_M above the tallest dish its rack may hold, the
    rack's floor lying `floor_below_m` (negative) from that point with the hand at X_above.
    [] when X_above is high enough already, the arm cannot reach the pose above it, or a
    dish not held by tines would come down within LEAN_SWING_M of a dish `beside` its place
    (boxes: centre, half-extents): it then arrives at X_above directly."""
    rise = floor_below_m + _tallest_in_rack_m() + ARRIVE_CLEAR_M
    if rise <= 0.0:
        return []
    X_high = RigidTransform(X_above.rotation(), X_above.translation() + [0.0, 0.0, rise])
    if not holding_clear(X_high, X_GO, category_name, 0.0):
        return []
    if category_name not in layout.IN_TINES and not all(
            held_dish_clear(RigidTransform(X_above.rotation(), X_above.translation() + [0.0, 0.0, u * rise]),
                            X_GO, category_name, beside, LEAN_SWING_M) for u in np.linspace(0.0, 1.0, 9)):
        return []
    try:
        q_high = motions.solve_ik(model, X_high, q_above)
        return motions.straight_line(model, X_high, X_above, q_high, 0.0, 0.6 + 4.0 * rise, 0.0)
    except motions.IkFailed:
        return []


SLIDE_IN_M = (0.0, 0.06, 0.10)  # straight down, or down in front of the target and in along +x
SLIDE_LIFT_M = 0.03  # above the release, where a dish slides in


def place_approach(X_place: RigidTransform, X_GO: RigidTransform, category_name: str, above_m: float,
                   beside: Sequence[tuple[np.ndarray, np.ndarray]] = ()) -> list[RigidTransform]:
    """Hand poses from above the target down to it that keep the hand and the dish clear of the
    tub: straight down if that is clear, else down in front of the target (towards the robot)
    and in along +x, under the tub's top edge (a pulled-out rack's back row lies close to it).
    The hand must also open there without touching the tub, and its palm keep clear of the
    dishes `beside` the place (boxes: centre, half-extents) all the way (`palm_clear`)."""
    p = X_place.translation()
    R = X_place.rotation()
    if not holding_clear(X_place, None, None, OPEN_M):
        raise CannotExecute(f"the hand would hit the dishwasher's tub opening around the {category_name}")
    if not palm_clear(X_place, beside):
        raise CannotExecute(f"the hand would hit a dish beside the {category_name}'s place")
    for d, lift in [(d, lift) for d in SLIDE_IN_M for lift in (SLIDE_LIFT_M, 0.0)]:
        # In along +x a little above the release, then down: slid in at the release height,
        # a bowl's foot caught the rack's wires and pushed the rack in.
        path = [RigidTransform(R, p + [-d, 0, above_m]), RigidTransform(R, p + [-d, 0, lift]),
                RigidTransform(R, p + [0, 0, lift]), X_place]
        if d == 0.0:
            path = [path[0], X_place]
        elif lift == 0.0:
            path = [*path[:2], X_place]
        poses = [RigidTransform(R, (1 - u) * a.translation() + u * b.translation())
                 for a, b in zip(path, path[1:]) for u in np.linspace(0.0, 1.0, 9)]
        clear = all(holding_clear(X, X_GO, category_name, 0.0) and palm_clear(X, beside) for X in poses)
        if clear:
            return path
    raise CannotExecute(f"lowering the {category_name} there, the hand or the dish would hit the "
                        "dishwasher's tub or a dish beside its place")


def sink_drop_pose(pose_W, X_WG: RigidTransform) -> RigidTransform:
    """Where the hand lets go of a dish pinched at X_WG (perceived at `pose_W`) over the sink."""
    X_WO = _X_WO(pose_W)
    return RigidTransform(X_WO.rotation(), np.asarray(layout.SINK_DROP_XYZ_M)) @ X_WO.inverse() @ X_WG


def pick_and_drop_in_sink(model, q_start, t0_s: float, grasp: Grasp, category_name: str, pose_W
                          ) -> list[motions.Waypoint]:
    """Pick the dish and let it go above the sink."""
    X_drop = sink_drop_pose(pose_W, grasp.X_WG)
    X_lift = RigidTransform(grasp.X_WG.rotation(), grasp.X_WG.translation() + [0, 0, 0.2])
    k = _pick(model, q_start, t0_s, grasp, X_lift)
    q_drop = _ik(model, X_drop, k.q, "over the sink")
    X_GO = grasp.X_WG.inverse() @ _X_WO(pose_W)
    _free_move(model.holding(category_name, X_GO) if model.holding else model, k, RELEASE, q_drop, 0.0,
               0.8, 1.0, "carrying over the sink")
    return k.hold("opened", 0.5, OPEN_M).hold("", 0.5).waypoints


def rack_bar_W(rack_name: str, out_m: float) -> np.ndarray:
    """World position of a rack's handle bar when the rack is `out_m` out."""
    r = layout.rack(rack_name)
    return np.array([r.center_in_x_m - out_m - r.inner_size_m[0] / 2 - RACK_WIRE_M / 2, 0.0,
                     r.floor_z_m + r.wall_height_m + RACK_HANDLE_GAP_M[rack_name]])


_RACK_PITCH_DEG = {"top": 0.0, "bottom": 15.0}  # the bottom rack's bar is low: reach down to it


HANDLE_REACHES_M = (0.10, 0.06, 0.04)  # how far in front of a rack's handle the hand comes from


def rack_handle_poses(rack_name: str, out_m: float, pulling: bool, reach_m: float = 0.10
                      ) -> tuple[RigidTransform, RigidTransform]:
    """The hand at a rack's handle bar (`out_m` out): gripping it to pull, or the closed
    fingertips against it to push; and `reach_m` back along the approach, where it comes from."""
    R = RotationMatrix.MakeYRotation(math.radians(_RACK_PITCH_DEG[rack_name])) @ R_WG_FORWARD_BAR \
        @ RotationMatrix.MakeZRotation(math.pi)
    approach = R.matrix()[:, 2]
    grip = rack_bar_W(rack_name, out_m) + (0.015 if pulling else -(HANDLE_BAR_M / 2 + 0.012)) * approach
    return RigidTransform(R, grip), RigidTransform(R, grip - reach_m * approach)


def move_rack(model, q_start, t0_s: float, rack_name: str, out_now_m: float, out_goal_m: float
              ) -> list[motions.Waypoint]:
    """Slide a rack from `out_now_m` to `out_goal_m` (0: pushed in) by its handle bar. Out:
    grip the bar (fingers closing across it) and pull, let go, back off. In: the closed
    fingertips push the bar straight in to the goal, not past it (pressed on against the
    joint's limit, the fingertips slid over the bar and hooked it as they backed off, pulling
    the rack out again), then back off."""
    pulling = out_goal_m > out_now_m
    X_grip, _ = rack_handle_poses(rack_name, out_now_m, pulling)
    R, grip = X_grip.rotation(), X_grip.translation()
    approach = R.matrix()[:, 2]
    X_goal = RigidTransform(R, grip - [out_goal_m - out_now_m, 0, 0])
    width = BAR_OPEN_M if pulling else 0.0
    # Seeded from the home posture, not from wherever the arm is: from there the whole slide
    # stays on one branch of the arm's IK (near the base, other branches run out of reach).
    # A handle close to the base (a rack already part out) leaves less room to come in from.
    # The grip first, then the way in from its posture: one IK branch for both; a stroke
    # that leaves its branch is tried from the arm's other branches at the grip.
    q_grip = _ik(model, X_grip, panda.HOME_Q, f"{rack_name} rack handle")

    def build(q_grip: np.ndarray) -> list[motions.Waypoint]:
        for reach_m in HANDLE_REACHES_M:
            X_pre = RigidTransform(R, grip - reach_m * approach)
            try:
                qa = _ik(model, X_pre, q_grip, f"{rack_name} rack handle")
                break
            except CannotExecute:
                if reach_m == HANDLE_REACHES_M[-1]:
                    raise
        k = Keyframes(q_start, width, t0_s)
        _approach(model, k, "before the handle", qa, width, f"to the {rack_name} rack handle")
        k.line("at the handle", model, X_pre, X_grip, 0.8, width, "to the handle")
        if pulling:
            k.hold(PINCH, 0.5, 0.0).hold("pinched", 0.3)
        dur = 1.0 + 5.0 * abs(out_goal_m - out_now_m)  # slowly: a pulled bar is held by friction alone
        k.line("slid", model, X_grip, X_goal, dur, 0.0, f"sliding the {rack_name} rack")
        # A pulled bar is let go; pushing fingertips stay closed: opened against the bar they
        # close round it, and backing off then pulled the rack out again.
        off = BAR_OPEN_M if pulling else 0.0
        k.hold("let go", 0.4, off)
        # Back off until the fingertips clear the bar (2.1 cm at least); near the base, where a
        # rack pulled out ends, the arm reaches only so far, so the shortest that works.
        for back_m in (0.03, 0.025, 0.022):
            X_back = RigidTransform(R, X_goal.translation() - back_m * approach)
            try:
                k.line("off the handle", model, X_goal, X_back, 0.5, off, "off the handle")
                break
            except CannotExecute:
                if back_m == 0.022:
                    raise
        X_up = RigidTransform(R, X_back.translation() - 0.04 * approach + [0, 0, 0.04])
        try:  # further away and up, where the arm reaches (a rack pulled out ends close to the base)
            k.line("clear", model, X_back, X_up, 0.5, off, "up from the handle")
        except CannotExecute:
            pass
        return k.waypoints

    return _first_branch(model, X_grip, q_grip, build)


def X_WDoor(theta_rad: float) -> RigidTransform:
    """The door's hinge frame at an opening angle."""
    d = layout.DISHWASHER
    return RigidTransform(RotationMatrix.MakeYRotation(-theta_rad), [d.front_x_m, 0, d.hinge_z_m])


DOOR_PULL_RAD = 0.3  # pulled by the handle this far open, then pushed down from above
BAR_GRIP_M = 0.008  # the TCP this far past the handle bar's axis: the bar between the pads


def _door_bar_D() -> np.ndarray:
    """The handle bar's axis (its middle) in the door's hinge frame: along the top edge."""
    d = layout.DISHWASHER
    return np.array([-d.door_thickness_m / 2, 0.0, d.door_length_m + DOOR_HANDLE_GAP_M])


def door_handle_pose(theta_rad: float) -> RigidTransform:
    """The hand pinching the handle bar from above the closed door (fingers closing across the
    bar), as the bar moves with the door `theta_rad` open: the grip that pulls it open."""
    R_DG = motions.R_WG_DOWN_X  # the hinge frame is the world's at theta = 0
    return X_WDoor(theta_rad) @ RigidTransform(R_DG, _door_bar_D() + [0, 0, -BAR_GRIP_M])


def door_lift_pose(theta_rad: float) -> RigidTransform:
    """The hand pinching the handle bar from above the open door (the bar then lies at the
    door's free end), as the bar moves with the door `theta_rad` open: the grip that lifts it."""
    # Approach -x_D (down when the door lies open), fingers closing along z_D (across the bar).
    R_DG = RotationMatrix(np.array([[0, 0, -1.0], [-1.0, 0, 0], [0, 1.0, 0]]))
    return X_WDoor(theta_rad) @ RigidTransform(R_DG, _door_bar_D() + [-BAR_GRIP_M, 0, 0])


def _pinch_door_bar(model, q_start, t0_s: float, X_grip: RigidTransform, seed=panda.HOME_Q
                    ) -> Keyframes:
    """To 10 cm back along the approach of a grip on the door's handle bar (on the IK branch
    nearest `seed`, on which the door's arc then stays), in, and pinch."""
    X_pre = RigidTransform(X_grip.rotation(), X_grip.translation() - 0.10 * X_grip.rotation().matrix()[:, 2])
    qa = _ik(model, X_pre, seed, "door handle")
    k = Keyframes(q_start, OPEN_M, t0_s)
    _approach(model, k, "before the handle", qa, BAR_OPEN_M, "to the door handle")
    k.line("at the handle", model, X_pre, X_grip, 1.0, BAR_OPEN_M, "onto the door handle")
    return k.hold(PINCH, 0.8, 0.0).hold("pinched", 0.5)


def open_door(model, q_start, t0_s: float, pull_rad: float = DOOR_PULL_RAD) -> list[motions.Waypoint]:
    """Pinch the handle bar on the door's top edge from above and pull the door `pull_rad` open
    along its arc, let go, reach over its top edge and push its inner face down along the arc
    until the hinge's limit stops it (lying flat)."""
    d = layout.DISHWASHER
    R_down = motions.R_WG_DOWN_X

    def on_inner_face(theta, s_m=0.45, depth_m=0.01):  # the TCP, fingertips on the face
        u = np.array([-np.sin(theta), 0, np.cos(theta)])
        n = np.array([np.cos(theta), 0, np.sin(theta)])
        tip = np.array([d.front_x_m, 0, d.hinge_z_m]) + s_m * u - depth_m * n
        return RigidTransform(R_down, tip + [0, 0, 0.01])

    k = _pinch_door_bar(model, q_start, t0_s, door_handle_pose(0.0))
    q, t, ride = k.q, k.t_s, []
    for i in range(1, 9):  # the grasp rides the door's rotation
        q = _ik(model, door_handle_pose(pull_rad * i / 8), q, "pulling the door")
        ride.append(W(t + 2.0 * motions.smooth_time(i / 8), q, 0.0, smooth=False))
    k.reach("pulled open", ride).hold("let go", 0.5, BAR_OPEN_M)
    X_rel = door_handle_pose(pull_rad)
    top_edge = X_WDoor(pull_rad) @ np.array([0, 0, d.door_length_m])
    X_up = RigidTransform(X_rel.rotation(), X_rel.translation() + [0, 0, 0.10])
    X_touch = on_inner_face(pull_rad, depth_m=0.0)
    X_above = RigidTransform(R_down, [X_touch.translation()[0], 0, top_edge[2] + 0.14])
    k.line("off the handle", model, X_rel, X_up, 0.8, BAR_OPEN_M, "off the handle")
    q_above = _ik(model, X_above, k.q, "over the door")
    k.hold("fingers closed", 0.0, 0.0)
    _approach(model, k, "over the door", q_above, 0.0, "over the door")
    k.line("on the door", model, X_above, X_touch, 1.0, 0.0, "onto the door")
    q, t, push = k.q, k.t_s, []
    for i in range(1, 17):  # push along the arc, down to flat
        q = _ik(model, on_inner_face(pull_rad + (1.5 - pull_rad) * i / 16), q, "pushing the door")
        push.append(W(t + 3.0 * motions.smooth_time(i / 16), q, 0.0, smooth=False))
    k.reach("pushed flat", push)
    X_end = on_inner_face(1.5)
    X_clear = RigidTransform(R_down, X_end.translation() + [0, 0, 0.25])
    return k.line("clear", model, X_end, X_clear, 1.0, 0.0, "up from the door", start_s=0.3).waypoints


DOOR_RELEASE_RAD = 0.80  # the handle grip lifts the door up to here (past it the wrist runs
# out of range); the fingertips push the rest
DOOR_PUSH_INSET_M = 0.04  # the fingertips push this far down the outer face from the top edge
DOOR_FINGER_M = 0.012  # from the TCP to the fingers' face on the door
DOOR_FRONT_M = 0.12  # the hand comes down this far off the face before it moves onto it
DOOR_PUSH_Y_M = -0.15  # on the arm's side of the middle
DOOR_LIFTED_RAD = 0.05  # a door this close to DOOR_RELEASE_RAD (or more shut) is not lifted first
DOOR_SHUT_PAST_M = 0.012  # the push ends this far past the shut door's face: the limit holds it


def door_face_point(theta_rad: float, s_m: float, out_m: float, y_m: float = DOOR_PUSH_Y_M) -> np.ndarray:
    """A point `s_m` up the door from its hinge and `out_m` off its outer face (outwards), the
    door at `theta_rad` (0 shut, pi/2 open flat: its outer face then faces down)."""
    d = layout.DISHWASHER
    u = np.array([-math.sin(theta_rad), 0.0, math.cos(theta_rad)])  # up the door
    n = np.array([-math.cos(theta_rad), 0.0, -math.sin(theta_rad)])  # out of its outer face
    return np.array([d.front_x_m, y_m, d.hinge_z_m]) + s_m * u + (d.door_thickness_m + out_m) * n


def door_push_path(flip: bool = False) -> list[RigidTransform]:
    """The hand pointing down, its fingertips on the door's outer face DOOR_PUSH_INSET_M below
    its top edge, riding the door's arc from DOOR_RELEASE_RAD to just past shut: first a pose
    in front of the face, then on it, then along the arc. `flip`: the hand turned half a turn
    about its axis (the wrist's other end). A push along +x at a fixed height met a door let go
    at 0.8 rad where its face leans over the hand, which slid up it and left the door open."""
    d = layout.DISHWASHER
    R = motions.R_WG_DOWN_Y @ RotationMatrix.MakeZRotation(math.pi if flip else 0.0)
    s_m = d.door_length_m - DOOR_PUSH_INSET_M
    past_rad = DOOR_SHUT_PAST_M / s_m
    thetas = np.linspace(DOOR_RELEASE_RAD, -past_rad, 9)
    return ([RigidTransform(R, door_face_point(DOOR_RELEASE_RAD, s_m, DOOR_FINGER_M + DOOR_FRONT_M))]
            + [RigidTransform(R, door_face_point(float(th), s_m, DOOR_FINGER_M)) for th in thetas])


def _ride_door(model, q, t: float, pose, theta_a: float, theta_b: float, n: int, what: str
               ) -> list[motions.Waypoint]:
    """The grip `pose(theta)` riding the door's rotation from theta_a to theta_b, slowly (the
    bar is held by friction), on one IK branch."""
    out = []
    for i in range(1, n + 1):
        th = theta_a + (theta_b - theta_a) * i / n
        q_prev, q = q, _ik(model, pose(th), q, what)
        if float(np.max(np.abs(q - q_prev))) > motions.MAX_PATH_STEP_RAD:
            raise CannotExecute(f"{what}: the arm would leave its IK branch on the arc")
        out.append(W(t + 5.0 * abs(theta_b - theta_a) * motions.smooth_time(i / n), q, 0.0, smooth=False))
    return out


# The door's lift rides one IK branch from the pinch: from the home posture's, joint 1 swung
# to its stop (-2.897 rad) by the release and stayed there over the door's top edge, which a
# real arm's envelope refuses (`hardware.envelope`, the stops less JOINT_MARGIN_RAD). So
# branches are tried, from these seeds, until one keeps every posture of the plan
# DOOR_MARGIN_RAD inside its joints' ranges: from the door fully open, the reach-back branch
# (joint 1 near +1.9, the shoulder back) keeps 0.13 rad; from a door left part-way up, some of
# the fixed random seeds find one (0.12 rad at 1.3 rad, 0.21 at 1.0).
DOOR_MARGIN_RAD = 2.0 * panda.JOINT_MARGIN_RAD
DOOR_PINCH_SEEDS = (np.asarray(panda.HOME_Q), np.array([1.9, -1.6, -2.7, -1.1, -0.9, 2.56, -1.25]),
                    *motions.RESTARTS[1:],
                    *np.random.default_rng(0).uniform(panda.Q_MIN, panda.Q_MAX, size=(16, 7)))


def joint_margin_rad(plan: list[motions.Waypoint], q_min=panda.Q_MIN, q_max=panda.Q_MAX) -> float:
    """How close the plan comes to an end of a joint's range."""
    q = np.array([w.q for w in plan], float)
    return float(np.min(np.minimum(q - np.asarray(q_min), np.asarray(q_max) - q)))


def close_door(model, q_start, t0_s: float, theta_now_rad: float = layout.DISHWASHER.door_open_rad
               ) -> list[motions.Waypoint]:
    """Pinch the handle bar (at the open door's free end) from above and lift the door along its
    arc to DOOR_RELEASE_RAD, let go and go up over its top edge; then down in front of it and
    push its outer face shut with the fingertips along the door's arc (`door_push_path`), just
    past shut (the hinge's limit stops it), and back off. A door already at the release angle
    or more shut is only pushed. The first pinch branch (DOOR_PINCH_SEEDS) whose plan keeps
    DOOR_MARGIN_RAD off every joint's stop, else the one that comes least close."""
    best, why = None, ""
    for seed in DOOR_PINCH_SEEDS:
        try:
            plan = _close_door(model, q_start, t0_s, theta_now_rad, seed)
        except CannotExecute as e:
            why = str(e)
            continue
        margin = joint_margin_rad(plan, model.q_min, model.q_max)
        if margin >= DOOR_MARGIN_RAD:
            return plan
        if best is None or margin > best[0]:
            best = (margin, plan)
        if float(theta_now_rad) <= DOOR_RELEASE_RAD + DOOR_LIFTED_RAD:
            break  # only pushed: no pinch to try on other branches
    if best is None:
        raise CannotExecute(why)
    return best[1]


def _close_door(model, q_start, t0_s: float, theta_now_rad: float, seed) -> list[motions.Waypoint]:
    theta0, n = float(theta_now_rad), 16
    X_rel = door_lift_pose(DOOR_RELEASE_RAD)
    back = X_rel.rotation().matrix()[:, 2]
    X_back = RigidTransform(X_rel.rotation(), X_rel.translation() - 0.04 * back)
    X_over = RigidTransform(X_back.rotation(), X_back.translation() + [0, 0, 0.14])
    if theta0 <= DOOR_RELEASE_RAD + DOOR_LIFTED_RAD:
        # A door already up to the release (a try that stopped there): pushed from where it is.
        k = Keyframes(q_start, BAR_OPEN_M, t0_s)
    else:
        k = _pinch_door_bar(model, q_start, t0_s, door_lift_pose(theta0), seed)
        k.reach("lifted", _ride_door(model, k.q, k.t_s, door_lift_pose, theta0, DOOR_RELEASE_RAD, n,
                                     "lifting the door"))
        k.hold("let go", 0.5, BAR_OPEN_M)
        # Off the bar and up over the door's top edge, then down in front of it.
        k.line("off the handle", model, X_rel, X_back, 0.8, BAR_OPEN_M, "off the handle")
        k.line("over the door", model, X_back, X_over, 0.8, BAR_OPEN_M, "over the door")
    why = ""
    for flip in (False, True):
        try:
            return k.waypoints + _push_door_shut(model, k.waypoints[-1], X_over, door_push_path(flip))
        except CannotExecute as e:
            why = str(e)
    raise CannotExecute(why)


def _push_door_shut(model, start: motions.Waypoint, X_over: RigidTransform, push: list[RigidTransform]
                    ) -> list[motions.Waypoint]:
    """From above the door's top edge: in front of it, down, onto its outer face and along
    its arc to just past shut (`door_push_path`), then back off. In front of the door on the
    arm's own IK branch when it reaches there and the descent stays on it (a shorter move
    than a swing to another), else on the home posture's."""
    X_high = RigidTransform(push[0].rotation(), [*push[0].translation()[:2], X_over.translation()[2]])
    try:
        q_high = motions.solve_ik(model, X_high, start.q)
        if float(np.max(np.abs(q_high - start.q))) > FAR_RAD:
            raise motions.IkFailed("on another branch")
        down = motions.straight_line(model, X_high, push[0], q_high, 0.0, 1.0, 0.0)[1:]
    except motions.IkFailed:
        # Low first, then high from there: the descent between them stays on one IK branch.
        q_low = _ik(model, push[0], panda.HOME_Q, "in front of the door")
        q_high = _ik(model, X_high, q_low, "in front of the door")
        down = _line(model, X_high, push[0], q_high, 0.0, 1.0, 0.0, "down in front of the door")
    k = Keyframes(start.q, start.width_m, start.t_s)
    k.hold("fingers closed", 0.3, 0.0)
    _approach(model, k, "high in front of the door", q_high, 0.0, "in front of the door")
    k.then("in front of the door", down)
    k.line("on the door", model, push[0], push[1], 0.6, 0.0, "onto the door")
    for i, (X_a, X_b) in enumerate(zip(push[1:], push[2:])):
        k.line("shut" if i == len(push) - 3 else "", model, X_a, X_b, 0.6, 0.0, "pushing the door shut")
    k.hold("held shut", 0.8)  # while the arm catches up with the plan
    X_away = RigidTransform(push[-1].rotation(), push[-1].translation() - [0.10, 0, 0])
    k.line("clear", model, push[-1], X_away, 0.8, 0.0, "off the door", start_s=0.2)
    return k.waypoints[1:]
