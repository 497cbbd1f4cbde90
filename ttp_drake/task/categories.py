"""The seven dish categories: sizes (z-up), colours and the token extents of the dishwasher.

This module is the single source of dish sizes and of the colour palette: the Drake dish
models, perception's colour classifier and the planner's instance tokens all read it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Category:
    name: str
    original_name: str  # name in the authors' original code and session files
    half_extents_m: tuple[float, float, float]  # x, y, z in a z-up frame, as the dish rests
    rgb: tuple[float, float, float]  # palette colour in [0, 1], distinct per category
    mass_kg: float

    @property
    def footprint_half_m(self) -> tuple[float, float]:
        return self.half_extents_m[0], self.half_extents_m[1]

    @property
    def height_m(self) -> float:
        return 2.0 * self.half_extents_m[2]


# Half-extents from the paper's table (original y-up: x, y(up), z) converted to z-up:
# (x, z_orig, y_orig). Masses are typical of real kitchenware of that size.
CATEGORIES: tuple[Category, ...] = (
    Category("cup", "Cup", (0.075, 0.054, 0.055), (0.85, 0.10, 0.10), 0.20),
    Category("glass", "Glass", (0.050, 0.050, 0.069), (0.20, 0.75, 0.90), 0.18),
    Category("tray", "Tray", (0.101, 0.138, 0.033), (0.95, 0.85, 0.10), 0.30),
    Category("small_bowl", "SW-Bowl", (0.082, 0.082, 0.034), (0.10, 0.65, 0.20), 0.20),
    Category("big_bowl", "BB-Bowl", (0.095, 0.094, 0.050), (0.10, 0.20, 0.85), 0.35),
    Category("small_plate", "Q-Plate", (0.075, 0.079, 0.010), (0.80, 0.20, 0.80), 0.20),
    Category("big_plate", "B-Plate", (0.125, 0.131, 0.013), (0.95, 0.50, 0.10), 0.40),
)

CATEGORY_NAMES: tuple[str, ...] = tuple(c.name for c in CATEGORIES)
BY_NAME: dict[str, Category] = {c.name: c for c in CATEGORIES}

# Prefixes of the authors' ReplicaCAD object names (category_vocab.json of their code).
ORIGINAL_OBJECT_PREFIX: dict[str, str] = {
    "frl_apartment_cup_02_": "cup",
    "frl_apartment_kitchen_utensil_06_": "glass",
    "ktc_clutter_tray_": "tray",
    "frl_apartment_bowl_07_small_": "small_bowl",
    "frl_apartment_bowl_03_": "big_bowl",
    "frl_apartment_plate_01_small_": "small_plate",
    "frl_apartment_plate_01_": "big_plate",
}


def category(name: str) -> Category:
    """The category called `name`; KeyError names the known ones."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"unknown category {name!r}; known: {', '.join(CATEGORY_NAMES)}") from None


def extents_m(name: str) -> np.ndarray:
    """Full bounding-box extents (3,) of a category, the planner's category input."""
    return 2.0 * np.asarray(category(name).half_extents_m)


def palette() -> dict[str, np.ndarray]:
    """Category name -> RGB in [0, 1]."""
    return {c.name: np.asarray(c.rgb) for c in CATEGORIES}
