"""The one training loop of every learned planner: imitation (`train.Trainer`) and REINFORCE
(`reinforce.ReinforceTrainer`) differ only in their data, loss and validation (the hooks
below); the loop, the checkpoint files and resuming are written once, here.

A run: every update draws its batch from (seed, update) alone, computes the algorithm's
loss, steps the optimiser (and the learning-rate schedule, if any); every `val_every`
updates it validates, keeps the best weights (`model.safetensors`), writes the full trainer
state (`trainer_state.pt`), the curves (`history.csv`, `curves.png`) and the card, all
atomically. `--resume` restores model, optimiser, schedule, counters and curves, so a
resumed run performs the updates an uninterrupted one would. A resumed run keeps the config
it started with, except the stopping fields (`STOP_FIELDS`), taken from the given config
when `config_given` (so a finished run can be extended).
"""

from __future__ import annotations

import dataclasses
import math
import shlex
import sys
import time
from pathlib import Path

import torch
from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.learning import checkpoint as ck
from ttp_drake.learning.device import resolve
from ttp_drake.learning.model import build
from ttp_drake.outputs import staged_dir


def make_optimizer(params, t) -> torch.optim.Optimizer:
    """`t`: a TrainConfig or ReinforceConfig (optimizer, lr, momentum, dampening, weight_decay)."""
    if t.optimizer == "sgd":
        return torch.optim.SGD(params, lr=t.lr, momentum=t.momentum, dampening=t.dampening,
                               weight_decay=t.weight_decay)
    if t.optimizer == "adam":
        return torch.optim.Adam(params, lr=t.lr, weight_decay=t.weight_decay)
    return torch.optim.AdamW(params, lr=t.lr, weight_decay=t.weight_decay)


def limit_reached(update: int, elapsed_s: float, max_updates: int, max_minutes: float) -> str:
    """Why a run stops at its limits now, or "" while it may go on (max_minutes 0: no limit)."""
    if update >= max_updates:
        return f"max_updates {max_updates} reached"
    if max_minutes and elapsed_s >= 60 * max_minutes:
        return f"max_minutes {max_minutes} reached"
    return ""


def command_line() -> str:
    """How this process was started, as a user would type it."""
    argv = [shlex.quote(a) for a in sys.argv[1:]]
    if Path(sys.argv[0]).name == "ttp-drake":
        return "ttp-drake " + " ".join(argv)
    return "python -m ttp_drake.learning.train " + " ".join(argv)


class TrainingLoop:
    """A run of one algorithm. Subclasses set `algorithm`, `history_fields`, `stop_fields`,
    `section` (the config's recipe section: `train` or `reinforce`) and implement the hooks."""

    algorithm = ""
    section = ""
    history_fields: tuple[str, ...] = ()
    stop_fields: tuple[str, ...] = ("max_updates", "max_minutes", "threads")

    def __init__(self, out_dir: str | Path, cfg, resume: bool = False, progress: bool = True,
                 command: str | None = None, config_given: bool = True, on_validation=None,
                 device: str | torch.device = "cpu", force: bool = False, init: str | Path | None = None):
        """`on_validation(loop, row) -> bool`, if given, runs after every validation (the
        training benchmark's closed-loop checks); its time is not counted as training time;
        returning True stops the run. `init`: a checkpoint whose weights (and model config) a new
        run starts from, with a fresh optimiser (`--init`: fine-tuning)."""
        self.out, self.cfg, self.resume, self.progress = Path(out_dir), cfg, resume, progress
        self.command = command or command_line()
        self.config_given, self.on_validation = config_given, on_validation
        self.device = resolve(device)
        self.force = force  # a new run may replace the files of `out`
        self.init = Path(init) if init else None
        self._keep = resume  # the next write keeps `out`'s files (always, after the first)
        self.callback_s = 0.0
        self.rank, self.world = 0, 1

    # ------------------------------------------------------------------ hooks
    @property
    def recipe(self):
        return getattr(self.cfg, self.section)

    def config_from_state(self, data: dict, where: str):
        """The config a run was started with, from its trainer state."""
        raise NotImplementedError

    def prepare(self, state: dict | None) -> None:
        """Data and anything the model config depends on (before the model is built)."""

    def make_scheduler(self) -> torch.optim.lr_scheduler.LRScheduler | None:
        return None

    def loss(self) -> tuple[torch.Tensor, dict[str, float]]:
        """The loss of update `self.update` and its statistics (summed into the curves)."""
        raise NotImplementedError

    def train_row(self, sums: dict[str, float], n: int) -> dict[str, float]:
        """The curves' training columns from the statistics summed over `n` updates."""
        return {k: v / max(n, 1) for k, v in sums.items()}

    def validate(self) -> dict[str, float]:
        raise NotImplementedError

    def score(self, val: dict[str, float]) -> float:
        """Higher is better: the weights of the best validation are the ones kept."""
        raise NotImplementedError

    def extra_state(self) -> dict:
        return {}

    def restore(self, state: dict) -> None:
        """Restore what `extra_state` saved."""

    def plot(self, a1, a2) -> None:
        raise NotImplementedError

    def card(self) -> dict:
        raise NotImplementedError

    def postfix(self, sums: dict[str, float], n: int) -> dict[str, str]:
        return {}

    # ------------------------------------------------------------------ setup
    def _setup(self) -> None:
        state = ck.open_run(self.out, self.resume, self.force)
        if state is not None:
            if state.get("algorithm", "imitation") != self.algorithm:
                raise UserError(f"{self.out / ck.STATE_FILE}: a {state.get('algorithm', 'imitation')} run, "
                                f"not {self.algorithm} (train it with --algorithm "
                                f"{state.get('algorithm', 'imitation')})")
            given = self.recipe
            self.cfg = self.config_from_state(state["config"], str(self.out / ck.STATE_FILE))
            if self.config_given:
                setattr(self.cfg, self.section, dataclasses.replace(
                    self.recipe, **{k: getattr(given, k) for k in self.stop_fields}))
        torch.set_num_threads(self.recipe.threads)
        start = self._init_model() if state is None and self.init is not None else None
        self.prepare(state)
        torch.manual_seed(self.recipe.seed)
        self.model = build(self.cfg.model).to(self.device)
        if start is not None:
            try:
                self.model.load_state_dict(start)
            except RuntimeError as e:  # e.g. a GNN whose preference vocabulary the data changes
                raise UserError(f"--init: {self.init}: its weights do not fit this run's model: "
                                f"{str(e).splitlines()[0][:200]}") from None
        self.opt = make_optimizer(self.model.parameters(), self.recipe)
        self.sched = self.make_scheduler()
        self.update, self.elapsed, self.best, self.bad = 0, 0.0, -math.inf, 0
        self.best_val: dict = {}
        self.history: list[dict] = []
        self.stop_reason = ""
        if state is not None:
            self.model.load_state_dict(state["model"])
            self.opt.load_state_dict(state["optimizer"])
            if self.sched is not None:
                self.sched.load_state_dict(state["scheduler"])
            self.update, self.elapsed = int(state["update"]), float(state["elapsed_s"])
            self.best, self.bad = float(state["best"]), int(state.get("bad", 0))
            self.best_val = dict(state["best_val"])
            self.history = [dict(r) for r in state["history"]]
            torch.set_rng_state(state["torch_rng"])
            self.restore(state)

    def _init_model(self) -> dict:
        """The `--init` checkpoint's weights; its model config becomes the run's (a config file
        given must agree with it)."""
        model, mcfg, _card = ck.load_model(self.init)
        if self.config_given and mcfg != self.cfg.model:
            k = next(f.name for f in dataclasses.fields(mcfg)
                     if getattr(mcfg, f.name) != getattr(self.cfg.model, f.name))
            raise UserError(f"--init: {self.init}: its model has {k} = {getattr(mcfg, k)!r}, --config's "
                            f"model: section {getattr(self.cfg.model, k)!r} (fine-tuning keeps the model)")
        self.cfg.model = mcfg
        return model.state_dict()

    # ------------------------------------------------------------------ steps
    def train_step(self) -> dict[str, float]:
        loss, stats = self.loss()
        ck.check_loss(loss, self.update + 1, self.opt.param_groups[0]["lr"], self.out)
        self.opt.zero_grad(set_to_none=True)
        loss.backward()
        if self.recipe.grad_clip > 0:
            torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.recipe.grad_clip)
        self.opt.step()
        if self.sched is not None:
            self.sched.step()
        self.update += 1
        return stats

    # ------------------------------------------------------------------ files
    def _state(self) -> dict:
        state = {
            "algorithm": self.algorithm, "model": self.model.state_dict(), "optimizer": self.opt.state_dict(),
            "update": self.update, "elapsed_s": self.elapsed, "best": self.best, "bad": self.bad,
            "best_val": self.best_val, "history": self.history, "torch_rng": torch.get_rng_state(),
            "config": {"model": dataclasses.asdict(self.cfg.model),
                       self.section: dataclasses.asdict(self.recipe)},
            **self.extra_state(),
        }
        if self.sched is not None:
            state["scheduler"] = self.sched.state_dict()
        return state

    def _write(self, improved: bool) -> None:
        if self.rank != 0:
            return
        with staged_dir(self.out, keep=self._keep) as d:  # readers see the old set or the new
            if improved or not (d / ck.MODEL_FILE).exists():
                ck.save_model(d, self.model)
            ck.save_config(d, self.cfg)
            ck.save_state(d, self._state())
            ck.write_history(d, self.history, self.history_fields)
            fig, (a1, a2) = ck.subplots(2)
            self.plot(a1, a2)
            ck.write_png(d / "curves.png", fig)
            ck.write_card(d, self.card())
        self._keep = True

    def old_card(self) -> dict:
        """The card of the run being continued ({} for a new run, whose --out is replaced)."""
        return ck.read_card(self.out) if self._keep else {}

    def card_common(self, old: dict) -> dict:
        """The card's fields every algorithm writes."""
        return {
            "name": self.out.name,
            "model": dataclasses.asdict(self.cfg.model),
            "d_model": self.cfg.model.d_model,
            "parameters": sum(p.numel() for p in self.model.parameters()),
            "commands": list(dict.fromkeys(old.get("commands", []) + [self.command])),
            "evaluations": old.get("evaluations", {}),
            "notes": old.get("notes", []),
            **({"initialised_from": str(self.init)} if self.init else {}),
        }

    # ------------------------------------------------------------------ loop
    def run(self) -> dict:
        self._setup()
        r = self.recipe
        sums: dict[str, float] = {}
        n = 0
        bar = tqdm(total=r.max_updates, initial=self.update, desc=self.algorithm, unit="update",
                   disable=not self.progress or self.rank != 0, dynamic_ncols=True)
        start = time.perf_counter() - self.elapsed
        patience = getattr(r, "patience", 0)
        if patience and self.bad >= patience:
            self.stop_reason = "early stopping (patience reached before resume)"
        while not self.stop_reason:
            self.stop_reason = limit_reached(self.update, self.elapsed, r.max_updates, r.max_minutes)
            if self.stop_reason:
                break
            for k, v in self.train_step().items():
                sums[k] = sums.get(k, 0.0) + v
            n += 1
            self.elapsed = time.perf_counter() - start
            bar.update()
            bar.set_postfix(self.postfix(sums, n))
            if self.update % r.val_every and self.update < r.max_updates:
                continue
            v = self.validate()
            self.elapsed = time.perf_counter() - start
            row = {"update": self.update, **self.progress_columns(), "elapsed_s": round(self.elapsed, 1),
                   **self.train_row(sums, n), **v}
            self.history.append(row)
            sums, n = {}, 0
            score = self.score(v)
            improved = score > self.best  # ties: the first best is kept
            if improved:
                self.best, self.bad, self.best_val = score, 0, {**v, "update": self.update}
            else:
                self.bad += 1
            if patience and self.bad >= patience:
                self.stop_reason = f"early stopping: no better validation in {patience} validations"
            self._write(improved)
            if self.on_validation is not None:
                c0 = time.perf_counter()
                if self.on_validation(self, row):
                    self.stop_reason = "stopped by the validation callback"
                spent = time.perf_counter() - c0
                self.callback_s += spent
                start += spent  # callback time is not training time
        bar.close()
        self._write(False)  # the last state, so --resume after a finished run is a no-op
        return {"updates": self.update, "stop_reason": self.stop_reason, "best_val": self.best_val,
                "elapsed_s": self.elapsed, "out": str(self.out), **self.result_extras()}

    def progress_columns(self) -> dict:
        """Columns of a curve row after `update` (the epoch, episodes so far)."""
        return {}

    def result_extras(self) -> dict:
        return {}
