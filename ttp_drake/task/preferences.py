"""Preferences: which rack is loaded first and the ordered categories of each rack.

The YAML contract (docs/design.md §3), one preference or a list of them::

    name: bottom-first-bowls
    first_rack: bottom            # top | bottom
    top: [small_plate, glass, cup]
    bottom: [big_bowl, tray, big_plate, small_bowl]

A category in neither list goes to the sink.

The preference space of the paper's Table 1: cups and glasses always on top; big plates,
big bowls and trays always at the bottom; small bowls and small plates on either rack;
the first rack and both orders free. That is 2 x (2!5! + 2 x 3!4! + 4!3!) = 1,344
preferences. The split is fixed and documented: every preference is ranked by the SHA-256
of its canonical name; the first 100 in that ranking are the unseen-test preferences and
never used in training; the rest form the training pool, led by the three preferences of
the paper's Table 1. `TRAINING` (the paper's seven) is the head of that pool; the seen-test
setting evaluates those same preferences on new scenes.

Run ``python -m ttp_drake.task.preferences`` to print the sizes.
"""

from __future__ import annotations

import hashlib
import itertools
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import yaml

from ttp_drake.errors import UserError, field_error, short
from ttp_drake.io import read_yaml
from ttp_drake.task.categories import CATEGORY_NAMES

_CODE = {
    "cup": "c",
    "glass": "g",
    "tray": "t",
    "small_bowl": "s",
    "big_bowl": "b",
    "small_plate": "p",
    "big_plate": "P",
}
_KEYS = ("name", "first_rack", "top", "bottom")
ALWAYS_TOP = ("cup", "glass")
ALWAYS_BOTTOM = ("big_plate", "big_bowl", "tray")
EITHER = ("small_bowl", "small_plate")
NUM_UNSEEN_TEST = 100
NUM_TRAINING = 7


@dataclass(frozen=True)
class Preference:
    name: str
    first_rack: str
    top: tuple[str, ...]
    bottom: tuple[str, ...]

    @property
    def canonical_name(self) -> str:
        t = "".join(_CODE[c] for c in self.top)
        b = "".join(_CODE[c] for c in self.bottom)
        return f"{self.first_rack}-T{t}-B{b}"

    def rack_of(self, category_name: str) -> str | None:
        if category_name in self.top:
            return "top"
        if category_name in self.bottom:
            return "bottom"
        return None

    def order(self, rack_name: str) -> tuple[str, ...]:
        return self.top if rack_name == "top" else self.bottom

    @property
    def rack_order(self) -> tuple[str, str]:
        return ("top", "bottom") if self.first_rack == "top" else ("bottom", "top")

    def to_json(self) -> dict:
        return {
            "name": self.name,
            "first_rack": self.first_rack,
            "top": list(self.top),
            "bottom": list(self.bottom),
        }


def make(first_rack: str, top, bottom, name: str | None = None) -> Preference:
    p = Preference(name or "", first_rack, tuple(top), tuple(bottom))
    return p if name else Preference(p.canonical_name, first_rack, p.top, p.bottom)


def from_dict(d: object, source: str = "<preference>") -> Preference:
    """Validate one preference mapping; errors name the source, the key and the value."""
    if not isinstance(d, dict):
        raise UserError(f"{source}: expected a mapping with keys {', '.join(_KEYS)}, got {short(d)}")
    for k in d:
        if k not in _KEYS:
            raise field_error(source, str(k), d[k], f"unknown key (allowed: {', '.join(_KEYS)})")
    for k in ("first_rack", "top", "bottom"):
        if k not in d:
            raise UserError(f"{source}: missing key {k!r}")
    if d["first_rack"] not in ("top", "bottom"):
        raise field_error(source, "first_rack", d["first_rack"], "must be top or bottom")
    seen: dict[str, str] = {}
    for k in ("top", "bottom"):
        v = d[k]
        if v is None:
            v = []
        if not isinstance(v, list):
            raise field_error(source, k, v, "must be a list of categories")
        for c in v:
            if not isinstance(c, str) or c not in CATEGORY_NAMES:
                raise field_error(
                    source, k, c, f"unknown category (known: {', '.join(CATEGORY_NAMES)})"
                )
            if c in seen:
                raise field_error(source, k, c, f"repeated category (already in {seen[c]})")
            seen[c] = k
    name = d.get("name")
    if name is not None and (not isinstance(name, str) or len(name) > 200 or not name.isprintable()):
        raise field_error(source, "name", name, "must be a one-line string of at most 200 characters")
    return make(d["first_rack"], d["top"] or [], d["bottom"] or [], name)


def load(path: str | Path) -> list[Preference]:
    """Load a preference file holding one preference or a list of them."""
    path = Path(path)
    data = read_yaml(path, "preference")
    items = data if isinstance(data, list) else [data]
    if not items:
        raise UserError(f"{path}: holds no preference")
    prefs = [from_dict(d, f"{path}[{i}]" if isinstance(data, list) else str(path))
             for i, d in enumerate(items)]
    seen: dict[str, str] = {}
    for p in prefs:
        if p.name in seen.values():
            raise field_error(path, "name", p.name, "two preferences share this name")
        if p.canonical_name in seen:
            raise field_error(path, "name", p.name,
                              f"the same preference as {seen[p.canonical_name]!r} (same racks and orders)")
        seen[p.canonical_name] = p.name
    return prefs


def dump(prefs: list[Preference]) -> str:
    return yaml.safe_dump([p.to_json() for p in prefs], sort_keys=False)


@cache
def space() -> tuple[Preference, ...]:
    """Every preference of the Table 1 space (1,344), in a canonical order."""
    out = []
    for first in ("top", "bottom"):
        for mask in itertools.product((False, True), repeat=len(EITHER)):
            top_set = ALWAYS_TOP + tuple(c for c, on_top in zip(EITHER, mask) if on_top)
            bottom_set = ALWAYS_BOTTOM + tuple(c for c, on_top in zip(EITHER, mask) if not on_top)
            for top in itertools.permutations(top_set):
                for bottom in itertools.permutations(bottom_set):
                    out.append(make(first, top, bottom))
    return tuple(out)


# The three example preferences of the paper's Table 1.
TABLE_1: tuple[Preference, ...] = (
    make("top", ["cup", "glass", "small_bowl"], ["big_plate", "small_plate", "tray", "big_bowl"]),
    make("bottom", ["cup", "glass", "small_bowl"], ["big_plate", "small_plate", "tray", "big_bowl"]),
    make("bottom", ["small_plate", "glass", "cup"], ["big_bowl", "tray", "big_plate", "small_bowl"]),
)


def _rank(p: Preference) -> str:
    return hashlib.sha256(p.canonical_name.encode()).hexdigest()


@cache
def _split() -> tuple[tuple[Preference, ...], tuple[Preference, ...]]:
    ranked = sorted(space(), key=_rank)
    table1 = {p.canonical_name for p in TABLE_1}
    unseen = tuple(p for p in ranked if p.canonical_name not in table1)[:NUM_UNSEEN_TEST]
    unseen_names = {p.canonical_name for p in unseen}
    rest = [p for p in ranked if p.canonical_name not in unseen_names | table1]
    return unseen, TABLE_1 + tuple(rest)


def unseen_test() -> tuple[Preference, ...]:
    """The 100 held-out preferences: never trained on."""
    return _split()[0]


def training_pool() -> tuple[Preference, ...]:
    """Preferences that may be trained on (1,244), Table 1's three first."""
    return _split()[1]


def training(n: int = NUM_TRAINING) -> tuple[Preference, ...]:
    """The first `n` of the training pool (the paper trains on 7)."""
    pool = training_pool()
    if not 1 <= n <= len(pool):
        raise UserError(f"number of training preferences must be 1..{len(pool)}, got {n}")
    return pool[:n]


def seen_test(n: int = NUM_TRAINING) -> tuple[Preference, ...]:
    """Seen-test preferences: the training ones, evaluated on new scenes."""
    return training(n)


def main() -> None:
    print(f"preference space: {len(space())} preferences")
    print(f"training pool:    {len(training_pool())} (paper's training set: first {NUM_TRAINING})")
    print(f"unseen test:      {len(unseen_test())}")
    for p in training():
        print(f"  train  {p.canonical_name}")


if __name__ == "__main__":
    main()
