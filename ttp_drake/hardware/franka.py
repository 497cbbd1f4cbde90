"""Franka Panda arm and hand drivers over franky (libfranka's network protocol).

The arm driver streams joint targets as asynchronous franky `JointMotion`s: a new motion
takes over the running one seamlessly, so a target that changes every period is tracked.
The hand driver opens with `move` and closes with `grasp` at a force limit (like the
simulated hand, whose squeeze is set by the effort limit, not the position error).
Both sample the robot's state at a fixed period into discrete state, so the outputs are
what was measured at the last period, in simulated and in wall-clock time alike.

Connecting is separate (`connect`), so tests hand the drivers a robot served on loopback by
franky-sim; a real robot's address comes from the scenario (Franka's usual 172.16.0.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ttp_drake.errors import UserError
from ttp_drake.scene import panda

HAND_MAX_WIDTH_M = 0.08


class FrankaError(UserError):
    """The robot is unreachable, reported an error or was sent a bad target: the run stops
    and says why in one line."""


def check_joint_targets(q: np.ndarray, margin_rad: float = 0.0) -> np.ndarray:
    """The targets as a (7,) array, or FrankaError naming the first joint outside its limits."""
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (7,) or not np.all(np.isfinite(q)):
        raise FrankaError(f"panda.position: expected 7 finite joint targets, got {q.tolist()}")
    lo, hi = np.asarray(panda.Q_MIN) + margin_rad, np.asarray(panda.Q_MAX) - margin_rad
    for j in range(7):
        if not lo[j] <= q[j] <= hi[j]:
            raise FrankaError(f"panda.position: joint {j + 1} target {q[j]:.4f} rad is outside "
                              f"[{lo[j]:.4f}, {hi[j]:.4f}]")
    return q


def needs_new_target(sent: np.ndarray | None, target: np.ndarray, tolerance: float) -> bool:
    return sent is None or float(np.max(np.abs(np.asarray(target) - sent))) > tolerance


@dataclass
class HandCommand:
    kind: str  # "move" (open or go to a width) or "grasp" (close on an object at a force limit)
    width_m: float


def hand_command(target_m: float, measured_m: float, tolerance_m: float = 0.001) -> HandCommand | None:
    """What to send the hand for a width target: a move when opening, a grasp when closing."""
    target_m = float(np.clip(target_m, 0.0, HAND_MAX_WIDTH_M))
    if abs(target_m - measured_m) <= tolerance_m:
        return None
    return HandCommand("grasp" if target_m < measured_m else "move", target_m)


def connect(hostname: str, relative_dynamics_factor: float = 0.1, realtime: bool = True):
    """A connected (franky.Robot, franky.Gripper) pair. `realtime=False` is for simulators
    and machines without a real-time kernel."""
    import franky

    try:
        cfg = franky.RealtimeConfig.Enforce if realtime else franky.RealtimeConfig.Ignore
        robot = franky.Robot(hostname, realtime_config=cfg)
        robot.relative_dynamics_factor = relative_dynamics_factor
        gripper = franky.Gripper(hostname)
    except Exception as e:  # franky raises its own network/command exception types
        raise FrankaError(f"cannot connect to the Franka at {hostname}: {e}") from e
    return robot, gripper


class FrankaArmDriver(LeafSystem):
    """Sends joint targets to a Franka arm and reports its measured state.

    .. pydrake_system::

        name: FrankaArmDriver
        input_ports:
        - panda.position
        output_ports:
        - panda.position_measured
        - panda.velocity_estimated
        - panda.state_estimated
    """

    def __init__(self, robot, period_s: float = 0.01, tolerance_rad: float = 1e-4):
        LeafSystem.__init__(self)
        self.set_name("franka_arm_driver")
        self._robot = robot
        self._tolerance = tolerance_rad
        self._sent: np.ndarray | None = None
        self._target = self.DeclareVectorInputPort("panda.position", 7)
        q0 = np.asarray(robot.current_joint_state.position, dtype=float)
        self._state = self.DeclareDiscreteState(np.concatenate([q0, np.zeros(7)]))
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareVectorOutputPort("panda.position_measured", 7,
                                     lambda c, o: o.SetFromVector(self._xv(c)[:7]),
                                     prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort("panda.velocity_estimated", 7,
                                     lambda c, o: o.SetFromVector(self._xv(c)[7:]),
                                     prerequisites_of_calc={self.xd_ticket()})
        self.DeclareVectorOutputPort("panda.state_estimated", 14,
                                     lambda c, o: o.SetFromVector(self._xv(c)),
                                     prerequisites_of_calc={self.xd_ticket()})

    def _xv(self, context) -> np.ndarray:
        return context.get_discrete_state(self._state).get_value()

    def _update(self, context, discrete_state) -> None:
        import franky

        if self._robot.has_errors:
            raise FrankaError(f"the Franka reports errors: {self._robot.state.current_errors}")
        if self._target.HasValue(context):
            q = check_joint_targets(self._target.Eval(context))
            if needs_new_target(self._sent, q, self._tolerance):
                self._robot.move(franky.JointMotion(q.tolist(), return_when_finished=False),
                                 asynchronous=True)
                self._sent = q
        js = self._robot.current_joint_state
        discrete_state.get_mutable_vector(self._state).SetFromVector(
            np.concatenate([np.asarray(js.position, float), np.asarray(js.velocity, float)]))


class FrankaHandDriver(LeafSystem):
    """Drives the Franka hand to a width: opens with a move, closes with a force-limited grasp.

    ``hand.state`` is [width, d width / dt], as the simulated station's.

    .. pydrake_system::

        name: FrankaHandDriver
        input_ports:
        - hand.position
        output_ports:
        - hand.state
    """

    def __init__(self, gripper, period_s: float = 0.05, speed_m_s: float = 0.05, force_N: float = 40.0):
        LeafSystem.__init__(self)
        self.set_name("franka_hand_driver")
        self._gripper, self._speed, self._force = gripper, speed_m_s, force_N
        self._pending = None
        self._last_target: float | None = None
        self._target = self.DeclareVectorInputPort("hand.position", BasicVector(1))
        self._period = period_s
        self._state = self.DeclareDiscreteState(np.array([float(gripper.width), 0.0]))
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "hand.state", 2,
            lambda c, o: o.SetFromVector(c.get_discrete_state(self._state).get_value()),
            prerequisites_of_calc={self.xd_ticket()})

    def _update(self, context, discrete_state) -> None:
        prev = context.get_discrete_state(self._state).get_value()
        width = float(self._gripper.width)
        busy = self._pending is not None and not self._pending.wait(0)
        if self._target.HasValue(context) and not busy:
            target = float(self._target.Eval(context)[0])
            cmd = None if self._last_target == target else hand_command(target, width)
            if cmd is not None:
                if cmd.kind == "move":
                    self._pending = self._gripper.move_async(cmd.width_m, self._speed)
                else:
                    # Stop on whatever is between the fingers: epsilon_outer spans the stroke.
                    self._pending = self._gripper.grasp_async(cmd.width_m, self._speed, self._force,
                                                              epsilon_inner=0.005,
                                                              epsilon_outer=HAND_MAX_WIDTH_M)
            self._last_target = target
        discrete_state.get_mutable_vector(self._state).SetFromVector(
            [width, (width - prev[0]) / self._period])
