"""A primitive's plan built as named keyframes, each reached a set time after the one before.

As in RussTedrake/manipulation's `pick.py` (`times["pick"] = times["prepick"] + 1.0`), a
primitive names the poses that matter (the pre-grasp, the pinch, the release) and how long
each move between them takes; the moves are holds (the arm still, the fingers to a width),
straight hand lines (dense IK paths, `motions.straight_line`), paths timed on their own and
free joint moves. The waypoint that reaches a keyframe carries its name
(`motions.Waypoint.keyframe`): the closed loop finds the release and the pinch in the plan it
plays (`motions.keyframe`), after any `motions.retime`, instead of inferring them from the
fingers' widths.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from pydrake.math import RigidTransform

from ttp_drake.scene import motions

# The keyframes the closed loop looks for in a plan: where the fingers have closed on what
# the primitive grips, and where a held dish has arrived at its release pose.
PINCH = "pinch"
RELEASE = "release"


class CannotExecute(RuntimeError):
    """The arm cannot carry out this action (unreachable, or a motion not built)."""


class Keyframes:
    """The waypoints of a plan under construction, from (q, width_m) at t0_s (keyframe `name`)."""

    def __init__(self, q, width_m: float, t0_s: float, name: str = "start"):
        self.waypoints = [motions.Waypoint(t0_s, np.asarray(q, float), width_m, keyframe=name)]

    @classmethod
    def after(cls, waypoints: list[motions.Waypoint]) -> Keyframes:
        """A plan that goes on from (a copy of) these waypoints."""
        k = cls.__new__(cls)
        k.waypoints = list(waypoints)
        return k

    @property
    def t_s(self) -> float:
        """When the plan so far ends."""
        return self.waypoints[-1].t_s

    @property
    def q(self) -> np.ndarray:
        return self.waypoints[-1].q

    def reach(self, name: str, waypoints: list[motions.Waypoint]) -> Keyframes:
        """Append timed waypoints, the last of which reaches keyframe `name`."""
        if waypoints:
            self.waypoints += [*waypoints[:-1], replace(waypoints[-1], keyframe=name)]
        return self

    def hold(self, name: str, duration_s: float, width_m: float | None = None) -> Keyframes:
        """The arm still for duration_s while the fingers go to width_m (stay, if None)."""
        width = self.waypoints[-1].width_m if width_m is None else width_m
        return self.reach(name, [motions.Waypoint(self.t_s + duration_s, self.q, width)])

    def then(self, name: str, path: list[motions.Waypoint]) -> Keyframes:
        """Append a path timed from the plan's end (t = 0 there, where it starts from)."""
        return self.reach(name, [replace(w, t_s=w.t_s + self.t_s) for w in path])

    def line(self, name: str, model, X_from: RigidTransform, X_to: RigidTransform, duration_s: float,
             width_m: float, what: str, start_s: float = 0.0) -> Keyframes:
        """The hand along a straight line from X_from to X_to over duration_s (its time law from
        `start_s` after the plan's end: the first point is then reached that much later), on
        the IK branch of the plan's last posture. Raises `CannotExecute` saying `what` when
        the arm cannot follow the line."""
        t0 = self.t_s + start_s
        try:
            path = motions.straight_line(model, X_from, X_to, self.q, t0, t0 + duration_s, width_m)[1:]
        except motions.IkFailed as e:
            raise CannotExecute(f"{what}: {e}") from None
        return self.reach(name, path)
