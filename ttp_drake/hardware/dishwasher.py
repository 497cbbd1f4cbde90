"""The hardware dishwasher's state, from the planner's own book-keeping.

The real dishwasher has no joint sensors, so `dishwasher.state` (door hinge rad, top rack
m, bottom rack m, then their rates) is what the executed primitives say they did: the
controller calls `record(context, door_open=..., ...)` after each door or rack primitive.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import LeafSystem

from ttp_drake.task import layout


def joint_positions(door_open: bool, top_out: bool, bottom_out: bool) -> np.ndarray:
    return np.array([layout.DISHWASHER.door_open_rad if door_open else 0.0,
                     layout.rack("top").travel_m if top_out else 0.0,
                     layout.rack("bottom").travel_m if bottom_out else 0.0])


class DishwasherBookkeeping(LeafSystem):
    """Holds the dishwasher's joints as the executed primitives left them.

    .. pydrake_system::

        name: DishwasherBookkeeping
        output_ports:
        - dishwasher.state
    """

    def __init__(self, q0=(0.0, 0.0, 0.0)):
        LeafSystem.__init__(self)
        self.set_name("dishwasher_bookkeeping")
        self._q = self.DeclareDiscreteState(np.concatenate([np.asarray(q0, float), np.zeros(3)]))
        self.DeclareStateOutputPort("dishwasher.state", self._q)

    def record(self, context, door_open: bool, top_out: bool, bottom_out: bool) -> None:
        """Set the state after a primitive; `context` is this system's context."""
        q = joint_positions(door_open, top_out, bottom_out)
        context.get_mutable_discrete_state(self._q).SetFromVector(np.concatenate([q, np.zeros(3)]))
