"""System-level: the station's rendered cameras -> PointCloudFusion -> ObjectSegmenter -> Tokenizer."""

import numpy as np
import pytest

pytest.importorskip("pydrake")

from pydrake.systems.analysis import Simulator  # noqa: E402
from pydrake.systems.framework import DiagramBuilder  # noqa: E402

from ttp_drake.resources import DEFAULT_SCENARIO  # noqa: E402
from ttp_drake.scenario import load_scenario_string  # noqa: E402
from ttp_drake.station import MakeStation, fix_commands, station_dishes, station_plant  # noqa: E402
from ttp_drake.systems.perception import add_perception  # noqa: E402
from ttp_drake.task import layout  # noqa: E402
from ttp_drake.task.tokens import MARKER_OBJECT  # noqa: E402


def scenario_with_open_dishwasher():
    """The default scenario's six counter dishes, the door open, the top rack out with a glass
    on one of its candidates (the bottom rack stays in: under the top rack it is hidden)."""
    c = layout.candidates("top", "glass")[2]
    p = layout.dish_in_rack_pose_W(c, True)
    text = DEFAULT_SCENARIO.read_text().replace(
        "  random_dishes: {count: 0, seed: 0}",
        f"  - category: glass\n    X_WO: {{translation: [{p[0]}, {p[1]}, {p[2]}]}}\n"
        "  random_dishes: {count: 0, seed: 0}").replace(
        "dishwasher: {door_rad: 0.0, top_rack_m: 0.0, bottom_rack_m: 0.0}",
        f"dishwasher: {{door_rad: {layout.DISHWASHER.door_open_rad}, "
        f"top_rack_m: {layout.rack('top').travel_m}, bottom_rack_m: 0.0}}")
    return load_scenario_string(text, origin="test"), c.index


@pytest.fixture(scope="module")
def diagram():
    scenario, cand = scenario_with_open_dishwasher()
    b = DiagramBuilder()
    station = b.AddSystem(MakeStation(scenario))
    systems = add_perception(b, station, scenario.cameras)
    d = b.Build()
    return d, station, systems, scenario, cand


def truth(station, context):
    plant = station_plant(station)
    pc = plant.GetMyContextFromRoot(context)
    out = []
    for info in station_dishes(station):
        body = plant.GetBodyByName("body", plant.GetModelInstanceByName(info.name))
        out.append((info.category, plant.EvalBodyPoseInWorld(pc, body).translation()))
    return out


@pytest.mark.slow
def test_rendered_station_to_tokens_matches_ground_truth(diagram):
    d, station, ps, scenario, cand = diagram
    ctx = d.CreateDefaultContext()
    fix_commands(station, station.GetMyContextFromRoot(ctx), scenario)
    tctx = ps.tokenizer.GetMyContextFromRoot(ctx)
    tokens = ps.tokenizer.GetOutputPort("pick_tokens").Eval(tctx)
    perceived = ps.tokenizer.GetOutputPort("observation").Eval(tctx)
    obs = perceived.observation
    assert obs.door_open and obs.rack_out == {"top": True, "bottom": False}
    gt = truth(station, ctx)
    assert len(obs.dishes) == len(gt) == 7 and perceived.left_out == []
    for category, p in gt:
        d_ = min(obs.dishes, key=lambda o: np.linalg.norm(o.pose_W[:3] - p))
        assert d_.category == category
        assert np.linalg.norm(d_.pose_W[:3] - p) < 0.01, (category, d_.pose_W, p)
        c = layout.COUNTER
        assert d_.on_counter == (c.x_min <= p[0] <= c.x_max and c.y_min <= p[1] <= c.y_max)
    assert list(perceived.candidates.values()) == [cand]
    assert tokens.refs[-4:] == ["door", "top", "bottom", "act"]
    assert np.all(tokens.marker[:7] == MARKER_OBJECT) and tokens.pickable[:7].sum() == 6
    pc = ps.fusion.GetOutputPort("point_cloud").Eval(ps.fusion.GetMyContextFromRoot(ctx))
    assert pc.size() > 10000 and pc.has_rgbs()


@pytest.mark.slow
def test_systems_compute_only_when_asked_and_once_per_decision(diagram):
    d, station, ps, scenario, _ = diagram
    sim = Simulator(d)
    ctx = sim.get_mutable_context()
    fix_commands(station, station.GetMyContextFromRoot(ctx), scenario)
    before = ps.fusion.calls, ps.segmenter.calls, ps.tokenizer.calls
    sim.AdvanceTo(0.01)  # physics steps: nobody asks for tokens, nothing is computed
    assert (ps.fusion.calls, ps.segmenter.calls, ps.tokenizer.calls) == before
    tctx = ps.tokenizer.GetMyContextFromRoot(ctx)
    for _ in range(3):  # one decision asks three times: one computation
        ps.tokenizer.GetOutputPort("pick_tokens").Eval(tctx)
    assert ps.fusion.calls == before[0] + 1 and ps.segmenter.calls == before[1] + 1
    sim.AdvanceTo(0.02)  # the next decision sees new images
    ps.tokenizer.GetOutputPort("pick_tokens").Eval(tctx)
    assert ps.fusion.calls == before[0] + 2


@pytest.mark.slow
def test_demonstration_from_rendered_snapshots_infers_the_persons_actions():
    """A person opens the door, pulls the top rack out, puts the cup in it and drops the glass
    in the sink; a snapshot of perception after each step gives back those four actions."""
    from pydrake.math import RigidTransform

    from ttp_drake.perception.demo import snapshot_from_perceived, steps_from_snapshots
    from ttp_drake.scenario import load_scenario
    from ttp_drake.task.state import Action

    scenario = load_scenario()
    b = DiagramBuilder()
    station = b.AddSystem(MakeStation(scenario))
    ps = add_perception(b, station, scenario.cameras)
    d = b.Build()
    ctx = d.CreateDefaultContext()
    fix_commands(station, station.GetMyContextFromRoot(ctx), scenario)
    plant = station_plant(station)
    pctx = plant.GetMyContextFromRoot(ctx)
    tctx = ps.tokenizer.GetMyContextFromRoot(ctx)
    body = {i.category: plant.GetBodyByName("body", plant.GetModelInstanceByName(i.name))
            for i in station_dishes(station)}

    def snap():
        return snapshot_from_perceived(ps.tokenizer.GetOutputPort("observation").Eval(tctx))

    snaps = [snap()]
    plant.GetJointByName("door_hinge").set_angle(pctx, layout.DISHWASHER.door_open_rad)
    snaps.append(snap())
    plant.GetJointByName("top_rack_slide").set_translation(pctx, layout.rack("top").travel_m)
    snaps.append(snap())
    cand = layout.candidates("top", "cup")[-1]  # the front of the rack
    plant.SetFreeBodyPose(pctx, body["cup"], RigidTransform(layout.dish_in_rack_pose_W(cand, True)[:3]))
    snaps.append(snap())
    floor = layout.COUNTER_TOP_Z_M - layout.SINK_DEPTH_M
    x, y = layout.SINK.center
    plant.SetFreeBodyPose(pctx, body["glass"], RigidTransform([x, y, floor + 0.07]))
    snaps.append(snap())

    assert [len(s.dishes) for s in snaps] == [6, 6, 6, 6, 5]
    states, actions = steps_from_snapshots(snaps)
    cup = next(dd.id for dd in states[0].dishes if dd.category == "cup")
    glass = next(dd.id for dd in states[0].dishes if dd.category == "glass")
    assert actions == [Action("toggle", "door"), Action("toggle", "top"),
                       Action("place", cup, "top", cand.index), Action("sink", glass)]
