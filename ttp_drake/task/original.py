"""Import the authors' original session files (docs/paper.md §5) into session records.

The original records are y-up, name objects "<ReplicaCAD name>:<id>" and code actions as
`toggle-0|1|2` (bottom rack, door, top rack), `pickplace-True|False` (True = top rack),
`drop` (sink) and `init` (a dish appears). Positions are converted to z-up
(x, y, z)_yup -> (x, -z, y) and kept in the original kitchen's frame: the importer reads the
format, it does not pretend the original kitchen is ours. A placement becomes the first
free candidate of that category in the chosen rack of our rack geometry, so the imported
record replays through our rules; rack choices, categories and order are the original's.
The `placedUtensils` lists are not read: in the authors' files they carry over from the
previous session, while the keyframes show those dishes back on the counter. A person may
re-place a dish inside a pulled-out rack (the originals do); our rules allow that.
"""

from __future__ import annotations

import math
from pathlib import Path

from ttp_drake.errors import UserError, field_error, short
from ttp_drake.io import read_json
from ttp_drake.task.categories import ORIGINAL_OBJECT_PREFIX
from ttp_drake.task.preferences import make
from ttp_drake.task.session import Session, Step, from_json
from ttp_drake.task.state import Action, Dish, InfeasibleAction, State

_TOGGLE = {"toggle-0": "bottom", "toggle-1": "door", "toggle-2": "top"}
_Q_YUP_TO_ZUP = (math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0)  # +90 deg about x


def _quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def yup_to_zup(pos, quat_wxyz) -> tuple[float, ...]:
    x, y, z = (float(v) for v in pos)
    return (x, -z, y, *_quat_mul(_Q_YUP_TO_ZUP, tuple(float(v) for v in quat_wxyz)))


def category_of(object_name: str, where: str) -> str:
    prefix = object_name.split(":")[0]
    if prefix not in ORIGINAL_OBJECT_PREFIX:
        raise field_error(where, "rigidObj", object_name, "unknown original object category")
    return ORIGINAL_OBJECT_PREFIX[prefix]


def import_session(path: str | Path) -> Session:
    path = Path(path)
    try:
        session = _import(path, read_json(path, "original session"))
    except (KeyError, IndexError, TypeError, ValueError, AttributeError) as e:
        # The authors' format has no schema: a missing or mistyped field shows up here.
        raise UserError(f"{path}: not an original session file: {type(e).__name__} "
                        f"{short(e.args[0] if e.args else '')}") from None
    return from_json(session.to_json(), str(path))  # the record's own checks (finite, unit poses)


def _import(path: Path, raw) -> Session:
    data = raw["session"]
    pref_d = data["preference"]
    actions = data["userActions"]
    keyframe0 = data["keyframes"][0]
    where = str(path)
    pref = make(
        "top" if pref_d["load_top_rack_first"] else "bottom",
        [category_of(n, f"{where}: preference") for n in pref_d["category_order_top_rack"]],
        [category_of(n, f"{where}: preference") for n in pref_d["category_order_bottom_rack"]],
    )
    setting = "dynamic" if any(a["actionType"] == "init" for a in actions) else "full"

    names: list[str] = []
    appear: set[str] = set()
    for a in actions:
        n = a.get("rigidObj") or ""
        if n and n not in names:
            names.append(n)
        if a["actionType"] == "init":
            appear.add(n)
    rigid0 = keyframe0["rigidObjects"]
    dishes = []
    for i, n in enumerate(names):
        if n in appear:
            act = next(a for a in actions if a["rigidObj"] == n and a["actionType"] == "init")
            pose = yup_to_zup(act["endPose"][:3], act["endPose"][3:7])
        else:
            pose = yup_to_zup(rigid0[n]["pos"], rigid0[n]["rot"])
        dishes.append(Dish(id=i, category=category_of(n, where), pose_counter=pose, visible=n not in appear))
    joints = keyframe0["articulatedObjects"]["ktc_dishwasher_:0000"]["joints"]
    state = State(
        dishes=dishes,
        door_open=abs(joints[1]) > 0.75,
        rack_out={"bottom": joints[0] > 0.3, "top": joints[2] > 0.3},
    )
    session = Session(setting, pref, state.copy(), source=f"original:{path.name}",
                      dish_names=dict(enumerate(names)))
    for k, a in enumerate(actions):
        kind, n = a["actionType"], a.get("rigidObj") or ""
        w = f"{where}: userActions[{k}]"
        if kind == "init":
            state.dish(names.index(n)).visible = True
            continue
        if kind in _TOGGLE:
            action = Action("toggle", _TOGGLE[kind])
        elif kind == "drop":
            action = Action("sink", names.index(n))
        elif kind in ("pickplace-True", "pickplace-False"):
            rack = "top" if kind.endswith("True") else "bottom"
            d = state.dish(names.index(n))
            free = state.remaining_candidates(rack, d.category, moving=d.id) if state.rack_out[rack] else []
            if not free:
                raise field_error(w, "actionType", kind, f"no free {d.category} candidate in our {rack} rack")
            action = Action("place", d.id, rack, free[0].index)
        else:
            raise field_error(w, "actionType", kind, "unknown action type")
        session.steps.append(Step(state.copy(), action))
        try:
            state.apply(action)
        except InfeasibleAction as e:
            raise field_error(w, "actionType", kind, f"infeasible under the dishwasher rules: {e}") from None
    session.final_state = state.copy()
    return session


def import_dir(src: str | Path, out: str | Path) -> list[Path]:
    """Import every `*.json` under `src` (recursively), writing records under `out`."""
    from ttp_drake.outputs import check_outputs, writer_lock

    src, out = Path(src), Path(out)
    if not src.is_dir():
        raise UserError(f"{src}: not a directory of original session files")
    files = sorted(p for p in src.rglob("*.json") if _looks_original(p))
    if not files:
        raise UserError(f"{src}: no original session files found")
    targets = [out / f.relative_to(src) for f in files]
    check_outputs({"--out": out}, {"SRC_DIR": src}, directories=("--out",))
    sessions = [import_session(f) for f in files]  # all are read before anything is written
    with writer_lock(out):
        return [s.save(t) for s, t in zip(sessions, targets)]


def _looks_original(p: Path) -> bool:
    try:
        with p.open("rb") as fh:
            head = fh.read(200)
    except OSError:
        return False
    return b'"session"' in head
