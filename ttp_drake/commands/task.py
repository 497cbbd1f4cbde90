"""`ttp-drake generate` and `ttp-drake import-original`: the task domain's commands."""

from __future__ import annotations

import argparse


def register(sub) -> None:
    g = sub.add_parser("generate", help="generate expert demonstration sessions",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    g.add_argument("--out", required=True, metavar="DIR", help="output directory")
    g.add_argument("--preferences", metavar="FILE",
                   help="preference YAML (default: the 7 training preferences)")
    g.add_argument("--sessions-per-preference", type=int, default=100, metavar="N")
    g.add_argument("--setting", choices=("full", "dynamic"), default="full")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    g.set_defaults(run=run_generate)

    i = sub.add_parser("import-original",
                       help="convert the authors' original session files into session records")
    i.add_argument("src", metavar="SRC_DIR")
    i.add_argument("--out", required=True, metavar="DIR")
    i.set_defaults(run=run_import)


def run_generate(args) -> int:
    from ttp_drake.errors import UserError
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    if args.sessions_per_preference < 1:
        raise UserError(f"--sessions-per-preference: {args.sessions_per_preference}: must be >= 1")
    prefs = preferences.load(args.preferences) if args.preferences else list(preferences.training())
    r = generate(args.out, prefs, args.sessions_per_preference, args.setting, args.seed, args.workers)
    print(f"{r.written} sessions written, {r.skipped} already there, "
          f"{r.preferences} preferences x {args.sessions_per_preference}, setting {args.setting}")
    print(f"files: {r.out_dir}/<preference>/sess_*.json (preferences: {r.out_dir}/preferences.yaml)")
    return 0


def run_import(args) -> int:
    from ttp_drake.task.original import import_dir
    from ttp_drake.task.session import Session

    for p in import_dir(args.src, args.out):
        s = Session.load(p)
        print(f"{p}: {s.setting}, {len(s.steps)} actions, preference {s.preference.name}")
    return 0
