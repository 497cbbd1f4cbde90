"""Real (small) training runs: overfitting, checkpoints, resume after a kill, DDP."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from learning_fixtures import make_data, tiny_config
from safetensors.torch import load_file

from ttp_drake.errors import UserError
from ttp_drake.learning import checkpoint as ck
from ttp_drake.learning import config as C
from ttp_drake.learning.data import validation_pairs
from ttp_drake.learning.train import Trainer, summary, teacher_forced

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    return make_data(tmp_path_factory.mktemp("data"), num_prefs=2, sessions=3)


def _weights(state: dict) -> dict:
    return state["model"]


@pytest.mark.slow
def test_tiny_model_overfits_a_handful_of_sessions(data, tmp_path):
    cfg = tiny_config(max_updates=250, val_every=50, val_split="sessions", val_fraction=0.0)
    tr = Trainer(data, tmp_path / "ck", cfg, progress=False)
    res = tr.run()
    assert res["updates"] == 250
    pairs = validation_pairs(tr.train_s, 0, 100)  # every training session, all its decisions
    s = summary({k: v.item() for k, v in teacher_forced(tr.model, pairs, tr.vocab).items()})
    assert s["val_category_accuracy"] == 1.0
    assert s["val_place_accuracy"] == 1.0
    hist = (tmp_path / "ck" / "history.csv").read_text().splitlines()
    assert len(hist) == 1 + 5 and hist[0].startswith("update,epoch")


def test_checkpoint_contract(data, tmp_path):
    out = tmp_path / "ck"
    Trainer(data, out, tiny_config(max_updates=10, val_every=5), progress=False,
            command="ttp-drake train test").run()
    for f in ("model.safetensors", "config.yaml", "card.md", "card.json", "trainer_state.pt",
              "history.csv", "curves.png"):
        assert (out / f).is_file(), f
    sd = load_file(out / "model.safetensors")
    state = torch.load(out / "trainer_state.pt", weights_only=True)
    assert state["update"] == 10 and set(sd) == set(state["model"])
    model, cfg, card = ck.load_model(out)
    assert cfg == tiny_config().model
    assert card["data"]["sessions"] == 6 and len(card["data"]["train_preferences"]) == 2
    assert card["commands"] == ["ttp-drake train test"]
    assert (out / "curves.png").read_bytes()[:4] == b"\x89PNG"
    with pytest.raises(UserError, match="--resume"):
        Trainer(data, out, tiny_config(), progress=False).run()


def test_resumed_run_matches_an_uninterrupted_one(data, tmp_path):
    full = tmp_path / "full"
    Trainer(data, full, tiny_config(max_updates=20, val_every=5), progress=False).run()
    part = tmp_path / "part"
    Trainer(data, part, tiny_config(max_updates=10, val_every=5), progress=False).run()
    Trainer(data, part, tiny_config(max_updates=20, val_every=5), resume=True, progress=False).run()
    a = torch.load(full / "trainer_state.pt", weights_only=True)
    b = torch.load(part / "trainer_state.pt", weights_only=True)
    assert a["update"] == b["update"] == 20
    for k in a["model"]:
        assert torch.allclose(a["model"][k], b["model"][k], atol=1e-6), k
    assert [r["val_loss"] for r in a["history"]] == pytest.approx([r["val_loss"] for r in b["history"]])


def _write_cfg(path: Path, **train) -> Path:
    path.write_text(C.to_yaml(tiny_config(**train)))
    return path


@pytest.mark.slow
def test_killed_training_resumes_to_the_same_model(data, tmp_path):
    cfg = _write_cfg(tmp_path / "c.yaml", max_updates=60, val_every=5)
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "ttp_drake.learning.train", "--data", str(data), "--out", str(out),
           "--config", str(cfg), "--no-progress"]
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    try:
        while time.monotonic() < deadline:
            st = out / "trainer_state.pt"
            if st.exists() and torch.load(st, weights_only=True)["update"] >= 15:
                break
            if proc.poll() is not None:
                pytest.fail(f"training ended before it could be killed: {proc.stderr.read().decode()}")
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait()
    at_kill = torch.load(out / "trainer_state.pt", weights_only=True)["update"]
    assert 15 <= at_kill < 60
    r = subprocess.run(cmd + ["--resume"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    resumed = torch.load(out / "trainer_state.pt", weights_only=True)
    ref = tmp_path / "ref"
    Trainer(data, ref, tiny_config(max_updates=60, val_every=5), progress=False).run()
    full = torch.load(ref / "trainer_state.pt", weights_only=True)
    assert resumed["update"] == full["update"] == 60
    for k in full["model"]:
        assert torch.allclose(resumed["model"][k], full["model"][k], atol=1e-6), k


@pytest.mark.slow
def test_ddp_two_processes_train_the_same_model(data, tmp_path):
    cfg = _write_cfg(tmp_path / "c.yaml", max_updates=10, val_every=5, batch_pairs=4,
                     decisions_per_pair=4, optimizer="sgd", lr=0.05)
    out = tmp_path / "ddp"
    torchrun = Path(sys.executable).parent / "torchrun"
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    r = subprocess.run([str(torchrun), "--standalone", "--nproc-per-node", "2", "-m",
                        "ttp_drake.learning.train",
                        "--data", str(data), "--out", str(out), "--config", str(cfg), "--no-progress"],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    card = json.loads((out / "card.json").read_text())
    assert card["training"]["world_size"] == 2 and card["training"]["updates"] == 10
    # Each process takes half of every batch (equal numbers of decisions) and DDP averages
    # the gradients: the updates are those of one process on the whole batch. (SGD here: Adam
    # divides by the gradient's size, which turns float rounding noise on parameters whose
    # true gradient is zero, like attention key biases, into visible differences.)
    single = tmp_path / "single"
    Trainer(data, single, C.load(cfg), progress=False).run()
    a = torch.load(out / "trainer_state.pt", weights_only=True)["model"]
    b = torch.load(single / "trainer_state.pt", weights_only=True)["model"]
    # Not bitwise: each process pads its half's prompts to its own longest, the single process
    # to the batch's (sums in another order and shape), and the difference varies run to run.
    # Over 10 updates at lr 0.05, which move a parameter by up to 0.15, the difference
    # reached 3.3e-4 and 1.3e-3 in two runs on the tray layout's data (under 1e-4 on the data
    # before; where the growth comes from is not traced). A half batch's gradient left
    # unaveraged would differ by its sampling error, a fair part of an update.
    for k in a:
        assert torch.allclose(a[k], b[k], atol=5e-3), (k, float((a[k] - b[k]).abs().max()))


def test_train_command_generates_fresh_data_and_trains(tmp_path, capsys):
    from ttp_drake import cli
    from ttp_drake.task import preferences

    prefs = tmp_path / "p.yaml"
    prefs.write_text(preferences.dump(list(preferences.training(2))))
    cfg = _write_cfg(tmp_path / "c.yaml", max_updates=4, val_every=2)
    rc = cli.main(["train", "--generate", str(prefs), "--sessions-per-preference", "2",
                   "--dynamic-sessions-per-preference", "1", "--data",
                   str(tmp_path / "data"), "--out", str(tmp_path / "ck"), "--config", str(cfg),
                   "--no-progress"])
    assert rc == 0
    assert len(list((tmp_path / "data").glob("*/sess_*.json"))) == 4
    assert len(list((tmp_path / "data" / "dynamic").glob("*/sess_*.json"))) == 2
    assert "trained 4 updates" in capsys.readouterr().out
    card = json.loads((tmp_path / "ck" / "card.json").read_text())
    assert card["data"]["sessions"] == 6 and card["training"]["updates"] == 4


def test_bad_config_file_exits_2_naming_the_key(tmp_path, capsys, data):
    from ttp_drake import cli

    bad = tmp_path / "bad.yaml"
    bad.write_text("train: {optimiser: sgd}\n")
    assert cli.main(["train", "--data", str(data), "--out", str(tmp_path / "o"), "--config", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "train.optimiser" in err and str(bad) in err


def test_init_fine_tunes_from_a_checkpoints_weights(data, tmp_path, capsys):
    import dataclasses

    from ttp_drake import cli

    base = tmp_path / "base"
    Trainer(data, base, tiny_config(max_updates=20, val_every=10), progress=False).run()
    start = load_file(base / "model.safetensors")
    # a step too small to move the weights: the run starts where the checkpoint is
    ft = tmp_path / "ft"
    Trainer(data, ft, tiny_config(max_updates=5, val_every=5, lr=1e-12), progress=False, init=base).run()
    got = torch.load(ft / "trainer_state.pt", weights_only=True)["model"]
    assert set(got) == set(start)
    for k in start:
        assert torch.allclose(got[k], start[k], atol=1e-6), k
    assert json.loads((ft / "card.json").read_text())["initialised_from"] == str(base)
    # without --config the checkpoint's model is the run's; a config naming another model is refused
    free = tmp_path / "free"
    tr = Trainer(data, free, C.Config(train=tiny_config(max_updates=2, val_every=2).train), progress=False,
                 config_given=False, init=base)
    tr.run()
    assert tr.cfg.model == tiny_config().model
    other = tiny_config(max_updates=2)
    other.model = dataclasses.replace(other.model, ff_dim=32)
    with pytest.raises(UserError, match=r"--init: .*ff_dim = 64.*32"):
        Trainer(data, tmp_path / "other", other, progress=False, init=base).run()
    assert cli.main(["train", "--data", str(data), "--out", str(ft), "--init", str(base), "--resume"]) == 2
    assert "not with --resume" in capsys.readouterr().err
