"""`ttp-drake study scaling`: how much data a new preference space needs.

A grid of training runs, each *cell* one (training preferences, demonstrations per
preference, prompt style, seed), varied one axis at a time around a base cell; every cell
trains a small TTP from scratch on the first `training_preferences` preferences of the
training pool x the first `demos_per_preference` expert sessions of each (one shared,
deterministic data directory: `ttp-drake generate` writes the same session for the same
seed, preference and index), then is evaluated closed loop on the same unseen-test
preferences and cases. A finished cell is one JSON row in `OUT/rows.jsonl` and is never
retrained (the study resumes cell by cell). Cells run in parallel through an executor:
local processes by default, a Ray cluster with `--ray ADDRESS`.

What is shrunk so that the grid finishes in hours on 2 CPU cores (`StudyConfig`): the
model (instance embedding 32 instead of the shipped 64, 16 slots), a fixed number of
updates per cell instead of early stopping, and the evaluation (a few unseen preferences x
episodes per cell). The temporal context of the paper's appendix is not an axis: the
shipped planner reads only the current observation of the situation (a window of 1), and
the prompt always holds every step of the demonstration.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path

from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.io import write_text_atomic
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.metrics import METRIC_KEYS

AXES: dict[str, tuple[int, ...]] = {
    "training_preferences": (1, 3, 7, 15, 30, 100),
    "demos_per_preference": (3, 10, 30, 100),
}
ROWS = "rows.jsonl"


@dataclass(frozen=True)
class Cell:
    training_preferences: int
    demos_per_preference: int
    prompt_style: str
    seed: int
    context_states: int = 1  # the situation window of the shipped model (see the module docstring)

    @property
    def key(self) -> str:
        return (f"P{self.training_preferences}-D{self.demos_per_preference}-C{self.context_states}-"
                f"{self.prompt_style}-s{self.seed}")


@dataclass
class StudyConfig:
    """The base cell and the shrunk training and evaluation of every cell."""

    base_preferences: int = 30
    base_demos: int = 10
    seeds: int = 2
    prompt_style: str = "expert_full"
    updates: int = 400
    eval_preferences: int = 10
    eval_episodes: int = 2
    eval_seed: int = 0
    data_seed: int = 0
    threads: int = 1
    device: str = "cpu"
    model: dict = field(default_factory=lambda: dict(
        category_dim=8, pose_dim=12, temporal_dim=8, marker_dim=4, ff_dim=64, num_slots=16,
        timestep_encoding="fourier", memory="slots+tokens", category_bias=True))
    train: dict = field(default_factory=lambda: dict(
        optimizer="adamw", lr=0.003, weight_decay=0.01, grad_clip=1.0, batch_pairs=16,
        decisions_per_pair=4, val_split="sessions", val_fraction=0.1, val_pairs=32, patience=1000))


def grid(axes: Sequence[str], sc: StudyConfig) -> list[Cell]:
    """Every cell of the axes, one axis varied at a time around the base, `sc.seeds` seeds
    each (a cell shared by two axes appears once)."""
    cells: dict[str, Cell] = {}
    for axis in axes:
        if axis not in AXES:
            raise UserError(f"--axes: {axis!r}: must be among {', '.join(AXES)}")
        for v in AXES[axis]:
            for seed in range(sc.seeds):
                p = v if axis == "training_preferences" else sc.base_preferences
                d = v if axis == "demos_per_preference" else sc.base_demos
                c = Cell(p, d, sc.prompt_style, seed)
                cells.setdefault(c.key, c)
    return list(cells.values())


def cell_preferences(n: int) -> list:
    return list(prefs_mod.training_pool()[:n])


def ensure_data(data_dir: Path, cells: Sequence[Cell], sc: StudyConfig, workers: int = 1) -> None:
    """Generate the sessions the cells need, per preference into DATA/<preference>/n<k>
    (resumable: files already there are kept; the generator's session i of a preference is
    the same for every k, so a cell takes the first of any directory that holds enough)."""
    from ttp_drake.task.generate import generate

    need: dict[str, tuple] = {}
    for c in cells:
        for p in cell_preferences(c.training_preferences):
            k = max(need.get(p.canonical_name, (p, 0))[1], c.demos_per_preference)
            need[p.canonical_name] = (p, k)
    for name, (p, k) in need.items():
        if not _source(data_dir, name, k):
            generate(data_dir / name / f"n{k}", [p], k, "full", sc.data_seed, workers, progress=False)


def _source(data_dir: Path, name: str, k: int) -> Path | None:
    """A generated directory holding at least k sessions of the preference, if any."""
    dirs = [d for d in (data_dir / name).glob("n*") if d.name[1:].isdigit() and int(d.name[1:]) >= k]
    return min(dirs, key=lambda d: int(d.name[1:])) if dirs else None


def _cell_samples(data_dir: Path, cell: Cell):
    """The cell's sessions: the first `demos_per_preference` of each of its preferences."""
    from ttp_drake.learning.data import sample_of
    from ttp_drake.task.generate import session_path
    from ttp_drake.task.session import Session

    out = {}
    for p in cell_preferences(cell.training_preferences):
        src = _source(data_dir, p.canonical_name, cell.demos_per_preference)
        if src is None:
            raise UserError(f"{data_dir}: no sessions of {p.canonical_name} for cell {cell.key}")
        paths = [session_path(src, p, i) for i in range(cell.demos_per_preference)]
        out[p.canonical_name] = [sample_of(Session.load(f), str(f)) for f in paths]
    return out


def run_cell(cell: Cell, data_dir: str, out_dir: str, sc: StudyConfig) -> dict:
    """Train and evaluate one cell; its JSON row. Runs in a worker process (or a Ray task)."""
    import torch

    from ttp_drake.learning import config as config_mod
    from ttp_drake.learning.evaluate import LearnedPolicy, evaluate_policy, make_cases
    from ttp_drake.learning.train import Trainer

    torch.set_num_threads(sc.threads)
    cfg = config_mod.from_dict({"model": {"kind": "ttp", **sc.model},
                                "train": {**sc.train, "max_updates": sc.updates, "val_every": sc.updates,
                                          "seed": cell.seed, "threads": sc.threads}}, "<study>")
    samples = _cell_samples(Path(data_dir), cell)
    ck_dir = Path(out_dir) / "cells" / cell.key
    t0 = time.perf_counter()
    tr = Trainer(data_dir, ck_dir, cfg, progress=False, samples=samples, force=True,
                 command=f"ttp-drake study scaling (cell {cell.key})", device=sc.device)
    res = tr.run()
    train_s = time.perf_counter() - t0
    cases = make_cases(list(prefs_mod.unseen_test()[: sc.eval_preferences]), sc.eval_episodes,
                       "unseen_preferences", sc.eval_seed, cell.prompt_style)
    rep = evaluate_policy(LearnedPolicy(tr.model, tr.cfg.model), cases, "unseen_preferences")
    return {**dataclasses.asdict(cell), **{k: rep[k] for k in METRIC_KEYS},
            "invalid_rate": rep["invalid_rate"], "failure_rate": rep["failure_rate"],
            "train_s": round(train_s, 1), "train_loop_s": round(res["elapsed_s"], 1),
            "updates": res["updates"], "sessions": sum(len(v) for v in samples.values()),
            "eval_episodes": rep["episodes"], "key": cell.key}


def read_rows(out: Path) -> list[dict]:
    f = out / ROWS
    if not f.is_file():
        return []
    rows = []
    for i, line in enumerate(f.read_text().splitlines()):
        if line.strip():
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as e:
                raise UserError(f"{f}: line {i + 1}: not a JSON row: {e.msg}") from None
    return rows


def append_row(out: Path, row: dict) -> None:
    """Rows are appended by rewriting the file atomically (a killed study leaves whole rows)."""
    rows = read_rows(out) + [row]
    write_text_atomic(out / ROWS, "".join(json.dumps(r, sort_keys=True) + "\n" for r in rows))


class LocalExecutor:
    """Cells in local worker processes (fork), `workers` at a time."""

    def __init__(self, workers: int):
        self.pool = ProcessPoolExecutor(max_workers=workers, mp_context=get_context("fork"))

    def map_unordered(self, fn, items, *args):
        futures = {self.pool.submit(fn, it, *args): it for it in items}
        for f in as_completed(futures):
            yield futures[f], f.result()

    def close(self):
        self.pool.shutdown()


class RayExecutor:
    """Cells as Ray tasks on the cluster at `address` (`pip install ttp-drake[ray]`); `local`
    starts a Ray instance on this machine for the run (and stops it after)."""

    def __init__(self, address: str, cpus_per_cell: int = 1):
        try:
            import ray
        except ImportError:
            raise UserError("--ray: the ray package is not installed "
                            "(pip install 'ttp-drake[ray]')") from None
        self.ray = ray
        try:
            ray.init(address=None if address == "local" else address, ignore_reinit_error=True,
                     log_to_driver=False, include_dashboard=False,
                     **({"num_cpus": 1} if address == "local" else {}))
        except (ConnectionError, RuntimeError, ValueError) as e:
            raise UserError(f"--ray: {address!r}: cannot connect: {str(e).splitlines()[0][:200]}") from None
        self.remote = ray.remote(num_cpus=cpus_per_cell)(run_cell)

    def map_unordered(self, fn, items, *args):
        pending = {self.remote.remote(it, *args): it for it in items}
        while pending:
            done, _ = self.ray.wait(list(pending), num_returns=1)
            for ref in done:
                yield pending.pop(ref), self.ray.get(ref)

    def close(self):
        self.ray.shutdown()


def run_study(out: str | Path, axes: Sequence[str], sc: StudyConfig, workers: int = 1,
              ray_address: str | None = None, progress: bool = True, data_dir: str | Path | None = None,
              cells: Sequence[Cell] | None = None) -> list[dict]:
    """Run every cell not yet in `OUT/rows.jsonl`; all rows (old and new) in grid order."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    data = Path(data_dir) if data_dir else out / "data"
    cells = list(cells) if cells is not None else grid(axes, sc)
    done = {r["key"]: r for r in read_rows(out)}
    todo = [c for c in cells if c.key not in done]
    ensure_data(data, todo, sc, workers)
    bar = tqdm(total=len(cells), initial=len(cells) - len(todo), desc="study cells", unit="cell",
               disable=not progress)
    ex = RayExecutor(ray_address) if ray_address else LocalExecutor(workers)
    try:
        for cell, row in ex.map_unordered(run_cell, todo, str(data), str(out), sc):
            append_row(out, row)
            done[cell.key] = row
            bar.update()
            bar.set_postfix(last=cell.key, ied=f"{row['inverse_edit_distance']:.3f}")
    finally:
        ex.close()
        bar.close()
    return [done[c.key] for c in cells if c.key in done]


# ---------------------------------------------------------------------------------- reports
def axis_rows(rows: Sequence[dict], axis: str, sc_base: dict) -> dict[int, list[dict]]:
    """Rows on one axis (the other axis at its base value), by axis value."""
    other = "demos_per_preference" if axis == "training_preferences" else "training_preferences"
    out: dict[int, list[dict]] = {}
    for r in rows:
        if r[other] == sc_base[other]:
            out.setdefault(r[axis], []).append(r)
    return dict(sorted(out.items()))


def table(rows: Sequence[dict], sc: StudyConfig) -> str:
    base = {"training_preferences": sc.base_preferences, "demos_per_preference": sc.base_demos}
    lines = ["| axis | value | seeds | PE | inverse edit | TE | category acc. | train s (mean) |",
             "|---|---|---|---|---|---|---|---|"]
    for axis in AXES:
        for v, rs in axis_rows(rows, axis, base).items():
            def stat(k, rs=rs):
                xs = [r[k] for r in rs]
                m = sum(xs) / len(xs)
                return f"{m:.3f} ({min(xs):.3f}-{max(xs):.3f})" if len(xs) > 1 else f"{m:.3f}"
            lines.append(f"| {axis} | {v} | {len(rs)} | " + " | ".join(stat(k) for k in METRIC_KEYS)
                         + f" | {sum(r['train_s'] for r in rs) / len(rs):.0f} |")
    return "\n".join(lines)


def plot(rows: Sequence[dict], sc: StudyConfig, path: Path) -> list[Path]:
    """One PNG per axis: each metric against the axis (mean, seed range shaded)."""
    from ttp_drake.learning import checkpoint as ck

    base = {"training_preferences": sc.base_preferences, "demos_per_preference": sc.base_demos}
    written = []
    for axis in AXES:
        by = axis_rows(rows, axis, base)
        if not by:
            continue
        fig, ax = ck.subplots(1)
        xs = list(by)
        for k in METRIC_KEYS:
            vals = [[r[k] for r in by[x]] for x in xs]
            mean = [sum(v) / len(v) for v in vals]
            ax.plot(xs, mean, marker="o", label=k.replace("_", " "))
            ax.fill_between(xs, [min(v) for v in vals], [max(v) for v in vals], alpha=0.2)
        ax.set_xscale("log")
        ax.set_xlabel(axis.replace("_", " ")), ax.set_ylabel("metric on unseen preferences")
        ax.set_ylim(0, 1.02), ax.legend(loc="lower right")
        p = path.parent / f"{path.stem}_{axis}.png"
        ck.write_png(p, fig)
        written.append(p)
    return written


def run(args) -> int:
    sc = StudyConfig(base_preferences=args.base_preferences, base_demos=args.base_demos, seeds=args.seeds,
                     prompt_style=args.prompt_style, updates=args.updates,
                     eval_preferences=args.eval_preferences, eval_episodes=args.eval_episodes,
                     device=args.device)
    from ttp_drake.task.demonstrations import check_style

    check_style(sc.prompt_style)
    axes = args.axes.split(",")
    cells = grid(axes, sc)
    if args.max_cells:
        cells = cells[: args.max_cells]
    t0 = time.perf_counter()
    rows = run_study(args.out, axes, sc, args.workers, args.ray, not args.no_progress, args.data, cells)
    wall = time.perf_counter() - t0
    out = Path(args.out)
    md = table(rows, sc)
    write_text_atomic(out / "table.md", md + "\n")
    pngs = plot(rows, sc, out / "scaling.png")
    print(md)
    print(f"{len(rows)} of {len(cells)} cells in {out / ROWS}; this run {wall:.0f} s; plots: "
          + ", ".join(str(p) for p in pngs))
    complete = len(rows) == len(cells) and all(math.isfinite(r["inverse_edit_distance"]) for r in rows)
    return 0 if complete else 1
