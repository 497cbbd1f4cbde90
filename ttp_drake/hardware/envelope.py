"""The safety envelope: what a joint target must satisfy before it is sent to the arm.

Checked on every target, before it leaves the process: the joint ranges of the scenario's
robot model less a margin; the velocity the stream of targets asks for (finite differences
over a few periods) within the model's limits less a margin; and, on the forward kinematics
of the target, the elbow, wrist, hand and TCP inside the workspace box and outside every
keep-out box (world frame). The measured state is checked too: a joint faster than its
limit, or further from its target than the tracking bound, stops the arm. Acceleration and
jerk are franky's to keep: its motion generator plans within the model's limits less the
margin (`franka.configure` sets them). Every refusal is an `EnvelopeError` naming the joint
or the point and the value.
"""

from __future__ import annotations

import numpy as np

from ttp_drake.hardware.config import SafetySettings
from ttp_drake.hardware.limits import RobotLimits
from ttp_drake.hardware.stopping import FrankaError

# Points of the arm checked against the boxes (the hand's TCP is between the fingertips).
CHECKED_FRAMES = ("panda_link4", "panda_link6", "panda_hand", "panda_hand_tcp")
RATE_WINDOW = 5  # periods over which a target velocity is measured


class EnvelopeError(FrankaError):
    """A target or a measured state outside the safety envelope (never sent; the arm stops)."""


class SafetyEnvelope:
    def __init__(self, limits: RobotLimits, settings: SafetySettings, period_s: float,
                 dynamics_factor: float = 1.0):
        """`dynamics_factor`: of the limits, what franky is allowed to use while streaming
        (the global relative dynamics factor times the stream's); a stream asking for more
        than that would leave the arm behind its plan."""
        from ttp_drake.scene import motions

        self.limits, self.settings, self.period_s = limits, settings, period_s
        q_min, q_max, v, a, j = limits.arrays()
        m = settings.position_margin_rad
        self.q_lo, self.q_hi = q_min + m, q_max - m
        keep = 1.0 - settings.dynamics_margin
        self.v_max, self.a_max, self.j_max = keep * v, keep * a, keep * j
        self.dynamics_factor = dynamics_factor
        self.v_stream = dynamics_factor * self.v_max
        # FR3 and Panda share their kinematics: one model for both
        self._model = motions.arm_model()
        self._frames = [self._model.plant.GetFrameByName(n) for n in CHECKED_FRAMES]
        self._history: list[tuple[np.ndarray, float | None]] = []  # the last targets (for rates)

    def reset(self, q_measured=None, t_s: float | None = None) -> None:
        """Start the stream's history again (from where the arm is measured, if given)."""
        self._history = [] if q_measured is None else [(np.asarray(q_measured, float), t_s)]

    def last_target(self) -> np.ndarray | None:
        return self._history[-1][0] if self._history else None

    def points_W(self, q: np.ndarray) -> dict[str, np.ndarray]:
        self._model.plant.SetPositions(self._model.context, self._model.arm, q)
        return {f.name(): f.CalcPoseInWorld(self._model.context).translation() for f in self._frames}

    def check_position(self, q) -> np.ndarray:
        """The target as a (7,) array if inside the joint ranges, the workspace and outside
        every keep-out box; EnvelopeError otherwise."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (7,) or not np.all(np.isfinite(q)):
            raise EnvelopeError(f"panda.position: expected 7 finite joint targets, got {q.tolist()}")
        for i in range(7):
            if not self.q_lo[i] <= q[i] <= self.q_hi[i]:
                raise EnvelopeError(
                    f"joint {i + 1} target {q[i]:.4f} rad is outside [{self.q_lo[i]:.4f}, "
                    f"{self.q_hi[i]:.4f}] ({self.limits.name} range less "
                    f"{self.settings.position_margin_rad} rad)")
        ws = self.settings.workspace
        for name, p in self.points_W(q).items():
            xyz = ", ".join(f"{x:+.3f}" for x in p)
            if not ws.contains(p):
                lo, hi = ([round(x, 3) for x in b] for b in (ws.min_m, ws.max_m))
                raise EnvelopeError(f"{name} at ({xyz}) m would leave the workspace box {lo}..{hi}")
            for box in self.settings.keep_out:
                if box.contains(p):
                    raise EnvelopeError(f"{name} at ({xyz}) m would enter keep-out box {box.name!r}")
        return q

    def check_reach(self, q: np.ndarray) -> None:
        """Where a velocity command takes the arm if nothing follows it: inside the model's
        joint ranges (the margin is the targets'; this is the stops')."""
        q_min, q_max = np.asarray(self.limits.q_min), np.asarray(self.limits.q_max)
        out = np.flatnonzero((q < q_min) | (q > q_max))
        if out.size:
            i = int(out[0])
            raise EnvelopeError(f"joint {i + 1} would reach {q[i]:.4f} rad, outside [{q_min[i]:.4f}, "
                                f"{q_max[i]:.4f}] ({self.limits.name} range), if the stream stopped now")

    def check_rates(self, q: np.ndarray, t_s: float | None = None) -> None:
        """The velocity the stream asks for with `q` as its next target at time `t_s` (the
        diagram's; None: one period after the last), over the last `RATE_WINDOW` targets (a
        new plan starts where the arm was measured, a step of the tracking error from the
        last target: not a velocity the plan asks for)."""
        if not self._history:
            return
        k = len(self._history[-RATE_WINDOW:])
        q_k, t_k = self._history[-k]
        dt = k * self.period_s if t_s is None or t_k is None else max(t_s - t_k, self.period_s)
        v = (q - q_k) / dt
        i = int(np.argmax(np.abs(v) / self.v_stream))
        if abs(v[i]) > self.v_stream[i]:
            raise EnvelopeError(
                f"joint {i + 1} target velocity {v[i]:+.3f} rad/s exceeds {self.v_stream[i]:.3f} rad/s "
                f"({self.limits.name} limit less margin, times dynamics factor {self.dynamics_factor:g}): "
                "raise driver.relative_dynamics_factor or slow the plan down")

    def accept(self, q, t_s: float | None = None) -> np.ndarray:
        """`check_position` and `check_rates`; the target joins the history once accepted."""
        q = self.check_position(q)
        self.check_rates(q, t_s)
        self._history = self._history[-RATE_WINDOW + 1:] + [(q, t_s)]
        return q

    def check_measured(self, q: np.ndarray, v: np.ndarray, target: np.ndarray | None) -> None:
        """The measured state: every joint slower than the model's limit (the margin is kept
        by what franky commands; a joint's servo may overshoot that a little), near the plan's
        target."""
        v_limit = np.asarray(self.limits.v_max)
        i = int(np.argmax(np.abs(v) / v_limit))
        if abs(v[i]) > v_limit[i]:
            raise EnvelopeError(f"joint {i + 1} measured velocity {v[i]:+.3f} rad/s exceeds "
                                f"{v_limit[i]:.3f} rad/s ({self.limits.name} limit)")
        if target is not None:
            e = np.abs(np.asarray(q) - target)
            i = int(np.argmax(e))
            if e[i] > self.settings.tracking_error_rad:
                raise EnvelopeError(f"joint {i + 1} is {e[i]:.3f} rad from its target (tracking bound "
                                    f"{self.settings.tracking_error_rad} rad)")
