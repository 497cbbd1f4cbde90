"""Toggles the shipped TTP undoes, prompted by one of the authors' sessions, with and without
the no-toggle-straight-back rule (`task.policy.returning_toggles`): task-domain rollouts on
full-visibility situations of the unseen-preference setting (`situation_of`, seeds 0..N-1).
A toggle undone is a door or rack toggled right after the same part was.

    python benchmarks/toggle_loops.py [--session out/original/partial_visibility/sess_1.json]
        [--scenes 16] [--json OUT]

The session comes from `ttp-drake import-original <authors' sessions> --out out/original`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from ttp_drake.errors import UserError
from ttp_drake.io import write_json_atomic
from ttp_drake.learning.evaluate import LearnedPolicy, situation_of
from ttp_drake.perception import demo
from ttp_drake.resources import TTP_CHECKPOINT
from ttp_drake.task.rollout import rollout_batch

TOGGLES = ("door", "top_rack", "bottom_rack")


def undone(symbols: list[str]) -> int:
    return sum(1 for a, b in zip(symbols, symbols[1:]) if a == b and a in TOGGLES)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--session", default="out/original/partial_visibility/sess_1.json")
    ap.add_argument("--scenes", type=int, default=16)
    ap.add_argument("--json")
    args = ap.parse_args()
    prompt = demo.load_prompt(Path(args.session))
    scenes = [situation_of("unseen_preferences", np.random.default_rng(i)) for i in range(args.scenes)]
    out = {"session": args.session, "scenes": args.scenes}
    for rule in (False, True):
        policy = LearnedPolicy.load(TTP_CHECKPOINT)
        policy.no_toggle_back = rule
        res = rollout_batch(policy, [prompt] * len(scenes), scenes, "full", [0] * len(scenes))
        lengths = [len(r.trace.symbols) for r in res]
        row = {"actions_min": min(lengths), "actions_max": max(lengths),
               "most_toggles_undone_in_an_episode": max(undone(r.trace.symbols) for r in res),
               "episodes_failed": sum(r.trace.failure is not None for r in res)}
        out["with_rule" if rule else "without_rule"] = row
        print(("with the rule:   " if rule else "without the rule:"), row)
    if args.json:
        write_json_atomic(args.json, out)
        print(f"report written to {args.json}")


if __name__ == "__main__":
    try:
        main()
    except UserError as e:
        raise SystemExit(f"toggle_loops: {e}") from None
