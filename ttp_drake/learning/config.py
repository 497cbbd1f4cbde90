"""Configuration dataclasses for the models and for training, loaded from YAML with a schema.

A config file holds up to two sections, `model:` and `train:`; every key must be a field of
the dataclass, of its type, or loading fails naming the file, the key and the value. The
defaults of `ModelConfig` are the paper's sizes (facts section 2): instance embedding 256 =
category 64 + pose 128 + timestep 32 + marker 32, 2 layers, 2 heads, feed-forward 512,
50 slots and 3 slot iterations. The defaults of `TrainConfig` are the paper's recipe: SGD,
momentum 0.9, dampening 0.1, weight decay 1e-4, lr 0.01 decayed by 0.9995 every 10 updates,
early stopping with patience 100 (validations).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ttp_drake.errors import UserError, field_error
from ttp_drake.io import read_yaml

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
    # GNN baseline (facts section 2): 12 attributes + one-hot preference, hidden 128.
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
        if t in (int, float) and v < 0:
            raise field_error(source, f"{section}.{k}", v, "must not be negative")
        kwargs[k] = v
    return cls(**kwargs)


def from_dict(data: Any, source: str = "<config>") -> Config:
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise UserError(f"{source}: expected a mapping with keys model, train; got {data!r}")
    for k in data:
        if k not in ("model", "train"):
            raise field_error(source, str(k), data[k], "unknown section (allowed: model, train)")
    model = _check_fields(ModelConfig, data.get("model"), source, "model")
    train = _check_fields(TrainConfig, data.get("train"), source, "train")
    if model.d_model % model.num_heads:
        raise field_error(source, "model.num_heads", model.num_heads,
                          f"must divide the instance embedding size {model.d_model}")
    for k in ("batch_pairs", "decisions_per_pair", "val_every", "lr_decay_every", "threads"):
        if getattr(train, k) < 1:
            raise field_error(source, f"train.{k}", getattr(train, k), "must be at least 1")
    return Config(model, train)


def load(path: str | Path) -> Config:
    return from_dict(read_yaml(path, "config"), str(path))


def load_model_config(path: str | Path) -> ModelConfig:
    """A checkpoint's config.yaml: the `model:` section (a `train:` section is allowed)."""
    return load(path).model


def to_yaml(cfg: Config) -> str:
    return yaml.safe_dump({"model": dataclasses.asdict(cfg.model),
                           "train": dataclasses.asdict(cfg.train)}, sort_keys=False)
