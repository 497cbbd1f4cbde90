"""Training: `ttp-drake train --data DIR --out CKPT [--resume] [--config FILE]`, or
data-parallel with `torchrun --nproc-per-node 2 -m ttp_drake.learning.train --data ... --out ...`
(gloo backend: every process takes its share of each batch, gradients are averaged, so the
updates are those of one process on the whole batch).

Every `val_every` updates: validation (teacher-forced loss, pick category accuracy, place
accuracy on fixed prompt-situation pairs), the best weights to `model.safetensors`, the full
trainer state to `trainer_state.pt`, the curves to `history.csv` and `curves.png`, and the
card; all atomic. `--resume` continues from `trainer_state.pt` with the model, optimiser,
scheduler, RNG and position in the data stream as they were, so a resumed run performs the
same updates as an uninterrupted one.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import shlex
import sys
import time
from pathlib import Path

import torch
import torch.distributed as dist
from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.learning import checkpoint as ck
from ttp_drake.learning import config as config_mod
from ttp_drake.learning.config import Config
from ttp_drake.learning.data import (
    PairStream,
    load_samples,
    make_batch,
    split,
    validation_pairs,
)
from ttp_drake.learning.model import build, set_loss
from ttp_drake.outputs import check_outputs, staged_dir, writer_lock
from ttp_drake.task import preferences as prefs_mod

HISTORY_FIELDS = ("update", "epoch", "elapsed_s", "lr", "train_loss", "train_pick_acc",
                  "val_loss", "val_category_accuracy", "val_place_accuracy")


def make_optimizer(params, t: config_mod.TrainConfig | config_mod.ReinforceConfig) -> torch.optim.Optimizer:
    if t.optimizer == "sgd":
        return torch.optim.SGD(params, lr=t.lr, momentum=t.momentum, dampening=t.dampening,
                               weight_decay=t.weight_decay)
    if t.optimizer == "adam":
        return torch.optim.Adam(params, lr=t.lr, weight_decay=t.weight_decay)
    return torch.optim.AdamW(params, lr=t.lr, weight_decay=t.weight_decay)


def batch_stats(logits: torch.Tensor, b) -> dict[str, torch.Tensor]:
    """Sums over a batch of decisions: loss, and correct picks (by category) and places."""
    d = b.decisions
    loss = set_loss(logits, d.target)
    choice = logits.argmax(-1)
    hit = d.cat_target.gather(1, choice.unsqueeze(1)).squeeze(1)
    pick = d.is_pick
    return {
        "loss_sum": loss.sum(), "n": torch.tensor(float(len(loss))),
        "pick_hit": (hit & pick).sum().float(), "pick_n": pick.sum().float(),
        "place_hit": (hit & ~pick).sum().float(), "place_n": (~pick).sum().float(),
    }


def command_line() -> str:
    """How this process was started, as a user would type it."""
    argv = [shlex.quote(a) for a in sys.argv[1:]]
    if Path(sys.argv[0]).name == "ttp-drake":
        return "ttp-drake " + " ".join(argv)
    return "python -m ttp_drake.learning.train " + " ".join(argv)


def teacher_forced(model: torch.nn.Module, pairs, vocab: dict[str, int], chunk: int = 16) -> dict:
    """Sums of `batch_stats` over prompt-situation pairs, in inference mode."""
    was_training = model.training
    model.eval()
    tot: dict[str, torch.Tensor] = {k: torch.tensor(0.0) for k in (
        "loss_sum", "n", "pick_hit", "pick_n", "place_hit", "place_n")}
    with torch.inference_mode():
        for i in range(0, len(pairs), chunk):
            b = make_batch(pairs[i:i + chunk], vocab)
            s = batch_stats(model(b.prompt, b.decisions, b.pair_index, b.pref_index), b)
            for k, v in s.items():
                tot[k] = tot[k] + v
    model.train(was_training)
    return tot


def summary(r: dict[str, float]) -> dict[str, float]:
    return {"val_loss": r["loss_sum"] / max(r["n"], 1),
            "val_category_accuracy": r["pick_hit"] / max(r["pick_n"], 1),
            "val_place_accuracy": r["place_hit"] / max(r["place_n"], 1)}


STOP_FIELDS = ("max_updates", "max_minutes", "patience", "threads")


def limit_reached(update: int, elapsed_s: float, max_updates: int, max_minutes: float) -> str:
    """Why a run stops at its limits now, or "" while it may go on (max_minutes 0: no limit)."""
    if update >= max_updates:
        return f"max_updates {max_updates} reached"
    if max_minutes and elapsed_s >= 60 * max_minutes:
        return f"max_minutes {max_minutes} reached"
    return ""


class Trainer:
    """One training run. On `resume`, the run keeps the config it started with, except the
    stopping fields (max_updates, max_minutes, patience, threads), which are taken from `cfg`
    when `config_given` (so a finished run can be extended)."""

    def __init__(self, data_dir: str | Path, out_dir: str | Path, cfg: Config, resume: bool = False,
                 progress: bool = True, command: str | None = None, config_given: bool = True,
                 on_validation=None, samples=None, force: bool = False):
        """`on_validation(trainer, row) -> bool`, if given, runs after every validation (the
        training benchmark's closed-loop checks); its time is not counted as training time;
        returning True stops the run."""
        self.on_validation = on_validation
        self._samples = samples  # already loaded sessions (the ablations reuse them)
        self.callback_s = 0.0
        self.data_dir, self.out = Path(data_dir), Path(out_dir)
        self.cfg = cfg
        self.config_given = config_given
        self.resume = resume
        self.force = force  # a new run may replace the files of --out
        self._keep = resume  # the next write keeps --out's files (always, after the first)
        self.progress = progress
        self.command = command or command_line()
        self.world = int(os.environ.get("WORLD_SIZE", "1"))
        self.rank = int(os.environ.get("RANK", "0"))

    # ------------------------------------------------------------------ setup
    def _setup(self) -> None:
        t = self.cfg.train
        torch.set_num_threads(t.threads)
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("gloo")
        state = ck.open_run(self.out, self.resume, self.force)
        if state is not None:  # a resumed run keeps the config it started with
            given = self.cfg.train
            self.cfg = config_mod.from_dict(state["config"], str(self.out / ck.STATE_FILE))
            if self.config_given:
                self.cfg.train = dataclasses.replace(
                    self.cfg.train, **{k: getattr(given, k) for k in STOP_FIELDS})
            t = self.cfg.train
            torch.set_num_threads(t.threads)
        samples = self._samples or load_samples(self.data_dir, t.pick_target == "category",
                                                self.progress and self.rank == 0)
        unseen = {p.canonical_name for p in prefs_mod.unseen_test()}
        self.unseen_used = sorted(unseen & set(samples))
        mode = t.val_split
        if mode == "auto":
            mode = "preferences" if self.cfg.model.kind == "ttp" and len(samples) >= 10 else "sessions"
        self.val_mode = mode
        self.train_s, self.val_s = split(samples, mode, t.val_fraction, t.seed)
        self.vocab = {p: i for i, p in enumerate(sorted(self.train_s))}
        if self.cfg.model.kind == "gnn" and self.cfg.model.num_preferences < len(self.vocab):
            self.cfg.model = dataclasses.replace(self.cfg.model, num_preferences=len(self.vocab))
        self.stream = PairStream(self.train_s, t.seed, t.batch_pairs, t.decisions_per_pair)
        self.val_pairs = validation_pairs(self.val_s, t.seed, t.val_pairs)
        self.n_sessions = sum(len(v) for v in samples.values())
        self.n_decisions = sum(len(s.decisions) for v in samples.values() for s in v)

        torch.manual_seed(t.seed)
        self.model = build(self.cfg.model)
        self.opt = make_optimizer(self.model.parameters(), t)
        self.sched = torch.optim.lr_scheduler.LambdaLR(
            self.opt, lambda u: t.lr_decay ** (u // t.lr_decay_every))
        self.update, self.elapsed, self.best, self.bad = 0, 0.0, math.inf, 0
        self.best_val: dict = {}
        self.history: list[dict] = []
        self.stop_reason = ""
        if state is not None:
            self.model.load_state_dict(state["model"])
            self.opt.load_state_dict(state["optimizer"])
            self.sched.load_state_dict(state["scheduler"])
            self.update, self.elapsed = int(state["update"]), float(state["elapsed_s"])
            self.best, self.bad = float(state["best"]), int(state["bad"])
            self.best_val = dict(state["best_val"])
            self.history = [dict(r) for r in state["history"]]
            torch.set_rng_state(state["torch_rng"])
        self.ddp = (torch.nn.parallel.DistributedDataParallel(self.model) if self.world > 1
                    else self.model)

    # ------------------------------------------------------------------ steps
    def _my_pairs(self, pairs):
        return pairs[self.rank::self.world]

    def _reduce(self, stats: dict[str, torch.Tensor]) -> dict[str, float]:
        keys = sorted(stats)
        v = torch.stack([stats[k].detach().float() for k in keys])
        if self.world > 1:
            dist.all_reduce(v)
        return dict(zip(keys, v.tolist()))

    def validate(self) -> dict[str, float]:
        return summary(self._reduce(teacher_forced(self.model, self._my_pairs(self.val_pairs), self.vocab)))

    def train_step(self) -> dict[str, float]:
        pairs = self._my_pairs(self.stream.batch(self.update))
        b = make_batch(pairs, self.vocab)
        logits = self.ddp(b.prompt, b.decisions, b.pair_index, b.pref_index)
        stats = batch_stats(logits, b)
        # Mean over this process's decisions; DDP averages over processes.
        loss = stats["loss_sum"] / stats["n"]
        ck.check_loss(loss, self.update + 1, self.sched.get_last_lr()[0], self.out)
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        if self.cfg.train.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.train.grad_clip)
        self.opt.step()
        self.sched.step()
        self.update += 1
        return self._reduce(stats)

    # ------------------------------------------------------------------ files
    def _state(self) -> dict:
        return {
            "model": self.model.state_dict(), "optimizer": self.opt.state_dict(),
            "scheduler": self.sched.state_dict(), "update": self.update,
            "elapsed_s": self.elapsed, "best": self.best, "bad": self.bad,
            "best_val": self.best_val, "history": self.history,
            "torch_rng": torch.get_rng_state(),
            "config": {"model": dataclasses.asdict(self.cfg.model),
                       "train": dataclasses.asdict(self.cfg.train)},
        }

    def card(self) -> dict:
        old = ck.read_card(self.out) if self._keep else {}
        t = self.cfg.train
        card = {
            "name": self.out.name,
            "description": old.get("description", "TTP checkpoint" if self.cfg.model.kind == "ttp"
                                   else "GNN-IL baseline checkpoint"),
            "model": dataclasses.asdict(self.cfg.model),
            "d_model": self.cfg.model.d_model,
            "parameters": sum(p.numel() for p in self.model.parameters()),
            "data": {
                "dir": str(self.data_dir), "sessions": self.n_sessions,
                "train_sessions": sum(len(v) for v in self.train_s.values()),
                "val_sessions": sum(len(v) for v in self.val_s.values()),
                "decisions": self.n_decisions,
                "train_preferences": sorted(self.train_s),
                "val_preferences": sorted(self.val_s) if self.val_mode == "preferences" else [],
                "val_split": self.val_mode,
                "unseen_test_used": self.unseen_used or "none",
                "preference_vocabulary": sorted(self.vocab, key=self.vocab.get),
            },
            "training": {
                "algorithm": "imitation", "optimizer": t.optimizer, "recipe": dataclasses.asdict(t),
                "updates": self.update,
                "epochs": self.stream.epoch_of(self.update), "elapsed_s": self.elapsed,
                "threads": t.threads, "world_size": self.world, "stop_reason": self.stop_reason,
                "best_val": self.best_val,
            },
            "commands": list(dict.fromkeys(old.get("commands", []) + [self.command])),
            "evaluations": old.get("evaluations", {}),
            "notes": old.get("notes", []),
        }
        return card

    def _write(self, improved: bool) -> None:
        if self.rank != 0:
            return
        with staged_dir(self.out, keep=self._keep) as d:  # readers see the old set or the new
            if improved or not (d / ck.MODEL_FILE).exists():
                ck.save_model(d, self.model)
            ck.save_config(d, self.cfg)
            ck.save_state(d, self._state())
            self._write_curves(d)
            ck.write_card(d, self.card())
        self._keep = True

    def _write_curves(self, d: Path) -> None:
        ck.write_history(d, self.history, HISTORY_FIELDS)
        fig, (a1, a2) = ck.subplots(2)
        u = [r["update"] for r in self.history]
        a1.plot(u, [r["train_loss"] for r in self.history], label="train")
        a1.plot(u, [r["val_loss"] for r in self.history], label="validation")
        a1.set_xlabel("update"), a1.set_ylabel("loss"), a1.legend()
        a2.plot(u, [r["train_pick_acc"] for r in self.history], label="train pick (category)")
        a2.plot(u, [r["val_category_accuracy"] for r in self.history], label="val category")
        a2.plot(u, [r["val_place_accuracy"] for r in self.history], label="val place")
        a2.set_xlabel("update"), a2.set_ylabel("accuracy"), a2.set_ylim(0, 1.02), a2.legend()
        ck.write_png(d / "curves.png", fig)

    # ------------------------------------------------------------------ loop
    def run(self) -> dict:
        self._setup()
        t = self.cfg.train
        acc = {"loss_sum": 0.0, "n": 0.0, "pick_hit": 0.0, "pick_n": 0.0}
        bar = tqdm(total=t.max_updates, initial=self.update, desc="training", unit="update",
                   disable=not self.progress or self.rank != 0, dynamic_ncols=True)
        start = time.perf_counter() - self.elapsed
        if self.bad >= t.patience:
            self.stop_reason = "early stopping (patience reached before resume)"
        while not self.stop_reason:
            self.stop_reason = limit_reached(self.update, self.elapsed, t.max_updates, t.max_minutes)
            if self.stop_reason:
                break
            s = self.train_step()
            for k in acc:
                acc[k] += s[k]
            self.elapsed = time.perf_counter() - start
            bar.update()
            bar.set_postfix(loss=f"{acc['loss_sum'] / max(acc['n'], 1):.3f}",
                            acc=f"{acc['pick_hit'] / max(acc['pick_n'], 1):.3f}")
            if self.update % t.val_every == 0 or self.update >= t.max_updates:
                v = self.validate()
                row = {"update": self.update, "epoch": round(self.stream.epoch_of(self.update), 3),
                       "elapsed_s": round(self.elapsed, 1), "lr": self.sched.get_last_lr()[0],
                       "train_loss": acc["loss_sum"] / max(acc["n"], 1),
                       "train_pick_acc": acc["pick_hit"] / max(acc["pick_n"], 1), **v}
                self.history.append(row)
                acc = {k: 0.0 for k in acc}
                # Lower validation loss is better; ties broken by nothing (first best kept).
                improved = v["val_loss"] < self.best
                if improved:
                    self.best, self.bad, self.best_val = v["val_loss"], 0, {**v, "update": self.update}
                else:
                    self.bad += 1
                if self.bad >= t.patience:
                    self.stop_reason = (f"early stopping: no better validation loss in {t.patience} "
                                        "validations")
                self._write(improved)
                if self.on_validation is not None:
                    c0 = time.perf_counter()
                    if self.on_validation(self, row):
                        self.stop_reason = "stopped by the validation callback"
                    spent = time.perf_counter() - c0
                    self.callback_s += spent
                    start += spent  # callback time is not training time
                bar.set_postfix(loss=f"{row['train_loss']:.3f}", val_acc=f"{v['val_category_accuracy']:.3f}",
                                val_place=f"{v['val_place_accuracy']:.3f}")
        bar.close()
        self._write(False)  # the last state, so --resume after a finished run is a no-op
        if self.world > 1:
            dist.barrier()
        return {"updates": self.update, "stop_reason": self.stop_reason, "best_val": self.best_val,
                "elapsed_s": self.elapsed, "out": str(self.out)}


def load_config(path: str | None) -> Config:
    return config_mod.load(path) if path else Config()


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ttp_drake.learning.cli_args import add_train_arguments

    add_train_arguments(p)


def run(args) -> int:
    if args.algorithm == "reinforce":
        from ttp_drake.learning import reinforce

        return reinforce.run(args)
    if not args.data:
        raise UserError("--data: required for --algorithm imitation (a directory of sessions, "
                        "`ttp-drake generate --out DIR`)")
    if args.preferences:
        raise UserError("--preferences: only for --algorithm reinforce (imitation trains on the "
                        "preferences of --data; --generate PREFERENCES makes that data)")
    cfg = load_config(args.config)
    check_outputs({"--out": args.out}, {"--data": args.data, "--config": args.config,
                                        "--generate": args.generate}, directories=("--out",))
    if args.generate:  # the generator writes DATA/preferences.yaml
        check_outputs({"--data": Path(args.data) / "preferences.yaml"}, {"--generate": args.generate})
    if int(os.environ.get("RANK", "0")) == 0:  # rank 0 writes; the lock is its
        with writer_lock(args.out):
            return _run(args, cfg)
    return _run(args, cfg)


def _run(args, cfg: Config) -> int:
    if getattr(args, "generate", None) and int(os.environ.get("WORLD_SIZE", "1")) > 1:
        raise UserError("--generate: run the generator before torchrun, not inside it")
    if getattr(args, "generate", None):
        from ttp_drake.task import preferences as prefs
        from ttp_drake.task.generate import generate

        if args.sessions_per_preference < 1:
            raise UserError(f"--sessions-per-preference: {args.sessions_per_preference}: must be >= 1")
        r = generate(args.data, prefs.load(args.generate), args.sessions_per_preference, "full",
                     args.seed, args.workers, progress=not args.no_progress)
        print(f"{r.written} sessions generated into {args.data} ({r.skipped} already there)")
        if args.dynamic_sessions_per_preference > 0:
            d = generate(Path(args.data) / "dynamic", prefs.load(args.generate),
                         args.dynamic_sessions_per_preference, "dynamic", args.seed, args.workers,
                         progress=not args.no_progress)
            print(f"{d.written} dynamic sessions generated into {d.out_dir} ({d.skipped} already there)")

    res = Trainer(args.data, args.out, cfg, resume=args.resume, progress=not args.no_progress,
                  config_given=args.config is not None, force=args.force).run()
    if int(os.environ.get("RANK", "0")) == 0:
        bv = res["best_val"]
        print(f"trained {res['updates']} updates in {res['elapsed_s']:.0f} s ({res['stop_reason']}); "
              f"best validation: loss {bv.get('val_loss', float('nan')):.4f}, category accuracy "
              f"{bv.get('val_category_accuracy', float('nan')):.4f}, place accuracy "
              f"{bv.get('val_place_accuracy', float('nan')):.4f}; checkpoint {res['out']}")
    if dist.is_initialized():
        dist.destroy_process_group()
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m ttp_drake.learning.train",
                                description=__doc__.splitlines()[0])
    add_arguments(p)
    args = p.parse_args(argv)
    try:
        return run(args)
    except UserError as e:
        print(f"ttp-drake train: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
