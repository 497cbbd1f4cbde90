"""A device read on a thread of its own, so a slow or dead device never blocks the diagram."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any


class LatestReading:
    """Calls `read()` over and over on a daemon thread and keeps the newest value that is not
    None (`value`, and `at`, its time.monotonic()); the first exception ends the thread and is
    kept in `error` as one line. `read()` should block until it has something or return None
    (then the thread sleeps `idle_s`)."""

    def __init__(self, read: Callable[[], Any], idle_s: float, name: str, value: Any = None):
        self.value, self.at, self.error = value, time.monotonic(), None
        self._read, self._idle = read, idle_s
        self._stopped = False
        threading.Thread(target=self._loop, name=name, daemon=True).start()

    def stop(self) -> None:
        self._stopped = True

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
