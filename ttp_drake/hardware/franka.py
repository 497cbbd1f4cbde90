"""Franka arm and hand drivers over franky (libfranka's network protocol).

The arm driver streams the controller's joint targets as joint velocities: each period it
sends a franky `JointVelocityMotion` (taking over the running one without a stop) whose
velocity is the stream's own (the difference of its last two targets) plus a correction of
the measured position towards the target, `STREAM_GAIN_PER_S` per second of it. Feedback on
the measured position makes the arm follow the plan whatever the joint controller's own lag;
the feed-forward makes it follow without falling behind. The position it is held to is the
target of `STREAM_PREVIEW_S` ago, so the velocity leads it: a plan's velocity steps (the
closed loop's dense straight-line paths are piecewise linear in joint space) are ramped into
from before, not only after, they come. The closed loop plays its plans that much early
(`command_lead_s`, `PlanPlayer(lead_s=...)`), so the arm is where a plan says at the plan's own
time (benchmarks/hardware_tracking.py measures the closed loop's own plans). A velocity
motion ends by itself (decelerating within the dynamics limits)
`STREAM_HOLD_S` after the last one was sent, so a stream that stops arriving stops the arm.
Before a target joins the stream, the safety envelope (`hardware.envelope`) checks it; a
target outside is never sent.

The driver keeps the diagram at the robot's time itself (it waits while the diagram is ahead
of the robot's clock, the wall clock before the stream starts; after a stall it goes on from
the time it is, never playing targets fast to catch up), so a hardware diagram never runs
faster than the robot, whatever the simulator's own pacing: on a real arm, real time; on
franky-sim starved of CPU, its slower clock.

Faults are found at every period (10 ms): an exception of the motion thread
(`poll_motion`), errors the robot reports, a robot state that stopped advancing (a frozen or
killed connection, `safety.fault_timeout_s`), a measured velocity or tracking error outside
the envelope. Each one stops the arm with franky's stop motion and raises a one-line
`FrankaError`; the time from the fault's detection to the arm at rest is kept
(`stop_s`), and for a lost connection how long the state had not advanced when it was found
(`detected_after_s`). A watchdog thread stops the arm when the diagram has not ticked the
driver for `safety.watchdog_s` (an exception elsewhere, Ctrl-C in a notebook); the next tick
resumes. `recover()` (`recover_from_errors`) is only called when asked.

The hand driver reads the gripper's width on a thread of its own, so a slow or dead hand
never blocks the diagram; it opens with `move` and closes with `grasp` at a force limit
(like the simulated hand, whose squeeze is set by the effort limit, not the position error).

Connecting is separate (`connect`), so tests hand the drivers a robot served on loopback by
franky-sim; a real robot's address comes from the scenario (Franka's usual 172.16.0.2).
"""

from __future__ import annotations

import threading
import time
import weakref
from dataclasses import dataclass

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from ttp_drake.hardware import stopping
from ttp_drake.hardware.config import MotionFactors, SafetySettings
from ttp_drake.hardware.envelope import SafetyEnvelope
from ttp_drake.hardware.limits import RobotLimits
from ttp_drake.hardware.reader import LatestReading
from ttp_drake.hardware.stopping import FrankaError, one_line

HAND_MAX_WIDTH_M = 0.08
STOP_TIMEOUT_S = 3.0  # the longest a stop motion is waited for
# The stream (see the module's docstring). Against franky-sim, the closed loop's plans at up to
# 1.5 rad/s: the measured joints within 0.074 rad of the plan with no preview, 0.019 with
# 15 ms, 0.010 with 30 ms (benchmarks/hardware_tracking.py). A gain of 20/s is a fifth of the
# stream's rate (100 Hz).
STREAM_GAIN_PER_S = 20.0
STREAM_PREVIEW_S = 0.03
STREAM_HOLD_S = 0.05  # a moving velocity command is kept this long (robot's clock) without a new one
STREAM_REST_RAD_S = 0.005  # slower than this the arm holds its velocity until the next target
REST_HOLD_S = 1.0  # (the watchdog stops it long before)
MAX_BEHIND_S = 0.05  # the diagram this far behind the robot's clock: pace from now on


def stream_velocity(stream: list[tuple[float, np.ndarray]], v_max: np.ndarray) -> np.ndarray:
    """The stream's velocity: the backward difference of its last two (time, target)s, within
    `v_max` (zero until there are two)."""
    if len(stream) < 2:
        return np.zeros(7)
    (t_a, q_a), (t_b, q_b) = stream[-2], stream[-1]
    return np.clip((q_b - q_a) / max(t_b - t_a, 1e-6), -v_max, v_max)


def preview_target(stream: list[tuple[float, np.ndarray]], t_s: float) -> np.ndarray:
    """The stream's target at time t_s (between two of its targets, linearly; its first one
    before it began)."""
    if t_s <= stream[0][0]:
        return stream[0][1]
    for (t_a, q_a), (t_b, q_b) in zip(stream, stream[1:]):
        if t_s <= t_b:
            return q_a + (t_s - t_a) / max(t_b - t_a, 1e-9) * (q_b - q_a)
    return stream[-1][1]


def velocity_command(stream: list[tuple[float, np.ndarray]], q_measured: np.ndarray, t_s: float,
                     v_max: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the velocity to send, the target it holds the arm to): the stream's velocity now plus
    a correction of the measured position towards the target of STREAM_PREVIEW_S ago."""
    q_ref = preview_target(stream, t_s - STREAM_PREVIEW_S)
    v = stream_velocity(stream, v_max) + STREAM_GAIN_PER_S * (q_ref - q_measured)
    return np.clip(v, -v_max, v_max), q_ref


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


def connect(hostname: str, realtime: bool = True, with_gripper: bool = True):
    """A connected (franky.Robot, franky.Gripper or None). `realtime=False` is for simulators
    and machines without a real-time kernel."""
    import franky

    try:
        cfg = franky.RealtimeConfig.Enforce if realtime else franky.RealtimeConfig.Ignore
        robot = franky.Robot(hostname, realtime_config=cfg)
        gripper = franky.Gripper(hostname) if with_gripper else None
    except Exception as e:  # franky raises its own network/command exception types
        raise FrankaError(f"cannot connect to the Franka at {hostname}: {one_line(e)}") from e
    return robot, gripper


def connect_gripper(hostname: str):
    """The Franka hand alone (franky.Gripper), e.g. beside an arm driven over LCM."""
    import franky

    try:
        return franky.Gripper(hostname)
    except Exception as e:
        raise FrankaError(f"cannot connect to the Franka hand at {hostname}: {one_line(e)}") from e


def configure(robot, limits: RobotLimits, safety: SafetySettings, relative_dynamics_factor: float) -> None:
    """franky's limits from the robot model's (less the margin; never above what franky
    allows), the global dynamics factor, and the collision reflexes' thresholds."""
    keep = 1.0 - safety.dynamics_margin
    _, _, v, a, j = limits.arrays()
    try:
        for lim, values in ((robot.joint_velocity_limit, v), (robot.joint_acceleration_limit, a),
                            (robot.joint_jerk_limit, j)):
            lim.set(np.minimum(keep * values, lim.max))
        robot.relative_dynamics_factor = relative_dynamics_factor
        robot.set_collision_behavior(safety.collision_torque_Nm, safety.collision_force_N)
    except Exception as e:
        raise FrankaError(f"cannot configure the Franka: {one_line(e)}") from e


def halt(robot, factor: float = 1.0) -> None:
    """Stop whatever motion franky runs (a joint position or a joint velocity one: its stop
    motion is of the same kind) and wait for it to end; errors are left to the caller's next
    command."""
    import franky

    for stop in (franky.JointVelocityStopMotion, franky.JointStopMotion):
        try:
            if not robot.is_in_control:
                return
            robot.move(stop(factor), asynchronous=True)
            robot.join_motion(STOP_TIMEOUT_S)
            return
        except franky.InvalidMotionTypeException:
            continue
        except Exception:
            return


def move_to(robot, envelope: SafetyEnvelope, q, factor: float) -> None:
    """One point-to-point joint motion (franky plans it within the limits), the target
    checked by the envelope first; blocks until the arm is there. Stopped on Ctrl-C."""
    import franky

    q = envelope.check_position(q)
    stopping.release(robot)  # a station streaming to it stops first
    try:
        halt(robot)  # (a stream of a station no longer there: franky keeps one kind of motion at a time)
        robot.move(franky.JointMotion(q.tolist(), relative_dynamics_factor=factor), asynchronous=True)
        while not robot.join_motion(0.05):
            pass
    except BaseException as e:
        halt(robot)
        raise FrankaError(f"the move to {np.round(q, 3).tolist()} failed: {one_line(e)}") from e


class FrankaArmDriver(LeafSystem):
    """Sends joint targets to a Franka arm and reports its measured state.

    With `robot=None` the driver is offline: the diagram can be built and drawn, and its
    first update raises.

    .. pydrake_system::

        name: FrankaArmDriver
        input_ports:
        - panda.position
        output_ports:
        - panda.position_measured
        - panda.velocity_estimated
        - panda.state_estimated
    """

    # The stream holds the arm to the target it was sent STREAM_PREVIEW_S ago: a plan played
    # that much early (`PlanPlayer(lead_s=...)`) is followed at its own time.
    command_lead_s = STREAM_PREVIEW_S

    def __init__(self, robot, envelope: SafetyEnvelope, period_s: float = 0.01,
                 factors: MotionFactors | None = None, q0=None):
        LeafSystem.__init__(self)
        self.set_name("franka_arm_driver")
        self._robot, self._envelope, self._period = robot, envelope, period_s
        self._factors = factors or MotionFactors()
        self._safety = envelope.settings
        self._lock = threading.RLock()
        self._sent: np.ndarray | None = None  # the last target streamed (None: no stream yet)
        self._stream: list[tuple[float, np.ndarray]] = []  # (diagram time, target), the last ones
        self._target_now: np.ndarray | None = None
        self._cause: str | None = None  # why the arm was stopped (it stays stopped)
        self._connection_lost = False
        self._paused = False
        self._closed = False
        self._watchdog_thread: threading.Thread | None = None
        self._last_tick = time.monotonic()
        self._anchor: tuple[float, float, bool] | None = None  # (clock, diagram time, robot's clock)
        self._robot_time: float | None = None
        self._robot_time_seen = time.monotonic()
        self.stop_s: float | None = None  # how long the last stop motion took (reported)
        # a lost connection: how long the robot's state had not advanced when it was found
        self.detected_after_s: float | None = None
        self._target = self.DeclareVectorInputPort("panda.position", 7)
        if robot is not None:
            q0 = np.asarray(robot.current_joint_state.position, dtype=float)
        self._state = self.DeclareDiscreteState(np.concatenate([np.asarray(q0, float), np.zeros(7)]))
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
        if robot is not None:
            stopping.register(self)
            self._watchdog_thread = threading.Thread(target=self._watchdog, name="franka-arm-watchdog",
                                                     daemon=True)
            self._watchdog_thread.start()

    @property
    def robot(self):
        return self._robot

    @property
    def cause(self) -> str | None:
        """Why the arm was stopped, or None while it runs."""
        return self._cause

    def _xv(self, context) -> np.ndarray:
        return context.get_discrete_state(self._state).get_value()

    # --- the diagram's tick ---

    def _update(self, context, discrete_state) -> None:
        if self._robot is None:
            raise FrankaError("the hardware station was built offline (not connected to a robot)")
        self._pace(context.get_time())
        with self._lock:
            self._last_tick = time.monotonic()
            if self._cause is not None:
                raise FrankaError(f"the arm was stopped: {self._cause}")
            try:
                q, v = self._measure()
                self._envelope.check_measured(q, v, self._target_now)
                if self._target.HasValue(context):
                    self._send(self._target.Eval(context), q, context.get_time())
            except FrankaError as e:  # the envelope's refusals too
                self.stop(str(e))
                raise
            except Exception as e:  # franky's network, control and command exceptions
                if self.detected_after_s is None:
                    self.detected_after_s = time.monotonic() - self._robot_time_seen
                self.stop(one_line(e))
                raise FrankaError(f"the Franka failed: {one_line(e)}") from e
        discrete_state.get_mutable_vector(self._state).SetFromVector(np.concatenate([q, v]))

    def _pace(self, t_s: float) -> None:
        """Keep the diagram at the robot's time, whatever the simulator's pacing: wait while
        the diagram's time is ahead of the robot's clock (the wall clock until the stream
        runs, when the state is read on request); after a stall (perception, planning, a
        debugger) start again from now instead of catching up by playing the plan fast."""
        streaming = self._sent is not None and not self._paused

        def clock() -> float:
            return self._robot.state.time.to_sec() if streaming else time.monotonic()

        now = clock()
        if (self._anchor is None or self._anchor[2] != streaming
                or now - (self._anchor[0] + t_s - self._anchor[1]) > MAX_BEHIND_S):
            self._anchor = (now, t_s, streaming)
            return
        # A clock that stopped (a frozen robot) is _measure's to report: wait no longer.
        give_up = time.monotonic() + self._safety.fault_timeout_s
        while (ahead := self._anchor[0] + (t_s - self._anchor[1]) - now) > 0 and time.monotonic() < give_up:
            time.sleep(ahead if not streaming else min(ahead, 0.001))
            now = clock()

    def diagram_time(self, robot_time_s: float, default_s: float | None = None) -> float | None:
        """The diagram's time that the robot's clock reading stands for while the stream runs
        (the stream is played on the robot's clock: a tick late by less than the preview
        still finds its target in the stream); `default_s` before."""
        if self._anchor is None or not self._anchor[2]:
            return default_s
        return self._anchor[1] + robot_time_s - self._anchor[0]

    def _measure(self) -> tuple[np.ndarray, np.ndarray]:
        """The robot's state; FrankaError on a motion error, a robot error or a stale state."""
        if self._sent is not None:
            self._robot.poll_motion()  # raises what the motion thread raised
        st = self._robot.state
        t = st.time.to_sec()
        now = time.monotonic()
        if t != self._robot_time:
            self._robot_time, self._robot_time_seen = t, now
        elif self._sent is not None and now - self._robot_time_seen > self._safety.fault_timeout_s:
            self._connection_lost = True
            self.detected_after_s = now - self._robot_time_seen
            raise FrankaError(f"no robot state for {1000 * (now - self._robot_time_seen):.0f} ms: "
                              "the connection to the Franka is lost")
        if self._robot.has_errors:
            raise FrankaError(f"the Franka reports errors: {st.current_errors}")
        return np.asarray(st.q, float).copy(), np.asarray(st.dq, float).copy()

    def _send(self, target, q_measured: np.ndarray, t_s: float) -> None:
        import franky

        if self._sent is None or self._paused:
            # The stream starts where the arm is: a first target further away than the tracking
            # bound is no plan to follow.
            gap = np.abs(np.asarray(target, float).reshape(-1)[:7] - q_measured)
            if gap.shape == (7,) and np.max(gap) > self._safety.tracking_error_rad:
                i = int(np.argmax(gap))
                raise FrankaError(f"the first target is {gap[i]:.3f} rad from joint {i + 1}'s measured "
                                  "position: a stream starts where the arm is (move it to the start "
                                  "first, e.g. `ttp-drake hardware check --move-home`)")
            self._envelope.reset()
            self._stream = []
        q = self._envelope.accept(target, t_s)
        self._stream = [x for x in self._stream if x[0] >= t_s - 2 * STREAM_PREVIEW_S] + [(t_s, q)]
        t_play = self.diagram_time(self._robot_time, t_s)
        v, self._target_now = velocity_command(self._stream, q_measured, t_play, self._envelope.v_stream)
        hold_s = REST_HOLD_S if float(np.max(np.abs(v))) < STREAM_REST_RAD_S else STREAM_HOLD_S
        # where the arm would be if no other command came: never past a joint's stop
        self._envelope.check_reach(q_measured + v * hold_s)
        self._robot.move(franky.JointVelocityMotion(v, franky.Duration(int(round(1000 * hold_s))),
                                                    self._factors.stream), asynchronous=True)
        self._sent, self._paused = q, False

    # --- stopping ---

    def stop(self, cause: str) -> None:
        """Stop the arm with franky's stop motion (within the dynamics limits) and remember
        why; the driver stays stopped. With the connection lost, the robot stops itself."""
        import franky

        with self._lock:
            if self._cause is not None or self._robot is None:
                return
            self._cause = cause
            if self._sent is None or self._connection_lost:
                return
            t0 = time.monotonic()
            try:
                if not self._robot.has_errors:  # with errors, the robot's reflex stopped it
                    self._robot.move(franky.JointVelocityStopMotion(self._factors.stop), asynchronous=True)
                    self._robot.join_motion(STOP_TIMEOUT_S)
            except Exception:  # stopping anyway; the cause is what the user needs
                pass
            self.stop_s = time.monotonic() - t0
            stopping.unregister(self)

    def close(self) -> None:
        """End the watchdog and wait for franky's motion thread (at exit)."""
        self._closed = True
        if self._watchdog_thread is not None and self._watchdog_thread is not threading.current_thread():
            self._watchdog_thread.join(1.0)
        try:
            self._robot.join_motion(1.0)
        except Exception:  # the motion's error was reported when it stopped the arm
            pass

    def recover(self) -> bool:
        """franky's `recover_from_errors` (only when asked: the user has seen the cause)."""
        with self._lock:
            ok = bool(self._robot.recover_from_errors())
            if ok:
                self._cause, self._sent, self._connection_lost = None, None, False
                stopping.register(self)
            return ok

    def _pause(self) -> None:
        import franky

        with self._lock:
            if self._cause is None and self._sent is not None and not self._paused:
                try:
                    self._robot.move(franky.JointVelocityStopMotion(self._factors.stop), asynchronous=True)
                except Exception as e:
                    self.stop(f"stop motion failed: {one_line(e)}")
                self._paused = True

    def _watchdog(self) -> None:
        """Stops the arm when the diagram stops ticking the driver; ends with the driver."""
        me = weakref.ref(self)
        while True:
            time.sleep(self._period)
            d = me()
            if d is None or d._cause is not None or d._closed:
                return
            if time.monotonic() - d._last_tick > d._safety.watchdog_s:
                d._pause()
            del d


class FrankaHandDriver(LeafSystem):
    """Drives the Franka hand to a width: opens with a move, closes with a force-limited grasp.

    ``hand.state`` is [width, d width / dt], as the simulated station's. The width is read on
    a thread of its own; a width older than `timeout_s` (or a failed read) stops the arms and
    raises.

    .. pydrake_system::

        name: FrankaHandDriver
        input_ports:
        - hand.position
        output_ports:
        - hand.state
    """

    def __init__(self, gripper, period_s: float = 0.05, speed_m_s: float = 0.05, force_N: float = 40.0,
                 width0_m: float = HAND_MAX_WIDTH_M, timeout_s: float = 0.5):
        LeafSystem.__init__(self)
        self.set_name("franka_hand_driver")
        self._gripper, self._speed, self._force = gripper, speed_m_s, force_N
        self._period, self._timeout = period_s, timeout_s
        self._pending = None
        self._last_target: float | None = None
        self._width: LatestReading | None = None
        self._target = self.DeclareVectorInputPort("hand.position", BasicVector(1))
        w0 = float(gripper.width) if gripper is not None else width0_m
        self._state = self.DeclareDiscreteState(np.array([w0, 0.0]))
        self.DeclarePeriodicDiscreteUpdateEvent(period_s, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "hand.state", 2,
            lambda c, o: o.SetFromVector(c.get_discrete_state(self._state).get_value()),
            prerequisites_of_calc={self.xd_ticket()})
        if gripper is not None:
            def read() -> float:
                time.sleep(period_s / 2)
                return float(gripper.width)

            self._width = LatestReading(read, period_s / 2, "franka-hand-reader", w0)
            weakref.finalize(self, self._width.stop)

    def _fault(self, cause: str) -> None:
        stopping.stop_all(cause)
        raise FrankaError(cause)

    def _update(self, context, discrete_state) -> None:
        if self._gripper is None:
            raise FrankaError("the hardware station was built offline (not connected to a hand)")
        if self._width.error is not None:
            self._fault(f"the Franka hand failed: {self._width.error}")
        age = time.monotonic() - self._width.at
        if age > self._timeout:
            self._fault(f"no hand state for {1000 * age:.0f} ms: the connection to the hand is lost")
        prev = context.get_discrete_state(self._state).get_value()
        width = self._width.value
        try:
            busy = self._pending is not None and not self._pending.wait(0)
            if self._target.HasValue(context) and not busy:
                target = float(self._target.Eval(context)[0])
                cmd = None if self._last_target == target else hand_command(target, width)
                if cmd is not None:
                    if cmd.kind == "move":
                        self._pending = self._gripper.move_async(cmd.width_m, self._speed)
                    else:
                        # Stop on whatever is between the fingers: epsilon_outer spans the stroke.
                        self._pending = self._gripper.grasp_async(
                            cmd.width_m, self._speed, self._force, epsilon_inner=0.005,
                            epsilon_outer=HAND_MAX_WIDTH_M)
                self._last_target = target
        except Exception as e:
            self._fault(f"the Franka hand failed: {one_line(e)}")
        discrete_state.get_mutable_vector(self._state).SetFromVector(
            [width, (width - prev[0]) / self._period])
