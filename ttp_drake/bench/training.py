"""Time to train TTP from scratch to the unseen-preference targets (fresh data, this machine)."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from ttp_drake.cli_types import COUNT, THREADS, float_in, int_in
from ttp_drake.resources import TRAIN_CONFIG, TRAINING_PREFERENCES

TARGETS = {"packing_efficiency": 0.95, "inverse_edit_distance": 0.95, "temporal_efficiency": 0.90,
           "category_accuracy": 0.98}


def add_arguments(p) -> None:
    p.add_argument("--preferences", default=str(TRAINING_PREFERENCES),
                   help="training preferences (default: the shipped checkpoint's)")
    p.add_argument("--sessions-per-preference", type=COUNT, default=20, metavar="N",
                   help="full-visibility sessions generated per preference")
    p.add_argument("--dynamic-sessions-per-preference", type=int_in(0), default=10, metavar="N",
                   help="dynamic-setting sessions generated per preference")
    p.add_argument("--config", default=str(TRAIN_CONFIG),
                   help="model and training config")
    p.add_argument("--max-minutes", type=float_in(0.0, 1e5), default=None, metavar="MIN",
                   help="training time limit in minutes (default: the config's)")
    p.add_argument("--eval-preferences", type=COUNT, default=10,
                   help="unseen preferences of the closed-loop check after each validation")
    p.add_argument("--eval-episodes", type=COUNT, default=2, metavar="N",
                   help="episodes per preference of that check")
    p.add_argument("--out", default=None, help="where to keep data and checkpoint (default: a temp dir)")
    p.add_argument("--workers", type=THREADS, default=None, help="generator processes (default: all cores)")


def run(args) -> dict:
    import dataclasses

    from ttp_drake.learning import config as config_mod
    from ttp_drake.learning.evaluate import LearnedPolicy, evaluate_policy, make_cases
    from ttp_drake.learning.train import Trainer
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    cfg = config_mod.load(args.config)
    if args.max_minutes is not None:
        cfg.train = dataclasses.replace(cfg.train, max_minutes=args.max_minutes)
    prefs = preferences.load(args.preferences)
    tmp = tempfile.TemporaryDirectory() if args.out is None else None
    root = Path(args.out or tmp.name)
    try:
        t0 = time.perf_counter()
        generate(root / "data", prefs, args.sessions_per_preference, "full", 0, args.workers, progress=False)
        if args.dynamic_sessions_per_preference > 0:
            generate(root / "data" / "dynamic", prefs, args.dynamic_sessions_per_preference, "dynamic", 0,
                     args.workers, progress=False)
        gen_s = time.perf_counter() - t0
        cases = make_cases(list(preferences.unseen_test()[: args.eval_preferences]), args.eval_episodes,
                           "unseen_preferences", 12345)
        checks: list[dict] = []

        def check(trainer, row) -> bool:
            pol = LearnedPolicy(trainer.model, trainer.cfg.model)
            r = evaluate_policy(pol, cases, "unseen_preferences")
            trainer.model.train()
            met = all(r[k] >= v for k, v in TARGETS.items())
            checks.append({"update": row["update"], "train_s": trainer.elapsed, "met": met,
                           **{k: r[k] for k in TARGETS}})
            return met

        tr = Trainer(root / "data", root / "ckpt", cfg, progress=False, command="ttp-drake bench training",
                     on_validation=check)
        res = tr.run()
        first = next((c for c in checks if c["met"]), None)
        last = checks[-1] if checks else {}
        return {
            "targets_met": first is not None,
            "time_to_targets_s": first["train_s"] if first else float("nan"),
            "updates_to_targets": first["update"] if first else -1,
            "generate_s": gen_s,
            "train_s": res["elapsed_s"],
            "updates": res["updates"],
            "stop_reason": res["stop_reason"],
            "threads": cfg.train.threads,
            "sessions": tr.n_sessions,
            **{f"last_check_{k}": last.get(k, float("nan")) for k in TARGETS},
            "checks": checks,
            "eval_preferences": args.eval_preferences,
            "eval_episodes": args.eval_episodes,
        }
    finally:
        if tmp is not None:
            tmp.cleanup()
