"""The hardware scenario's settings (`driver:` of a scenario with `hardware: true`).

Dataclasses loaded with `yaml_load_typed` as part of `ttp_drake.scenario.Scenario`; this
module imports neither franky nor pyrealsense2, so every scenario loads without them.
"""

# No `from __future__ import annotations`: yaml_load_typed reads the real field types.

import math
from dataclasses import dataclass, field

from ttp_drake.errors import field_error
from ttp_drake.scene import panda
from ttp_drake.task import layout


@dataclass
class Box:
    """An axis-aligned box in the world frame (m)."""

    name: str = ""
    min_m: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    max_m: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])

    def contains(self, p) -> bool:
        return all(lo <= x <= hi for lo, x, hi in zip(self.min_m, p, self.max_m))


def default_workspace() -> Box:
    """Around the robot's base, as far as the arm reaches (0.855 m from the shoulder, and the
    hand), and nothing below the bottom rack's floor (world frame, from the layout)."""
    bx, by, bz = layout.ROBOT_BASE_XYZ_M
    reach = 1.05
    return Box("workspace", [bx - reach, by - reach, layout.rack("bottom").floor_z_m - 0.03],
               [bx + reach, by + reach, bz + 1.25])


def default_keep_out() -> list[Box]:
    """The counter's body below its top, and the dishwasher's cabinet below its bottom rack."""
    c, dw = layout.COUNTER, layout.DISHWASHER
    return [
        Box("counter", [c.x_min, c.y_min, 0.0], [c.x_max, c.y_max, layout.COUNTER_TOP_Z_M - 0.01]),
        Box("dishwasher_base", [dw.front_x_m, -dw.width_m / 2, 0.0],
            [dw.front_x_m + dw.depth_m, dw.width_m / 2, layout.rack("bottom").floor_z_m - 0.02]),
    ]


@dataclass
class SafetySettings:
    """The envelope every target must be inside before it is sent (`hardware.envelope`)."""

    # kept clear of each end of every joint's range: the planner's own margin by default
    position_margin_rad: float = panda.JOINT_MARGIN_RAD
    dynamics_margin: float = 0.1  # fraction of each velocity/acceleration/jerk limit never used
    workspace: Box = field(default_factory=default_workspace)
    keep_out: list[Box] = field(default_factory=default_keep_out)
    tracking_error_rad: float = 0.15  # measured vs target, any joint: the arm is stopped
    fault_timeout_s: float = 0.05  # no new robot state for this long: the connection is lost
    watchdog_s: float = 0.5  # the diagram not ticking the arm driver for this long: stop motion
    # franky's collision behaviour (libfranka's reflexes): contact torques and forces
    collision_torque_Nm: list[float] = field(default_factory=lambda: [20.0] * 7)
    collision_force_N: list[float] = field(default_factory=lambda: [30.0] * 6)


@dataclass
class MotionFactors:
    """franky's relative dynamics factor per kind of motion, multiplied by the global one
    (`driver.relative_dynamics_factor`)."""

    stream: float = 1.0  # the controller's targets
    stop: float = 1.0  # the stop motion after a fault
    home: float = 0.5  # `hardware check --move-home`


def validate_driver(d, where: str) -> None:
    """Checks the fields this module adds to `driver:`; UserError naming the first bad one."""
    from ttp_drake.hardware.limits import ROBOTS

    if d.robot not in ROBOTS:
        raise field_error(where, "driver.robot", d.robot, f"must be one of {', '.join(ROBOTS)}")
    if d.interface not in ("franky", "lcm"):
        raise field_error(where, "driver.interface", d.interface, "must be franky or lcm")
    s = d.safety
    for key, lo, hi in (("position_margin_rad", 0.0, 0.3), ("dynamics_margin", 0.0, 0.9),
                        ("tracking_error_rad", 1e-3, 1.0), ("fault_timeout_s", 0.002, 1.0),
                        ("watchdog_s", 0.01, 10.0)):
        v = getattr(s, key)
        if not (math.isfinite(v) and lo <= v <= hi):
            raise field_error(where, f"driver.safety.{key}", v, f"must be in [{lo}, {hi}]")
    for key, n in (("collision_torque_Nm", 7), ("collision_force_N", 6)):
        v = getattr(s, key)
        if len(v) != n or not all(math.isfinite(x) and x > 0 for x in v):
            raise field_error(where, f"driver.safety.{key}", v, f"needs {n} positive values")
    for i, b in enumerate([s.workspace] + list(s.keep_out)):
        key = "driver.safety.workspace" if i == 0 else f"driver.safety.keep_out[{i - 1}]"
        if len(b.min_m) != 3 or len(b.max_m) != 3 or any(lo >= hi for lo, hi in zip(b.min_m, b.max_m)):
            raise field_error(where, key, {"min_m": b.min_m, "max_m": b.max_m},
                              "needs 3 values each with min_m < max_m")
    for key in ("stream", "stop", "home"):
        v = getattr(d.motion_factors, key)
        if not 0.0 < v <= 1.0:
            raise field_error(where, f"driver.motion_factors.{key}", v, "must be in (0, 1]")
