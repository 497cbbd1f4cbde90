"""PlanPlayer: the plan in its state, played on both command ports."""

import numpy as np
import pytest

from ttp_drake.scene import motions
from ttp_drake.systems.plan_player import Plan, PlanPlayer


def test_both_ports_follow_the_plan_and_a_new_plan_replaces_it():
    q0, q1 = np.zeros(7), np.full(7, 0.4)
    player = PlanPlayer(q0, 0.08)
    ctx = player.CreateDefaultContext()
    q_port, w_port = player.GetOutputPort("panda.position"), player.GetOutputPort("hand.position")
    player.set_plan(ctx, Plan([motions.Waypoint(1.0, q0, 0.08), motions.Waypoint(3.0, q1, 0.0)], "move"))
    for t, q_want, w_want in [(0.0, q0, 0.08), (2.0, 0.5 * q1, 0.04), (5.0, q1, 0.0)]:
        ctx.SetTime(t)
        q, w = q_port.Eval(ctx), w_port.Eval(ctx)[0]
        assert q == pytest.approx(q_want) and w == pytest.approx(w_want)  # a smoothstep's middle is its mean
    player.set_plan(ctx, Plan([motions.Waypoint(5.0, q0, 0.03)], "hold"))
    assert q_port.Eval(ctx) == pytest.approx(q0) and w_port.Eval(ctx)[0] == pytest.approx(0.03)


def test_a_plan_is_a_drake_trajectory_at_rest_at_its_keyframes_and_linear_along_a_path():
    q0, q1, q2 = np.zeros(7), np.full(7, 0.4), np.full(7, 0.6)
    plan = Plan([motions.Waypoint(1.0, q0, 0.08), motions.Waypoint(3.0, q1, 0.0),
                 motions.Waypoint(3.5, 0.5 * (q1 + q2), 0.0, smooth=False),
                 motions.Waypoint(4.0, q2, 0.0, smooth=False),
                 motions.Waypoint(4.0, q2, 0.08), motions.Waypoint(5.0, q2, 0.08)], "pick")
    traj = plan.trajectory
    assert (traj.start_time(), traj.end_time()) == (1.0, 5.0) and traj.rows() == 8
    v = traj.MakeDerivative()
    for t in (1.0, 3.0 - 1e-9):  # a rest-to-rest segment starts and stops at rest
        assert np.abs(v.value(t)).max() == pytest.approx(0.0, abs=1e-6)
    # a quarter of the way through the smoothstep: 3/16 - 2/64 of the move
    assert motions.sample(traj, 1.5)[0] == pytest.approx(q1 * (3 / 16 - 2 / 64))
    # along the dense path: constant speed between its points
    assert motions.sample(traj, 3.25)[0] == pytest.approx(0.5 * (q1 + 0.5 * (q1 + q2)))
    assert v.value(3.75)[:7, 0] == pytest.approx((q2 - 0.5 * (q1 + q2)) / 0.5)
    # the hand opens at once where two waypoints share a time, then holds
    assert motions.sample(traj, 4.5)[1] == pytest.approx(0.08)
    assert motions.sample(traj, 9.0)[0] == pytest.approx(q2)  # held after the end


def test_a_plan_played_early_leads_by_its_lead_and_only_a_franky_station_asks_for_one():
    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.hardware.franka import STREAM_PREVIEW_S
    from ttp_drake.hardware.station import MakeHardwareStation
    from ttp_drake.resources import HARDWARE_SCENARIO
    from ttp_drake.scenario import load_scenario
    from ttp_drake.systems.plan_player import command_lead_s

    q0, q1 = np.zeros(7), np.full(7, 0.4)
    plan = Plan([motions.Waypoint(1.0, q0, 0.08), motions.Waypoint(3.0, q1, 0.0)], "move")
    on_time, early = PlanPlayer(q0, 0.08), PlanPlayer(q0, 0.08, lead_s=0.25)
    c_on, c_early = on_time.CreateDefaultContext(), early.CreateDefaultContext()
    on_time.set_plan(c_on, plan)
    early.set_plan(c_early, plan)
    c_on.SetTime(1.75)
    c_early.SetTime(1.5)
    assert early.GetOutputPort("panda.position").Eval(c_early) == pytest.approx(
        on_time.GetOutputPort("panda.position").Eval(c_on))
    assert early.GetOutputPort("panda.position").Eval(c_early)[0] > 0.0
    with pytest.raises(ValueError, match="lead_s"):
        PlanPlayer(q0, 0.08, lead_s=-0.01)

    # the hardware station, drawn offline (it connects to nothing)
    franky = MakeHardwareStation(load_scenario(HARDWARE_SCENARIO), offline=True)
    assert command_lead_s(franky) == STREAM_PREVIEW_S > 0.0
    builder = DiagramBuilder()
    builder.AddSystem(PlanPlayer(q0, 0.08))  # any diagram without a franky arm driver
    assert command_lead_s(builder.Build()) == 0.0
