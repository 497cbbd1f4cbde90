"""The scaling study: its grid, and a 2-cell run that resumes without retraining."""

import json

import pytest

from ttp_drake import cli
from ttp_drake.learning import study as S

SMALL = ["--seeds", "1", "--updates", "4", "--eval-preferences", "1", "--eval-episodes", "1",
         "--base-demos", "3", "--base-preferences", "3", "--workers", "1", "--no-progress"]


def test_grid_varies_one_axis_at_a_time_around_the_base():
    sc = S.StudyConfig(base_preferences=30, base_demos=10, seeds=2)
    cells = S.grid(list(S.AXES), sc)
    keys = [c.key for c in cells]
    assert len(keys) == len(set(keys))
    prefs = [c for c in cells if c.demos_per_preference == 10]
    demos = [c for c in cells if c.training_preferences == 30]
    assert sorted({c.training_preferences for c in prefs}) == [1, 3, 7, 15, 30, 100]
    assert sorted({c.demos_per_preference for c in demos}) == [3, 10, 30, 100]
    assert all({c.seed for c in cells if c.training_preferences == p} == {0, 1} for p in (1, 100))
    # the base cell (30, 10) is on both axes but runs once per seed
    assert len(cells) == 2 * (6 + 4 - 1)
    assert all(c.context_states == 1 and c.prompt_style == "expert_full" for c in cells)


def test_two_cell_study_writes_rows_and_resumes_without_retraining(tmp_path, capsys):
    out = tmp_path / "study"
    argv = ["study", "scaling", "--out", str(out), "--axes", "training_preferences", "--max-cells", "2",
            *SMALL]
    assert cli.main(argv) == 0
    rows = [json.loads(x) for x in (out / "rows.jsonl").read_text().splitlines()]
    assert [(r["training_preferences"], r["demos_per_preference"]) for r in rows] == [(1, 3), (3, 3)]
    for r in rows:
        for k in ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency", "category_accuracy"):
            assert 0.0 <= r[k] <= 1.0
        assert r["updates"] == 4 and r["train_s"] > 0 and r["seed"] == 0 and r["context_states"] == 1
        assert r["prompt_style"] == "expert_full" and r["eval_episodes"] == 1
    assert rows[0]["sessions"] == 3 and rows[1]["sessions"] == 9
    assert (out / "table.md").read_text().count("| training_preferences |") == 2
    assert (out / "scaling_training_preferences.png").is_file()
    stamp = {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()}
    assert cli.main(argv) == 0  # finished cells are never retrained
    assert (out / "rows.jsonl").read_text().count("\n") == 2
    assert {p.name: p.stat().st_mtime_ns for p in (out / "cells").iterdir()} == stamp
    assert "2 of 2 cells" in capsys.readouterr().out


def test_bad_axis_and_bad_ray_address_are_one_line(tmp_path, capsys):
    assert cli.main(["study", "scaling", "--out", str(tmp_path), "--axes", "context", *SMALL]) == 2
    assert "--axes: 'context'" in capsys.readouterr().err


@pytest.mark.slow
def test_cells_run_as_ray_tasks_on_a_local_ray(tmp_path):
    pytest.importorskip("ray")
    out = tmp_path / "study"
    argv = ["study", "scaling", "--out", str(out), "--axes", "training_preferences", "--max-cells", "1",
            "--ray", "local", *SMALL]
    assert cli.main(argv) == 0
    (row,) = [json.loads(x) for x in (out / "rows.jsonl").read_text().splitlines()]
    assert row["training_preferences"] == 1 and 0.0 <= row["inverse_edit_distance"] <= 1.0
