"""The hashed locks that `make setup` installs stay in step with pyproject.toml's ranges.

`make setup` installs a lock, then the project with --no-deps: a dependency added to
pyproject.toml but not to the locks would never be installed. This says so, and `make lock`
(requirements/compile.sh) is the fix.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

if sys.version_info >= (3, 11):
    import tomllib
else:
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parents[1]
LOCKS = sorted((ROOT / "requirements").glob("py3.*.txt"))
PIN = re.compile(r"^([A-Za-z0-9_.-]+)==(\S+)", re.M)


def _requirements() -> list[Requirement]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"])
    for extra in ("dev", "hardware"):
        reqs += project["optional-dependencies"][extra]
    return [Requirement(r) for r in reqs]


def _pins(lock: Path) -> dict[str, Version]:
    return {canonicalize_name(n): Version(v) for n, v in PIN.findall(lock.read_text())}


def test_a_lock_per_supported_python():
    assert [p.name for p in LOCKS] == ["py3.10.txt", "py3.11.txt", "py3.12.txt", "py3.13.txt"]
    text = (ROOT / "requirements" / "py3.11.txt").read_text()
    # Every pin hashed (pip --require-hashes refuses the file otherwise).
    for block in re.split(r"\n(?=[A-Za-z0-9])", text.split("\n", 2)[2]):
        assert "--hash=sha256:" in block, block.splitlines()[0]


@pytest.mark.parametrize("lock", LOCKS, ids=[p.stem for p in LOCKS])
def test_every_requirement_is_pinned_within_its_range(lock):
    pins = _pins(lock)
    for req in _requirements():
        name = canonicalize_name(req.name)
        assert name in pins, f"{lock.name} lacks {req.name}: run `make lock`"
        assert req.specifier.contains(pins[name], prereleases=True), (
            f"{lock.name} pins {req.name}=={pins[name]} outside {req.specifier}: run `make lock`")
    assert canonicalize_name("setuptools") in pins  # the build backend of `pip install -e .`


def test_the_ci_lock_takes_the_cpu_torch():
    assert _pins(ROOT / "requirements" / "py3.11.txt")["torch"] == Version("2.13.0+cpu")
