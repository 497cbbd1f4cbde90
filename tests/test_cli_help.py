"""`ttp-drake --version`, and every command's --help: each flag explained, with its default
(or what happens without it), and a unit where the value is a physical quantity."""

from __future__ import annotations

import argparse
import re

import pytest

import ttp_drake
from ttp_drake import cli

UNIT = re.compile(r"\b(s|ms|seconds?|minutes?|MIN|S|M|m|metres?|mm|rad|deg|N|Hz)\b")


def _commands(p: argparse.ArgumentParser, path: tuple[str, ...] = ()):
    yield path, p
    for action in p._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sp in action.choices.items():
                yield from _commands(sp, (*path, name))


COMMANDS = list(_commands(cli.parser()))
FLAGS = [(" ".join(path), a) for path, p in COMMANDS for a in p._actions
         if not isinstance(a, (argparse._HelpAction, argparse._VersionAction, argparse._SubParsersAction))]


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == f"ttp-drake {ttp_drake.__version__}"


def test_every_command_is_walked():
    names = {" ".join(path) for path, _ in COMMANDS}
    assert {"demo", "generate", "train", "evaluate", "simulate", "diagram", "bench episode"} <= names
    assert len(FLAGS) > 80


@pytest.mark.parametrize("command, action", FLAGS, ids=[f"{c}:{a.dest}" for c, a in FLAGS])
def test_every_flag_says_what_it_is_and_its_default(command, action):
    formatter = cli.HelpFormatter(prog="ttp-drake")
    text = formatter._get_help_string(action) or ""
    assert action.help, f"ttp-drake {command} {action.option_strings or action.dest}: no help"
    if action.option_strings and not action.required:
        assert "default" in text, f"ttp-drake {command} {action.option_strings[0]}: no default in {text!r}"
    if action.type is float or getattr(action.type, "__name__", "") == "number":  # cli_types.float_in
        said = f"{text} {action.metavar or ''}"
        assert UNIT.search(said), f"ttp-drake {command} {action.option_strings[0]}: no unit in {said!r}"


@pytest.mark.parametrize("path", [p for p, _ in COMMANDS],
                         ids=[" ".join(p) or "ttp-drake" for p, _ in COMMANDS])
def test_help_prints_each_flag_with_its_default(path, capsys):
    with pytest.raises(SystemExit) as e:
        cli.main([*path, "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    parser = dict(COMMANDS)[path]
    for a in parser._actions:
        for flag in a.option_strings:
            assert flag in out
        if a.option_strings and a.default not in (None, False, argparse.SUPPRESS) and not a.required:
            assert f"(default: {a.default})" in " ".join(out.split()) or "default" in (a.help or "")
