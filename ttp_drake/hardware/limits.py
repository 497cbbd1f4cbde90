"""Joint limits of the two Franka arms, from Franka's published specifications (the libfranka
documentation's "Robot and interface specifications", one table per robot).

The Panda (libfranka < 0.10) and the Franka Research 3 (libfranka >= 0.10) share their
kinematics (the same DH parameters) but not their limits: the FR3's joint 6, for one,
starts at 0.5445 rad where the Panda's starts at -0.0175 rad, and its joints are faster but
accelerate less. The scenario says which arm is there (`driver.robot: panda | fr3`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ttp_drake.scene import panda


@dataclass(frozen=True)
class RobotLimits:
    name: str
    q_min: tuple[float, ...]  # rad
    q_max: tuple[float, ...]
    v_max: tuple[float, ...]  # rad/s
    a_max: tuple[float, ...]  # rad/s^2
    j_max: tuple[float, ...]  # rad/s^3
    tau_max: tuple[float, ...]  # N m

    def arrays(self) -> tuple[np.ndarray, ...]:
        return tuple(np.asarray(x, float) for x in
                     (self.q_min, self.q_max, self.v_max, self.a_max, self.j_max))


PANDA = RobotLimits(
    "panda",
    q_min=panda.Q_MIN,  # the simulated Panda's and the planner's
    q_max=panda.Q_MAX,
    v_max=panda.V_MAX,
    a_max=(15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0),
    j_max=(7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0),
    tau_max=(87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0),
)

FR3 = RobotLimits(
    "fr3",
    q_min=(-2.7437, -1.7837, -2.9007, -3.0421, -2.8065, 0.5445, -3.0159),
    q_max=(2.7437, 1.7837, 2.9007, -0.1518, 2.8065, 4.5169, 3.0159),
    v_max=(2.62, 2.62, 2.62, 2.62, 5.26, 4.18, 5.26),
    a_max=(10.0,) * 7,
    j_max=(5000.0,) * 7,
    tau_max=(87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0),
)

ROBOTS: dict[str, RobotLimits] = {r.name: r for r in (PANDA, FR3)}


def robot_limits(name: str) -> RobotLimits:
    try:
        return ROBOTS[name]
    except KeyError:
        raise ValueError(f"unknown robot {name!r}; known: {', '.join(ROBOTS)}") from None
