"""Stop first, always: every live arm driver stops its arm on a fault, an exception, a signal.

Each `FrankaArmDriver` registers here when it connects. `stop_all(cause)` has every one of
them run franky's stop motion (within the dynamics limits) and remember the cause, so the
next tick of the diagram raises it. The commands run hardware inside `guarded()`: SIGINT and
SIGTERM stop the arms from the signal handler, and any exception leaving the block (a driver
or robot error, a lost connection, a bug anywhere in the diagram, Ctrl-C) stops them before
it turns into a one-line `FrankaError` with a non-zero exit status. Outside a guard (a
notebook), the driver's own watchdog stops the arm when the diagram stops ticking it.
"""

from __future__ import annotations

import atexit
import signal
import threading
import weakref
from collections.abc import Iterator
from contextlib import contextmanager

from ttp_drake.errors import UserError

_ACTIVE: weakref.WeakSet = weakref.WeakSet()  # drivers whose arm may move
_ALL: weakref.WeakSet = weakref.WeakSet()  # every connected driver (closed at exit)


class FrankaError(UserError):
    """The robot is unreachable, reported an error, left the safety envelope or was stopped:
    the run stops and says why in one line. `exit_code` is the CLI's status."""

    exit_code = 2


class Interrupted(FrankaError):
    """SIGINT or SIGTERM: the arm was stopped and the run ends (status 128 + signal)."""

    def __init__(self, signum: int):
        self.signum = signum
        self.exit_code = 128 + signum
        super().__init__(f"stopped the arm: {signal.Signals(signum).name} received")


def one_line(e: BaseException) -> str:
    """An exception as one line: its type (unless ours) and its message, whitespace folded."""
    msg = " ".join(str(e).split())
    if isinstance(e, UserError):
        return msg
    return f"{type(e).__name__}: {msg}" if msg else type(e).__name__


def register(driver) -> None:
    _ACTIVE.add(driver)
    _ALL.add(driver)


def unregister(driver) -> None:
    _ACTIVE.discard(driver)


def release(robot) -> None:
    """Stop the drivers that hold `robot` (a new station is taking it over)."""
    for driver in list(_ACTIVE):
        if driver.robot is robot:
            driver.stop("another station took the robot over")


def stop_all(cause: str) -> None:
    """Stop every registered arm (each one once; later causes are not recorded)."""
    for driver in list(_ACTIVE):
        driver.stop(cause)


def _at_exit() -> None:
    from ttp_drake.hardware.reader import stop_readers

    stop_all("the process exits")
    for driver in list(_ALL):
        driver.close()
    stop_readers()


atexit.register(_at_exit)


@contextmanager
def guarded() -> Iterator[None]:
    """Run hardware: SIGINT/SIGTERM and any exception stop every arm, then end the block
    with a one-line FrankaError (Interrupted for a signal). With no arm connected (the
    simulated station) nothing changes: Ctrl-C is a KeyboardInterrupt, SIGTERM a SystemExit,
    exceptions pass unchanged. The CLI runs every command in one."""

    received: list[int] = []

    def on_signal(signum, frame):
        if not _ACTIVE:
            if signum == signal.SIGINT:
                raise KeyboardInterrupt
            raise SystemExit(128 + signum)
        received.append(signum)
        stop_all(f"{signal.Signals(signum).name} received")
        raise Interrupted(signum)

    # signal handlers belong to the main thread (elsewhere the driver's watchdog still stops)
    main = threading.current_thread() is threading.main_thread()
    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)} if main else {}
    try:
        yield
    except BaseException as e:  # a driver's FrankaError, Ctrl-C, anything from the diagram
        if received:
            # The handler's exception is raised wherever the main thread is, maybe inside a
            # driver's own `except`, which reports it as its failure: the signal is the cause.
            if isinstance(e, Interrupted):
                raise
            raise Interrupted(received[0]) from None
        if not _ACTIVE:
            raise
        cause = str(e) if isinstance(e, FrankaError) else one_line(e)
        stop_all(cause)
        if isinstance(e, FrankaError):
            raise
        if isinstance(e, KeyboardInterrupt):
            raise Interrupted(signal.SIGINT) from None
        raise FrankaError(f"stopped the arm: {cause}") from e
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
