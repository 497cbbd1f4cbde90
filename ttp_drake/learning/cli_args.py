"""Argument definitions of `ttp-drake train` and `ttp-drake evaluate` (torch-free, so the
CLI starts without importing torch)."""

from __future__ import annotations

import argparse

from ttp_drake.cli_types import COUNT, SEED, THREADS, int_in
from ttp_drake.resources import GNN_IL_CHECKPOINT, GNN_RL_CHECKPOINT, TTP_CHECKPOINT

SETTINGS = ("seen", "unseen_preferences", "more_objects", "dynamic")


def add_train_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--algorithm", choices=("imitation", "reinforce"), default="imitation",
                   help="imitation: TTP or GNN-IL on expert sessions (--data); reinforce: the GNN-RL "
                        "baseline by policy gradient on task-domain rollouts (--preferences, no data)")
    p.add_argument("--data", metavar="DIR", help="directory of sessions (ttp-drake generate --out); "
                   "imitation only, and needed there (default: none)")
    p.add_argument("--out", required=True, help="checkpoint directory to write")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint's trainer state")
    p.add_argument("--init", metavar="CKPT", help="start a new run from this checkpoint's weights and model "
                   "config, with a fresh optimiser (fine-tuning, e.g. models/ttp on a new kitchen's "
                   "sessions; default: random weights)")
    p.add_argument("--force", action="store_true",
                   help="start a new run even if --out holds files (a checkpoint made elsewhere, or "
                        "another run); they are replaced as a set")
    p.add_argument("--config", help="YAML with model: and train: sections (default: the paper's sizes "
                                    "and recipe); with --algorithm reinforce, model: and reinforce:")
    p.add_argument("--preferences", metavar="FILE", help="with --algorithm reinforce: the preferences to "
                   "train on (default: the paper's seven training preferences)")
    p.add_argument("--generate", metavar="PREFERENCES", help="first generate fresh expert sessions for "
                   "these preferences into --data (as `ttp-drake generate`), then train (default: none, "
                   "--data holds the sessions already)")
    p.add_argument("--sessions-per-preference", type=COUNT, default=20, help="with --generate")
    p.add_argument("--dynamic-sessions-per-preference", type=int_in(0), default=0,
                   help="with --generate: also this many dynamic-setting sessions, into DATA/dynamic")
    p.add_argument("--person-sessions-per-preference", type=int_in(0), default=0,
                   help="with --generate: also this many of the person demonstrator's sessions, into "
                        "DATA/person (prompts only: the situations stay the expert's)")
    p.add_argument("--seed", type=SEED, default=0, help="with --generate: the generator's seed")
    p.add_argument("--workers", type=THREADS, default=1, help="with --generate: generator processes")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_device_argument(p)


def add_device_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--device", choices=("auto", "cpu", "cuda"), default="auto",
                   help="where the network runs: auto is CUDA when torch sees a GPU, else the CPU")


def add_evaluate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--checkpoint", default=str(TTP_CHECKPOINT), help="checkpoint directory")
    p.add_argument("--setting", choices=SETTINGS, required=True,
                   help="which test: the training preferences on new scenes, unseen preferences, "
                        "15-18 dishes, or dishes appearing during the episode")
    p.add_argument("--preferences", metavar="FILE",
                   help="preference YAML to evaluate instead of the setting's own (default: the setting's)")
    p.add_argument("--num-preferences", type=COUNT, default=20,
                   help="how many of the setting's preferences (ignored with --preferences)")
    p.add_argument("--episodes", type=COUNT, default=5, help="episodes per preference (per session with "
                   "imported:DIR)")
    p.add_argument("--prompt-style", default="expert_full", metavar="STYLE",
                   help="how the prompt is demonstrated: expert_full (the expert, 14 dishes of every "
                        "category), dynamic (the expert, dishes appearing one per step), crowded (the "
                        "expert, 16-18 dishes: racks full, dishes to the sink), person (a person's "
                        "order, capacity, visibility and pose noise, drawn), or imported:DIR (every "
                        "session file under DIR, each with its own preference; the situations hold "
                        "only the categories it shows)")
    p.add_argument("--seed", type=SEED, default=0, metavar="S", help="seed of the scenes")
    p.add_argument("--json", metavar="OUT",
                   help="write the report as one JSON object (default: printed only)")
    p.add_argument("--baselines", action="store_true",
                   help="also roll out the expert, random-feasible, GNN-IL and GNN-RL policies")
    p.add_argument("--gnn-checkpoint", default=str(GNN_IL_CHECKPOINT),
                   help="GNN-IL checkpoint for --baselines (skipped if absent)")
    p.add_argument("--gnn-rl-checkpoint", default=str(GNN_RL_CHECKPOINT),
                   help="GNN-RL checkpoint for --baselines (skipped if absent)")
    p.add_argument("--update-card", action="store_true",
                   help="record the results in the checkpoint's card.json and card.md")
    p.add_argument("--threads", type=THREADS, default=1, help="torch threads")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_device_argument(p)


def add_study_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, metavar="DIR",
                   help="results: rows.jsonl (one JSON row per finished cell), table.md, plots, cells/")
    p.add_argument("--data", metavar="DIR", help="the shared session directory (default: OUT/data)")
    p.add_argument("--axes", default="training_preferences,demos_per_preference",
                   help="comma-separated axes to vary, one at a time around the base cell")
    p.add_argument("--seeds", type=COUNT, default=2, help="training seeds per cell")
    p.add_argument("--base-preferences", type=COUNT, default=30, help="training preferences of the base cell")
    p.add_argument("--base-demos", type=COUNT, default=10,
                   help="demonstrations per preference of the base cell")
    p.add_argument("--prompt-style", default="expert_full", metavar="STYLE",
                   help="prompt style of the evaluation (as evaluate --prompt-style)")
    p.add_argument("--updates", type=COUNT, default=400, help="training updates per cell")
    p.add_argument("--eval-preferences", type=COUNT, default=10, help="unseen-test preferences per cell")
    p.add_argument("--eval-episodes", type=COUNT, default=2, help="episodes per evaluation preference")
    p.add_argument("--workers", type=THREADS, default=2, help="local worker processes (cells at once)")
    p.add_argument("--ray", metavar="ADDRESS", help="run the cells as tasks on this Ray cluster instead "
                   "(pip install 'ttp-drake[ray]'; local: start one on this machine for the run; "
                   "default: none, --workers local processes)")
    p.add_argument("--max-cells", type=int_in(0), default=0, help="run only the first N cells of the grid "
                   "(0: all)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_device_argument(p)
