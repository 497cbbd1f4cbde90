"""Hostile inputs and faults, one case per class: each bad file or value is one line naming
file, field and value with exit status 2; outputs never replace inputs; checkpoints are
written as one set; resumes check what they resume; a second writer is refused."""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path

import pytest
import torch
from learning_fixtures import make_data, tiny_config

from ttp_drake import cli, outputs
from ttp_drake.errors import UserError
from ttp_drake.io import parse_yaml, read_json, read_yaml, write_bytes_atomic
from ttp_drake.learning import checkpoint as ck
from ttp_drake.task import layout, preferences
from ttp_drake.task.categories import category
from ttp_drake.task.generate import generate

ROOT = Path(__file__).resolve().parents[1]
PROMPT = ROOT / "diagrams" / "prompt_default.json"


def _cli(capsys, *argv) -> str:
    """Runs the command, asserts exit status 2 and one short line on stderr; returns it."""
    rc = cli.main(list(argv))
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.count("\n") == 1 and len(err) < 500, err
    return err


# ----------------------------------------------------------------------------- reading
def test_binary_and_non_utf8_files_are_one_line(tmp_path, capsys):
    bad = tmp_path / "prefs.yaml"
    bad.write_bytes(b"name: x\nfirst_rack: top\n\xff\xfe\x00top: [cup]\n")
    err = _cli(capsys, "generate", "--out", str(tmp_path / "o"), "--preferences", str(bad))
    assert f"{bad}: line 3: byte 0xff is not UTF-8" in err
    snap = tmp_path / "snap.json"
    snap.write_bytes(bytes(range(256)))
    err = _cli(capsys, "simulate", "--prompt", str(snap), "--duration", "0.01")
    assert str(snap) in err and "not UTF-8" in err


def test_duplicate_keys_nonfinite_numbers_and_alias_bombs(tmp_path):
    p = tmp_path / "p.yaml"
    p.write_text("name: x\nfirst_rack: top\ntop: [cup]\ntop: [glass]\nbottom: []\n")
    with pytest.raises(UserError, match=r"p.yaml: line 4: top: repeated key"):
        preferences.load(p)
    with pytest.raises(UserError, match=r"line 1: a\.b\[1\]: \.nan: not a finite number"):
        parse_yaml("a: {b: [1, .nan]}", "f", "test")
    for text in ("a: 1e999", "a: !!float nan", "a: -inf"):  # yaml-cpp, !!float, bare words
        with pytest.raises(UserError, match="a: .*: not a finite number"):
            parse_yaml(text, "f", "test")
    assert parse_yaml("a: '1e999'\nb: 1:30.5", "f", "test") == {"a": "1e999", "b": 90.5}
    # 381 bytes that expand to 9^9 values: refused by the count, in well under a second.
    bomb = "a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{c}: &{c} [{', '.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    bomb_file = tmp_path / "bomb.yaml"
    bomb_file.write_text(bomb + "default:\n  unknown_key: *i\n")
    with pytest.raises(UserError, match="more than 200000 values") as e:
        read_yaml(bomb_file, "scenario")
    assert len(str(e.value)) < 200
    j = tmp_path / "s.json"
    j.write_text('{"a": 1, "a": 2}')
    with pytest.raises(UserError, match="a: repeated key"):
        read_json(j, "session")
    j.write_text('{"a": NaN}')
    with pytest.raises(UserError, match="NaN: not a finite number"):
        read_json(j, "session")
    j.write_text("[" * 100_000)
    with pytest.raises(UserError, match="nested too deeply"):
        read_json(j, "session")


def test_oversized_file_is_refused_before_parsing(tmp_path):
    from ttp_drake.io import MAX_TEXT_BYTES

    big = tmp_path / "big.yaml"
    with open(big, "wb") as f:  # sparse: no disk written
        f.truncate(MAX_TEXT_BYTES + 1)
    with pytest.raises(UserError, match=f"big.yaml: larger than {MAX_TEXT_BYTES} bytes"):
        preferences.load(big)


def test_scenario_duplicate_block_and_impossible_scenes(tmp_path):
    from ttp_drake.scenario import load_scenario

    base = (ROOT / "diagrams" / "default.yaml").read_text()
    p = tmp_path / "s.yaml"
    p.write_text(base.replace("  plant:", "  plant: {time_step: 0.002}\n  plant:", 1))
    with pytest.raises(UserError, match="default.plant: repeated key"):
        load_scenario(p)

    def scene(dishes: str, extra: str = "") -> Path:
        p.write_text(f"default:\n  dishes:\n{dishes}{extra}")
        return p

    cup = "  - category: cup\n    X_WO: {{translation: [{}, {}, {}]}}\n"
    c = layout.COUNTER
    x, y = (c.x_min + c.x_max) / 2, (c.y_min + c.y_max) / 2
    z = layout.COUNTER_TOP_Z_M + category("cup").half_extents_m[2]  # resting on the counter
    cases = {  # scene -> what the error says
        cup.format(x, y, z) + cup.format(x + 0.01, y, z): "inside the cup of dishes[0]",
        cup.format(x, y, z - 0.2): "inside the counter",
        cup.format(1000.0, y, z): "outside the kitchen",
        cup.format(-1.0, 1.5, 0.01): "below the floor",
        cup.format(x, y, ".nan"): "not a finite number",
    }
    for dishes, why in cases.items():
        with pytest.raises(UserError, match=re.escape(why)) as e:
            load_scenario(scene(dishes))
        assert "dishes[" in str(e.value) and str(p) in str(e.value)
    ok = scene(cup.format(x, y, z))
    assert len(load_scenario(ok).dishes) == 1
    for extra, field in [("  plant: {time_step: 10}\n", "plant.time_step"),
                         ("  random_dishes: {count: 35, seed: 0}\n", "random_dishes.count"),
                         ("  random_dishes: {count: 2, seed: -1}\n", "random_dishes.seed")]:
        with pytest.raises(UserError, match=field):
            load_scenario(scene(cup.format(x, y, z), extra))


def test_camera_clipping_near_beyond_far(tmp_path):
    from ttp_drake.scenario import load_scenario

    text = (ROOT / "diagrams" / "default.yaml").read_text()
    assert "clipping_near: 0.05" in text
    p = tmp_path / "s.yaml"
    p.write_text(text.replace("clipping_near: 0.05", "clipping_near: 600.0", 1))
    with pytest.raises(UserError, match=r"cameras\[0\]\.clipping_near: 600.0: must be in \(0, 100\]"):
        load_scenario(p)


def test_session_with_nan_bool_or_zero_quaternion_pose(tmp_path):
    from ttp_drake.task.session import Session

    good = json.loads(PROMPT.read_text())
    for bad, why in [([0, 0, 0.5, 0, 0, 0, 0], "norm 0, not 1"),
                     ([True, 0, 0.5, 1, 0, 0, 0], "must be a number"),
                     ([1e6, 0, 0.5, 1, 0, 0, 0], "outside the kitchen")]:
        d = json.loads(json.dumps(good))
        d["initial_state"]["dishes"][0]["pose_counter"] = bad
        p = tmp_path / "s.json"
        p.write_text(json.dumps(d))
        with pytest.raises(UserError, match=why) as e:
            Session.load(p)
        assert "initial_state.dishes[0]" in str(e.value) and "pose_counter" in str(e.value)
    text = PROMPT.read_text().replace("0.505", "NaN", 1)
    p.write_text(text)
    with pytest.raises(UserError, match="NaN: not a finite number"):
        Session.load(p)


def test_calibration_points_with_huge_or_too_close_values(tmp_path, capsys):
    pts = tmp_path / "p.yaml"
    pts.write_text("areas:\n  counter:\n    hw: [[0, 0], [1e300, 1]]\n    sim: [[0, 0], [1, 1]]\n")
    err = _cli(capsys, "calibrate", "--points", str(pts), "--out", str(tmp_path / "m.yaml"))
    assert "areas.counter.hw" in err and "within 100.0 m" in err
    pts.write_text("areas:\n  counter:\n    hw: [[0, 0], [1e-9, 1]]\n    sim: [[0, 0], [1, 1]]\n")
    assert "differing by 0.01 m" in _cli(capsys, "calibrate", "--points", str(pts), "--out",
                                         str(tmp_path / "m.yaml"))
    assert not (tmp_path / "m.yaml").exists()


def test_cli_numbers_are_checked_before_any_work(capsys):
    for argv, what in [(["simulate", "--duration", "nan"], "--duration: nan"),
                       (["simulate", "--duration", "inf"], "--duration: inf"),
                       (["generate", "--out", "x", "--workers", "0"], "--workers: 0"),
                       (["generate", "--out", "x", "--seed", "-1"], "--seed: -1"),
                       (["evaluate", "--setting", "seen", "--threads", "0"], "--threads: 0")]:
        with pytest.raises(SystemExit) as e:
            cli.main(argv)
        err = capsys.readouterr().err
        assert e.value.code == 2 and err.count("\n") == 1 and what in err, err


def test_error_values_are_cut_short():
    from ttp_drake.errors import field_error

    msg = str(field_error("f.yaml", "k", list(range(10**6)), "bad"))
    assert msg.startswith("f.yaml: k: [0, 1, 2") and len(msg) < 200


def test_write_error_names_the_users_path_not_a_temp_file(tmp_path):
    target = tmp_path / "sub"
    target.write_text("a file where a folder is expected")
    with pytest.raises(UserError) as e:
        write_bytes_atomic(target / "out.json", b"{}")
    assert str(target / "out.json") in str(e.value) and ".tmp" not in str(e.value)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sub"]


# ----------------------------------------------------------------------------- outputs
def test_outputs_never_replace_inputs(tmp_path, capsys):
    pts = tmp_path / "p.yaml"
    pts.write_text("areas:\n  counter:\n    hw: [[0, 0], [1, 1]]\n    sim: [[0, 0], [1, 1]]\n")
    before = pts.read_text()
    assert "is the input of --points" in _cli(capsys, "calibrate", "--points", str(pts), "--out", str(pts))
    assert pts.read_text() == before
    scen = shutil.copy(ROOT / "diagrams" / "default.yaml", tmp_path / "s.yaml")
    assert "is the input of --scenario" in _cli(capsys, "simulate", "--scenario", str(scen),
                                                 "--json", str(scen))
    src = tmp_path / "orig"
    src.mkdir()
    (src / "a.json").write_text('{"session": {}}')
    assert "is or holds the input of SRC_DIR" in _cli(capsys, "import-original", str(src),
                                                       "--out", str(src))
    assert (src / "a.json").read_text() == '{"session": {}}'
    assert "is a directory" in _cli(capsys, "simulate", "--json", str(tmp_path), "--duration", "0.01")


def test_staged_dir_is_one_set_and_cleans_up_on_every_path(tmp_path):
    d = tmp_path / "ck"
    with outputs.staged_dir(d) as s:
        (s / "a").write_text("1")
        (s / "b").write_text("1")
    with pytest.raises(RuntimeError), outputs.staged_dir(d) as s:
        (s / "a").write_text("2")
        raise RuntimeError("killed half-way")
    assert (d / "a").read_text() == "1" and (d / "b").read_text() == "1"
    stale = tmp_path / ".ck.new-leftover"  # what a kill -9 mid-write leaves
    stale.mkdir()
    with outputs.staged_dir(d, keep=True) as s:
        (s / "a").write_text("3")
    assert (d / "a").read_text() == "3" and (d / "b").read_text() == "1"
    with outputs.staged_dir(d, keep=False) as s:
        (s / "c").write_text("4")
    assert sorted(p.name for p in d.iterdir()) == ["c"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ck"]


def test_second_writer_is_refused(tmp_path):
    with outputs.writer_lock(tmp_path / "d"):
        with pytest.raises(UserError, match="another ttp-drake command is writing"):
            with outputs.writer_lock(tmp_path / "d"):
                pass
    with outputs.writer_lock(tmp_path / "d"):  # released, and its file removed
        pass
    assert list(tmp_path.iterdir()) == []


def test_generate_while_another_writes_there_exits_2(tmp_path, capsys):
    out = tmp_path / "g"
    with outputs.writer_lock(out):
        err = _cli(capsys, "generate", "--out", str(out), "--sessions-per-preference", "1", "--workers", "1")
    assert "another ttp-drake command is writing" in err and not list(out.glob("*/sess_*.json"))


# ----------------------------------------------------------------------------- resume
def test_generate_refuses_other_arguments_and_redoes_damaged_files(tmp_path):
    prefs = list(preferences.training(1))
    out = tmp_path / "g"
    r = generate(out, prefs, 2, "full", 0, workers=1, progress=False)
    assert (r.written, r.skipped) == (2, 0)
    manifest = json.loads((out / "generate.json").read_text())
    assert manifest["seed"] == 0 and manifest["setting"] == "full"
    for kwargs, what in [(dict(seed=1), "with another seed"), (dict(setting="dynamic"), "another setting")]:
        args = dict(setting="full", seed=0) | kwargs
        with pytest.raises(UserError, match=what):
            generate(out, prefs, 2, args["setting"], args["seed"], workers=1, progress=False)
    with pytest.raises(UserError, match="generate.json: preferences: 1 preferences"):
        generate(out, list(preferences.training(2)), 2, "full", 0, workers=1, progress=False)
    files = sorted(out.glob("*/sess_*.json"))
    intact = files[1].read_bytes()
    files[0].write_bytes(files[0].read_bytes()[:100])  # truncated by a crash elsewhere
    r = generate(out, prefs, 2, "full", 0, workers=1, progress=False)
    assert (r.written, r.skipped, r.replaced_damaged) == (1, 1, 1)
    assert files[1].read_bytes() == intact
    r = generate(out, list(preferences.training(2)), 1, "full", 5, workers=1, progress=False, fresh=True)
    assert r.written == 2 and json.loads((out / "generate.json").read_text())["seed"] == 5
    assert len(list(out.glob("*/sess_*.json"))) == 2


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    return make_data(tmp_path_factory.mktemp("data"), num_prefs=2, sessions=3)


def test_train_guards_resume_force_and_nonfinite_loss(data, tmp_path):
    from ttp_drake.learning.train import Trainer

    foreign = tmp_path / "shipped"
    # As shipped: a checkout where the model was retrained also holds its (ignored) trainer state.
    shutil.copytree(ROOT / "models" / "ttp", foreign,
                    ignore=shutil.ignore_patterns("baselines", "trainer_state.pt"))
    (foreign / "notes.txt").write_text("not a file of the training run")
    before = (foreign / "model.safetensors").read_bytes()
    with pytest.raises(UserError, match="did not make"):
        Trainer(data, foreign, tiny_config(max_updates=2, val_every=2), progress=False).run()
    assert (foreign / "model.safetensors").read_bytes() == before
    with pytest.raises(UserError, match="holds no trainer state"):
        Trainer(data, foreign, tiny_config(max_updates=2, val_every=2), resume=True, progress=False).run()
    Trainer(data, foreign, tiny_config(max_updates=2, val_every=2), progress=False, force=True).run()
    assert (foreign / "model.safetensors").read_bytes() != before
    assert not (foreign / "notes.txt").exists()  # the old set is gone as a set
    assert sorted(p.name for p in tmp_path.iterdir()) == ["shipped"]

    blown = tmp_path / "blown"
    with pytest.raises(UserError, match="loss is nan") as e:
        Trainer(data, blown, tiny_config(max_updates=40, val_every=2, lr=10.0, grad_clip=0.0,
                                         optimizer="sgd", momentum=0.0), progress=False).run()
    assert "update" in str(e.value)
    if blown.exists():  # the checkpoint written before the blow-up holds finite weights
        ck.load_model(blown)


def test_nonfinite_or_truncated_weights_are_refused(data, tmp_path):
    from safetensors.torch import load_file, save_file

    ckpt = tmp_path / "ck"
    shutil.copytree(ROOT / "models" / "ttp", ckpt, ignore=shutil.ignore_patterns("baselines"))
    sd = load_file(ckpt / ck.MODEL_FILE)
    key = sorted(sd)[0]
    sd[key] = torch.full_like(sd[key], float("nan"))
    save_file(sd, ckpt / ck.MODEL_FILE)
    with pytest.raises(UserError, match=f"{key}: .*not finite"):
        ck.load_model(ckpt)
    (ckpt / ck.MODEL_FILE).write_bytes((ROOT / "models" / "ttp" / ck.MODEL_FILE).read_bytes()[:5000])
    with pytest.raises(UserError, match="not a safetensors file"):
        ck.load_model(ckpt)
    (ckpt / ck.CARD_JSON).write_text("[1, 2]")
    shutil.copyfile(ROOT / "models" / "ttp" / ck.MODEL_FILE, ckpt / ck.MODEL_FILE)
    with pytest.raises(UserError, match="a model card is a JSON object"):
        ck.load_model(ckpt)
    (ckpt / ck.STATE_FILE).write_bytes(b"PK\x03\x04 truncated")
    with pytest.raises(UserError, match="not a trainer state"):
        ck.load_state(ckpt)
    assert os.listdir(tmp_path) == ["ck"]


# ----------------------------------------------------------------------------- determinism
def test_ransac_plane_recovers_the_plane_and_is_deterministic():
    import numpy as np

    from ttp_drake.perception.segmentation import ransac_plane

    rng = np.random.default_rng(3)
    xy = rng.uniform(-0.5, 0.5, (3000, 2))
    n_true = np.array([0.05, -0.03, 1.0]) / np.linalg.norm([0.05, -0.03, 1.0])
    z = (0.45 - n_true[0] * xy[:, 0] - n_true[1] * xy[:, 1]) / n_true[2]  # n.p = 0.45
    pts = np.r_[np.c_[xy, z + rng.normal(0, 0.001, len(z))], rng.uniform(-0.5, 0.8, (2000, 3))]
    runs = [ransac_plane(pts, 0.004, 200, np.random.default_rng(0)) for _ in range(3)]
    n, d, inl = runs[0]
    n, d = (n, d) if n[2] > 0 else (-n, -d)
    assert np.allclose(n, n_true, atol=2e-3) and d == pytest.approx(-0.45, abs=1e-3)
    assert inl[:3000].mean() > 0.99 and inl[3000:].mean() < 0.05
    for n2, d2, inl2 in runs[1:]:
        assert np.array_equal(n2, runs[0][0]) and d2 == runs[0][1] and np.array_equal(inl2, inl)


def test_detection_is_the_same_on_every_run_of_the_same_cloud():
    """Was not: open3d's RANSAC gave another support plane each call (so 1200 or 1202 points
    for the same cup, poses 0.4 mm apart), whatever its seed and OMP_NUM_THREADS."""
    import numpy as np

    from ttp_drake.perception.fusion import voxel_downsample
    from ttp_drake.perception.objects import detect
    from ttp_drake.perception.synthetic import SynthDish, scene_cloud

    c = layout.COUNTER
    x, y = (c.x_min + c.x_max) / 2, (c.y_min + c.y_max) / 2
    top = layout.COUNTER_TOP_Z_M
    truth = [SynthDish(name, (x + dx, y, top + category(name).half_extents_m[2]), yaw)
             for name, dx, yaw in (("big_plate", -0.15, 0.0), ("cup", 0.12, 0.5))]
    cloud = voxel_downsample(scene_cloud(truth, spacing_m=0.004, seed=1, noise_m=0.002), 0.004)
    runs = [detect(cloud) for _ in range(4)]
    first = [(d.category, d.points, d.pose_W.tolist()) for d in runs[0].detections]
    assert sorted(c for c, _, _ in first) == ["big_plate", "cup"]
    for r in runs[1:]:
        assert [(d.category, d.points, d.pose_W.tolist()) for d in r.detections] == first
    assert np.isfinite(np.array([p for _, _, p in first])).all()


def test_a_reader_sees_the_old_set_or_the_new_one_never_both(tmp_path):
    """A writer replaces a two-file set 300 times while a reader reads it: every read is one
    version (`read_set` retries across a swap), every write leaves no staging directory."""
    import threading

    d = tmp_path / "ck"
    with outputs.staged_dir(d) as s:
        (s / "a").write_text("0")
        (s / "b").write_text("0")
    done = threading.Event()

    def writer():
        for k in range(1, 301):
            with outputs.staged_dir(d) as s:
                (s / "a").write_text(str(k))
                (s / "b").write_text(str(k))
        done.set()

    t = threading.Thread(target=writer)
    t.start()
    seen = []
    while not done.is_set():
        seen.append(outputs.read_set(d, lambda p: ((p / "a").read_text(), (p / "b").read_text())))
    t.join()
    assert seen and all(a == b for a, b in seen)
    assert (d / "a").read_text() == "300" and sorted(p.name for p in tmp_path.iterdir()) == ["ck"]
