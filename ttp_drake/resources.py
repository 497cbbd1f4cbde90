"""Where the files the program ships are found: the `models/` and `diagrams/` folders.

In the repository both folders sit at the top level beside `ttp_drake/` (the layout in
docs/design.md). Building the wheel maps them into the package as `ttp_drake/models` and
`ttp_drake/diagrams` (setup.py), so an installed copy finds them with `importlib.resources`
wherever it runs from. A source checkout (PYTHONPATH or `pip install -e .`) has no such folders
inside the package and uses the top-level ones. Nothing else in the project builds a path from
`__file__` to reach them: ask here.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def _shipped(folder: str) -> Path:
    packaged = resources.files("ttp_drake").joinpath(folder)
    if packaged.is_dir():
        # Wheels are installed unzipped, so the Traversable is a real directory: Drake's
        # parser and torch need file names, not streams.
        return Path(str(packaged))
    return Path(__file__).resolve().parent.parent / folder


MODELS_DIR = _shipped("models")
DIAGRAMS_DIR = _shipped("diagrams")

# The defaults the commands use, by what they are rather than where they lie.
DEFAULT_SCENARIO = DIAGRAMS_DIR / "default.yaml"
HARDWARE_SCENARIO = DIAGRAMS_DIR / "hardware.yaml"
DEFAULT_PROMPT = DIAGRAMS_DIR / "prompt_default.json"
TTP_CHECKPOINT = MODELS_DIR / "ttp"
# Checkpoint directories hold only what training writes (so `train --force` replaces one as a
# set); the recipes that made them are in models/recipes/.
GNN_IL_CHECKPOINT = MODELS_DIR / "baselines" / "gnn_il"
GNN_RL_CHECKPOINT = MODELS_DIR / "baselines" / "gnn_rl"
RECIPES_DIR = MODELS_DIR / "recipes"
TRAINING_PREFERENCES = RECIPES_DIR / "training_preferences.yaml"
TRAIN_CONFIG = RECIPES_DIR / "ttp.yaml"


def model_path(relative: str) -> Path:
    """A file under models/, e.g. `model_path("panda/panda_arm.sdf")`."""
    return MODELS_DIR / relative
