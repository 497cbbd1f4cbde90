"""Argument types for the command line: numbers are finite and within their range, or
argparse rejects them (one line, exit status 2) before any work starts."""

from __future__ import annotations

import argparse
import math


def int_in(lo: int, hi: int | None = None):
    """An integer in [lo, hi] (hi None: no upper bound)."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text[:40]!r}: not an integer") from None
        if v < lo or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(
                f"{v}: must be {'>= ' + str(lo) if hi is None else f'in {lo}..{hi}'}")
        return v

    parse.__name__ = "integer"
    return parse


def float_in(lo: float, hi: float, lo_open: bool = True):
    """A finite float in (lo, hi] ([lo, hi] when not `lo_open`)."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text[:40]!r}: not a number") from None
        if not math.isfinite(v) or v > hi or v < lo or (lo_open and v == lo):
            raise argparse.ArgumentTypeError(
                f"{text[:40]}: must be a finite number in {'(' if lo_open else '['}{lo:g}, {hi:g}]")
        return v

    parse.__name__ = "number"
    return parse


SEED = int_in(0, 2**32 - 1)  # numpy's and torch's seeds
COUNT = int_in(1)
THREADS = int_in(1, 1024)
SECONDS = float_in(0.0, 3600.0)  # simulated seconds: an hour at most
