"""`ttp-drake train`, `ttp-drake evaluate` and `ttp-drake study scaling`: the learned planner's
commands."""

from __future__ import annotations

import argparse
import importlib


def _command(sub, name: str, help: str, module: str, add_arguments) -> None:
    """A command whose work is `ttp_drake.learning.<module>.run(args)` (imported when run, so
    the CLI starts without torch)."""
    p = sub.add_parser(name, help=help, formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    add_arguments(p)
    p.set_defaults(run=lambda args: importlib.import_module(f"ttp_drake.learning.{module}").run(args))


def register(sub) -> None:
    from ttp_drake.learning.cli_args import add_evaluate_arguments, add_study_arguments, add_train_arguments

    _command(sub, "train", "train the TTP planner or the GNN-IL baseline on sessions, or the GNN-RL "
             "baseline by REINFORCE (--algorithm reinforce)", "train", add_train_arguments)
    _command(sub, "evaluate", "closed-loop rollouts of a checkpoint against the expert", "evaluate",
             add_evaluate_arguments)
    st = sub.add_parser("study", help="studies over many training runs (scaling: how much data a new "
                                      "preference space needs)")
    _command(st.add_subparsers(dest="study", required=True, metavar="STUDY"), "scaling",
             "train and evaluate a grid of cells (training preferences x demonstrations per preference "
             "x seeds), resumable cell by cell", "study", add_study_arguments)
