import numpy as np
import pytest

from ttp_drake.cli import main
from ttp_drake.perception.real2sim import Real2SimMaps


def test_calibrate_fits_prints_residuals_and_writes_maps(tmp_path, capsys):
    rng = np.random.default_rng(1)
    hw = rng.uniform(0, 1, (8, 2))
    sim = hw * [1.1, 0.95] + [-0.8, 0.3] + rng.normal(0, 0.001, hw.shape)
    pts = tmp_path / "points.yaml"
    pts.write_text(f"areas:\n  bottom:\n    hw: {hw.tolist()}\n    sim: {sim.tolist()}\n")
    out = tmp_path / "maps.yaml"
    assert main(["calibrate", "--points", str(pts), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "bottom: 8 points, residual rms" in text and "maps written" in text
    maps = Real2SimMaps.load(out)
    want = [0.5 * 1.1 - 0.8, 0.5 * 0.95 + 0.3, 0.2]
    assert np.allclose(maps.to_sim([0.5, 0.5, 0.2], "bottom"), want, atol=2e-3)


def test_calibrate_bad_points_file_is_one_line_and_exit_2(tmp_path, capsys):
    pts = tmp_path / "points.yaml"
    pts.write_text("areas:\n  counter:\n    hw: [[0, 0], [1, 1]]\n    sim: [[0, 0], [1, 1]]\n    extra: 1\n")
    assert main(["calibrate", "--points", str(pts), "--out", str(tmp_path / "m.yaml")]) == 2
    err = capsys.readouterr().err
    assert str(pts) in err and "extra" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "m.yaml").exists()


@pytest.mark.slow
def test_perceive_prints_detections_and_appends_snapshots(tmp_path, capsys):
    import json

    from ttp_drake.perception.demo import load_snapshots

    snap, report = tmp_path / "demo.json", tmp_path / "seen.json"
    for _ in range(2):
        assert main(["perceive", "--snapshot", str(snap), "--json", str(report)]) == 0
    out = capsys.readouterr().out
    assert "6 dish tokens" in out and "snapshot 1 appended" in out
    seen = json.loads(report.read_text())
    assert sorted(d["category"] for d in seen["detections"]) == sorted(
        ["glass", "cup", "small_bowl", "small_plate", "big_bowl", "big_plate"])
    assert len(load_snapshots(snap)) == 2
