import subprocess
import sys

from ttp_drake.task import preferences as P
from ttp_drake.task.generate import generate, session_files
from ttp_drake.task.session import Session


def _contents(d):
    return {f"{k}/{f.name}": f.read_text() for k, fs in session_files(d).items() for f in fs}


def test_deterministic_whatever_the_workers(tmp_path):
    prefs = list(P.training()[:2])
    generate(tmp_path / "a", prefs, 4, "full", seed=3, workers=1, progress=False)
    generate(tmp_path / "b", prefs, 4, "full", seed=3, workers=2, progress=False)
    a, b = _contents(tmp_path / "a"), _contents(tmp_path / "b")
    assert len(a) == 8 and a == b
    generate(tmp_path / "c", prefs, 4, "full", seed=4, workers=1, progress=False)
    assert _contents(tmp_path / "c") != a


def test_resumes_by_skipping_written_sessions(tmp_path):
    prefs = list(P.training()[:1])
    r1 = generate(tmp_path, prefs, 3, "dynamic", seed=0, workers=1, progress=False)
    first = session_files(tmp_path)[prefs[0].canonical_name][0]
    first.unlink()
    r2 = generate(tmp_path, prefs, 3, "dynamic", seed=0, workers=1, progress=False)
    assert (r1.written, r2.written, r2.skipped) == (3, 1, 2)
    assert Session.load(first).setting == "dynamic"


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "ttp_drake.cli", *args], capture_output=True, text=True)


def test_generate_command_prints_where_files_went(tmp_path):
    r = _cli("generate", "--out", str(tmp_path), "--sessions-per-preference", "2", "--workers", "1")
    assert r.returncode == 0, r.stderr
    assert "14 sessions written" in r.stdout and str(tmp_path) in r.stdout
    assert len(_contents(tmp_path)) == 14


def test_bad_preference_file_is_one_line_exit_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("first_rack: sideways\ntop: []\nbottom: []\n")
    r = _cli("generate", "--out", str(tmp_path / "o"), "--preferences", str(bad))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "first_rack: 'sideways'" in r.stderr


def test_import_original_command(original_sessions, tmp_path):
    r = _cli("import-original", str(original_sessions), "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert len(list(tmp_path.rglob("sess_*.json"))) == 4 and "22 actions" in r.stdout


def test_an_output_path_that_is_a_file_is_one_line_exit_2(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    r = _cli("generate", "--out", str(blocker), "--sessions-per-preference", "1", "--workers", "1")
    assert r.returncode == 2 and str(blocker) in r.stderr and "Traceback" not in r.stderr
