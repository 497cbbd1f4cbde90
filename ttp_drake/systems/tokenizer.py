"""Tokenizer: detections + the dishwasher's joints -> the planner's observation and pick tokens."""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ttp_drake.perception.objects import DetectionResult
from ttp_drake.perception.observation import (
    Perceived,
    dishwasher_state,
    observation_from_detections,
    perceived_pick_tokens,
)
from ttp_drake.perception.real2sim import Real2SimMaps, identity_maps
from ttp_drake.task.tokens import Observation, Tokens


def _empty_perceived() -> Perceived:
    return Perceived(Observation([], False, {"top": False, "bottom": False}), [])


class Tokenizer(LeafSystem):
    """Turns detections into the task domain's `Observation` (real-to-sim maps applied, rack
    dishes on their nearest placement candidate, hidden and unknown ones left out with a
    reason) and into pick tokens through `ttp_drake.task.tokens.pick_tokens`, the function the
    planner was trained on. Place tokens depend on the dish chosen: the planner gets them
    from the ``observation`` output with `perception.observation.perceived_place_tokens`.

    ``dishwasher.state`` is the station's port of that name: the dishwasher's joint positions
    (door hinge, top rack slide, bottom rack slide), optionally followed by their velocities.
    ``timestep`` (optional; 0 when unconnected) is the decision's index in the episode.
    Computed only when an output is evaluated.

    .. pydrake_system::

        name: Tokenizer
        input_ports:
        - detections
        - dishwasher.state
        - timestep
        output_ports:
        - observation
        - pick_tokens
    """

    def __init__(self, maps: Real2SimMaps | None = None):
        LeafSystem.__init__(self)
        self.set_name("Tokenizer")
        self._maps = maps or identity_maps()
        self._detections = self.DeclareAbstractInputPort("detections", AbstractValue.Make(DetectionResult()))
        self._dishwasher = self.DeclareVectorInputPort("dishwasher.state", 6)
        self._timestep = self.DeclareVectorInputPort("timestep", 1)
        self.calls = 0
        obs = self.DeclareAbstractOutputPort("observation", lambda: AbstractValue.Make(_empty_perceived()),
                                             self._calc_observation)
        self._obs_port = obs
        self.DeclareAbstractOutputPort(
            "pick_tokens", lambda: AbstractValue.Make(Tokens.build([], 0)), self._calc_tokens,
            prerequisites_of_calc={obs.cache_entry().ticket(), self._timestep.ticket()})

    def _calc_observation(self, context, output) -> None:
        self.calls += 1
        q = np.asarray(self._dishwasher.Eval(context))[:3]
        result = self._detections.Eval(context)
        output.set_value(observation_from_detections(result.detections, dishwasher_state(q), self._maps))

    def _calc_tokens(self, context, output) -> None:
        t = int(self._timestep.Eval(context)[0]) if self._timestep.HasValue(context) else 0
        output.set_value(perceived_pick_tokens(self._obs_port.Eval(context), t))
