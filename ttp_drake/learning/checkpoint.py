"""Checkpoint directories (docs/design.md §3): `model.safetensors` (state dict only),
`config.yaml` (the architecture, and the training recipe that made it), `card.md` and
`card.json` (training preferences, data size, commands, metrics), and, while training,
`trainer_state.pt` (model, optimiser, scheduler, position in the data stream, curves;
tensors and plain values only, read with `torch.load(weights_only=True)`). The whole
directory is written as one set (`ttp_drake.outputs.staged_dir`); loaded weights must be
finite.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Sequence
from pathlib import Path

import torch
from safetensors import SafetensorError
from safetensors.torch import load as st_load
from safetensors.torch import save as st_save
from torch import nn

from ttp_drake.errors import UserError, field_error
from ttp_drake.io import read_bytes, read_json, write_bytes_atomic, write_json_atomic, write_text_atomic
from ttp_drake.learning import config as config_mod
from ttp_drake.learning.config import Config, ModelConfig, RLConfig
from ttp_drake.learning.model import build
from ttp_drake.outputs import read_set

MODEL_FILE = "model.safetensors"
CONFIG_FILE = "config.yaml"
STATE_FILE = "trainer_state.pt"
CARD_JSON = "card.json"
CARD_MD = "card.md"
MAX_WEIGHTS_BYTES = 4 << 30  # a checkpoint of this project is a few MB


def save_model(out: Path, model: nn.Module) -> None:
    sd = {k: v.detach().cpu().contiguous() for k, v in model.state_dict().items()}
    write_bytes_atomic(out / MODEL_FILE, st_save(sd))


def save_config(out: Path, cfg: Config | RLConfig) -> None:
    write_text_atomic(out / CONFIG_FILE, config_mod.to_yaml(cfg))


def load_model(ckpt: str | Path) -> tuple[nn.Module, ModelConfig, dict]:
    """Rebuild a model from a checkpoint directory: (model in eval mode, its config, card)."""
    ckpt = Path(ckpt)
    if not ckpt.is_dir():
        raise UserError(f"{ckpt}: checkpoint directory does not exist")
    return read_set(ckpt, _load_model)  # a training run may replace the set meanwhile


def _load_model(ckpt: Path) -> tuple[nn.Module, ModelConfig, dict]:
    for f in (MODEL_FILE, CONFIG_FILE):
        if not (ckpt / f).is_file():
            raise UserError(f"{ckpt}: not a checkpoint (missing {f})")
    cfg = config_mod.load_model_config(ckpt / CONFIG_FILE)
    model = build(cfg)
    path = ckpt / MODEL_FILE
    try:
        sd = st_load(read_bytes(path, "weights", MAX_WEIGHTS_BYTES))
    except SafetensorError as e:
        raise UserError(f"{path}: not a safetensors file (truncated?): {str(e)[:120]}") from None
    check_finite(sd, path)
    try:
        model.load_state_dict(sd)
    except RuntimeError as e:
        raise UserError(f"{ckpt / MODEL_FILE}: weights do not fit {ckpt / CONFIG_FILE}: "
                        f"{str(e).splitlines()[0][:200]}") from None
    model.eval()
    card = read_card(ckpt)
    return model, cfg, card


def check_finite(state_dict: dict, path: object) -> None:
    """Every floating-point tensor finite, or a UserError naming the file and the tensor."""
    for k, v in state_dict.items():
        if isinstance(v, torch.Tensor) and v.is_floating_point() and not bool(torch.isfinite(v).all()):
            bad = int((~torch.isfinite(v)).sum())
            raise field_error(path, k, f"{bad} of {v.numel()} values", "not finite (NaN or inf)")


def read_card(ckpt: Path) -> dict:
    p = Path(ckpt) / CARD_JSON
    if not p.is_file():
        return {}
    card = read_json(p, "model card")
    if not isinstance(card, dict):
        raise field_error(p, "<top>", card, "a model card is a JSON object")
    return card


def save_state(out: Path, state: dict) -> None:
    buf = io.BytesIO()
    torch.save(state, buf)
    write_bytes_atomic(out / STATE_FILE, buf.getvalue())


STATE_KEYS = ("model", "optimizer", "update", "elapsed_s", "best", "best_val", "history", "config")


def load_state(out: Path) -> dict | None:
    p = out / STATE_FILE
    if not p.is_file():
        return None
    data = read_bytes(p, "trainer state", MAX_WEIGHTS_BYTES)
    try:
        state = torch.load(io.BytesIO(data), weights_only=True, map_location="cpu")
    except Exception as e:  # truncated zip, a pickle of other things: torch raises many kinds
        raise UserError(f"{p}: not a trainer state (truncated?): "
                        f"{' '.join(str(e).split())[:120]}") from None
    if not isinstance(state, dict) or any(k not in state for k in STATE_KEYS):
        raise UserError(f"{p}: not a trainer state (expected the keys {', '.join(STATE_KEYS)})")
    if not isinstance(state["model"], dict):
        raise field_error(p, "model", type(state["model"]).__name__, "must be a state dict")
    check_finite(state["model"], p)
    return state


def open_run(out: Path, resume: bool, force: bool) -> dict | None:
    """The trainer state to resume from (None: a new run), after the checks of `--out`:
    `--resume` needs a state; a new run into a directory holding files needs `--force`
    (those files are then replaced as a set, not mixed with the new ones)."""
    if out.exists() and not out.is_dir():
        raise UserError(f"--out: {out}: exists and is not a directory")
    if resume:
        state = load_state(out)
        if state is None:
            raise UserError(f"--resume: {out}: holds no trainer state ({STATE_FILE}) to resume; "
                            "train without --resume to start a new run")
        return state
    if (out / STATE_FILE).exists() and not force:
        raise UserError(f"{out}: holds a training run already; pass --resume to continue "
                        f"it, --force to replace it, or choose another --out")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise UserError(f"--out: {out}: holds files this training did not make (a checkpoint "
                        "from elsewhere?); pass --force to replace them, or choose another --out")
    return None


def check_loss(loss: torch.Tensor, update: int, lr: float, out: Path) -> None:
    """Stops a run whose loss is NaN or inf: the next weights would be garbage, and the last
    checkpoint written is the last good one."""
    if not bool(torch.isfinite(loss)):
        raise UserError(f"{out}: training stopped at update {update}: the loss is {float(loss.detach())} "
                        f"(not finite) at learning rate {lr:g}; lower the learning rate or check "
                        "the data; the checkpoint keeps the last finite weights")


def write_history(out: Path, rows: Sequence[dict], fields: Sequence[str]) -> None:
    """The training curves as `history.csv` (one row per validation; missing values empty)."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(fields))
    w.writeheader()
    for r in rows:
        w.writerow({k: r.get(k, "") for k in fields})
    write_text_atomic(out / "history.csv", buf.getvalue())


def subplots(ncols: int):
    """A matplotlib (figure, axes) on the Agg backend, for `write_png`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(1, ncols, figsize=(4.5 * ncols, 3.5))


def write_png(path: Path, fig) -> None:
    import matplotlib.pyplot as plt

    fig.tight_layout()
    png = io.BytesIO()
    fig.savefig(png, format="png", dpi=90)
    plt.close(fig)
    write_bytes_atomic(path, png.getvalue())


def write_card(out: Path, card: dict) -> None:
    write_json_atomic(out / CARD_JSON, card)
    write_text_atomic(out / CARD_MD, card_markdown(card))


def _fmt(v) -> str:
    if v is None:  # a metric the evaluation that wrote this row did not compute
        return "-"
    return f"{v:.4f}" if isinstance(v, float) else str(v)


def card_markdown(card: dict) -> str:
    lines = [f"# Model card: {card.get('name', 'checkpoint')}", ""]
    if card.get("description"):
        lines += [card["description"], ""]
    m = card.get("model", {})
    lines += ["## Model", "", f"- kind: {m.get('kind')}, parameters: {card.get('parameters')}",
              f"- config: `config.yaml` (instance embedding {card.get('d_model')})", ""]
    t = card.get("training", {})
    if t.get("algorithm") == "reinforce":
        lines += _reinforce_lines(card)
    else:
        lines += _imitation_lines(card)
    cmds = card.get("commands", [])
    if cmds:
        lines += ["## Commands", ""] + [f"    {c}" for c in cmds] + [""]
    ev = card.get("evaluations", {})
    if ev:
        keys = ["packing_efficiency", "inverse_edit_distance", "consistent_inverse_edit_distance",
                "temporal_efficiency", "category_accuracy", "invalid_rate"]
        lines += ["## Evaluation (closed loop, `ttp-drake evaluate`)", "",
                  "| setting | policy | episodes | " + " | ".join(keys) + " |",
                  "|---|---|---|" + "---|" * len(keys)]
        for setting, rep in ev.items():
            for pol, row in rep.get("policies", {}).items():
                lines.append(f"| {setting} | {pol} | {row.get('episodes')} | "
                             + " | ".join(_fmt(row.get(k)) for k in keys) + " |")
        lines += [""] + [f"- {s}: `{r.get('command')}`" for s, r in ev.items()] + [""]
    if card.get("notes"):
        lines += ["## Notes", ""] + [f"- {n}" for n in card["notes"]] + [""]
    return "\n".join(lines)


def _imitation_lines(card: dict) -> list[str]:
    d = card.get("data", {})
    lines = ["## Training data", "",
             f"- data directory: `{d.get('dir')}`",
             f"- sessions: {d.get('sessions')} ({d.get('train_sessions')} train, "
             f"{d.get('val_sessions')} validation), decisions: {d.get('decisions')}",
             f"- training preferences ({len(d.get('train_preferences', []))}): "
             + ", ".join(d.get("train_preferences", [])[:12])
             + (" ..." if len(d.get("train_preferences", [])) > 12 else ""),
             f"- validation split: {d.get('val_split')}; validation preferences: "
             + ", ".join(d.get("val_preferences", [])[:12]),
             "- unseen-test preferences (preferences.unseen_test()) used in training: "
             + str(d.get("unseen_test_used", "unknown")), ""]
    t = card.get("training", {})
    lines += ["## Training", "", f"- optimiser: {t.get('optimizer')}, updates: {t.get('updates')}, "
             f"epochs: {_fmt(t.get('epochs'))}, wall time: {_fmt(t.get('elapsed_s'))} s, "
             f"threads: {t.get('threads')}, processes: {t.get('world_size')}",
             f"- stopped because: {t.get('stop_reason')}",
             f"- best validation: {json.dumps(t.get('best_val', {}))}", ""]
    return lines


def _reinforce_lines(card: dict) -> list[str]:
    d, t, r = card.get("data", {}), card.get("training", {}), card.get("reward", {})
    prefs = d.get("train_preferences", [])
    rv, bv = t.get("random_val", {}), t.get("best_val", {})
    return ["## Training (REINFORCE in the task domain: no sessions, no expert)", "",
            f"- episodes sampled: {d.get('episodes')}, decisions: {d.get('decisions')}",
            f"- training preferences ({len(prefs)}): " + ", ".join(prefs[:12])
            + (" ..." if len(prefs) > 12 else ""),
            "- unseen-test preferences (preferences.unseen_test()) used in training: "
            + str(d.get("unseen_test_used", "unknown")),
            f"- reward: {r.get('paper')}",
            f"- shaping beyond the paper: {r.get('shaping')}",
            f"- optimiser: {t.get('optimizer')}, updates: {t.get('updates')}, wall time: "
            f"{_fmt(t.get('elapsed_s'))} s, threads: {t.get('threads')}",
            f"- stopped because: {t.get('stop_reason')}",
            f"- best greedy validation ({t.get('val_episodes')} fixed episodes): {json.dumps(bv)}",
            f"- random-feasible policy on the same episodes: {json.dumps(rv)}", ""]
