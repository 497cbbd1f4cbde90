"""PlanPlayer: plays the current primitive's joint plan into the station's commands."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer
from pydrake.trajectories import PiecewisePolynomial

from ttp_drake.scene import motions


@dataclass
class Plan:
    """The waypoints of one primitive, what it is for (reported), and the trajectory through
    them that is played (`motions.trajectory`, made once per plan)."""

    waypoints: list[motions.Waypoint] = field(default_factory=list)
    label: str = "hold"
    trajectory: PiecewisePolynomial = field(init=False, repr=False)

    def __post_init__(self):
        self.trajectory = motions.trajectory(self.waypoints)


def command_lead_s(station) -> float:
    """How early a plan is played into `station`: its arm driver's `command_lead_s` (the
    franky driver's stream), 0 for the simulated station and the LCM driver."""
    if station.HasSubsystemNamed("franka_arm_driver"):
        return float(station.GetSubsystemByName("franka_arm_driver").command_lead_s)
    return 0.0


def hold(q: np.ndarray, width_m: float, t_s: float, label: str = "hold") -> Plan:
    return Plan([motions.Waypoint(t_s, np.asarray(q, float), width_m)], label)


class PlanPlayer(LeafSystem):
    """Plays the plan held in its state: outputs the arm's joint targets and the hand's width
    along it at the context's time (a Drake `PiecewisePolynomial` through its waypoints:
    rest-to-rest cubics or dense straight-line paths, see `ttp_drake.scene.motions.trajectory`);
    before and after the plan, its end points. Any
    plan: a pick and place, a door or rack stroke, a hold. The episode's driver puts a new plan
    into the state for every decision (`set_plan`), made by `ttp_drake.manipulation.primitives`
    from the decision, the grasp chosen on the perceived dish and the dishwasher's joints.
    Both outputs read one sample of the plan, cached per time and plan.

    `lead_s` plays the plan that much early: a station whose driver holds the arm to the
    target it was sent that long ago (the franky stream, `FrankaArmDriver.command_lead_s`)
    then has the arm where the plan says at the plan's own time (`command_lead_s(station)`).

    .. pydrake_system::

        name: PlanPlayer
        output_ports:
        - panda.position
        - hand.position
    """

    def __init__(self, q0, width0_m: float, lead_s: float = 0.0):
        LeafSystem.__init__(self)
        self.set_name("PlanPlayer")
        if not 0.0 <= lead_s < 1.0:
            raise ValueError(f"PlanPlayer lead_s must be in [0, 1) s, not {lead_s}")
        self.lead_s = float(lead_s)
        self._plan = self.DeclareAbstractState(AbstractValue.Make(hold(q0, width0_m, 0.0)))
        self._sample = self.DeclareCacheEntry(
            "plan sample (q, width_m)",
            ValueProducer(allocate=lambda: AbstractValue.Make((np.zeros(7), 0.0)), calc=self._calc_sample),
            {self.time_ticket(), self.abstract_state_ticket(self._plan)})
        self.DeclareVectorOutputPort("panda.position", 7, self._calc_q, {self._sample.ticket()})
        self.DeclareVectorOutputPort("hand.position", 1, self._calc_width, {self._sample.ticket()})

    def plan(self, context) -> Plan:
        return context.get_abstract_state(self._plan).get_value()

    def set_plan(self, context, plan: Plan) -> None:
        context.get_mutable_abstract_state(self._plan).set_value(plan)

    def _calc_sample(self, context, value: AbstractValue) -> None:
        value.set_value(motions.sample(self.plan(context).trajectory, context.get_time() + self.lead_s))

    def _calc_q(self, context, output: BasicVector) -> None:
        output.SetFromVector(self._sample.Eval(context)[0])

    def _calc_width(self, context, output: BasicVector) -> None:
        output.SetFromVector([self._sample.Eval(context)[1]])
