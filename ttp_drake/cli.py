"""The `ttp-drake` command: a tiny main; every command's work lives in the library.

Each command module exposes `register(subparsers)`, adding its parser with
`set_defaults(run=...)`; heavy imports (Drake, torch) happen inside `run`, so `ttp-drake
generate` starts without loading a physics engine.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from ttp_drake.errors import UserError

# Modules that add commands, in the order `--help` lists them.
COMMAND_MODULES: tuple[str, ...] = (
    "ttp_drake.commands.demo",
    "ttp_drake.commands.task",
    "ttp_drake.commands.learning",
    "ttp_drake.commands.station",
    "ttp_drake.commands.perception",
    "ttp_drake.commands.reach",
    "ttp_drake.commands.hardware",
    "ttp_drake.bench",
)


MAX_MESSAGE = 400  # characters of an error line


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line (the README's promise), exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {_one_line(message)} (see {self.prog} --help)\n")


def _one_line(message: str) -> str:
    text = " ".join(str(message).split())
    return text if len(text) <= MAX_MESSAGE else text[: MAX_MESSAGE - 3] + "..."


def parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="ttp-drake",
        description="Transformer Task Planner on a Drake dishwasher-loading station.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    from ttp_drake.hardware.stopping import guarded

    try:
        with guarded():  # a real arm is stopped first on any error or signal (no-op in simulation)
            return int(args.run(args) or 0)
    except UserError as e:
        print(f"ttp-drake: {_one_line(e)}", file=sys.stderr)
        return getattr(e, "exit_code", 2)  # a stopped robot: 128 + the signal, or 2
    except OSError as e:  # a path the user gave: missing, a directory, not writable
        where = f"{e.filename}: " if e.filename is not None else ""
        print(f"ttp-drake: {_one_line(where + (e.strerror or str(e)))}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("ttp-drake: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
