"""Category from colour, checked against size.

Colours are compared by hue: a camera sees a dish's palette colour scaled by the shading
(darker on the side away from the light) and mixed with white where it shines, and both
leave the hue alone while they move the RGB vector. A colour is *neutral* (the kitchen's
furniture: grey steel, white, light wood) when its saturation is low or it is too dark to
have a hue; it is *unknown* when it is saturated but its hue is far from every palette
hue. Neither is ever forced into a category.

The size check compares what was measured (the cluster's extents in its own yaw frame) with
the category's bounding box as the dish stands there (on edge in a rack for plates and
trays): a cluster cannot be larger than its dish (a partly seen dish can be smaller), so
larger than the box plus a tolerance means the colour was wrong, and the detection is
reported as unknown with the reason.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ttp_drake.task.categories import CATEGORY_NAMES, category, palette
from ttp_drake.task.layout import STAND_ON_EDGE

NEUTRAL = -1  # label of colourless points (furniture)
UNKNOWN = -2  # label of saturated colours far from the palette
UNKNOWN_CATEGORY = "unknown"


@dataclass(frozen=True)
class ColourConfig:
    min_saturation: float = 0.40  # below: neutral (the counter's wood is 0.25)
    min_value: float = 0.08  # below: too dark to have a hue
    max_hue_deg: float = 11.0  # farther from every palette hue: unknown (nearest pair: 25 deg)


def rgb_to_hsv(rgb: np.ndarray) -> np.ndarray:
    """(..., 3) RGB in [0, 1] -> (..., 3) hue in degrees [0, 360), saturation, value."""
    rgb = np.asarray(rgb, dtype=float)
    mx = rgb.max(axis=-1)
    mn = rgb.min(axis=-1)
    delta = mx - mn
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    safe = np.where(delta > 0, delta, 1.0)
    h = np.where(mx == r, ((g - b) / safe) % 6.0,
                 np.where(mx == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0)) * 60.0
    h = np.where(delta > 0, h, 0.0) % 360.0
    s = np.where(mx > 0, delta / np.where(mx > 0, mx, 1.0), 0.0)
    return np.stack([h, s, mx], axis=-1)


def hue_distance_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float)) % 360.0
    return np.minimum(d, 360.0 - d)


_PALETTE_HUES = rgb_to_hsv(np.array([palette()[n] for n in CATEGORY_NAMES]))[:, 0]


def hue_label(hue_deg: np.ndarray, max_hue_deg: float) -> np.ndarray:
    """Index into CATEGORY_NAMES of the nearest palette hue, or UNKNOWN beyond `max_hue_deg`."""
    d = hue_distance_deg(np.asarray(hue_deg, dtype=float)[:, None], _PALETTE_HUES[None, :])
    nearest = np.argmin(d, axis=1)
    return np.where(d[np.arange(len(d)), nearest] <= max_hue_deg, nearest, UNKNOWN)


_LUT_BINS = 3600  # hue look-up table at 0.1 degree, for clouds of many points


def colour_labels(rgb: np.ndarray, cfg: ColourConfig = ColourConfig()) -> np.ndarray:
    """Per colour (N, 3): the index into CATEGORY_NAMES of the nearest palette hue, or
    NEUTRAL, or UNKNOWN. Hues go through a 0.1-degree look-up table of `hue_label`."""
    hsv = rgb_to_hsv(np.asarray(rgb, dtype=float).reshape(-1, 3))
    lut = _hue_lut(cfg.max_hue_deg)
    labels = lut[np.minimum((hsv[:, 0] * (_LUT_BINS / 360.0)).astype(np.int64), _LUT_BINS - 1)]
    neutral = (hsv[:, 1] < cfg.min_saturation) | (hsv[:, 2] < cfg.min_value)
    return np.where(neutral, NEUTRAL, labels).astype(np.int64)


_LUTS: dict[float, np.ndarray] = {}


def _hue_lut(max_hue_deg: float) -> np.ndarray:
    if max_hue_deg not in _LUTS:
        centres = (np.arange(_LUT_BINS) + 0.5) * (360.0 / _LUT_BINS)
        _LUTS[max_hue_deg] = hue_label(centres, max_hue_deg)
    return _LUTS[max_hue_deg]


def classify_colour(median_rgb: np.ndarray, cfg: ColourConfig = ColourConfig()) -> str:
    """A category name, `unknown`, or `neutral` for one colour."""
    label = int(colour_labels(np.asarray(median_rgb)[None], cfg)[0])
    if label == NEUTRAL:
        return "neutral"
    if label == UNKNOWN:
        return UNKNOWN_CATEGORY
    return CATEGORY_NAMES[label]


def standing_extents_m(name: str, in_rack: bool) -> np.ndarray:
    """Full extents (x, y, z) of a category's box as it stands: plates and trays stand on
    edge in a rack (their face normal along the rack's y)."""
    hx, hy, hz = category(name).half_extents_m
    if in_rack and name in STAND_ON_EDGE:
        return 2.0 * np.array([hx, hz, hy])
    return 2.0 * np.array([hx, hy, hz])


def size_consistent(name: str, measured_extents_m: np.ndarray, in_rack: bool,
                    tol_m: float = 0.02, tol_rel: float = 0.15) -> tuple[bool, str]:
    """Whether measured extents (footprint sorted large-small, then height) fit the category.

    The footprint is compared sorted (a yaw of 90 degrees swaps x and y) and only from
    above: occlusion makes a cluster smaller, never larger. Returns (ok, reason)."""
    e = standing_extents_m(name, in_rack)
    expected = np.array([*sorted(e[:2], reverse=True), e[2]])
    m = np.asarray(measured_extents_m, dtype=float)
    m = np.array([*sorted(m[:2], reverse=True), m[2]])
    limit = expected * (1.0 + tol_rel) + tol_m
    over = m > limit
    if over.any():
        axis = ("length", "width", "height")[int(np.argmax(over))]
        i = int(np.argmax(over))
        return False, (f"colour says {name} but the cluster's {axis} {m[i]:.3f} m exceeds "
                       f"{name}'s {expected[i]:.3f} m")
    return True, ""


def nearest_known_object(measured_extents_m: np.ndarray, in_rack: bool = False) -> str:
    """The category whose box (as it stands) is nearest the measured extents (footprint sorted,
    then height): the paper's mapping of a real object to the simulation object whose size
    then replaces the measured one (docs/paper.md §4)."""
    m = np.asarray(measured_extents_m, dtype=float)
    m = np.array([*sorted(m[:2], reverse=True), m[2]])
    best, best_d = CATEGORY_NAMES[0], np.inf
    for name in CATEGORY_NAMES:
        e = standing_extents_m(name, in_rack)
        e = np.array([*sorted(e[:2], reverse=True), e[2]])
        d = float(np.linalg.norm(e - m))
        if d < best_d:
            best, best_d = name, d
    return best
