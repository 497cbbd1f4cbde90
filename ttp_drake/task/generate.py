"""The demonstration generator: expert sessions for preferences, on all cores, resumable.

Layout of the output directory::

    DIR/preferences.yaml                  the preferences generated for
    DIR/generate.json                     the seed, setting and preference list
    DIR/<canonical name>/sess_00000.json  one session record each

Each session's random stream is seeded by (seed, preference name, index) only, so the
output does not depend on the number of workers or on what was generated before. A rerun
with the same seed, setting and preferences skips the sessions already written (each is
loaded and checked; a damaged one is written again); other arguments are refused, since
mixing them in one directory would make a data set no single command made.
"""

from __future__ import annotations

import os
import zlib
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ttp_drake.errors import UserError, short
from ttp_drake.io import read_json, write_json_atomic, write_text_atomic
from ttp_drake.outputs import writer_lock
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.demonstrations import record_person
from ttp_drake.task.preferences import Preference
from ttp_drake.task.scenes import DISHES_RANGE, random_scene
from ttp_drake.task.session import Session, record_expert


@dataclass
class GenerateReport:
    out_dir: Path
    written: int
    skipped: int
    preferences: int
    replaced_damaged: int = 0


def session_rng(seed: int, pref: Preference, index: int) -> np.random.Generator:
    return np.random.default_rng([seed, zlib.crc32(pref.canonical_name.encode()), index])


def session_path(out_dir: Path, pref: Preference, index: int) -> Path:
    return out_dir / pref.canonical_name / f"sess_{index:05d}.json"


def make_session(pref: Preference, index: int, setting: str, seed: int,
                 scene_kind: str | None = None):
    """One session: the expert in `setting`, or (`setting` "person") the person demonstrator
    of `task.demonstrations`, who draws their own visibility and number of dishes ("person_tidy":
    a tidy one, who pushes racks in before a sink drop and shuts the door between dishes)."""
    rng = session_rng(seed, pref, index)
    if setting in ("person", "person_tidy"):
        return record_person(pref, rng, seed=seed, tidy_rate=1.0 if setting == "person_tidy" else 0.0)
    lo, hi = DISHES_RANGE[scene_kind or setting]
    initial = random_scene(rng, int(rng.integers(lo, hi + 1)))
    return record_expert(initial, pref, setting, rng, seed=seed)


MANIFEST = "generate.json"
MANIFEST_FORMAT = "ttp-drake/generate"


def _job(args) -> int:
    """0: the file was there (and is a valid session of these arguments); 1: written; 2:
    written over a damaged file (truncated, or not a session)."""
    out_dir, pref, index, setting, seed = args
    path = session_path(out_dir, pref, index)
    damaged = 0
    if path.exists():
        try:
            old = Session.load(path)
        except UserError:
            damaged = 1
        else:
            # a person draws the visibility: their sessions are told apart by their source
            kind = old.source if old.source.startswith("person") else old.setting
            if (old.seed, kind, old.preference.canonical_name) != (seed, setting, pref.canonical_name):
                raise UserError(f"{path}: was generated with seed {old.seed}, setting {kind}, "
                                f"preference {old.preference.canonical_name}; this run has seed {seed}, "
                                f"setting {setting}: choose another --out or start afresh")
            return 0
    make_session(pref, index, setting, seed).save(path)
    return 1 + damaged


def _manifest(prefs: list[Preference], setting: str, seed: int) -> dict:
    return {"format": MANIFEST_FORMAT, "version": 1, "setting": setting, "seed": seed,
            "preferences": [p.canonical_name for p in prefs]}


def check_resume(out_dir: Path, prefs: list[Preference], setting: str, seed: int) -> None:
    """A directory generated into before must have been so with the same seed, setting and
    preference list (its `generate.json`; `preferences.yaml` for one from before that file)."""
    want = _manifest(prefs, setting, seed)
    m = out_dir / MANIFEST
    if m.exists():
        have = read_json(m, "generator record")
        if not isinstance(have, dict) or have.get("format") != MANIFEST_FORMAT:
            raise UserError(f"{m}: not a generator record (format {MANIFEST_FORMAT!r})")
        for key in ("seed", "setting", "preferences"):
            if have.get(key) != want[key]:
                shown = (f"{len(have.get(key) or [])} preferences" if key == "preferences"
                         else short(have.get(key)))
                raise UserError(f"{m}: {key}: {shown}: this directory was generated with another "
                                f"{key}; choose another --out, or pass --fresh to replace its sessions")
    elif (out_dir / "preferences.yaml").exists():
        old = [p.canonical_name for p in prefs_mod.load(out_dir / "preferences.yaml")]
        if old != want["preferences"]:
            raise UserError(f"{out_dir}: was generated for other preferences "
                            f"({out_dir / 'preferences.yaml'}); choose another --out, "
                            "or pass --fresh to replace its sessions")


def remove_generated(out_dir: Path) -> int:
    """Start afresh: delete what an earlier generate wrote into `out_dir` (its record, its
    preference list and the session files of its preferences), nothing else."""
    names: list[str] = []
    m = out_dir / MANIFEST
    if m.exists():
        have = read_json(m, "generator record")
        names = list(have.get("preferences", [])) if isinstance(have, dict) else []
    elif (out_dir / "preferences.yaml").exists():
        names = [p.canonical_name for p in prefs_mod.load(out_dir / "preferences.yaml")]
    n = 0
    for name in names:
        for f in (out_dir / str(name)).glob("sess_*.json"):
            f.unlink()
            n += 1
    for f in (m, out_dir / "preferences.yaml"):
        f.unlink(missing_ok=True)
    return n


def generate(out_dir: str | Path, prefs: list[Preference], sessions_per_preference: int,
             setting: str = "full", seed: int = 0, workers: int | None = None,
             progress: bool = True, fresh: bool = False) -> GenerateReport:
    """Sessions into `out_dir`; a rerun with the same arguments resumes (a valid file is kept,
    a damaged one written again); other arguments there are refused (`fresh`: replace)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with writer_lock(out_dir):
        if fresh:
            remove_generated(out_dir)
        check_resume(out_dir, prefs, setting, seed)
        for stale in out_dir.glob("*/.sess_*.tmp"):  # left by a kill mid-write
            stale.unlink(missing_ok=True)
        write_text_atomic(out_dir / "preferences.yaml", prefs_mod.dump(list(prefs)))
        write_json_atomic(out_dir / MANIFEST, _manifest(prefs, setting, seed))
        return _generate(out_dir, prefs, sessions_per_preference, setting, seed, workers, progress)


def _generate(out_dir: Path, prefs: list[Preference], sessions_per_preference: int, setting: str,
              seed: int, workers: int | None, progress: bool) -> GenerateReport:
    jobs = [(out_dir, p, i, setting, seed) for p in prefs for i in range(sessions_per_preference)]
    workers = workers or os.cpu_count() or 1
    bar = tqdm(total=len(jobs), desc=f"generating {setting} sessions", unit="session",
               disable=not progress)
    results = []
    if workers == 1:
        for j in jobs:
            results.append(_job(j))
            bar.update()
    else:
        with get_context("fork").Pool(workers) as pool:
            for w in pool.imap_unordered(_job, jobs, chunksize=max(1, len(jobs) // (workers * 8))):
                results.append(w)
                bar.update()
    bar.close()
    written = sum(r > 0 for r in results)
    return GenerateReport(out_dir, written, len(jobs) - written, len(prefs), sum(r == 2 for r in results))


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
