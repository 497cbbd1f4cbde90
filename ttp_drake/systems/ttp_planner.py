"""TtpPlanner: what perception saw + the prompt -> the planner's next decision."""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from ttp_drake.perception.observation import (
    Perceived,
    state_from_observation,
    with_remembered,
    without_masked,
)
from ttp_drake.task.policy import Decision, History, Policy, Prompt
from ttp_drake.task.state import Action, State
from ttp_drake.task.tokens import Tokens


def decide(policy: Policy, prompt: Prompt, perceived: Perceived, timestep: int,
           before_last: State | None = None) -> Decision:
    """The policy's decision in the perceived scene: the placement rules run on the state
    rebuilt from perception, never on the simulator's ground truth. `before_last`: the state
    the last action was decided in, if it was carried out (`History.before_last`)."""
    state = state_from_observation(perceived)
    (decision,) = policy.act([prompt], [History(state, timestep, before_last=before_last)])
    return decision


def _no_decision() -> Decision:
    t = Tokens.build([], 0)
    return Decision(Action("toggle", "door"), t, 0, t.pickable.astype(float))


class TtpPlanner(LeafSystem):
    """Chooses the next action from the Tokenizer's observation, conditioned on one prompt.

    ``observation`` is the Tokenizer's output of that name (a `Perceived`); ``timestep`` is
    the decision's index in the episode; ``masked_dishes`` (optional, a list of
    `DishMask`) the counter dishes the arm could not move, which the planner leaves out;
    ``placed_dishes`` (optional, a list of `PlacedDish`) the dishes the arm set in a rack,
    which the planner keeps there when the cameras do not see them; ``state_before_last``
    (optional, a `State` or None) the state the last action was decided in, once it was
    carried out, so that no toggle undoes it with nothing changed between. The
    decision (action, chosen tokens and their probabilities) is computed only when
    ``decision`` is evaluated, and cached until an input changes, so the network runs once
    per decision, not per physics step.

    .. pydrake_system::

        name: TtpPlanner
        input_ports:
        - observation
        - timestep
        - masked_dishes
        - placed_dishes
        - state_before_last
        output_ports:
        - decision
    """

    def __init__(self, policy: Policy, prompt: Prompt):
        LeafSystem.__init__(self)
        self.set_name("TtpPlanner")
        self._policy, self._prompt = policy, prompt
        self._observation = self.DeclareAbstractInputPort(
            "observation", AbstractValue.Make(Perceived(None, [])))
        self._timestep = self.DeclareVectorInputPort("timestep", 1)
        self._masked = self.DeclareAbstractInputPort("masked_dishes", AbstractValue.Make([]))
        self._placed = self.DeclareAbstractInputPort("placed_dishes", AbstractValue.Make([]))
        self._before = self.DeclareAbstractInputPort("state_before_last", AbstractValue.Make(None))
        self.DeclareAbstractOutputPort(
            "decision", lambda: AbstractValue.Make(_no_decision()), self._calc_decision,
            prerequisites_of_calc={self._observation.ticket(), self._timestep.ticket(),
                                   self._masked.ticket(), self._placed.ticket(), self._before.ticket()})

    @property
    def prompt(self) -> Prompt:
        return self._prompt

    def _calc_decision(self, context, output) -> None:
        t = int(self._timestep.Eval(context)[0])
        masks = self._masked.Eval(context) if self._masked.HasValue(context) else []
        placed = self._placed.Eval(context) if self._placed.HasValue(context) else []
        before = self._before.Eval(context) if self._before.HasValue(context) else None
        perceived = with_remembered(without_masked(self._observation.Eval(context), masks), placed)
        output.set_value(decide(self._policy, self._prompt, perceived, t, before))
