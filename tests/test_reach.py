"""The reach audit (`ttp-drake reach`) on a coarse grid: every place of the workcell that the
episode needs has a collision-free posture, but the top rack's tray candidates listed below."""

import json

import numpy as np
import pytest
from pydrake.math import RigidTransform

from ttp_drake.cli import main
from ttp_drake.manipulation import reach
from ttp_drake.scene import motions, panda
from ttp_drake.task import layout
from ttp_drake.task.scenes import counter_pose, random_scene

# `ttp-drake reach` at full resolution: the top rack's tray candidates no posture reaches.
TOP_RACK_TRAYS_OUT_OF_REACH = (15, 16, 17)


@pytest.mark.slow
def test_every_set_of_the_workcell_is_reached(tmp_path):
    out = tmp_path / "reach.json"
    plot = tmp_path / "reach.png"
    assert main(["reach", "--spacing", "0.25", "--steps", "3", "--stride", "5",
                 "--json", str(out), "--plot", str(plot)]) == 0
    sets = json.loads(out.read_text())["sets"]
    names = {s["name"] for s in sets}
    assert {"counter spawn cells", "sink drop", "door handle over its pull"} <= names
    assert {f"{r} rack handle over its travel" for r in layout.RACKS} <= names
    assert sum(n.endswith("rack: big_plate") for n in names) == 2
    # Every set at 1.0 (each rack candidate by the closed loop's own planner where the single
    # poses miss it: small plates let go in the tines; the door's closing by the primitive
    # from each angle of its swing) but the top rack's trays: its middle row beside the tines
    # stands level with the arm's base along x, where the level hand pointing +y has no IK
    # solution (README, Known limits).
    assert "door closing over its swing" in names
    missed = {s["name"]: set(s["missed"]) for s in sets if s["fraction"] < 1.0}
    known = {"top rack: tray": {f"candidate {i}" for i in TOP_RACK_TRAYS_OUT_OF_REACH}}
    assert all(m <= known.get(name, set()) for name, m in missed.items()), missed
    assert plot.stat().st_size > 10_000


def test_the_audit_sees_an_unreachable_place():
    """A counter cell far outside the arm's reach is reported as not reached (the audit can
    fail)."""
    cell = reach.Workcell()
    far = counter_pose(1.6, -1.6, 0.0, "cup")
    assert not reach._any_pinch(cell, "cup", far, reach.DOOR_OPEN_Q)
    near = counter_pose(*reach._PICK_XY, 0.0, "cup")
    assert reach._any_pinch(cell, "cup", near, reach.DOOR_OPEN_Q)


def test_scenes_spawn_only_where_the_arm_reaches():
    rng = np.random.default_rng(3)
    for n in (6, 10, 18):
        for d in random_scene(rng, n).dishes:
            assert layout.spawn_reachable(d.pose_counter[0], d.pose_counter[1])


@pytest.mark.slow
def test_the_arm_has_a_plan_for_every_expert_action_of_a_bench_scene(tmp_path):
    """`bench plans`: the closed loop's planner, on the true poses of an episode benchmark
    scene, finds a joint plan for each of the expert's actions (the door, both racks, and
    every dish, small plates in the tines included)."""
    out = tmp_path / "plans.json"
    assert main(["bench", "plans", "--scenes", "1", "--seed", "0", "--dishes", "6", "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    steps = rep["rows"][0]["steps"]
    assert {s["category"] for s in steps if "category" in s} >= {"small_plate", "big_plate", "small_bowl"}
    assert rep["dish_planned_rate"] == 1.0 and rep["toggle_planned_rate"] == 1.0, rep["failures"]


def test_a_carried_dish_keeps_clear_of_the_other_dishes_on_the_counter():
    """With the other counter dishes bound (`dishes`), a posture whose held plate overlaps one
    of them is not clear, and the same posture without it is."""
    from pydrake.math import RigidTransform

    from ttp_drake.manipulation import grasps as G
    from ttp_drake.scene import motions, panda
    from ttp_drake.task.categories import category

    cell = reach.Workcell()
    dw = (layout.DISHWASHER.door_open_rad, 0.0, 0.0)
    cat = "big_plate"
    pose = np.array([0.30, -0.98, layout.COUNTER_TOP_Z_M + category(cat).half_extents_m[2], 1, 0, 0, 0])
    g = G.select_grasps(cell.bind(dw), cat, pose, np.asarray(panda.HOME_Q))[0]
    X_WO = RigidTransform(pose[:3])
    X_GO = g.X_WG.inverse() @ X_WO
    X_lift = RigidTransform(g.X_WG.rotation(), g.X_WG.translation() + [0, 0, 0.15])
    q = motions.solve_ik(cell.model, X_lift, g.q)
    held_at = (X_lift @ X_GO).translation()
    bowl = (held_at + [0.05, 0.0, 0.0], np.array([0.095, 0.095, 0.05]))
    far = (np.array([0.9, -0.8, 0.5]), np.array([0.095, 0.095, 0.05]))
    assert cell.bind(dw, dishes=[far]).holding(cat, X_GO).clear(q)
    assert not cell.bind(dw, dishes=[far, bowl]).holding(cat, X_GO).clear(q)
    assert cell.bind(dw).holding(cat, X_GO).clear(q)


def test_the_empty_hand_reaching_for_a_dish_keeps_clear_of_the_others():
    """`reaching` checks the empty hand against the bound counter dishes: a posture whose
    fingers stand in one of them is not clear, the same posture is without it, and a model
    bound with no dishes has no `reaching` (nothing to keep clear of)."""
    from ttp_drake.scene import motions, panda

    cell = reach.Workcell()
    dw = (layout.DISHWASHER.door_open_rad, 0.0, 0.0)
    q = np.asarray(panda.HOME_Q)
    p_tcp = motions.tcp_pose(cell.model, q).translation()
    glass = (p_tcp + [0.0, 0.0, -0.02], np.array([0.04, 0.04, 0.08]))
    far = (np.array([0.9, -0.8, 0.5]), np.array([0.04, 0.04, 0.08]))
    assert cell.bind(dw, dishes=[far]).reaching().clear(q)
    assert not cell.bind(dw, dishes=[far, glass]).reaching().clear(q)
    assert cell.bind(dw).clear(q) and cell.bind(dw).reaching is None


def test_a_carried_dish_is_checked_against_the_arms_own_links():
    """The held dish's box rides on the hand, and the robot's bodies do not collide with each
    other in the checker: without its own rule a carried tray could sweep through the elbow
    (it did in the episode benchmark, and was knocked along in the fingers)."""
    cell = reach.Workcell()
    m = cell.model
    q = np.array(panda.HOME_Q)
    m.plant.SetPositions(m.context, m.arm, q)
    p_W4 = m.plant.GetBodyByName("panda_link4", m.arm).EvalPoseInWorld(m.context).translation()
    X_GO = motions.tcp_pose(m, q).inverse() @ RigidTransform(p_W4)  # a cup around link 4
    assert cell.collision_free(q, 0.0, reach.DOOR_OPEN_Q)
    assert cell.collision_free(q, 0.0, reach.DOOR_OPEN_Q, held=("cup", RigidTransform([0, 0, 0.05])))
    assert not cell.collision_free(q, 0.0, reach.DOOR_OPEN_Q, held=("cup", X_GO))
