import os
from pathlib import Path

import pytest

# The authors' files live beside the checkout (never copied into it): the nearest
# `shared/ttp-original-sessions` above the repository, so a git worktree finds them too.
ORIGINAL_SESSIONS = next(
    (p / "shared" / "ttp-original-sessions" for p in Path(__file__).resolve().parents[1:]
     if (p / "shared" / "ttp-original-sessions").is_dir()),
    Path(__file__).resolve().parents[1].parent / "shared" / "ttp-original-sessions")


@pytest.fixture
def original_sessions() -> Path:
    if not ORIGINAL_SESSIONS.is_dir():
        pytest.skip(f"{ORIGINAL_SESSIONS} not present")
    return ORIGINAL_SESSIONS


@pytest.fixture
def franky_server():
    """franky-sim on 127.0.0.1 in a process of its own (ttp_drake.hardware.sim_server)."""
    pytest.importorskip("franky_sim")
    from ttp_drake.hardware.sim_server import franky_sim_process

    with franky_sim_process() as proc:
        yield proc


os.environ.setdefault("OMP_NUM_THREADS", "1")
