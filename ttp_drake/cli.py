"""The `ttp-drake` command: a tiny main; every command's work lives in the library.

Each command module exposes `register(subparsers)`, adding its parser with
`set_defaults(run=...)`; heavy imports (Drake, torch) happen inside `run`, so `ttp-drake
generate` starts without loading a physics engine.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from ttp_drake import __version__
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


class HelpFormatter(argparse.HelpFormatter):
    """Every flag's help ends with its default, `(default: off)` for a switch; a flag whose
    default is None says in its own help what happens without it (argparse's
    ArgumentDefaultsHelpFormatter skips flags without help and prints "None")."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if (not action.option_strings or action.required or "default" in text
                or action.default in (None, argparse.SUPPRESS)):
            return text
        shown = "off" if action.default is False and action.nargs == 0 else "%(default)s"
        return f"{text} (default: {shown})".lstrip()


class RawDescriptionHelpFormatter(HelpFormatter, argparse.RawDescriptionHelpFormatter):
    """The same, keeping a command's description and epilog as written (examples of files)."""


def _subparsers(p: argparse.ArgumentParser):
    for action in p._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sp in action.choices.values():
                yield sp
                yield from _subparsers(sp)


def parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="ttp-drake",
        description="Transformer Task Planner on a Drake dishwasher-loading station.",
    )
    p.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    for sp in (p, *_subparsers(p)):
        raw = issubclass(sp.formatter_class, argparse.RawDescriptionHelpFormatter)
        sp.formatter_class = RawDescriptionHelpFormatter if raw else HelpFormatter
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
