"""A device read on a thread of its own, so a slow or dead device never blocks the diagram."""

from __future__ import annotations

import threading
import time
import weakref
from collections.abc import Callable
from typing import Any

_READERS: weakref.WeakSet = weakref.WeakSet()


def stop_readers(join_s: float = 0.5) -> None:
    """Stop every reader and wait for it (no device call may be in flight when the
    interpreter shuts down: a C++ thread cut short there aborts the process)."""
    for r in list(_READERS):
        r.stop(join_s)


class LatestReading:
    """Calls `read()` over and over on a daemon thread and keeps the newest value that is not
    None (`value`, and `at`, its time.monotonic()); the first exception ends the thread and is
    kept in `error` as one line. `read()` should block until it has something or return None
    (then the thread sleeps `idle_s`)."""

    def __init__(self, read: Callable[[], Any], idle_s: float, name: str, value: Any = None):
        self.value, self.at, self.error = value, time.monotonic(), None
        self._read, self._idle = read, idle_s
        self._stopped = False
        self._thread = threading.Thread(target=self._loop, name=name, daemon=True)
        self._thread.start()
        _READERS.add(self)

    def stop(self, join_s: float = 0.0) -> None:
        self._stopped = True
        if join_s > 0 and self._thread is not threading.current_thread():
            self._thread.join(join_s)

    def _loop(self) -> None:
        from ttp_drake.hardware.stopping import one_line

        while not self._stopped:
            try:
                v = self._read()
            except Exception as e:  # the next update of the driver reports it
                self.error = one_line(e)
                return
            if v is None:
                time.sleep(self._idle)
            else:
                self.value, self.at = v, time.monotonic()
