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
import math
from dataclasses import dataclass, field
from pathlib import Path

from pydrake.common.schema import Transform
from pydrake.common.yaml import yaml_load_typed
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.sensors import CameraConfig

from ttp_drake.errors import UserError, field_error
from ttp_drake.scene import panda
from ttp_drake.task import layout
from ttp_drake.task.categories import CATEGORY_NAMES

DEFAULT_SCENARIO_FILE = Path(__file__).resolve().parents[1] / "diagrams" / "default.yaml"


@dataclass
class DishSpawn:
    category: str = "cup"
    # Pose of the dish's bounding-box centre; base_frame: world (default), top_rack or
    # bottom_rack (the centre of that rack's floor, wherever the dishwasher joints put it).
    X_WO: Transform = field(default_factory=Transform)


@dataclass
class RandomDishes:
    """`count` dishes at free spots on the counter from `ttp_drake.task.scenes.random_scene`."""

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
    hand_force_N: float = 40.0  # squeeze limit of each finger (the real hand: up to 70 N)
    kp: list[float] = field(default_factory=lambda: [2000.0, 2000.0, 2000.0, 2000.0, 1000.0, 1000.0, 500.0])
    kd: list[float] = field(default_factory=lambda: [120.0, 120.0, 100.0, 100.0, 40.0, 30.0, 15.0])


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


def load_scenario(filename: str | Path | None = None, scenario_name: str = "default") -> Scenario:
    """Loads and checks scenario `scenario_name` of `filename` (default: diagrams/default.yaml)."""
    path = Path(filename) if filename is not None else DEFAULT_SCENARIO_FILE
    if not path.is_file():
        raise UserError(f"{path}: no such scenario file")
    try:
        scenario = yaml_load_typed(
            schema=Scenario, filename=str(path), child_name=scenario_name,
            defaults=Scenario(), allow_yaml_with_no_schema=False,
        )
    except KeyError:
        raise field_error(path, "<scenario name>", scenario_name,
                          f"no such scenario; the file has: {', '.join(_names(path))}") from None
    except Exception as e:  # yaml syntax errors and wrong value types
        raise _load_error(path, scenario_name, e) from None
    validate(scenario, f"{path}[{scenario_name}]")
    return scenario


def _load_error(path: Path, scenario_name: str, e: Exception) -> UserError:
    """One line naming the file and, where it can be found, the key holding the bad value."""
    import re

    from pydrake.common.yaml import yaml_load_file

    msg = " ".join(str(e).split())
    try:
        data = yaml_load_file(str(path)).get(scenario_name)
    except Exception:
        data = None
    for literal in re.findall(r"'([^']*)'", msg):
        key = _find_leaf(data, literal)
        if key is not None:
            return field_error(f"{path}[{scenario_name}]", key, literal, msg)
    return UserError(f"{path}: scenario {scenario_name!r}: {msg}")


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


def _names(path: Path) -> list[str]:
    import yaml

    try:
        return [k.value for k, _ in yaml.compose(path.read_text()).value]
    except Exception:
        return []


def load_scenario_string(text: str, scenario_name: str = "default", origin: str = "<string>") -> Scenario:
    try:
        scenario = yaml_load_typed(schema=Scenario, data=text, child_name=scenario_name,
                                   defaults=Scenario())
    except Exception as e:
        raise UserError(f"{origin}: scenario {scenario_name!r}: {e}") from None
    validate(scenario, f"{origin}[{scenario_name}]")
    return scenario


def validate(s: Scenario, where: str) -> None:
    """Raises a UserError naming `where`, the key and the value of the first bad field."""
    for i, d in enumerate(s.dishes):
        if d.category not in CATEGORY_NAMES:
            raise field_error(where, f"dishes[{i}].category", d.category,
                              f"unknown category; known: {', '.join(CATEGORY_NAMES)}")
        if (d.X_WO.base_frame or "world") not in ("world", "top_rack", "bottom_rack"):
            raise field_error(where, f"dishes[{i}].X_WO.base_frame", d.X_WO.base_frame,
                              "must be world, top_rack or bottom_rack")
    r = s.random_dishes
    if not 0 <= r.count <= 35:
        raise field_error(where, "random_dishes.count", r.count, "must be 0..35")
    dw = s.dishwasher
    if not 0.0 <= dw.door_rad <= layout.DISHWASHER.door_open_rad + 1e-9:
        raise field_error(where, "dishwasher.door_rad", dw.door_rad,
                          f"must be in [0, {layout.DISHWASHER.door_open_rad:.4f}]")
    for rack in ("top", "bottom"):
        v = getattr(dw, f"{rack}_rack_m")
        travel = layout.rack(rack).travel_m
        if not 0.0 <= v <= travel + 1e-9:
            raise field_error(where, f"dishwasher.{rack}_rack_m", v, f"must be in [0, {travel}]")
        if v > 1e-6 and dw.door_rad < layout.DISHWASHER.door_open_rad - 1e-6:
            raise field_error(where, f"dishwasher.{rack}_rack_m", v,
                              "a rack can be out only with the door open (door_rad = pi/2)")
    p = s.panda
    if len(p.q0) != 7:
        raise field_error(where, "panda.q0", p.q0, "needs 7 joint angles")
    for j, q in enumerate(p.q0):
        if not panda.Q_MIN[j] <= q <= panda.Q_MAX[j]:
            raise field_error(where, f"panda.q0[{j}]", q,
                              f"outside the joint limits [{panda.Q_MIN[j]}, {panda.Q_MAX[j]}]")
    if not 0.0 <= p.hand_width0_m <= 2 * panda.FINGER_MAX_M:
        raise field_error(where, "panda.hand_width0_m", p.hand_width0_m, "must be in [0, 0.08]")
    if not 0.0 < p.hand_force_N <= panda.FINGER_EFFORT_N:
        raise field_error(where, "panda.hand_force_N", p.hand_force_N,
                          f"must be in (0, {panda.FINGER_EFFORT_N}]")
    for key in ("kp", "kd"):
        g = getattr(p, key)
        if len(g) != 7 or any(not (x >= 0 and math.isfinite(x)) for x in g):
            raise field_error(where, f"panda.{key}", g, "needs 7 finite gains >= 0")
    names = [c.name for c in s.cameras]
    for i, c in enumerate(s.cameras):
        if names.count(c.name) > 1:
            raise field_error(where, f"cameras[{i}].name", c.name, "repeated camera name")
        if c.width <= 0 or c.height <= 0:
            raise field_error(where, f"cameras[{i}].width/height", (c.width, c.height),
                              "must be positive")
    if s.plant.time_step <= 0:
        raise field_error(where, "plant.time_step", s.plant.time_step,
                          "the station needs a discrete plant (time_step > 0)")
    if s.plant.discrete_contact_approximation not in ("sap", "lagged", "similar"):
        raise field_error(where, "plant.discrete_contact_approximation",
                          s.plant.discrete_contact_approximation,
                          "must be sap, lagged or similar (the joint PD controllers and the "
                          "hand's finger coupler need Drake's SAP solver)")
    if s.hardware:
        d = s.driver
        if len(d.realsense_serials) != len(s.cameras):
            raise field_error(where, "driver.realsense_serials", d.realsense_serials,
                              f"needs one serial per camera ({len(s.cameras)} cameras)")
        if not 0.0 < d.relative_dynamics_factor <= 1.0:
            raise field_error(where, "driver.relative_dynamics_factor", d.relative_dynamics_factor,
                              "must be in (0, 1]")
        for key in ("arm_period_s", "hand_period_s", "hand_speed_m_s"):
            if not getattr(d, key) > 0:
                raise field_error(where, f"driver.{key}", getattr(d, key), "must be > 0")


def replace(s: Scenario, **changes) -> Scenario:
    return dataclasses.replace(s, **changes)
