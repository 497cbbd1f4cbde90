"""`ttp-drake simulate`, `ttp-drake diagram` and `ttp-drake bench station` end to end."""

import json
import shutil

import pytest

from ttp_drake.cli import main


@pytest.mark.slow
def test_simulate_writes_a_report_and_images(tmp_path, capsys):
    out = tmp_path / "sim.json"
    rc = main(["simulate", "--duration", "0.3", "--json", str(out), "--images", str(tmp_path / "img")])
    assert rc == 0
    report = json.loads(out.read_text())
    assert len(report["dishes"]) == 6
    assert all(d["drift_m"] < 0.002 for d in report["dishes"])
    assert report["dishwasher_q"] == [0.0, 0.0, 0.0]
    assert report["hand_width_m"] == pytest.approx(0.08, abs=1e-3)
    for cam in ("camera0", "camera1", "camera2"):
        for kind in ("rgb", "depth"):
            png = (tmp_path / "img" / f"{cam}_{kind}.png").read_bytes()
            assert png.startswith(b"\x89PNG") and len(png) > 2000


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["session", "snapshots"])
def test_simulate_with_a_prompt_reports_the_planners_decision(tmp_path, kind):
    from ttp_drake.perception.demo import save_snapshots, snapshot_from_state
    from ttp_drake.resources import DEFAULT_PROMPT
    from ttp_drake.task.session import Session

    prompt = DEFAULT_PROMPT
    if kind == "snapshots":  # the same demonstration as a person's loading seen by the cameras
        s = Session.load(prompt)
        prompt = save_snapshots(tmp_path / "snaps.json", [snapshot_from_state(st.state) for st in s.steps]
                                + [snapshot_from_state(s.final_state)])
    out = tmp_path / "sim.json"
    assert main(["simulate", "--duration", "0.2", "--prompt", str(prompt), "--json", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["decision"] == "toggle door"  # the dishwasher starts closed
    assert report["perceived"] == sorted(d["category"] for d in report["dishes"])


@pytest.mark.slow
def test_simulate_records_meshcat_html(tmp_path):
    page = tmp_path / "rec.html"
    assert main(["simulate", "--duration", "0.1", "--record", str(page)]) == 0
    html = page.read_text()
    assert "<html" in html.lower() and len(html) > 100_000


def test_simulate_bad_scenario_is_one_line_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("default:\n  dishes:\n  - category: saucer\n")
    assert main(["simulate", "--scenario", str(bad), "--duration", "0.1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert str(bad) in err and "dishes[0].category" in err and "saucer" in err


@pytest.mark.skipif(shutil.which("dot") is None, reason="graphviz (make setup) not installed")
def test_diagram_writes_svg(tmp_path):
    svg = tmp_path / "station.svg"
    assert main(["diagram", "--out", str(svg)]) == 0
    text = svg.read_text()
    assert "<svg" in text and "panda.position" in text and "camera0.depth_image" in text


@pytest.mark.slow
def test_bench_station_reports_realtime_factor(tmp_path):
    out = tmp_path / "bench.json"
    assert main(["bench", "station", "--duration", "1.0", "--json", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["realtime_factor"] > 0 and report["build_s"] > 0
    assert report["decisions_rendered"] == 1 and report["cameras"] == 3
    assert report["max_dish_drift_m"] < 0.002


@pytest.mark.slow
def test_bench_station_path_reaches_its_targets_clear_of_the_kitchen():
    """The scripted path's postures put the hand at its layout targets, and every joint move
    of the loop (start, targets, start) keeps the arm clear of the kitchen and the dishwasher."""
    import numpy as np

    from ttp_drake.bench.station import scripted_path, scripted_targets
    from ttp_drake.manipulation.reach import Workcell
    from ttp_drake.scenario import load_scenario
    from ttp_drake.scene import motions

    scenario = load_scenario()
    cell = Workcell()
    q0 = np.asarray(scenario.panda.q0)
    qs = scripted_path(cell.model, q0)
    for q, p in zip(qs, scripted_targets(), strict=True):
        assert np.linalg.norm(motions.tcp_pose(cell.model, q).translation() - p) < 2e-3
    d = scenario.dishwasher
    dw = (d.door_rad, d.top_rack_m, d.bottom_rack_m)
    loop = [q0, *qs, q0]
    assert all(cell.edge_free(a, b, scenario.panda.hand_width0_m, dw) for a, b in zip(loop, loop[1:]))


@pytest.mark.slow
def test_simulate_meshcat_serves_on_localhost(monkeypatch, capsys):
    import io

    monkeypatch.setattr("sys.stdin", io.StringIO(""))  # no one presses Enter: it returns
    assert main(["simulate", "--duration", "0.05", "--meshcat"]) == 0
    out = capsys.readouterr().out
    assert "Meshcat: http://localhost:" in out


def test_bench_placements_names_a_bad_yaw_list(capsys):
    assert main(["bench", "placements", "--yaws", "0,abc", "--category", "tray", "--rack", "top"]) != 0
    assert "--yaws: '0,abc' is not a comma-separated list of degrees" in capsys.readouterr().err
