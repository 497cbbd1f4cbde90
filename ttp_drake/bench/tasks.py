"""Task-domain generator throughput: 700 full-visibility sessions (7 preferences x 100)."""

from __future__ import annotations

import os
import tempfile
import time

from ttp_drake.cli_types import COUNT, THREADS


def add_arguments(p) -> None:
    p.add_argument("--sessions-per-preference", type=COUNT, default=100, metavar="N",
                   help="sessions per training preference")
    p.add_argument("--workers", type=THREADS, default=None, help="generator processes (default: all cores)")


def run(args) -> dict:
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    prefs = list(preferences.training())
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        r = generate(tmp, prefs, args.sessions_per_preference, "full", seed=0,
                     workers=args.workers, progress=False)
        seconds = time.perf_counter() - t0
    return {
        "sessions": r.written,
        "seconds": seconds,
        "sessions_per_s": r.written / seconds,
        "workers": args.workers or os.cpu_count(),
    }
