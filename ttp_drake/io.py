"""Reading and writing files at the boundary, once for every command.

Reads: a file is read as bytes (at most `max_bytes`), decoded as UTF-8, and parsed; a file
that is missing, a directory, too large, not UTF-8, not valid JSON or YAML, with a repeated
key, a non-finite number or nested or aliased beyond the caps is one `UserError` naming the
file (and the line, for text). Writes are atomic: a crash mid-way leaves the old file or
none, never half of one, and the temporary file is removed on every path but a kill.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from pathlib import Path

from ttp_drake.errors import UserError

MAX_TEXT_BYTES = 16 << 20  # a session, scenario, preference or config file is far smaller
MAX_YAML_NODES = 200_000  # after alias expansion: a 381-byte alias bomb is billions
MAX_DEPTH = 64  # our formats nest 8 deep at most


# --------------------------------------------------------------------------- reading
def read_bytes(path: str | os.PathLike, what: str, max_bytes: int = MAX_TEXT_BYTES) -> bytes:
    """The file's bytes; missing, unreadable, a directory or over `max_bytes` is a UserError."""
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except FileNotFoundError:
        raise UserError(f"{path}: no such {what} file") from None
    except IsADirectoryError:
        raise UserError(f"{path}: is a directory, not a {what} file") from None
    except OSError as e:
        raise UserError(f"{path}: cannot read the {what}: {e.strerror or e}") from None
    if len(data) > max_bytes:
        raise UserError(f"{path}: larger than {max_bytes} bytes; not a {what} file")
    return data


def decode(data: bytes, path: object, what: str) -> str:
    """UTF-8 text (a byte-order mark allowed); other bytes are a UserError naming the place."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise UserError(f"{path}: line {line}: byte 0x{data[e.start]:02x} is not UTF-8 text; "
                        f"not a {what} file") from None
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n") + 1
        raise UserError(f"{path}: line {line}: a NUL character; not a {what} file (binary?)")
    return text


def read_text(path: str | os.PathLike, what: str, max_bytes: int = MAX_TEXT_BYTES) -> str:
    return decode(read_bytes(path, what, max_bytes), path, what)


def _no_duplicates(path: object):
    def hook(pairs):
        out = {}
        for k, v in pairs:
            if k in out:
                raise UserError(f"{path}: {k}: repeated key")
            out[k] = v
        return out

    return hook


def _finite_float(path: object):
    def parse(s: str) -> float:
        v = float(s)
        if not math.isfinite(v):
            raise UserError(f"{path}: {s[:40]}: not a finite number")
        return v

    return parse


def parse_json(text: str, path: object, what: str):
    """Parsed JSON; NaN/Infinity, numbers beyond a double, repeated keys and nesting past
    the stack are a UserError naming the file."""

    def constant(s: str):
        raise UserError(f"{path}: {s}: not a finite number")

    try:
        return json.loads(text, object_pairs_hook=_no_duplicates(path),
                          parse_float=_finite_float(path), parse_constant=constant)
    except json.JSONDecodeError as e:
        raise UserError(f"{path}: line {e.lineno}: not valid JSON ({e.msg}); "
                        f"not a {what} file") from None
    except RecursionError:
        raise UserError(f"{path}: nested too deeply; not a {what} file") from None
    except ValueError as e:  # an integer of more than 4300 digits
        raise UserError(f"{path}: {str(e)[:80]}") from None


def read_json(path: str | os.PathLike, what: str, max_bytes: int = MAX_TEXT_BYTES):
    """The parsed JSON file; any read, decode or syntax problem is one UserError line."""
    return parse_json(read_text(path, what, max_bytes), path, what)


_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
_NON_FINITE_WORDS = (".inf", ".nan", "inf", "nan", "infinity")
_FLOAT_TAG = "tag:yaml.org,2002:float"


def _scalar_float(node) -> float | None:
    """The number a YAML scalar reads as, by PyYAML (its float tag, implicit or `!!float`) or
    by yaml-cpp for Drake (`1e999`, `nan`), or None if it is not one."""
    s = (node.value or "").replace("_", "")
    if s.lower().lstrip("+-") in _NON_FINITE_WORDS and (node.style is None or node.tag == _FLOAT_TAG):
        return math.nan
    if node.tag == _FLOAT_TAG or (node.style is None and _NUMBER.fullmatch(s)):
        try:
            return float(s)
        except ValueError:  # sexagesimal 1:30.5, finite
            return None
    return None


def _check_yaml_tree(root, path: object, what: str) -> None:
    """Repeated keys, non-finite numbers, depth and the size after alias expansion."""
    import yaml

    sizes: dict[int, int] = {}

    def visit(node, where: str, depth: int) -> int:
        if id(node) in sizes:  # an alias: the same node again; its size counts again
            return sizes[id(node)]
        if depth > MAX_DEPTH:
            raise UserError(f"{path}: {where or '<top>'}: nested deeper than {MAX_DEPTH}")
        sizes[id(node)] = 0  # a recursive alias refers to itself: counted once
        line = node.start_mark.line + 1
        n = 1
        if isinstance(node, yaml.MappingNode):
            seen: set[str] = set()
            for k, v in node.value:
                key = k.value if isinstance(k, yaml.ScalarNode) else "<complex key>"
                if key in seen and key != "<<":
                    raise UserError(f"{path}: line {k.start_mark.line + 1}: "
                                    f"{(where + '.' if where else '') + key[:40]}: repeated key")
                seen.add(key)
                n += visit(k, where, depth + 1) + visit(v, f"{where}.{key[:40]}" if where else key[:40],
                                                        depth + 1)
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                n += visit(v, f"{where}[{i}]", depth + 1)
        elif not math.isfinite(_scalar_float(node) or 0.0):
            raise UserError(f"{path}: line {line}: {where or '<top>'}: {node.value[:40]}: "
                            "not a finite number")
        if n > MAX_YAML_NODES:
            raise UserError(f"{path}: more than {MAX_YAML_NODES} values (after expanding aliases); "
                            f"not a {what} file")
        sizes[id(node)] = n
        return n

    visit(root, "", 0)


def _compose(text: str, path: object, what: str, construct: bool):
    import yaml

    loader = None
    try:
        loader = yaml.SafeLoader(text)  # raises on control characters
        node = loader.get_single_node()
        if node is None:
            return None
        _check_yaml_tree(node, path, what)
        return loader.construct_document(node) if construct else None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise UserError(f"{path}: {where}not valid YAML ({str(problem)[:80]}); "
                        f"not a {what} file") from None
    except RecursionError:
        raise UserError(f"{path}: nested too deeply; not a {what} file") from None
    except (ValueError, TypeError, OverflowError) as e:  # a tagged value PyYAML cannot build
        raise UserError(f"{path}: not a valid {what} ({str(e)[:80]})") from None
    finally:
        if loader is not None:
            loader.dispose()


def parse_yaml(text: str, path: object, what: str):
    """Parsed YAML (safe loader) after the checks of `_check_yaml_tree`."""
    return _compose(text, path, what, construct=True)


def read_yaml(path: str | os.PathLike, what: str, max_bytes: int = MAX_TEXT_BYTES):
    """The parsed YAML file; any read, decode, syntax or check problem is one UserError line."""
    return parse_yaml(read_text(path, what, max_bytes), path, what)


def check_yaml_text(text: str, origin: object, what: str) -> None:
    """The checks of `_check_yaml_tree` alone, for YAML read by a loader of its own
    (pydrake's `yaml_load_typed`, which takes Drake's tags such as `!Rpy`)."""
    _compose(text, origin, what, construct=False)


def read_checked_yaml_text(path: str | os.PathLike, what: str, max_bytes: int = MAX_TEXT_BYTES) -> str:
    """The text of a YAML file that passes `check_yaml_text`."""
    text = read_text(path, what, max_bytes)
    check_yaml_text(text, path, what)
    return text


# --------------------------------------------------------------------------- writing
def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> Path:
    """Writes through a temporary file in the same directory, then renames it over `path`.
    A failure is a UserError naming `path` (never the temporary file)."""
    path = Path(path)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp makes 0600; give the usual permissions
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
        tmp = None
    except OSError as e:
        raise UserError(f"{path}: cannot write: {e.strerror or e}") from None
    finally:
        if tmp is not None:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
    return path


def current_umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    return write_bytes_atomic(path, text.encode())


def write_json_atomic(path: str | os.PathLike, obj: object) -> Path:
    return write_text_atomic(path, json.dumps(obj, indent=1) + "\n")


def check_writable(path: str | os.PathLike | None, flag: str) -> None:
    """Before the work: `path` can be written (not a directory; its folder exists or can be
    made, and takes a file), so a long run does not end on an unwritable output."""
    if path is None:
        return
    path = Path(path)
    if path.is_dir():
        raise UserError(f"{flag}: {path}: is a directory, not a file")
    folder = next((p for p in path.parents if p.exists()), None)
    if folder is not None and not folder.is_dir():
        raise UserError(f"{flag}: {path}: {folder} is a file, not a folder")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.close(fd)
        os.unlink(tmp)
    except OSError as e:
        raise UserError(f"{flag}: {path}: cannot write there: {e.strerror or e}") from None
