"""Configuration dataclasses for the models and for training, loaded from YAML with a schema.

A config file holds up to two sections, `model:` and `train:`; every key must be a field of
the dataclass, of its type, or loading fails naming the file, the key and the value. The
defaults of `ModelConfig` are the paper's sizes (docs/paper.md §2): instance embedding 256 =
category 64 + pose 128 + timestep 32 + marker 32, 2 layers, 2 heads, feed-forward 512,
50 slots and 3 slot iterations. The defaults of `TrainConfig` are the paper's recipe: SGD,
momentum 0.9, dampening 0.1, weight decay 1e-4, lr 0.01 decayed by 0.9995 every 10 updates,
early stopping with patience 100 (validations).

A reinforcement-learning config (`ttp-drake train --algorithm reinforce`, the GNN-RL
baseline) holds `model:` and `reinforce:` instead (`RLConfig`); a checkpoint's config.yaml
may hold either pair, and `load_model_config` reads the `model:` section of both.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ttp_drake.errors import UserError, field_error, short
from ttp_drake.io import read_yaml
from ttp_drake.validate import number_in

CHOICES: dict[str, tuple[str, ...]] = {
    "kind": ("ttp", "gnn"),
    "category_encoding": ("fourier", "mlp", "onehot"),
    "pose_encoding": ("fourier", "mlp"),
    "timestep_encoding": ("learned", "fourier", "none"),
    "situation_timestep": ("step", "now"),
    "memory": ("slots", "slots+tokens"),
    "optimizer": ("sgd", "adamw", "adam"),
    "val_split": ("auto", "preferences", "sessions"),
    "pick_target": ("category", "instance"),
}


# Ranges of the numeric fields (any section), in interval notation. A value outside is a
# typo or cannot train (dropout 2, no heads, a learning rate of 1e9).
_SIZES = ("category_dim", "pose_dim", "temporal_dim", "marker_dim", "ff_dim", "max_timestep",
          "num_slots", "gnn_hidden", "num_preferences")
_COUNTS = ("category_bands", "pose_bands", "num_layers", "num_heads", "slot_iters", "gnn_layers")
RANGES: dict[str, str] = {
    **{k: "[1, 4096]" for k in _SIZES}, **{k: "[1, 64]" for k in _COUNTS},
    "dropout": "[0, 1)", "lr": "(0, 10]", "momentum": "[0, 1)", "dampening": "[0, 1]",
    "weight_decay": "[0, 1]", "lr_decay": "(0, 1]", "lr_decay_every": "[1, 1e9]",
    "grad_clip": "[0, 1e6]", "batch_pairs": "[1, 4096]", "decisions_per_pair": "[1, 4096]",
    "max_updates": "[0, 1e9]", "max_minutes": "[0, 1e6]", "val_every": "[1, 1e9]",
    "val_pairs": "[1, 1e6]", "patience": "[1, 1e9]", "val_fraction": "[0, 0.9]",
    "seed": "[0, 4294967295]", "threads": "[1, 1024]",
    "episodes_per_update": "[2, 4096]",  # the baseline is a mean over the other episodes
    "group_size": "[1, 4096]", "gamma": "(0, 1]", "entropy_coef": "[0, 100]",
    "done_bonus": "[0, 100]", "min_dishes": "[1, 35]", "max_dishes": "[1, 35]",
    "dynamic_fraction": "[0, 1]", "val_episodes": "[1, 1e6]",
}


def _interval(text: str) -> tuple[float, float, bool, bool]:
    """"(0, 1]" -> (0.0, 1.0, True, False): low, high, low excluded, high excluded."""
    lo, hi = (float(x) for x in text[1:-1].split(","))
    return lo, hi, text[0] == "(", text[-1] == ")"


@dataclass
class ModelConfig:
    kind: str = "ttp"  # ttp: prompt encoder + situation decoder; gnn: one-hot preference baseline
    category_dim: int = 64
    pose_dim: int = 128
    temporal_dim: int = 32
    marker_dim: int = 32
    category_bands: int = 8  # Fourier bands of the extents: 2 x 8 = 16 features per axis (C_embed)
    pose_bands: int = 10
    category_encoding: str = "fourier"
    pose_encoding: str = "fourier"
    timestep_encoding: str = "learned"
    max_timestep: int = 64
    # The situation's tokens carry the episode's step ("step"), or all the same "now" stamp
    # (the last timestep embedding), so that only the prompt's order is encoded in time.
    situation_timestep: str = "step"
    num_layers: int = 2
    num_heads: int = 2
    ff_dim: int = 512
    dropout: float = 0.0
    use_slots: bool = True
    # What the situation decoder cross-attends to: the slots, or the slots and the prompt's
    # encoded tokens (with `category_bias`, whose attention logits get a learned bonus for
    # prompt tokens of similar bounding box: the instance-level match the slots blur).
    memory: str = "slots"
    category_bias: bool = False
    num_slots: int = 50
    slot_iters: int = 3
    # GNN baseline (docs/paper.md §2): 12 attributes + one-hot preference, hidden 128.
    gnn_hidden: int = 128
    gnn_layers: int = 2
    num_preferences: int = 12

    @property
    def d_model(self) -> int:
        return self.category_dim + self.pose_dim + self.temporal_dim + self.marker_dim


@dataclass
class TrainConfig:
    optimizer: str = "sgd"
    lr: float = 0.01
    momentum: float = 0.9
    dampening: float = 0.1
    weight_decay: float = 1e-4
    lr_decay: float = 0.9995
    lr_decay_every: int = 10
    grad_clip: float = 0.0  # 0: no clipping
    batch_pairs: int = 8  # prompt-situation pairs per update
    decisions_per_pair: int = 8  # decisions of the situation per pair (sampled)
    pick_target: str = "category"  # a pick is right if it has the target's category
    # Augmentation: this fraction of the prompts has its counter dishes moved by up to
    # prompt_shift_m along x and y (half along z), the same demonstration in another frame.
    prompt_shift_m: float = 0.0
    prompt_shift_fraction: float = 0.0
    max_updates: int = 20000
    max_minutes: float = 0.0  # 0: no time limit
    val_every: int = 100  # updates between validations (and checkpoints)
    val_pairs: int = 64
    patience: int = 100  # validations without improvement before stopping
    val_split: str = "auto"  # auto: held-out preferences for ttp with >= 10 of them, else sessions
    val_fraction: float = 0.1
    seed: int = 0
    threads: int = 1


@dataclass
class Config:
    model: ModelConfig = field(default_factory=ModelConfig)
    train: TrainConfig = field(default_factory=TrainConfig)


@dataclass
class ReinforceConfig:
    """REINFORCE in the task domain (`ttp_drake.learning.reinforce`). Defaults: the GNN's
    optimiser (Adam) at the lr that trains it stably here (GNN-IL's), scenes of the
    full-visibility training range (6-14 dishes)."""

    optimizer: str = "adam"
    lr: float = 0.001
    momentum: float = 0.9  # sgd only
    dampening: float = 0.0  # sgd only
    weight_decay: float = 0.0
    grad_clip: float = 1.0  # 0: no clipping
    episodes_per_update: int = 32  # sampled episodes per policy-gradient step
    # Episodes that share a scene and preference (different sampled actions); the baseline of
    # an episode's step t is the mean return-to-go at t of the others of its group (the
    # whole batch if 1).
    group_size: int = 4
    gamma: float = 0.9  # discount of the return; < 1 also prefers shorter episodes (fewer idle toggles)
    entropy_coef: float = 0.05  # bonus on the mean entropy of the pick and place choices (0.01 collapsed)
    # Shaping beyond the paper's reward: on finishing the episode (dishwasher closed), + this x
    # the fraction of its dishes that earned the paper's +1.
    done_bonus: float = 1.0
    min_dishes: int = 6
    max_dishes: int = 14
    dynamic_fraction: float = 0.0  # share of episodes in the partial-visibility setting
    max_updates: int = 2000
    max_minutes: float = 0.0  # 0: no time limit
    val_every: int = 25  # updates between greedy validations (and checkpoints)
    val_episodes: int = 64  # fixed validation scenes (training preferences, other seed)
    seed: int = 0
    threads: int = 1


@dataclass
class RLConfig:
    model: ModelConfig = field(default_factory=lambda: ModelConfig(kind="gnn"))
    reinforce: ReinforceConfig = field(default_factory=ReinforceConfig)


SECTIONS: dict[str, type] = {"model": ModelConfig, "train": TrainConfig, "reinforce": ReinforceConfig}


def _check_fields(cls, data: Any, source: str, section: str):
    if data is None:
        return cls()
    if not isinstance(data, dict):
        raise field_error(source, section, data, "must be a mapping")
    kwargs = {}
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for k, v in data.items():
        if k not in fields:
            raise field_error(source, f"{section}.{k}", v,
                              f"unknown key (allowed: {', '.join(fields)})")
        default = getattr(cls(), k)
        t = type(default)
        if t is float and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        if type(v) is not t:
            raise field_error(source, f"{section}.{k}", v, f"must be {t.__name__}")
        if k in CHOICES and v not in CHOICES[k]:
            raise field_error(source, f"{section}.{k}", v, f"must be one of {', '.join(CHOICES[k])}")
        if t in (int, float):
            number_in(source, f"{section}.{k}", v, *_interval(RANGES.get(k, "[0, inf]")))
        kwargs[k] = v
    return cls(**kwargs)


def _sections(data: Any, source: str, allowed: tuple[str, ...], hint: str = "") -> dict[str, Any]:
    """Each allowed section of a config mapping, parsed (absent: defaults) and checked."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise UserError(f"{source}: expected a mapping with keys {', '.join(allowed)}; got {short(data)}")
    for k in data:
        if k not in allowed:
            raise field_error(source, str(k), data[k],
                              f"unknown section (allowed: {', '.join(allowed)}){hint}")
    out = {k: _check_fields(SECTIONS[k], data.get(k), source, k) for k in allowed}
    model = out["model"]
    if model.d_model % model.num_heads:
        raise field_error(source, "model.num_heads", model.num_heads,
                          f"must divide the instance embedding size {model.d_model}")
    return out


def from_dict(data: Any, source: str = "<config>") -> Config:
    s = _sections(data, source, ("model", "train"),
                  "; a reinforce: section is for `ttp-drake train --algorithm reinforce`")
    return Config(s["model"], s["train"])


def rl_from_dict(data: Any, source: str = "<config>") -> RLConfig:
    """A REINFORCE config; a missing `model:` section is the GNN baseline's default."""
    data = {} if data is None else data
    if isinstance(data, dict) and "model" not in data:
        data = {**data, "model": {"kind": "gnn"}}
    s = _sections(data, source, ("model", "reinforce"),
                  "; a train: section is for imitation (`ttp-drake train --data DIR`)")
    r = s["reinforce"]
    if s["model"].kind != "gnn":
        raise field_error(source, "model.kind", s["model"].kind, "reinforce trains the gnn baseline only")
    if r.group_size < 1 or r.episodes_per_update % max(r.group_size, 1):
        raise field_error(source, "reinforce.group_size", r.group_size,
                          f"must be at least 1 and divide episodes_per_update ({r.episodes_per_update})")
    if not r.min_dishes <= r.max_dishes <= 35:
        raise field_error(source, "reinforce.max_dishes", r.max_dishes,
                          f"must be between min_dishes ({r.min_dishes}) and 35")
    return RLConfig(s["model"], r)


def load(path: str | Path) -> Config:
    return from_dict(read_yaml(path, "config"), str(path))


def load_rl(path: str | Path) -> RLConfig:
    return rl_from_dict(read_yaml(path, "config"), str(path))


def load_model_config(path: str | Path) -> ModelConfig:
    """A checkpoint's config.yaml: the `model:` section (a `train:` or `reinforce:` section is
    allowed)."""
    return _sections(read_yaml(path, "config"), str(path), tuple(SECTIONS))["model"]


def to_yaml(cfg: Config | RLConfig) -> str:
    return yaml.safe_dump({f.name: dataclasses.asdict(getattr(cfg, f.name)) for f in dataclasses.fields(cfg)},
                          sort_keys=False)
