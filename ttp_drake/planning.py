"""MakePlanningDiagram: the station's cameras -> perception -> the TTP planner's decision.

The perception-to-decision half of the diagram in docs/design.md §1: station (sim or,
later, hardware) -> PointCloudFusion -> ObjectSegmenter -> Tokenizer -> TtpPlanner. The
planner's ``decision`` output and the decision ``timestep`` input are exported, the arm's
commands left as inputs. `ttp_drake.closed_loop.MakeClosedLoopDiagram` is the same diagram with
grasp selection and the arm's controller closing the loop.
"""

from __future__ import annotations

from dataclasses import dataclass

from pydrake.systems.framework import Diagram, DiagramBuilder

from ttp_drake.perception.real2sim import Real2SimMaps
from ttp_drake.scenario import Scenario
from ttp_drake.station import MakeStation
from ttp_drake.systems.perception import PerceptionSystems, add_perception
from ttp_drake.systems.ttp_planner import TtpPlanner
from ttp_drake.task.policy import Policy, Prompt


@dataclass
class PlanningDiagram:
    diagram: Diagram
    station: Diagram
    perception: PerceptionSystems
    planner: TtpPlanner


def add_planner(builder: DiagramBuilder, station, scenario: Scenario, policy: Policy, prompt: Prompt
                ) -> tuple[PerceptionSystems, TtpPlanner]:
    """Adds perception and the planner after `station` (already in `builder`) and exports the
    decision ``timestep`` input and the ``decision`` and ``observation`` outputs."""
    maps = Real2SimMaps.load(scenario.perception.maps) if scenario.perception.maps else None
    perception = add_perception(builder, station, scenario.cameras, maps)
    planner = builder.AddSystem(TtpPlanner(policy, prompt))
    builder.Connect(perception.tokenizer.GetOutputPort("observation"), planner.GetInputPort("observation"))
    # One exported input feeds both: the tokens' timestep is the decision's index.
    timestep = builder.ExportInput(planner.GetInputPort("timestep"), "timestep")
    builder.ConnectInput(timestep, perception.tokenizer.GetInputPort("timestep"))
    builder.ExportInput(planner.GetInputPort("masked_dishes"), "masked_dishes")
    builder.ExportInput(planner.GetInputPort("placed_dishes"), "placed_dishes")
    builder.ExportInput(planner.GetInputPort("state_before_last"), "state_before_last")
    builder.ExportOutput(planner.GetOutputPort("decision"), "decision")
    builder.ExportOutput(perception.tokenizer.GetOutputPort("observation"), "observation")
    return perception, planner


def MakePlanningDiagram(scenario: Scenario, policy: Policy, prompt: Prompt, meshcat=None) -> PlanningDiagram:
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario, meshcat))
    perception, planner = add_planner(builder, station, scenario, policy, prompt)
    for name in ("panda.position", "hand.position"):
        builder.ExportInput(station.GetInputPort(name), name)
    builder.ExportOutput(station.GetOutputPort("body_poses"), "body_poses")
    diagram = builder.Build()
    diagram.set_name("ttp_planning")
    return PlanningDiagram(diagram, station, perception, planner)
