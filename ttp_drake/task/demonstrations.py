"""Demonstration styles: how the prompt a planner watches was made.

The expert (`task.expert`) demonstrates one way: all dishes visible, the dish nearest the
dishwasher first, the first free candidate, racks loaded to the rules' capacity, the other
rack pushed in before one is pulled out. A person shows the same preference in many ways,
and a planner must follow any of them. The styles (`ttp-drake evaluate --prompt-style`):

- `expert_full`: the expert, full visibility, a 14-dish scene holding every category (the
  evaluation's prompt before prompt styles existed);
- `dynamic`: the expert in the dynamic setting (dishes handed over one per step), same scene;
- `crowded`: the expert on 16-18 dishes holding every category: racks filled to capacity,
  dishes to the sink;
- `person`: the person demonstrator below, a new draw of traits per demonstration;
- `imported:DIR`: recorded sessions (`import-original`, `generate`), each its own preference.

The person demonstrator follows the preference's rack order and category order exactly (so
the demonstration still shows the preference) and draws everything the preference leaves
free: which dish of a category first (nearest, or any), which free candidate (the first,
or any), when a rack is full to them (the rules' capacity, or after 2-8 dishes: the rest
of its categories go to the sink, as in the authors' recordings), whether the other rack is
pushed in before one is pulled out, full or partial visibility, 6-18 dishes (all the counter's
reachable part holds), and the pose
noise of perception on the dishes it is seen with (a few millimetres, a degree or two). A *tidy*
person (`tidy_rate`; `ttp-drake generate --setting person_tidy`) also pushes the racks in before
every sink drop and shuts the door while waiting for the next dish, as the authors'
partial-visibility sessions do; the `person` prompt style never draws one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ttp_drake.errors import UserError
from ttp_drake.task.categories import CATEGORY_NAMES
from ttp_drake.task.expert import nearest_dish
from ttp_drake.task.layout import MAX_DISHES_PER_RACK, RACKS
from ttp_drake.task.preferences import Preference
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.session import Session, record_expert, record_policy
from ttp_drake.task.state import Action, State

STYLES: tuple[str, ...] = ("expert_full", "dynamic", "crowded", "person")
IMPORTED = "imported:"
PROMPT_DISHES = 14
CROWDED_DISHES = (16, 18)
PERSON_DISHES = (6, 18)  # the reachable part of the counter holds 18 (`layout.spawn_reachable`)
# Perception's median pose error is 1.6-1.7 mm (README, `bench perception`); a person's
# prompt seen by the cameras gets up to twice that, per axis, and a small yaw error.
POSE_NOISE_M = (0.0, 0.004)
YAW_NOISE_RAD = math.radians(2.0)


@dataclass(frozen=True)
class PersonTraits:
    """What one demonstration leaves free of the preference (see the module docstring)."""

    random_dish: bool  # any dish of the category, not the nearest
    random_candidate: bool  # any free candidate, not the first
    capacity: dict  # rack -> dishes after which the person sends the rack's categories to the sink
    both_racks_out: bool  # leaves the first rack out while loading the second
    setting: str  # full | dynamic
    num_dishes: int
    pose_noise_m: float
    tidy: bool = False  # pushes racks in before a sink drop, shuts the door while waiting for dishes

    @staticmethod
    def draw(rng: np.random.Generator, tidy_rate: float = 0.0) -> PersonTraits:
        """`tidy_rate`: how often a person is tidy (drawn last, and only when above 0, so the
        other traits of a seed are those drawn without it)."""
        cap = {r: int(rng.integers(2, MAX_DISHES_PER_RACK + 1)) if rng.random() < 0.4 else MAX_DISHES_PER_RACK
               for r in RACKS}
        return PersonTraits(
            random_dish=bool(rng.random() < 0.5), random_candidate=bool(rng.random() < 0.5), capacity=cap,
            both_racks_out=bool(rng.random() < 0.3), setting="dynamic" if rng.random() < 0.35 else "full",
            num_dishes=int(rng.integers(PERSON_DISHES[0], PERSON_DISHES[1] + 1)),
            pose_noise_m=float(rng.uniform(*POSE_NOISE_M)) if rng.random() < 0.5 else 0.0,
            tidy=bool(tidy_rate > 0 and rng.random() < tidy_rate))


def person_action(state: State, pref: Preference, traits: PersonTraits,
                  rng: np.random.Generator) -> Action | None:
    """The person's next action: the expert's procedure with the traits' free choices."""
    counter = state.counter_dishes()
    for rack_name in pref.rack_order:
        for cat in pref.order(rack_name):
            waiting = [d for d in counter if d.category == cat]
            if not waiting:
                continue
            free = state.remaining_candidates(rack_name, cat)
            full = len(state.in_rack(rack_name)) >= traits.capacity[rack_name]
            if not free or full:
                if traits.tidy and any(state.rack_out.values()):  # the authors' sessions do this
                    return Action("toggle", next(r for r in RACKS if state.rack_out[r]))
                d = waiting[int(rng.integers(len(waiting)))] if traits.random_dish else nearest_dish(waiting)
                return Action("sink", d.id)
            if not state.door_open:
                return Action("toggle", "door")
            other = "top" if rack_name == "bottom" else "bottom"
            if state.rack_out[other] and not traits.both_racks_out:
                return Action("toggle", other)
            if not state.rack_out[rack_name]:
                return Action("toggle", rack_name)
            d = waiting[int(rng.integers(len(waiting)))] if traits.random_dish else nearest_dish(waiting)
            c = free[int(rng.integers(len(free)))] if traits.random_candidate else free[0]
            return Action("place", d.id, rack_name, c.index)
    if counter:
        return Action("sink", counter[int(rng.integers(len(counter)))].id)
    for rack_name in RACKS:
        if state.rack_out[rack_name]:
            return Action("toggle", rack_name)
    if state.door_open and (traits.tidy or not state.hidden_dishes()):
        return Action("toggle", "door")  # a tidy person shuts it while waiting for the next dish
    return None


def with_pose_noise(state: State, sigma_m: float, rng: np.random.Generator) -> State:
    """A copy with every counter pose off by N(0, sigma) per axis and a small yaw error."""
    out = state.copy()
    if sigma_m <= 0:
        return out
    for d in out.dishes:
        x, y, z, qw, qx, qy, qz = d.pose_counter
        dx, dy, dz = rng.normal(0.0, sigma_m, 3)
        h = 0.5 * float(rng.normal(0.0, YAW_NOISE_RAD))
        cw, sz = math.cos(h), math.sin(h)  # (cw, 0, 0, sz) * q
        q = (cw * qw - sz * qz, cw * qx - sz * qy, cw * qy + sz * qx, cw * qz + sz * qw)
        d.pose_counter = (x + dx, y + dy, z + dz, *q)
    return out


def record_person(pref: Preference, rng: np.random.Generator, traits: PersonTraits | None = None,
                  seed: int | None = None, tidy_rate: float = 0.0) -> Session:
    traits = traits or PersonTraits.draw(rng, tidy_rate)
    scene = with_pose_noise(fitting_scene(rng, traits.num_dishes), traits.pose_noise_m, rng)
    return record_policy(scene, pref, traits.setting, rng, lambda s: person_action(s, pref, traits, rng),
                         seed=seed, source="person_tidy" if traits.tidy else "person")


def fitting_scene(rng: np.random.Generator, n: int, categories=None) -> State:
    """A random scene of `n` dishes (of `categories` only, if given), or of fewer when these do
    not fit the counter's reachable part (large dishes drawn at 16-18 sometimes do not)."""
    for k in range(n, 0, -1):
        try:
            return random_scene(rng, k, categories=categories)
        except RuntimeError:
            continue
    raise RuntimeError("could not fit a single dish on the counter")


def scene_with_every_category(rng: np.random.Generator, n: int = PROMPT_DISHES) -> State:
    """A random scene holding every category (so a demonstration shows the whole preference)."""
    for _ in range(200):
        try:
            s = random_scene(rng, n)
        except RuntimeError:  # these dishes did not fit: draw others
            continue
        if {d.category for d in s.dishes} >= set(CATEGORY_NAMES):
            return s
    raise RuntimeError("could not draw a scene holding every category")


def check_style(style: str) -> str:
    """The style, or a UserError naming the flag and the value."""
    if style in STYLES:
        return style
    if style.startswith(IMPORTED):
        d = Path(style[len(IMPORTED):])
        if not d.is_dir():
            raise UserError(f"--prompt-style: {style!r}: {d} is not a directory")
        return style
    raise UserError(f"--prompt-style: {style!r}: must be one of {', '.join(STYLES)} or imported:DIR")


def demonstrate(style: str, pref: Preference, rng: np.random.Generator) -> Session:
    """One demonstration of `pref` in a drawn style (not `imported:`)."""
    if style == "expert_full":
        return record_expert(scene_with_every_category(rng), pref, "full", rng)
    if style == "dynamic":
        return record_expert(scene_with_every_category(rng), pref, "dynamic", rng)
    if style == "crowded":
        n = int(rng.integers(CROWDED_DISHES[0], CROWDED_DISHES[1] + 1))
        return record_expert(scene_with_every_category(rng, n), pref, "full", rng)
    if style == "person":
        return record_person(pref, rng)
    raise ValueError(f"not a drawn prompt style: {style!r}")


def imported_sessions(style: str) -> list[tuple[Path, str, Session]]:
    """The sessions of an `imported:DIR` style: every `*.json` session file under DIR, sorted,
    as (path, path relative to DIR, session)."""
    d = Path(check_style(style)[len(IMPORTED):])
    out = []
    for f in sorted(d.rglob("*.json")):
        if '"ttp-drake/session"' in f.read_text()[:400]:
            out.append((f, f.relative_to(d).as_posix(), Session.load(f)))
    if not out:
        raise UserError(f"--prompt-style: {style!r}: no session files under {d} "
                        "(`ttp-drake import-original SRC --out DIR` writes them)")
    return out
