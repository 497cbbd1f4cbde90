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
