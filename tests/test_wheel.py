"""The built wheel is a package that runs anywhere: its data inside, no source tree needed.

Builds the wheel from a copy of the files the build reads, installs it into a fresh virtual
environment that reuses the dependencies already installed here (a .pth line, no downloads),
and runs the demo's plan and a benchmark from an empty directory with no PYTHONPATH.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BUILD_INPUTS = ("pyproject.toml", "setup.py", "README.md", "ttp_drake", "models", "diagrams")


def _data_files(folder: str) -> set[str]:
    """What the repository ships under a data folder, as paths inside the wheel."""
    return {f"ttp_drake/{p.relative_to(ROOT).as_posix()}" for p in (ROOT / folder).rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and not p.name.startswith(".")
            and p.name != "trainer_state.pt"}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    src = tmp_path_factory.mktemp("src")
    for name in BUILD_INPUTS:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name,
                            ignore=shutil.ignore_patterns("__pycache__", "trainer_state.pt"))
        else:
            shutil.copy2(ROOT / name, src / name)
    dist = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "--no-index", "-q", "-w", str(dist), str(src)], check=True, timeout=300)
    (whl,) = dist.glob("ttp_drake-*.whl")
    return whl


@pytest.fixture(scope="module")
def installed(wheel, tmp_path_factory) -> Path:
    env_dir = tmp_path_factory.mktemp("venv")
    venv.EnvBuilder(with_pip=False).create(env_dir)
    python = env_dir / "bin" / "python"
    purelib = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             check=True, capture_output=True, text=True).stdout.strip()
    # The dependencies come from this interpreter's site-packages, after the wheel's own.
    Path(purelib, "reuse_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
                    "--no-index", "-q", str(wheel)], check=True, timeout=300)
    return env_dir


def _run(env_dir: Path, cwd: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    return subprocess.run([str(env_dir / "bin" / "ttp-drake"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)


def test_wheel_holds_the_models_and_diagrams(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = _data_files("models") | _data_files("diagrams")
    assert {"ttp_drake/models/ttp/model.safetensors", "ttp_drake/models/panda/panda_arm.sdf",
            "ttp_drake/diagrams/default.yaml", "ttp_drake/diagrams/hardware.yaml",
            "ttp_drake/diagrams/prompt_default.json"} <= shipped
    assert shipped - names == set()
    assert not any(n.startswith(("tests/", "models/", "diagrams/", "notebooks/")) for n in names)


def test_installed_package_finds_its_files_inside_itself(installed, tmp_path):
    code = ("import ttp_drake, ttp_drake.resources as r; "
            "print(ttp_drake.__file__); print(r.MODELS_DIR); print(r.DEFAULT_SCENARIO.is_file())")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([str(installed / "bin" / "python"), "-c", code], cwd=tmp_path, env=env,
                         check=True, capture_output=True, text=True).stdout.split()
    site = str(installed.resolve())
    assert out[0].startswith(site) and out[1].startswith(site) and out[1].endswith("ttp_drake/models")
    assert out[2] == "True"
    r = _run(installed, tmp_path, "--version")
    assert r.returncode == 0 and r.stdout.strip() == f"ttp-drake {_version()}"


@pytest.mark.slow
def test_installed_demo_plans_and_bench_runs_from_an_empty_directory(installed, tmp_path):
    r = _run(installed, tmp_path, "demo", "--no-execute")
    report = json.loads((tmp_path / "out" / "demo" / "report.json").read_text())
    # The shipped prompt, the shipped checkpoint and scenario, all from inside the venv.
    assert report["prompt"].startswith(str(installed.resolve()))
    assert report["policy"] == "ttp" and len(report["perceived"]) == 6 and len(report["plan"]) >= 6
    for key in ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency"):
        assert 0.0 <= report[key] <= 1.0
    # ... and the same plan as the checkout gives from its own files.
    checkout = tmp_path / "checkout"
    checkout.mkdir()
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    ref = subprocess.run([sys.executable, "-m", "ttp_drake.cli", "demo", "--no-execute"], cwd=checkout,
                         env=env, capture_output=True, text=True, timeout=600)
    expected = json.loads((checkout / "out" / "demo" / "report.json").read_text())
    assert r.returncode == ref.returncode, r.stderr[-2000:]
    assert expected["prompt"].startswith(str(ROOT))
    for key in ("first_decision", "plan", "failure", "left_out", "packing_efficiency",
                "inverse_edit_distance", "temporal_efficiency"):
        assert report[key] == expected[key], key
    assert [d["category"] for d in report["perceived"]] == [d["category"] for d in expected["perceived"]]
    for got, want in zip(report["perceived"], expected["perceived"]):
        assert got["p_WO"] == pytest.approx(want["p_WO"], abs=1e-6)

    r = _run(installed, tmp_path, "bench", "policy", "--decisions", "10", "--prompt-steps", "10",
             "--json", "policy.json")
    assert r.returncode == 0, r.stderr[-2000:]
    bench = json.loads((tmp_path / "policy.json").read_text())
    assert bench["decisions_timed"] == 10 and bench["prompt_steps"] == 10
    assert bench["ms_per_decision"] > 0 and bench["parameters"] > 100_000
    assert bench["checkpoint"].startswith(str(installed.resolve()))


def _version() -> str:
    import ttp_drake

    return ttp_drake.__version__
