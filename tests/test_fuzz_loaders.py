"""Property-based fuzzing of every loader: a valid file, mutated (bytes, numbers, keys,
types, sizes, repeated lines), loads or fails with one short `UserError` line; never another
exception. Examples are derandomised, so a failure reproduces."""

from __future__ import annotations

import json
import re
import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ttp_drake.errors import UserError

ROOT = Path(__file__).resolve().parents[1]
FUZZ = settings(max_examples=25, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

# Values a careless or hostile user puts where a number, a name or a list was.
HOSTILE = ["nan", ".nan", "NaN", "Infinity", "-Infinity", ".inf", "-.inf", "1e999", "-1e999", "-1",
           "0", "1e308", "-0.0", "99999999999999999999999999", "true", "false", "null", "~",
           '"x"', "'x'", "[]", "{}", "[[[[[[1]]]]]]", "{a: 1}", '{"a": 1}', "&a [1, 2]", "*a",
           "!!binary AAAA", "!Rpy {deg: [0, 0, 0]}", "0x1F", "1_000", "2020-01-01", "9" * 5000,
           "[" * 300, "\t", '"\\ud800"', "\u00e9", "cup", "top", "a: b: c"]
TOKEN = re.compile(r"-?\d+(\.\d+)?(e[-+]?\d+)?|[A-Za-z_]+")


@st.composite
def mutated(draw, data: bytes) -> bytes:
    """One to three mutations of `data`: a token replaced, a line repeated or removed,
    bytes flipped, inserted or cut, or the file truncated."""
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["token", "token", "token", "repeat", "drop", "bytes", "truncate"]))
        text = data.decode("utf-8", "replace")
        if kind == "token":
            spans = [m.span() for m in TOKEN.finditer(text)]
            if not spans:
                continue
            a, b = spans[draw(st.integers(0, len(spans) - 1))]
            text = text[:a] + draw(st.sampled_from(HOSTILE)) + text[b:]
            data = text.encode()
        elif kind in ("repeat", "drop"):
            lines = text.splitlines(keepends=True)
            if not lines:
                continue
            i = draw(st.integers(0, len(lines) - 1))
            lines[i:i + 1] = [lines[i], lines[i]] if kind == "repeat" else []
            data = "".join(lines).encode()
        elif kind == "bytes":
            i = draw(st.integers(0, max(len(data) - 1, 0)))
            junk = draw(st.binary(min_size=1, max_size=8))
            data = data[:i] + junk + data[i + draw(st.integers(0, 4)):]
        else:
            data = data[: draw(st.integers(0, len(data)))]
    return data


def _fails_cleanly(load, path: Path, named: str | None = None) -> None:
    """`load(path)` returns, or raises a one-line UserError naming the file, of bounded size."""
    try:
        load(path)
    except UserError as e:
        msg = str(e)
        assert "\n" not in msg and len(msg) < 1200, msg[:300]
        assert (named or str(path)) in msg, msg


def _fuzz(load, src: Path, name: str | None = None):
    """A hypothesis test writing mutations of `src` to a fresh file and loading it."""
    data = src.read_bytes()

    @FUZZ
    @given(mutated(data))
    def run(blob: bytes):
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / (name or src.name)
            p.write_bytes(blob)
            _fails_cleanly(load, p)

    run()


def test_fuzz_preferences(tmp_path):
    from ttp_drake.task import preferences

    src = tmp_path / "prefs.yaml"
    src.write_text(preferences.dump(list(preferences.TABLE_1)))
    _fuzz(preferences.load, src)


def test_fuzz_scenario():
    from ttp_drake.scenario import load_scenario

    _fuzz(load_scenario, ROOT / "diagrams" / "default.yaml")


def test_fuzz_session():
    from ttp_drake.task.session import Session

    _fuzz(Session.load, ROOT / "diagrams" / "prompt_default.json")


def test_fuzz_prompt_and_snapshots(tmp_path):
    from ttp_drake.perception.demo import load_prompt, load_snapshots, save_snapshots, snapshot_from_state
    from ttp_drake.task.session import Session

    s = Session.load(ROOT / "diagrams" / "prompt_default.json")
    src = save_snapshots(tmp_path / "snaps.json", [snapshot_from_state(st.state) for st in s.steps[:4]])
    assert len(load_snapshots(src)) == 4
    _fuzz(load_prompt, src)


CALIBRATION = """\
areas:
  counter:
    hw: [[0.41, 0.52], [0.93, 0.50], [0.40, 1.10]]
    sim: [[-0.40, 0.35], [0.70, 0.33], [-0.42, 1.10]]
    heights: [{hw: 0.02, sim: 0.45}, {hw: 0.10, sim: 0.53}]
  top:
    hw: [[0.1, 0.1], [0.3, 0.4]]
    sim: [[0.2, 0.1], [0.4, 0.4]]
"""


def test_fuzz_calibration_points_and_maps(tmp_path):
    from ttp_drake.perception import real2sim

    pts = tmp_path / "points.yaml"
    pts.write_text(CALIBRATION)
    maps, _ = real2sim.calibrate(real2sim.load_points(pts))
    saved = maps.save(tmp_path / "maps.yaml")

    def calibrate(p):
        real2sim.calibrate(real2sim.load_points(p))

    _fuzz(calibrate, pts)
    _fuzz(real2sim.Real2SimMaps.load, saved)


def test_fuzz_training_config():
    from ttp_drake.learning import config

    _fuzz(config.load, ROOT / "models" / "recipes" / "ttp.yaml")
    _fuzz(config.load_rl, ROOT / "models" / "recipes" / "gnn_rl.yaml")


@pytest.mark.parametrize("member", ["card.json", "config.yaml", "model.safetensors"])
def test_fuzz_checkpoint_directory(member):
    """A shipped checkpoint with one of its files mutated (the weights' bytes, truncated or
    flipped, included) loads or is refused in one line; it is never half loaded."""
    from ttp_drake.learning.checkpoint import load_model

    src = ROOT / "models" / "ttp"
    original = (src / member).read_bytes()
    # The weights are 1 MB: mutate their header and a slice (a token mutation of the whole
    # would only rewrite the JSON header anyway).
    seed = original if member != "model.safetensors" else original[:4096]
    if member == "card.json":  # its head: the card's size only slows the fuzzer
        card = json.loads(original)
        seed = json.dumps({k: card[k] for k in ("name", "d_model", "parameters", "commands")},
                          indent=1).encode()

    @FUZZ
    @given(mutated(seed))
    def run(blob: bytes):
        with tempfile.TemporaryDirectory() as d:
            ck = Path(d) / "ck"
            ck.mkdir()
            for f in ("card.json", "config.yaml", "model.safetensors"):
                shutil.copyfile(src / f, ck / f)
            body = blob if member != "model.safetensors" else blob + original[4096:]
            (ck / member).write_bytes(body)
            _fails_cleanly(lambda p: load_model(p.parent), ck / member, named=str(ck))

    run()


def test_fuzz_original_session(original_sessions):
    from ttp_drake.task.original import import_session

    _fuzz(import_session, min(original_sessions.rglob("sess_*.json"), key=lambda p: p.stat().st_size))


def test_fuzz_trainer_state(tmp_path):
    """A trainer state (a torch zip of tensors and plain values) mutated: its bytes flipped,
    cut or extended; `torch.load(weights_only=True)` errors of every kind become one line."""
    import io

    import torch

    from ttp_drake.learning import checkpoint as ck

    state = {"model": {"w": torch.ones(4)}, "optimizer": {}, "update": 3, "elapsed_s": 1.0,
             "best": 0.5, "best_val": {}, "history": [], "config": {}}
    buf = io.BytesIO()
    torch.save(state, buf)
    (tmp_path / ck.STATE_FILE).write_bytes(buf.getvalue())
    assert ck.load_state(tmp_path)["update"] == 3

    @FUZZ
    @given(st.binary(max_size=64), st.integers(0, len(buf.getvalue())), st.integers(0, 64))
    def run(junk: bytes, at: int, cut: int):
        data = buf.getvalue()
        blob = data[:at] + junk + data[at + cut:]
        with tempfile.TemporaryDirectory() as d:
            (Path(d) / ck.STATE_FILE).write_bytes(blob)
            _fails_cleanly(lambda p: ck.load_state(p.parent), Path(d) / ck.STATE_FILE)

    run()


def test_fuzz_generator_record(tmp_path):
    """What `generate` finds in its output directory (its record of seed, setting and
    preferences) mutated: it resumes, or refuses in one line; never a traceback."""
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import MANIFEST, check_resume, generate

    prefs = list(preferences.training(1))
    generate(tmp_path / "g", prefs, 1, "full", 0, workers=1, progress=False)
    src = tmp_path / "g" / MANIFEST

    def resume(p: Path):
        check_resume(p.parent, prefs, "full", 0)

    _fuzz(resume, src)
