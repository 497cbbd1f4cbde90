import os
from pathlib import Path

import pytest

ORIGINAL_SESSIONS = Path(__file__).resolve().parents[1].parent / "shared" / "ttp-original-sessions"


@pytest.fixture
def original_sessions() -> Path:
    if not ORIGINAL_SESSIONS.is_dir():
        pytest.skip(f"{ORIGINAL_SESSIONS} not present")
    return ORIGINAL_SESSIONS


os.environ.setdefault("OMP_NUM_THREADS", "1")
