"""GraspSelectorSystem: the planner's decision + the fused cloud -> grasps on the chosen dish."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.perception import PointCloud
from pydrake.systems.framework import LeafSystem

from ttp_drake.manipulation.grasp_selector import GraspSelector, select_grasp
from ttp_drake.perception.fusion import Cloud
from ttp_drake.perception.observation import Perceived
from ttp_drake.scene import motions
from ttp_drake.task.policy import Decision
from ttp_drake.task.state import Action
from ttp_drake.task.tokens import Tokens


def _toggle() -> Decision:
    """A decision with no dish: the input's default, for which there is no grasp."""
    t = Tokens.build([], 0)
    return Decision(Action("toggle", "door"), t, 0, t.pickable.astype(float))


class GraspSelectorSystem(LeafSystem):
    """Grasps on the dish the planner's decision picks, from the fused cloud perception
    segmented it in (`manipulation.grasp_selector.select_grasp`: antipodal candidates on the
    dish's points, the category pinches if none pass; IK and collision filters; the most
    top-down of the 5 best first). A toggle (door, rack) has none: the output is then [].

    ``point_cloud`` is PointCloudFusion's output of that name (a Drake PointCloud: the same
    points, in the same order, as its ``cloud``, which each `Detection.indices` index);
    ``observation`` the Tokenizer's (the `Perceived` the decision was made on, unmasked);
    ``decision`` the TtpPlanner's; ``dishwasher.state`` the door's and racks' joints (the
    first three: door rad, top rack m, bottom rack m); ``panda.position_measured`` the arm's
    joints (the IK seed). Computed when ``grasps`` is evaluated, and cached until an input
    changes: once per decision.

    .. pydrake_system::

        name: GraspSelectorSystem
        input_ports:
        - point_cloud
        - observation
        - decision
        - dishwasher.state
        - panda.position_measured
        output_ports:
        - grasps
    """

    def __init__(self, model: motions.ArmModel | None = None, selector: GraspSelector | None = None):
        LeafSystem.__init__(self)
        self.set_name("GraspSelectorSystem")
        self._model = model or motions.arm_model()
        self.selector = selector or GraspSelector(self._model)
        self._cloud = self.DeclareAbstractInputPort("point_cloud", AbstractValue.Make(PointCloud(0)))
        self._observation = self.DeclareAbstractInputPort("observation",
                                                          AbstractValue.Make(Perceived(None, [])))
        self._decision = self.DeclareAbstractInputPort("decision", AbstractValue.Make(_toggle()))
        self._dishwasher = self.DeclareVectorInputPort("dishwasher.state", 6)  # positions, velocities
        self._q = self.DeclareVectorInputPort("panda.position_measured", 7)
        self.calls = 0
        self.DeclareAbstractOutputPort(
            "grasps", lambda: AbstractValue.Make([]), self._calc,
            prerequisites_of_calc={p.ticket() for p in (self._cloud, self._observation, self._decision,
                                                        self._dishwasher, self._q)})

    def _calc(self, context, output) -> None:
        action = self._decision.Eval(context).action
        if action.kind == "toggle":
            output.set_value([])
            return
        self.calls += 1
        pc = self._cloud.Eval(context)
        n = pc.size()
        cloud = Cloud(np.asarray(pc.xyzs(), float).T, np.zeros((n, 3)), np.zeros(n, np.int8))
        rack = action.rack if action.kind == "place" else None
        output.set_value(select_grasp(self._model, self._observation.Eval(context), int(action.target),
                                      cloud, self._q.Eval(context), self._dishwasher.Eval(context), rack,
                                      self.selector))
