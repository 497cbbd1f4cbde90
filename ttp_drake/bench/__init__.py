"""`ttp-drake bench NAME`: benchmarks that print the README's figures.

Each benchmark module exposes `add_arguments(parser)` and `run(args) -> dict`; the report is
printed as `key: value` lines and, with `--json OUT`, written as one JSON object.
"""

from __future__ import annotations

import importlib

BENCHMARKS: dict[str, str] = {
    "tasks": "ttp_drake.bench.tasks",
    "training": "ttp_drake.bench.training",
    "policy": "ttp_drake.bench.policy",
    "perception": "ttp_drake.bench.perception",
    "station": "ttp_drake.bench.station",
    "episode": "ttp_drake.bench.episode",
    "grasps": "ttp_drake.bench.grasps",
    "plans": "ttp_drake.bench.plans",
    "placements": "ttp_drake.bench.placements",
}


def _available() -> dict[str, object]:
    return {name: importlib.import_module(mod) for name, mod in BENCHMARKS.items()}


def register(sub) -> None:
    p = sub.add_parser("bench", help="run a benchmark and print its figures")
    bsub = p.add_subparsers(dest="benchmark", required=True, metavar="NAME")
    for name, module in _available().items():
        bp = bsub.add_parser(name, help=(module.__doc__ or "").strip().splitlines()[0])
        bp.add_argument("--json", metavar="OUT",
                        help="also write the report as one JSON object (default: printed only)")
        module.add_arguments(bp)
        bp.set_defaults(run=lambda args, m=module: _run(m, args))


def _run(module, args) -> int:
    from ttp_drake.io import check_writable, write_json_atomic

    check_writable(args.json, "--json")
    report = module.run(args)
    for k, v in report.items():
        if not isinstance(v, (dict, list)):
            print(f"{k}: {v:.4g}" if isinstance(v, float) else f"{k}: {v}")
    if args.json:
        write_json_atomic(args.json, report)
        print(f"report written to {args.json}")
    return 0
