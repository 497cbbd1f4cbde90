"""`ttp-drake train` and `ttp-drake evaluate`: the learned planner's commands."""

from __future__ import annotations

import argparse


def register(sub) -> None:
    t = sub.add_parser("train", help="train the TTP planner or the GNN-IL baseline on sessions, or the "
                                      "GNN-RL baseline by REINFORCE (--algorithm reinforce)",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)

    def run_train(args):
        from ttp_drake.learning import train

        return train.run(args)

    from ttp_drake.learning.cli_args import add_evaluate_arguments, add_train_arguments

    add_train_arguments(t)
    t.set_defaults(run=run_train)

    e = sub.add_parser("evaluate", help="closed-loop rollouts of a checkpoint against the expert",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)

    def run_evaluate(args):
        from ttp_drake.learning import evaluate

        return evaluate.run(args)

    add_evaluate_arguments(e)
    e.set_defaults(run=run_evaluate)
