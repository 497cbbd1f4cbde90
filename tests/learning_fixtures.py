"""Shared helpers of the learning tests: tiny session directories and tiny configs."""

from __future__ import annotations

from pathlib import Path

from ttp_drake.learning.config import Config, ModelConfig, TrainConfig
from ttp_drake.task import preferences
from ttp_drake.task.generate import generate


def make_data(out: Path, num_prefs: int = 2, sessions: int = 3, seed: int = 0) -> Path:
    generate(out, list(preferences.training(num_prefs)), sessions, "full", seed, workers=1, progress=False)
    return out


def tiny_checkpoint(root: Path, num_prefs: int = 2, sessions: int = 3, updates: int = 10) -> Path:
    """A tiny TTP checkpoint at root/ck, trained briefly on fresh sessions in root/data."""
    from ttp_drake.learning.train import Trainer

    data = make_data(root / "data", num_prefs, sessions)
    Trainer(data, root / "ck", tiny_config(max_updates=updates, val_every=updates), progress=False).run()
    return root / "ck"


def tiny_config(**train) -> Config:
    model = ModelConfig(category_dim=16, pose_dim=32, temporal_dim=8, marker_dim=8, ff_dim=64,
                        num_slots=8, pose_bands=8, category_bands=6, memory="slots+tokens",
                        category_bias=True, timestep_encoding="fourier")
    t = dict(optimizer="adamw", lr=3e-3, weight_decay=0.0, batch_pairs=4, decisions_per_pair=8,
             max_updates=20, val_every=10, val_pairs=8, val_split="sessions", seed=0)
    t.update(train)
    return Config(model, TrainConfig(**t))
