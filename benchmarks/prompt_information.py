"""How much of the preference a prompt style shows: the best inverse edit distance any planner
can reach from such prompts, in `ttp-drake evaluate`'s own cases.

For every case (the evaluation's prompt and situation, seed 0), the preferences of the
1,344-preference space that are consistent with the demonstration (the expert with that
preference takes, at every recorded state, an action with the recorded category and
destination) are found; a planner that knew the whole space and chose, among them, the one
with the best mean inverse edit distance against all of them (the Bayes choice under a
uniform prior) is scored against the true expert. Only the expert's styles are checked (a
person's free choices are not the expert's, so "consistent" is not defined the same way).

    python benchmarks/prompt_information.py [--styles expert_full,dynamic,crowded] [--json OUT]
"""

from __future__ import annotations

import argparse
import zlib

import numpy as np

from ttp_drake.learning import evaluate as E
from ttp_drake.task import demonstrations as D
from ttp_drake.task import metrics as M
from ttp_drake.task import preferences as P
from ttp_drake.task.expert import expert_action
from ttp_drake.task.session import record_expert


def _destination(a) -> str:
    return a.rack if a.kind == "place" else a.kind


def consistent(steps, pref) -> bool:
    """The expert with `pref` would have done, at every recorded state, the same thing."""
    for st in steps:
        a = expert_action(st.state, pref)
        if a is None or M.action_symbol(st.state, a) != M.action_symbol(st.state, st.action) \
                or _destination(a) != _destination(st.action):
            return False
    return True


def bound(style: str, num_preferences: int = 20, episodes: int = 5, seed: int = 0, limit: int = 16) -> dict:
    space = P.space()
    ieds, counts = [], []
    for p in P.unseen_test()[:num_preferences]:
        for e in range(episodes):
            rng = np.random.default_rng([seed, zlib.crc32(p.canonical_name.encode()), e, 991])
            demo = D.demonstrate(style, p, rng)  # the same draws as evaluate.make_cases
            situation = E.situation_of("unseen_preferences", rng)
            appear = int(rng.integers(2**31))
            cons = [q for q in space if consistent(demo.steps, q)]
            counts.append(len(cons))
            traces = [[M.action_symbol(s.state, s.action)
                       for s in record_expert(situation, q, "full", np.random.default_rng(appear)).steps]
                      for q in cons[:limit]]
            truth = [M.action_symbol(s.state, s.action)
                     for s in record_expert(situation, p, "full", np.random.default_rng(appear)).steps]
            best = max(traces, key=lambda t: np.mean([M.inverse_edit_distance(u, t) for u in traces]))
            ieds.append(M.inverse_edit_distance(truth, best))
    return {"style": style, "episodes": len(ieds), "best_inverse_edit_distance": float(np.mean(ieds)),
            "consistent_preferences_median": float(np.median(counts)),
            "consistent_preferences_max": max(counts)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--styles", default="expert_full,dynamic,crowded")
    ap.add_argument("--json")
    args = ap.parse_args()
    rows = [bound(s) for s in args.styles.split(",")]
    for r in rows:
        print(f"{r['style']:<12} best inverse edit distance {r['best_inverse_edit_distance']:.3f} "
              f"(consistent preferences: median {r['consistent_preferences_median']:.0f}, "
              f"max {r['consistent_preferences_max']}; {r['episodes']} cases)")
    if args.json:
        from ttp_drake.io import write_json_atomic

        write_json_atomic(args.json, rows)


if __name__ == "__main__":
    main()
