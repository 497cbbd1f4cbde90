"""The generator that writes the shipped model files (found through `ttp_drake.resources`).

`python -m ttp_drake.scene.models` rewrites `models/` from the generators; the test suite
checks the shipped files are what the generators give, so the two never drift apart.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ttp_drake.io import write_text_atomic
from ttp_drake.resources import MODELS_DIR
from ttp_drake.task.categories import CATEGORY_NAMES


def model_texts() -> dict[str, str]:
    """Path relative to models/ -> SDFormat text."""
    from ttp_drake.scene.dishes import dish_sdf
    from ttp_drake.scene.dishwasher import dishwasher_sdf, kitchen_sdf
    from ttp_drake.scene.panda import panda_arm_sdf, panda_hand_sdf

    out = {"panda/panda_arm.sdf": panda_arm_sdf(), "panda/panda_hand.sdf": panda_hand_sdf(),
           "dishwasher/dishwasher.sdf": dishwasher_sdf(),
           "kitchen/kitchen.sdf": kitchen_sdf()}
    for n in CATEGORY_NAMES:
        out[f"dishes/{n}.sdf"] = dish_sdf(n)
    return out


def write_models(root: Path = MODELS_DIR) -> list[Path]:
    return [write_text_atomic(root / rel, text) for rel, text in model_texts().items()]


if __name__ == "__main__":
    for p in write_models(Path(sys.argv[1]) if len(sys.argv) > 1 else MODELS_DIR):
        print(p)
