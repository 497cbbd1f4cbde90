"""The arm's motion building blocks: IK for a hand pose, straight hand lines, timed waypoints.

The IK runs on a small plant holding only the arm and the hand, built from the same model
files and welds as the station, so its joint angles drive the station's `panda.position`.
The manipulation primitives (`ttp_drake.manipulation.primitives`: approach, pinch, place,
door and rack strokes) and `PlanPlayer` are made of these; the station benchmark and
the physics tests script the arm with them directly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.plant import MultibodyPlant
from pydrake.solvers import Solve
from pydrake.trajectories import PiecewisePolynomial

from ttp_drake.scene import panda

# Hand pointing down, fingers closing along world y.
R_WG_DOWN_Y = RotationMatrix(np.array([[-1.0, 0, 0], [0, 1.0, 0], [0, 0, -1.0]]))
# Hand pointing down, fingers closing along world x.
R_WG_DOWN_X = R_WG_DOWN_Y @ RotationMatrix.MakeZRotation(np.pi / 2)


_H = np.asarray(panda.HOME_Q)
RESTARTS = (_H, _H + [0, 0.4, 0, 0.8, 0, -0.4, 0], _H + [0, -0.3, 0, -0.5, 0, 0.8, 0],
            _H + [0, 0.6, 0, 1.4, 0, 0.4, 0])


def facing(postures, p_W) -> list[np.ndarray]:
    """The postures with joint 1 turned so the arm faces the point p_W (the base's yaw from
    the layout)."""
    from ttp_drake.task import layout

    bx, by, _ = layout.ROBOT_BASE_XYZ_M
    azimuth = np.arctan2(p_W[1] - by, p_W[0] - bx) - layout.ROBOT_BASE_YAW_RAD
    out = []
    for q in postures:
        q = np.array(q, float)
        q1 = np.remainder(azimuth + np.pi, 2 * np.pi) - np.pi
        q[0] = float(np.clip(q1, panda.Q_MIN[0], panda.Q_MAX[0]))
        out.append(q)
    return out


def swivelled(postures) -> list[np.ndarray]:
    """The postures with the elbow swung round (joint 3, and joint 1 to keep the hand near
    where it was): seeds for solutions whose elbow keeps clear of what the first ones hit."""
    out = []
    for q in postures:
        for dq3, dq1 in ((1.2, 0.5), (-1.2, -0.5), (0.6, 0.5), (-0.6, -0.5)):
            s = np.array(q, float)
            s[2] = float(np.clip(s[2] + dq3, panda.Q_MIN[2], panda.Q_MAX[2]))
            s[0] = float(np.clip(s[0] + dq1, panda.Q_MIN[0], panda.Q_MAX[0]))
            out.append(s)
    return out


MAX_PATH_STEP_RAD = 0.5  # joints between two points of a dense straight path (2 cm apart)


class IkFailed(RuntimeError):
    pass


@dataclass
class ArmModel:
    """The arm's kinematics; `clear(q)` and `edge_clear(q_a, q_b)`, when set, say whether a
    posture and a straight joint move keep the arm clear of the kitchen (a collision checker
    that knows where the dishwasher's joints are now, `manipulation.reach.Workcell`)."""

    plant: MultibodyPlant
    context: object
    arm: object
    tcp: object
    clear: Callable[[np.ndarray], bool] | None = None
    edge_clear: Callable[[np.ndarray, np.ndarray], bool] | None = None
    # Checks against the door at another angle from here on (a primitive that moved it).
    rebind: Callable[..., None] | None = None
    # The same model with `clear` and `edge_clear` also checking a dish of a category held
    # at X_GO (the dish's frame in the hand's TCP frame): for moves that carry it.
    holding: Callable[[str, RigidTransform], ArmModel] | None = None
    # The same model also keeping the arm and the empty hand clear of the other dishes on
    # the counter: for the moves that reach for one of them.
    reaching: Callable[[], ArmModel] | None = None
    # The same model with the whole robot kept clear of the door and racks, the part the
    # primitive moves included: for the moves on the way to a handle, before the hand touches.
    untouched: Callable[[], ArmModel] | None = None
    # The joint ranges plans keep to (rad): the arm's stops, those of the robot on hardware
    # where they are narrower (an FR3's joint 6 starts at 0.5445 rad, a Panda's at -0.0175).
    q_min: tuple[float, ...] = panda.Q_MIN
    q_max: tuple[float, ...] = panda.Q_MAX


def arm_model(q_min=panda.Q_MIN, q_max=panda.Q_MAX) -> ArmModel:
    """A plant with the arm welded at the layout's base and the hand on its flange, planning
    within the joint ranges q_min..q_max (within the simulated Panda's: `joint_range`)."""
    plant = MultibodyPlant(0.0)
    arm, hand = panda.add_panda(plant)
    plant.Finalize()
    return ArmModel(plant, plant.CreateDefaultContext(), arm,
                    plant.GetFrameByName("panda_hand_tcp", hand),
                    q_min=tuple(float(v) for v in q_min), q_max=tuple(float(v) for v in q_max))


def joint_range(q_min, q_max) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """A robot's joint ranges within the simulated Panda's (whose stops the station has)."""
    lo = np.maximum(np.asarray(q_min, float), panda.Q_MIN)
    hi = np.minimum(np.asarray(q_max, float), panda.Q_MAX)
    if np.any(lo >= hi):
        raise ValueError(f"joint ranges {list(q_min)}..{list(q_max)} leave no range within the Panda's")
    return tuple(lo.tolist()), tuple(hi.tolist())


def tcp_pose(model: ArmModel, q) -> RigidTransform:
    model.plant.SetPositions(model.context, model.arm, np.asarray(q, float))
    return model.tcp.CalcPoseInWorld(model.context)


def solve_ik(model: ArmModel, X_WG: RigidTransform, q_seed, pos_tol_m: float = 1e-3,
             rot_tol_rad: float = 0.01) -> np.ndarray:
    """Arm joint angles (7,) putting the hand TCP at X_WG, near q_seed; raises IkFailed.

    The hand is the same under a half turn about its approach axis (two fingers, mirrored), so
    X_WG turned so is the same grasp: it is tried when X_WG itself has no solution (the wrist's
    range often allows only one of the two)."""
    collided = False
    for X in (X_WG, X_WG @ RigidTransform(RotationMatrix.MakeZRotation(np.pi))):
        q, hit = _solve_ik(model, X, q_seed, pos_tol_m, rot_tol_rad)
        if q is not None:
            return q
        collided = collided or hit
    what = "collision-free IK solution" if collided else "IK solution"
    raise IkFailed(f"no {what} for the hand at {X_WG.translation()}")


def _solve_ik(model: ArmModel, X_WG: RigidTransform, q_seed, pos_tol_m: float, rot_tol_rad: float
              ) -> tuple[np.ndarray | None, bool]:
    """(solution or None, whether a solution was found but collided)."""
    plant = model.plant
    ik = InverseKinematics(plant, with_joint_limits=True)
    q_var = ik.q()
    arm_idx = [plant.GetJointByName(f"panda_joint{j + 1}", model.arm).position_start()
               for j in range(7)]
    ik.AddPositionConstraint(model.tcp, [0, 0, 0], plant.world_frame(),
                             X_WG.translation() - pos_tol_m, X_WG.translation() + pos_tol_m)
    ik.AddOrientationConstraint(model.tcp, RotationMatrix(), plant.world_frame(),
                                X_WG.rotation(), rot_tol_rad)
    prog = ik.get_mutable_prog()
    seed = np.zeros(plant.num_positions())
    seed[arm_idx] = q_seed
    prog.AddQuadraticErrorCost(np.eye(len(arm_idx)), seed[arm_idx], q_var[arm_idx])
    # The joint ranges less the margin the hardware's envelope keeps (the plant's limits are the
    # stops): a solution inside the margin band is solved again from where it is with these
    # bounds; where none is (a pose only the last of a joint's range reaches) it stays as found,
    # and the envelope refuses it on a real arm.
    m = panda.JOINT_MARGIN_RAD
    q_min, q_max = np.asarray(model.q_min, float), np.asarray(model.q_max, float)
    lo, hi = q_min + m, q_max - m
    bounds = prog.AddBoundingBoxConstraint(q_min, q_max, q_var[arm_idx]).evaluator()
    fingers = [i for i in range(plant.num_positions()) if i not in arm_idx]
    for i in fingers:
        prog.AddBoundingBoxConstraint(0.04, 0.04, q_var[i])
        seed[i] = 0.04
    collided = False
    # The solver is local: if the seed fails, try again from the home pose and from a few
    # postures around it, each also turned (joint 1) to face the target (still preferring
    # joints near the seed through the cost).
    starts = [seed[arm_idx], *RESTARTS, *facing(RESTARTS, X_WG.translation())]
    if model.clear is not None:  # the elbow swung round: postures that keep clear of the kitchen
        starts += swivelled(facing(RESTARTS, X_WG.translation()))
    for start in starts:
        guess = seed.copy()
        guess[arm_idx] = start
        prog.SetInitialGuess(q_var, guess)
        result = Solve(prog)
        if result.is_success():
            q = np.asarray(result.GetSolution(q_var))[arm_idx]
            if np.any(q < lo) or np.any(q > hi):
                bounds.set_bounds(lo, hi)
                guess[arm_idx] = np.clip(q, lo, hi)
                prog.SetInitialGuess(q_var, guess)
                inside = Solve(prog)
                bounds.set_bounds(q_min, q_max)
                q_in = np.clip(np.asarray(inside.GetSolution(q_var))[arm_idx], lo, hi)  # (its tolerance)
                # the same branch only (a dense path's next point must not jump), and clear
                if (inside.is_success() and float(np.max(np.abs(q_in - q))) <= MAX_PATH_STEP_RAD
                        and (model.clear is None or model.clear(q_in))):
                    q = q_in
            if model.clear is None or model.clear(q):
                return q, collided
            collided = True
    return None, collided


@dataclass
class Waypoint:
    """Arm joints q (7,) and hand width reached at time t_s. The segment ending here is a
    smoothstep (rest to rest) when `smooth`, else linear (dense paths carry their own timing).
    `keyframe` names the waypoint that reaches one of its primitive's keyframes (the pre-grasp,
    the pinch, the release: `manipulation.keyframes`)."""

    t_s: float
    q: np.ndarray
    width_m: float
    smooth: bool = True
    keyframe: str = ""


def keyframe(waypoints: list[Waypoint], name: str) -> Waypoint | None:
    """The plan's first waypoint that reaches the keyframe `name`, or None if it has none."""
    return next((w for w in waypoints if w.keyframe == name), None)


def trajectory(waypoints: list[Waypoint]) -> PiecewisePolynomial:
    """The plan as one trajectory of [q (7); width_m] over time, held at its ends before the
    first waypoint and after the last: a segment ending at a `smooth` waypoint is the cubic with
    zero velocity at both ends (rest to rest, the smoothstep 3s^2 - 2s^3), the others linear
    (dense paths whose points carry their own timing). Waypoints at the same time as the one
    before start a new segment from there."""
    x = [np.append(np.asarray(w.q, float), w.width_m).reshape(-1, 1) for w in waypoints]
    traj = None
    for (a, xa), (b, xb) in zip(zip(waypoints, x), zip(waypoints[1:], x[1:])):
        if b.t_s <= a.t_s:
            continue
        samples = np.hstack([xa, xb])
        piece = (PiecewisePolynomial.CubicHermite([a.t_s, b.t_s], samples, np.zeros_like(samples))
                 if b.smooth else PiecewisePolynomial.FirstOrderHold([a.t_s, b.t_s], samples))
        if traj is None:
            traj = piece
        else:
            traj.ConcatenateInTime(piece)
    return traj if traj is not None else PiecewisePolynomial(x[-1])


def sample(traj: PiecewisePolynomial, t: float) -> tuple[np.ndarray, float]:
    """A `trajectory`'s arm joints and hand width at time t."""
    x = traj.value(t)[:, 0]
    return x[:-1], float(x[-1])


PLAN_SPEED_FRACTION = 0.6  # of each joint's velocity limit (panda.V_MAX) that a plan may reach


def retime(waypoints: list[Waypoint], fraction: float = PLAN_SPEED_FRACTION) -> list[Waypoint]:
    """The plan with each segment stretched (and everything after it shifted) where its
    joints would move faster than `fraction` of their limits: a dense straight path near a
    wrist singularity turns joints by up to MAX_PATH_STEP_RAD between points 2 cm apart, at
    12-14 rad/s on its nominal timing, and the arm thrown that fast flung a plate off the
    rack."""
    v = fraction * np.asarray(panda.V_MAX)
    out, shift = [waypoints[0]], 0.0
    for a, b in zip(waypoints, waypoints[1:]):
        peak = 1.5 if b.smooth else 1.0  # a smoothstep's peak speed over its mean
        need = peak * float(np.max(np.abs(np.asarray(b.q) - np.asarray(a.q)) / v))
        shift += max(0.0, need - (b.t_s - a.t_s))
        out.append(replace(b, t_s=b.t_s + shift))
    return out


def plan_speed_rad_s(waypoints: list[Waypoint]) -> np.ndarray:
    """Each joint's highest speed over a plan (its segments' peaks)."""
    top = np.zeros(len(waypoints[0].q))
    for a, b in zip(waypoints, waypoints[1:]):
        dt = max(b.t_s - a.t_s, 1e-9)
        top = np.maximum(top, (1.5 if b.smooth else 1.0) * np.abs(np.asarray(b.q) - np.asarray(a.q)) / dt)
    return top


def run_waypoints(simulator, station, waypoints: list[Waypoint], dt_s: float | None = None,
                  monitor=None) -> None:
    """Steps the simulator from the first to the last waypoint time, feeding the `trajectory`'s
    arm joints and hand width into panda.position and hand.position (of `station`, the root
    system or inside it) every `dt_s`, by default every step of its plant: the station
    differentiates panda.position once a step for the joints' velocity targets, and a command
    held over several steps turns that into a jolt per change (fed every 10 ms, the arm shook
    a held plate about the closing axis at half a radian per second: `ttp-drake bench
    placements` plays plans through the closed loop's own controller instead)."""
    ctx = simulator.get_mutable_context()
    sctx = station.GetMyMutableContextFromRoot(ctx)
    if dt_s is None:
        dt_s = station.GetSubsystemByName("plant").time_step()
    q_port, w_port = station.GetInputPort("panda.position"), station.GetInputPort("hand.position")
    traj = trajectory(waypoints)
    t = waypoints[0].t_s
    t_end = waypoints[-1].t_s
    while t < t_end - 1e-9:
        t = min(t + dt_s, t_end)
        q, w = sample(traj, t)
        q_port.FixValue(sctx, q)
        w_port.FixValue(sctx, [w])
        simulator.AdvanceTo(ctx.get_time() + dt_s)
        if monitor is not None:
            monitor(ctx)


def straight_line(model: ArmModel, X_start: RigidTransform, X_end: RigidTransform, q_seed,
                  t_start: float, t_end: float, width_m: float, step_m: float = 0.02
                  ) -> list[Waypoint]:
    """Waypoints moving the TCP on a straight line (fixed orientation of X_end) every step_m,
    with a smooth time law over [t_start, t_end]: each IK is seeded by the previous one."""
    p0, p1 = X_start.translation(), X_end.translation()
    n = max(1, int(np.ceil(np.linalg.norm(p1 - p0) / step_m)))
    out, q = [], np.asarray(q_seed, float)
    for i in range(n + 1):
        s = i / n
        q_prev = q
        q = solve_ik(model, RigidTransform(X_end.rotation(), p0 + s * (p1 - p0)), q)
        if i > 0 and float(np.max(np.abs(q - q_prev))) > MAX_PATH_STEP_RAD:
            # Another IK branch: between the two the joints would sweep the hand off the line.
            raise IkFailed(f"the straight path leaves the arm's IK branch near {p0 + s * (p1 - p0)}")
        # Invert the smoothstep so the path is followed with the smooth time law overall.
        out.append(Waypoint(t_start + smooth_time(s) * (t_end - t_start), q, width_m,
                            smooth=False))
    return out


def smooth_time(s: float) -> float:
    """u in [0, 1] with 3u^2 - 2u^3 = s (the time at which smoothstep reaches s)."""
    return 0.5 - np.sin(np.arcsin(1 - 2 * s) / 3)
