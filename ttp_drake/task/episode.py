"""One episode in the task domain: the state, the dishes still to appear, the step limit.

Full visibility shows every dish at the start. In the dynamic (partial visibility) setting
40% of the dishes are visible at the start; once every visible dish is off the counter
and both racks are in, one new dish appears after every action (docs/paper.md §1).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ttp_drake.task.state import Action, State

MAX_STEPS = {"full": 35, "dynamic": 50}
VISIBLE_AT_START = 0.4


@dataclass
class Episode:
    state: State
    setting: str = "full"
    appear_order: list[int] = field(default_factory=list)  # dish ids, in order of appearance
    steps: int = 0
    appearing: bool = False

    @classmethod
    def start(cls, initial: State, setting: str, rng=None) -> Episode:
        """Begin an episode; in `dynamic`, hide 60% of the dishes in a random order."""
        if setting not in MAX_STEPS:
            raise ValueError(f"setting must be one of {sorted(MAX_STEPS)}, got {setting!r}")
        state = initial.copy()
        order: list[int] = []
        if setting == "dynamic":
            ids = [d.id for d in state.dishes]
            perm = list(rng.permutation(len(ids))) if rng is not None else list(range(len(ids)))
            n_visible = max(1, round(VISIBLE_AT_START * len(ids)))
            order = [ids[i] for i in perm[n_visible:]]
            for d in state.dishes:
                d.visible = d.id not in order
        ep = cls(state=state, setting=setting, appear_order=order)
        ep._maybe_reveal()
        return ep

    @property
    def max_steps(self) -> int:
        return MAX_STEPS[self.setting]

    def _maybe_reveal(self) -> None:
        if not self.appearing:
            self.appearing = bool(self.state.hidden_dishes()) and not self.state.counter_dishes() \
                and not any(self.state.rack_out.values())
            if self.appearing:
                self._reveal_one()
        else:
            self._reveal_one()

    def _reveal_one(self) -> None:
        for dish_id in self.appear_order:
            d = self.state.dish(dish_id)
            if not d.visible:
                d.visible = True
                return

    def step(self, action: Action) -> None:
        """Apply a feasible action (InfeasibleAction otherwise); maybe reveal a dish."""
        self.state.apply(action)
        self.steps += 1
        self._maybe_reveal()

    @property
    def done(self) -> bool:
        return self.state.is_done() and not self.state.hidden_dishes()

    @property
    def out_of_steps(self) -> bool:
        return self.steps >= self.max_steps
