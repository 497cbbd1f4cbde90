"""Rollout metrics exactly as docs/paper.md §3 defines them, each in [0, 1].

- packing efficiency PE = (TPE + BPE) / 2, where TPE = (# dishes the policy put in the top
  rack whose category belongs to the top rack under the preference) / (# the expert put
  there), BPE the same for the bottom rack. A rack the expert left empty scores 1 (there
  was nothing to pack); a rack ratio is capped at 1 (a policy cannot pack more than all).
- inverse edit distance = 1 - Levenshtein(expert symbols, policy symbols) / longer length,
  where a symbol is the picked category, or `door`, `top_rack`, `bottom_rack`.
- temporal efficiency = PE x min(1, expert's actions / policy's actions) (SPL-like).
- category accuracy: the fraction of teacher-forced predictions whose category matches the
  target's.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from ttp_drake.task.preferences import Preference
from ttp_drake.task.state import Action, State

METRIC_KEYS = ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency", "category_accuracy")


def action_symbol(state: State, a: Action) -> str:
    """The symbol an action contributes to the edit distance, read in the state before it."""
    if a.kind == "toggle":
        return "door" if a.target == "door" else f"{a.target}_rack"
    return state.dish(int(a.target)).category


@dataclass
class Trace:
    """What one agent did in one episode: its symbols, final state and whether it failed."""

    symbols: list[str] = field(default_factory=list)
    final_state: State | None = None
    failure: str | None = None  # why the episode ended early (invalid action, out of steps)

    @property
    def num_actions(self) -> int:
        return len(self.symbols)


def rack_efficiency(pref: Preference, rack: str, expert_final: State, policy_final: State) -> float:
    expert_n = len(expert_final.in_rack(rack))
    if expert_n == 0:
        return 1.0
    good = sum(1 for d in policy_final.in_rack(rack) if pref.rack_of(d.category) == rack)
    return min(1.0, good / expert_n)


def packing_efficiency(pref: Preference, expert_final: State, policy_final: State) -> float:
    return 0.5 * (
        rack_efficiency(pref, "top", expert_final, policy_final)
        + rack_efficiency(pref, "bottom", expert_final, policy_final)
    )


def levenshtein(a: Sequence, b: Sequence) -> int:
    prev = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        cur = [i]
        for j, y in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (x != y)))
        prev = cur
    return prev[-1]


def inverse_edit_distance(expert: Sequence, policy: Sequence) -> float:
    longer = max(len(expert), len(policy))
    if longer == 0:
        return 1.0
    return 1.0 - levenshtein(expert, policy) / longer


def temporal_efficiency(pe: float, expert_actions: int, policy_actions: int) -> float:
    if policy_actions == 0:
        return pe if expert_actions == 0 else 0.0
    return pe * min(1.0, expert_actions / policy_actions)


def category_accuracy(predicted: Sequence[str], target: Sequence[str]) -> float:
    if len(predicted) != len(target):
        raise ValueError(f"{len(predicted)} predictions for {len(target)} targets")
    if not target:
        return 1.0
    return sum(p == t for p, t in zip(predicted, target)) / len(target)


def episode_metrics(pref: Preference, expert: Trace, policy: Trace) -> dict[str, float]:
    """PE, inverse edit distance and TE of one policy episode against the expert's."""
    pe = packing_efficiency(pref, expert.final_state, policy.final_state)
    return {
        "packing_efficiency": pe,
        "inverse_edit_distance": inverse_edit_distance(expert.symbols, policy.symbols),
        "temporal_efficiency": temporal_efficiency(pe, expert.num_actions, policy.num_actions),
    }
