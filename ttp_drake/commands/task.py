"""`ttp-drake generate` and `ttp-drake import-original`: the task domain's commands."""

from __future__ import annotations

import argparse

from ttp_drake.cli_types import COUNT, SEED, THREADS


def register(sub) -> None:
    g = sub.add_parser("generate", help="generate demonstration sessions (expert or person)",
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    g.add_argument("--out", required=True, metavar="DIR", help="output directory")
    g.add_argument("--preferences", metavar="FILE",
                   help="preference YAML (default: the 7 training preferences)")
    g.add_argument("--sessions-per-preference", type=COUNT, default=100, metavar="N",
                   help="sessions written per preference")
    g.add_argument("--setting", choices=("full", "dynamic", "person", "person_tidy"), default="full",
                   help="full: every dish on the counter from the start; dynamic: 40%% at first, then "
                        "one more after each action once those are loaded; person: the person "
                        "demonstrator (task/demonstrations.py: any order within the rules that shows "
                        "the preference, visibility, 6-18 dishes, capacity and pose noise drawn per "
                        "session), prompts for training; person_tidy: the same person, tidy (racks "
                        "pushed in before a sink drop, the door shut between dishes, as in the "
                        "authors' partial-visibility sessions)")
    g.add_argument("--seed", type=SEED, default=0, metavar="S",
                   help="seed of the scenes (the sessions depend on it alone, not on --workers)")
    g.add_argument("--workers", type=THREADS, default=None, help="processes (default: all cores)")
    g.add_argument("--fresh", action="store_true",
                   help="delete the sessions an earlier generate wrote into --out (with other "
                        "arguments) and start afresh; without it, other arguments are refused there")
    g.set_defaults(run=run_generate)

    i = sub.add_parser("import-original",
                       help="convert the authors' original session files into session records")
    i.add_argument("src", metavar="SRC_DIR",
                   help="folder of the authors' session files (searched recursively)")
    i.add_argument("--out", required=True, metavar="DIR", help="where the session records go")
    i.set_defaults(run=run_import)


def run_generate(args) -> int:
    from pathlib import Path

    from ttp_drake.outputs import check_outputs
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    check_outputs({"--out": Path(args.out) / "preferences.yaml"}, {"--preferences": args.preferences})
    prefs = preferences.load(args.preferences) if args.preferences else list(preferences.training())
    r = generate(args.out, prefs, args.sessions_per_preference, args.setting, args.seed, args.workers,
                 fresh=args.fresh)
    damaged = f" ({r.replaced_damaged} over damaged files)" if r.replaced_damaged else ""
    print(f"{r.written} sessions written{damaged}, {r.skipped} already there, "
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
