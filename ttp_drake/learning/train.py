"""Training: `ttp-drake train --data DIR --out CKPT [--resume] [--config FILE]`, or
data-parallel with `torchrun --nproc-per-node 2 -m ttp_drake.learning.train --data ... --out ...`
(gloo backend: every process takes its share of each batch, gradients are averaged, so the
updates are those of one process on the whole batch).

Every `val_every` updates: validation (teacher-forced loss, pick category accuracy, place
accuracy on fixed prompt-situation pairs), the best weights to `model.safetensors`, the full
trainer state to `trainer_state.pt`, the curves to `history.csv` and `curves.png`, and the
card; all atomic. `--resume` continues from `trainer_state.pt` with the model, optimiser,
scheduler, RNG and position in the data stream as they were, so a resumed run performs the
same updates as an uninterrupted one. `--init CKPT` starts a new run from another
checkpoint's weights and model config (fine-tuning) with a fresh optimiser and schedule.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

import torch
import torch.distributed as dist

from ttp_drake.errors import UserError
from ttp_drake.learning import config as config_mod
from ttp_drake.learning.config import Config
from ttp_drake.learning.data import (
    PairStream,
    load_samples,
    make_batch,
    split,
    validation_pairs,
)
from ttp_drake.learning.loop import TrainingLoop
from ttp_drake.learning.model import set_loss
from ttp_drake.outputs import check_outputs, writer_lock
from ttp_drake.task import preferences as prefs_mod

HISTORY_FIELDS = ("update", "epoch", "elapsed_s", "lr", "train_loss", "train_pick_acc",
                  "val_loss", "val_category_accuracy", "val_place_accuracy")


def batch_stats(logits: torch.Tensor, b) -> dict[str, torch.Tensor]:
    """Sums over a batch of decisions: loss, and correct picks (by category) and places."""
    d = b.decisions
    loss = set_loss(logits, d.target)
    choice = logits.argmax(-1)
    hit = d.cat_target.gather(1, choice.unsqueeze(1)).squeeze(1)
    pick = d.is_pick
    return {
        "loss_sum": loss.sum(), "n": torch.tensor(float(len(loss)), device=loss.device),
        "pick_hit": (hit & pick).sum().float(), "pick_n": pick.sum().float(),
        "place_hit": (hit & ~pick).sum().float(), "place_n": (~pick).sum().float(),
    }


def teacher_forced(model: torch.nn.Module, pairs, vocab: dict[str, int], chunk: int = 16) -> dict:
    """Sums of `batch_stats` over prompt-situation pairs, in inference mode (on the model's device)."""
    was_training = model.training
    model.eval()
    device = next(model.parameters()).device
    tot: dict[str, torch.Tensor] = {k: torch.tensor(0.0, device=device) for k in (
        "loss_sum", "n", "pick_hit", "pick_n", "place_hit", "place_n")}
    with torch.inference_mode():
        for i in range(0, len(pairs), chunk):
            b = make_batch(pairs[i:i + chunk], vocab).to(device)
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


# What a new run's card says the checkpoint is (a continued run keeps its card's).
DESCRIPTIONS = {
    "ttp": "TTP (Transformer Task Planner) for dishwasher loading: watches one demonstration (the "
           "prompt) and loads a new scene the same way, for preferences it never saw in training.",
    "gnn": "GNN-IL baseline checkpoint: attention over the situation's instances with a one-hot of "
           "the training preference (no prompt).",
}


class Trainer(TrainingLoop):
    """Imitation (TTP or GNN-IL) on expert sessions, data-parallel under torchrun (gloo: every
    process takes its share of each batch, DDP averages the gradients)."""

    algorithm = "imitation"
    section = "train"
    history_fields = HISTORY_FIELDS
    stop_fields = STOP_FIELDS

    def __init__(self, data_dir: str | Path, out_dir: str | Path, cfg: Config, resume: bool = False,
                 progress: bool = True, command: str | None = None, config_given: bool = True,
                 on_validation=None, samples=None, force: bool = False,
                 device: str | torch.device = "cpu", init: str | Path | None = None):
        """`samples`: sessions loaded already (the ablations and the scaling study reuse them)."""
        super().__init__(out_dir, cfg, resume, progress, command, config_given, on_validation, device,
                         force, init)
        self.data_dir = Path(data_dir)
        self._samples = samples
        self.world = int(os.environ.get("WORLD_SIZE", "1"))
        self.rank = int(os.environ.get("RANK", "0"))

    def config_from_state(self, data: dict, where: str) -> Config:
        return config_mod.from_dict(data, where)

    def prepare(self, state: dict | None) -> None:
        t = self.cfg.train
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("gloo")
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
        self.stream = PairStream(self.train_s, t.seed, t.batch_pairs, t.decisions_per_pair,
                                 t.prompt_shift_m, t.prompt_shift_fraction)
        self.val_pairs = validation_pairs(self.val_s, t.seed, t.val_pairs)
        self.n_sessions = sum(len(v) for v in samples.values())
        self.n_decisions = sum(len(s.decisions) for v in samples.values() for s in v)
        self.n_prompt_only = sum(not s.situation for v in samples.values() for s in v)

    def make_scheduler(self):
        t = self.cfg.train
        return torch.optim.lr_scheduler.LambdaLR(self.opt, lambda u: t.lr_decay ** (u // t.lr_decay_every))

    def _setup(self) -> None:
        super()._setup()
        self.ddp = (torch.nn.parallel.DistributedDataParallel(self.model) if self.world > 1
                    else self.model)

    def _my_pairs(self, pairs):
        return pairs[self.rank::self.world]

    def _reduce(self, stats: dict[str, torch.Tensor]) -> dict[str, float]:
        keys = sorted(stats)
        v = torch.stack([stats[k].detach().float() for k in keys]).cpu()
        if self.world > 1:
            dist.all_reduce(v)
        return dict(zip(keys, v.tolist()))

    def loss(self):
        b = make_batch(self._my_pairs(self.stream.batch(self.update)), self.vocab).to(self.device)
        stats = batch_stats(self.ddp(b.prompt, b.decisions, b.pair_index, b.pref_index), b)
        # Mean over this process's decisions; DDP averages over processes.
        return stats["loss_sum"] / stats["n"], self._reduce(stats)

    def train_row(self, sums, n):
        return {"lr": self.sched.get_last_lr()[0],
                "train_loss": sums.get("loss_sum", 0.0) / max(sums.get("n", 0), 1),
                "train_pick_acc": sums.get("pick_hit", 0.0) / max(sums.get("pick_n", 0), 1)}

    def postfix(self, sums, n):
        return {"loss": f"{sums['loss_sum'] / max(sums['n'], 1):.3f}",
                "acc": f"{sums['pick_hit'] / max(sums['pick_n'], 1):.3f}"}

    def progress_columns(self):
        return {"epoch": round(self.stream.epoch_of(self.update), 3)}

    def validate(self) -> dict[str, float]:
        return summary(self._reduce(teacher_forced(self.model, self._my_pairs(self.val_pairs), self.vocab)))

    def score(self, val):
        return -val["val_loss"]  # lower validation loss is better

    def plot(self, a1, a2) -> None:
        u = [r["update"] for r in self.history]
        a1.plot(u, [r["train_loss"] for r in self.history], label="train")
        a1.plot(u, [r["val_loss"] for r in self.history], label="validation")
        a1.set_xlabel("update"), a1.set_ylabel("loss"), a1.legend()
        a2.plot(u, [r["train_pick_acc"] for r in self.history], label="train pick (category)")
        a2.plot(u, [r["val_category_accuracy"] for r in self.history], label="val category")
        a2.plot(u, [r["val_place_accuracy"] for r in self.history], label="val place")
        a2.set_xlabel("update"), a2.set_ylabel("accuracy"), a2.set_ylim(0, 1.02), a2.legend()

    def card(self) -> dict:
        old = self.old_card()
        t = self.cfg.train
        return {
            **self.card_common(old),
            "description": old.get("description", DESCRIPTIONS[self.cfg.model.kind]),
            "data": {
                "dir": str(self.data_dir), "sessions": self.n_sessions,
                "train_sessions": sum(len(v) for v in self.train_s.values()),
                "val_sessions": sum(len(v) for v in self.val_s.values()),
                "prompt_only_sessions": self.n_prompt_only,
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
                "threads": t.threads, "world_size": self.world, "device": str(self.device),
                "stop_reason": self.stop_reason, "best_val": self.best_val,
            },
        }

    def run(self) -> dict:
        res = super().run()
        if self.world > 1:
            dist.barrier()
        return res


def load_config(path: str | None) -> Config:
    return config_mod.load(path) if path else Config()


def add_arguments(p: argparse.ArgumentParser) -> None:
    from ttp_drake.learning.cli_args import add_train_arguments

    add_train_arguments(p)


def run(args) -> int:
    if args.init and args.resume:
        raise UserError(f"--init: {args.init}: not with --resume (a resumed run has its own weights)")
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
                                        "--generate": args.generate, "--init": args.init},
                  directories=("--out",))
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
        for kind, n in (("dynamic", args.dynamic_sessions_per_preference),
                        ("person", args.person_sessions_per_preference)):
            if n > 0:
                d = generate(Path(args.data) / kind, prefs.load(args.generate), n, kind, args.seed,
                             args.workers, progress=not args.no_progress)
                print(f"{d.written} {kind} sessions generated into {d.out_dir} ({d.skipped} already there)")

    res = Trainer(args.data, args.out, cfg, resume=args.resume, progress=not args.no_progress,
                  config_given=args.config is not None, force=args.force, device=args.device,
                  init=args.init).run()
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
