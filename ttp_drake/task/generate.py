"""The demonstration generator: expert sessions for preferences, on all cores, resumable.

Layout of the output directory::

    DIR/preferences.yaml                  the preferences generated for
    DIR/<canonical name>/sess_00000.json  one session record each

Each session's random stream is seeded by (seed, preference name, index) only, so the
output does not depend on the number of workers or on what was generated before; a rerun
skips the sessions already written (records are written atomically, so an existing file is
a complete one).
"""

from __future__ import annotations

import os
import zlib
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.io import write_text_atomic
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.preferences import Preference
from ttp_drake.task.scenes import DISHES_RANGE, random_scene
from ttp_drake.task.session import record_expert


@dataclass
class GenerateReport:
    out_dir: Path
    written: int
    skipped: int
    preferences: int


def session_rng(seed: int, pref: Preference, index: int) -> np.random.Generator:
    return np.random.default_rng([seed, zlib.crc32(pref.canonical_name.encode()), index])


def session_path(out_dir: Path, pref: Preference, index: int) -> Path:
    return out_dir / pref.canonical_name / f"sess_{index:05d}.json"


def make_session(pref: Preference, index: int, setting: str, seed: int,
                 scene_kind: str | None = None):
    rng = session_rng(seed, pref, index)
    lo, hi = DISHES_RANGE[scene_kind or setting]
    initial = random_scene(rng, int(rng.integers(lo, hi + 1)))
    return record_expert(initial, pref, setting, rng, seed=seed)


def _job(args) -> bool:
    out_dir, pref, index, setting, seed = args
    path = session_path(out_dir, pref, index)
    if path.exists():
        return False
    make_session(pref, index, setting, seed).save(path)
    return True


def generate(out_dir: str | Path, prefs: list[Preference], sessions_per_preference: int,
             setting: str = "full", seed: int = 0, workers: int | None = None,
             progress: bool = True) -> GenerateReport:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_text_atomic(out_dir / "preferences.yaml", prefs_mod.dump(list(prefs)))
    jobs = [(out_dir, p, i, setting, seed) for p in prefs for i in range(sessions_per_preference)]
    workers = workers or os.cpu_count() or 1
    bar = tqdm(total=len(jobs), desc=f"generating {setting} sessions", unit="session",
               disable=not progress)
    written = 0
    if workers == 1:
        for j in jobs:
            written += _job(j)
            bar.update()
    else:
        with get_context("fork").Pool(workers) as pool:
            for w in pool.imap_unordered(_job, jobs, chunksize=max(1, len(jobs) // (workers * 8))):
                written += w
                bar.update()
    bar.close()
    return GenerateReport(out_dir, written, len(jobs) - written, len(prefs))


def session_files(data_dir: str | Path) -> dict[str, list[Path]]:
    """Preference canonical name -> its session files, sorted; UserError if there are none.

    Every `<preference>/sess_*.json` under the directory counts, at any depth (so one data
    directory may hold full-visibility sessions at its top and dynamic ones in `dynamic/`)."""
    root = Path(data_dir)
    if not root.is_dir():
        raise UserError(f"{root}: data directory does not exist")
    out: dict[str, list[Path]] = {}
    for f in sorted(root.rglob("sess_*.json")):
        out.setdefault(f.parent.name, []).append(f)
    if not out:
        raise UserError(f"{root}: no session files (expected {root}/<preference>/sess_*.json)")
    return out
