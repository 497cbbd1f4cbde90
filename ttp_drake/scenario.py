"""The scenario: what a station is built from, as dataclasses loaded with `yaml_load_typed`.

A scenario file maps names to scenarios (`default:` is the one used when no name is given):

```yaml
default:
  dishes:
  - category: cup
    X_WO: {translation: [0.35, 0.45, 0.505], rotation: !Rpy {deg: [0, 0, 90]}}
  random_dishes: {count: 0, seed: 0}
  dishwasher: {door_rad: 0.0, top_rack_m: 0.0, bottom_rack_m: 0.0}
  cameras: [...]            # pydrake CameraConfig, one per camera, named camera0..2
  plant: {time_step: 0.004, discrete_contact_approximation: lagged}
```
A misspelt key, an unknown category or an out-of-range joint is a `UserError` that names
the file, the key and the value.
"""

# No `from __future__ import annotations`: yaml_load_typed reads the real field types.

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pydrake.common.schema import Transform
from pydrake.common.yaml import yaml_load_typed
from pydrake.math import RigidTransform
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.sensors import CameraConfig

from ttp_drake.errors import UserError, field_error, short
from ttp_drake.hardware.config import MotionFactors, SafetySettings, validate_driver
from ttp_drake.io import check_yaml_text, read_checked_yaml_text
from ttp_drake.resources import DEFAULT_SCENARIO
from ttp_drake.scene import panda
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES, category
from ttp_drake.task.scenes import MAX_PER_CATEGORY, random_scene
from ttp_drake.validate import box_corners, boxes_overlap, integer_in, number_in, position_inside_kitchen

# The frames a dish's spawn pose may be given in (`X_WO.base_frame`).
SPAWN_FRAMES = ("world", "top_rack", "bottom_rack")


@dataclass
class DishSpawn:
    category: str = "cup"
    # Pose of the dish's bounding-box centre; base_frame: world (default), top_rack or
    # bottom_rack (the centre of that rack's floor, wherever the dishwasher joints put it).
    X_WO: Transform = field(default_factory=Transform)


MAX_RANDOM_DISHES = MAX_PER_CATEGORY * len(CATEGORY_NAMES)


@dataclass
class RandomDishes:
    """`count` dishes at free spots on the counter from `ttp_drake.task.scenes.random_scene`
    (up to MAX_RANDOM_DISHES; whether they fit depends on the seed, and is checked)."""

    count: int = 0
    seed: int = 0


@dataclass
class DishwasherInit:
    door_rad: float = 0.0  # 0 closed, layout.DISHWASHER.door_open_rad open (flat)
    top_rack_m: float = 0.0  # 0 pushed in, layout travel_m pulled out
    bottom_rack_m: float = 0.0


@dataclass
class PandaSettings:
    q0: list[float] = field(default_factory=lambda: list(panda.HOME_Q))
    hand_width0_m: float = 0.08
    hand_force_N: float = 70.0  # squeeze limit of each finger: the real hand's continuous force
    kp: list[float] = field(default_factory=lambda: [2000.0, 2000.0, 2000.0, 2000.0, 1000.0, 1000.0, 500.0])
    kd: list[float] = field(default_factory=lambda: [120.0, 120.0, 100.0, 100.0, 40.0, 30.0, 15.0])


@dataclass
class PerceptionSettings:
    # Real-to-sim maps of the work areas (`ttp-drake calibrate --out`), relative to the working
    # directory; empty: identity (the simulated station needs none).
    maps: str = ""


@dataclass
class HardwareDriver:
    """Settings of the hardware station (`hardware: true`, see ttp_drake/hardware/)."""

    franka_hostname: str = "172.16.0.2"  # Franka's usual FCI address; tests use 127.0.0.1
    realtime: bool = True  # libfranka's real-time kernel check (off for simulators)
    relative_dynamics_factor: float = 0.1  # of Franka's velocity/acceleration/jerk limits
    arm_period_s: float = 0.01
    hand_period_s: float = 0.05
    hand_speed_m_s: float = 0.05
    realsense_serials: list[str] = field(default_factory=list)  # one per camera, in order
    robot: str = "panda"  # panda or fr3: which joint limits (ttp_drake.hardware.limits)
    interface: str = "franky"  # franky (libfranka's protocol) or lcm (drake-franka-driver)
    lcm_url: str = ""  # the LCM bus for `interface: lcm` (empty: LCM's default)
    safety: SafetySettings = field(default_factory=SafetySettings)
    motion_factors: MotionFactors = field(default_factory=MotionFactors)


@dataclass
class Scenario:
    dishes: list[DishSpawn] = field(default_factory=list)
    random_dishes: RandomDishes = field(default_factory=RandomDishes)
    dishwasher: DishwasherInit = field(default_factory=DishwasherInit)
    panda: PandaSettings = field(default_factory=PandaSettings)
    cameras: list[CameraConfig] = field(default_factory=list)
    plant: MultibodyPlantConfig = field(
        default_factory=lambda: MultibodyPlantConfig(
            time_step=0.004, contact_model="point", discrete_contact_approximation="lagged"
        )
    )
    hardware: bool = False
    driver: HardwareDriver = field(default_factory=HardwareDriver)
    perception: PerceptionSettings = field(default_factory=PerceptionSettings)


def load_scenario(filename: str | Path | None = None, scenario_name: str = "default") -> Scenario:
    """Loads and checks scenario `scenario_name` of `filename` (default: diagrams/default.yaml)."""
    path = Path(filename) if filename is not None else DEFAULT_SCENARIO
    text = read_checked_yaml_text(path, "scenario")
    return _load_text(text, scenario_name, path)


def load_scenario_string(text: str, scenario_name: str = "default", origin: str = "<string>") -> Scenario:
    check_yaml_text(text, origin, "scenario")
    return _load_text(text, scenario_name, origin)


def _load_text(text: str, scenario_name: str, origin) -> Scenario:
    try:
        scenario = yaml_load_typed(
            schema=Scenario, data=text, child_name=scenario_name,
            defaults=Scenario(), allow_yaml_with_no_schema=False,
        )
    except KeyError:
        raise field_error(origin, "<scenario name>", scenario_name,
                          f"no such scenario; the file has: {', '.join(_names(text))}") from None
    except Exception as e:  # wrong value types, unknown keys
        raise _load_error(origin, text, scenario_name, e) from None
    validate(scenario, f"{origin}[{scenario_name}]")
    return scenario


def _load_error(origin, text: str, scenario_name: str, e: Exception) -> UserError:
    """One line naming the file and, where it can be found, the key holding the bad value."""
    import re

    from pydrake.common.yaml import yaml_load

    msg = " ".join(str(e).split())[:300]
    try:
        data = yaml_load(data=text).get(scenario_name)
    except Exception:
        data = None
    for literal in re.findall(r"'([^']*)'", msg):
        key = _find_leaf(data, literal)
        if key is not None:
            return field_error(f"{origin}[{scenario_name}]", key, literal, msg)
    return UserError(f"{origin}: scenario {short(scenario_name)}: {msg}")


def _find_leaf(node, literal: str, prefix: str = "") -> str | None:
    if isinstance(node, dict):
        items = ((f"{prefix}.{k}" if prefix else str(k), v) for k, v in node.items())
    elif isinstance(node, list):
        items = ((f"{prefix}[{i}]", v) for i, v in enumerate(node))
    else:
        return prefix if str(node) == literal and prefix else None
    for key, value in items:
        found = _find_leaf(value, literal, key)
        if found is not None:
            return found
    return None


def _names(text: str) -> list[str]:
    import yaml

    try:
        return [str(k.value)[:40] for k, _ in yaml.compose(text).value][:20]
    except Exception:
        return []


def dish_spawns(scenario: Scenario) -> list[DishSpawn]:
    """The scenario's listed dishes followed by its random counter layout (if any)."""
    spawns = list(scenario.dishes)
    if scenario.random_dishes.count > 0:
        rng = np.random.default_rng(scenario.random_dishes.seed)
        state = random_scene(rng, scenario.random_dishes.count)
        for d in state.dishes:
            x, y, z, qw, qx, qy, qz = d.pose_counter
            yaw_deg = float(np.degrees(2 * np.arctan2(qz, qw)))
            t = Transform()
            t.translation = [x, y, z]
            t.set_rotation_rpy_deg([0.0, 0.0, yaw_deg])
            spawns.append(DishSpawn(category=d.category, X_WO=t))
    return spawns


def spawn_pose_W(spawn: DishSpawn, scenario: Scenario) -> RigidTransform:
    """X_WO of a spawn whose pose may be given in a rack's frame (`base_frame: top_rack`: the
    centre of that rack's floor, where the scenario's dishwasher joints put it)."""
    X = spawn.X_WO.GetDeterministicValue()
    frame = spawn.X_WO.base_frame or "world"
    if frame == "world":
        return X
    rack_name = frame.removesuffix("_rack")
    spec = layout.rack(rack_name)
    out_m = getattr(scenario.dishwasher, f"{rack_name}_rack_m")
    return RigidTransform([spec.center_in_x_m - out_m, 0.0, spec.floor_z_m]) @ X


MAX_TIME_STEP_S = 0.01  # the contact and the PD gains are tuned at 4 ms; beyond 10 ms they fail
MAX_CAMERA_PIXELS = 8192  # a side of a rendered image
CONTACT_TOL_M = 0.005  # boxes may touch or overlap this much (a dish's feet, rounding)


def validate(s: Scenario, where: str) -> None:
    """Raises a UserError naming `where`, the key and the value of the first bad field."""
    for i, d in enumerate(s.dishes):
        if d.category not in CATEGORY_NAMES:
            raise field_error(where, f"dishes[{i}].category", d.category,
                              f"unknown category; known: {', '.join(CATEGORY_NAMES)}")
        if (d.X_WO.base_frame or "world") not in SPAWN_FRAMES:
            raise field_error(where, f"dishes[{i}].X_WO.base_frame", d.X_WO.base_frame,
                              f"must be {', '.join(SPAWN_FRAMES[:-1])} or {SPAWN_FRAMES[-1]}")
        _transform(where, f"dishes[{i}].X_WO", d.X_WO)
    r = s.random_dishes
    integer_in(where, "random_dishes.seed", r.seed, 0, 2**32 - 1)
    integer_in(where, "random_dishes.count", r.count, 0, MAX_RANDOM_DISHES)
    _check_dishwasher(s.dishwasher, where)
    _check_panda(s.panda, where)
    _check_cameras(s.cameras, where)
    _check_plant(s.plant, where)
    if s.hardware:
        _check_driver(s.driver, len(s.cameras), where)
    if s.perception.maps and not Path(s.perception.maps).is_file():
        raise field_error(where, "perception.maps", s.perception.maps, "no such file")
    _check_physical(s, where)


def _transform(where: str, key: str, t: Transform) -> RigidTransform:
    """A deterministic transform of finite values (a Uniform rotation is not)."""
    if not t.IsDeterministic():
        raise field_error(where, key, "random", "must be a fixed pose (no random rotation)")
    X = t.GetDeterministicValue()
    M = X.GetAsMatrix4()
    if not np.isfinite(M).all():
        raise field_error(where, key, M[:3, 3].tolist(), "must be finite")
    return X


def _check_dishwasher(dw: DishwasherInit, where: str) -> None:
    number_in(where, "dishwasher.door_rad", dw.door_rad, 0.0, layout.DISHWASHER.door_open_rad + 1e-9)
    for rack in ("top", "bottom"):
        v = number_in(where, f"dishwasher.{rack}_rack_m", getattr(dw, f"{rack}_rack_m"),
                      0.0, layout.rack(rack).travel_m + 1e-9)
        if v > 1e-6 and dw.door_rad < layout.DISHWASHER.door_open_rad - 1e-6:
            raise field_error(where, f"dishwasher.{rack}_rack_m", v,
                              "a rack can be out only with the door open (door_rad = pi/2)")


def _check_panda(p: PandaSettings, where: str) -> None:
    if len(p.q0) != 7:
        raise field_error(where, "panda.q0", p.q0, "needs 7 joint angles")
    for j, q in enumerate(p.q0):
        number_in(where, f"panda.q0[{j}]", q, panda.Q_MIN[j], panda.Q_MAX[j])
    number_in(where, "panda.hand_width0_m", p.hand_width0_m, 0.0, 2 * panda.FINGER_MAX_M)
    number_in(where, "panda.hand_force_N", p.hand_force_N, 0.0, panda.FINGER_EFFORT_N, lo_open=True)
    for key in ("kp", "kd"):
        g = getattr(p, key)
        if len(g) != 7:
            raise field_error(where, f"panda.{key}", g, "needs 7 gains")
        for j, x in enumerate(g):
            number_in(where, f"panda.{key}[{j}]", x, 0.0, 1e5)


def _check_cameras(cameras: list[CameraConfig], where: str) -> None:
    names = [c.name for c in cameras]
    for i, c in enumerate(cameras):
        w = f"cameras[{i}]"
        if names.count(c.name) > 1:
            raise field_error(where, f"{w}.name", c.name, "repeated camera name")
        integer_in(where, f"{w}.width", c.width, 1, MAX_CAMERA_PIXELS)
        integer_in(where, f"{w}.height", c.height, 1, MAX_CAMERA_PIXELS)
        for near, far in (("clipping_near", "clipping_far"), ("z_near", "z_far")):
            n = number_in(where, f"{w}.{near}", getattr(c, near), 0.0, 100.0, lo_open=True)
            number_in(where, f"{w}.{far}", getattr(c, far), n, 1e4, lo_open=True)
        number_in(where, f"{w}.fps", c.fps, 0.0, 1000.0, lo_open=True)
        number_in(where, f"{w}.capture_offset", c.capture_offset, 0.0, 3600.0)
        number_in(where, f"{w}.output_delay", c.output_delay, 0.0, 3600.0)
        f = c.focal
        for axis in ("x", "y"):
            v = getattr(f, axis)
            if v is None:
                continue
            if type(f).__name__ == "FovDegrees":
                number_in(where, f"{w}.focal.{axis}", v, 0.0, 180.0, lo_open=True, hi_open=True)
            else:
                number_in(where, f"{w}.focal.{axis}", v, 0.0, 1e6, lo_open=True)
        for key in ("center_x", "center_y"):
            if getattr(c, key) is not None:
                number_in(where, f"{w}.{key}", getattr(c, key), 0.0, MAX_CAMERA_PIXELS)
        for key in ("X_PB", "X_BC", "X_BD"):
            X = _transform(where, f"{w}.{key}", getattr(c, key))
            if key == "X_PB":
                position_inside_kitchen(where, f"{w}.X_PB.translation", X.translation())


def _check_plant(plant: MultibodyPlantConfig, where: str) -> None:
    if plant.time_step <= 0:
        raise field_error(where, "plant.time_step", plant.time_step,
                          "the station needs a discrete plant (time_step > 0)")
    number_in(where, "plant.time_step", plant.time_step, 0.0, MAX_TIME_STEP_S, lo_open=True)
    number_in(where, "plant.penetration_allowance", plant.penetration_allowance, 0.0, 0.1, lo_open=True)
    number_in(where, "plant.stiction_tolerance", plant.stiction_tolerance, 0.0, 1.0, lo_open=True)
    number_in(where, "plant.sap_near_rigid_threshold", plant.sap_near_rigid_threshold, 0.0, 1e3)
    if plant.discrete_contact_approximation not in ("sap", "lagged", "similar"):
        raise field_error(where, "plant.discrete_contact_approximation",
                          plant.discrete_contact_approximation,
                          "must be sap, lagged or similar (the joint PD controllers and the "
                          "hand's finger coupler need Drake's SAP solver)")


def _check_driver(d: HardwareDriver, n_cameras: int, where: str) -> None:
    if len(d.realsense_serials) != n_cameras:
        raise field_error(where, "driver.realsense_serials", d.realsense_serials,
                          f"needs one serial per camera ({n_cameras} cameras)")
    number_in(where, "driver.relative_dynamics_factor", d.relative_dynamics_factor, 0.0, 1.0,
              lo_open=True)
    for key in ("arm_period_s", "hand_period_s"):
        number_in(where, f"driver.{key}", getattr(d, key), 0.0, 1.0, lo_open=True)
    number_in(where, "driver.hand_speed_m_s", d.hand_speed_m_s, 0.0, 1.0, lo_open=True)
    validate_driver(d, where)


# Solid boxes of the kitchen a dish may stand on but not be inside: (name, x/y box, top z).
_SOLIDS = (
    ("counter", layout.COUNTER, layout.COUNTER_TOP_Z_M),
    ("sink", layout.SINK, layout.COUNTER_TOP_Z_M - layout.SINK_DEPTH_M),
    ("dishwasher", layout.Box2(layout.DISHWASHER.front_x_m,
                               layout.DISHWASHER.front_x_m + layout.DISHWASHER.depth_m,
                               -layout.DISHWASHER.width_m / 2, layout.DISHWASHER.width_m / 2),
     min(r.floor_z_m for r in layout.RACK_SPECS.values())),
)


def _check_physical(s: Scenario, where: str) -> None:
    """Every dish (listed, then random) inside the kitchen, not below the floor or inside the
    counter, sink or dishwasher below it, and not inside another dish (its bounding box)."""
    try:
        spawns = dish_spawns(s)
    except RuntimeError as e:  # random_scene found no room
        raise field_error(where, "random_dishes.count", s.random_dishes.count,
                          f"{e} with seed {s.random_dishes.seed}") from None
    n_listed = len(s.dishes)
    boxes = []
    for i, spawn in enumerate(spawns):
        key = f"dishes[{i}].X_WO" if i < n_listed else f"random_dishes (dish {i - n_listed})"
        X = spawn_pose_W(spawn, s)
        p, R = X.translation(), X.rotation().matrix()
        half = np.asarray(category(spawn.category).half_extents_m)
        position_inside_kitchen(where, key, p)
        z_low = float(box_corners(R, p, half)[:, 2].min())
        if z_low < -CONTACT_TOL_M:
            raise field_error(where, key, np.round(p, 4).tolist(),
                              f"the {spawn.category} reaches {z_low:.3f} m: below the floor")
        for name, area, top in _SOLIDS:
            if area.x_min <= p[0] <= area.x_max and area.y_min <= p[1] <= area.y_max \
                    and z_low < top - CONTACT_TOL_M:
                raise field_error(where, key, np.round(p, 4).tolist(),
                                  f"the {spawn.category} reaches {z_low:.3f} m, inside the {name} "
                                  f"(its surface is at {top:.3f} m)")
        for j, (Rj, pj, hj, cat_j) in enumerate(boxes):
            if boxes_overlap(R, p, half, Rj, pj, hj, CONTACT_TOL_M):
                other = f"dishes[{j}]" if j < n_listed else f"random dish {j - n_listed}"
                raise field_error(where, key, np.round(p, 4).tolist(),
                                  f"the {spawn.category} is inside the {cat_j} of {other}")
        boxes.append((R, p, half, spawn.category))


def replace(s: Scenario, **changes) -> Scenario:
    return dataclasses.replace(s, **changes)
