"""The one exception type for mistakes a user can fix (bad file, bad field, bad value)."""

import reprlib

# Values quoted in an error are cut to a few elements and characters: a message stays one
# short line whatever the input held (a YAML alias can make a 381-byte file a huge value).
_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict = 3, 8, 8, 4
_REPR.maxset = _REPR.maxfrozenset = _REPR.maxdeque = _REPR.maxarray = 8
_REPR.maxstring, _REPR.maxother, _REPR.maxlong = 60, 60, 40
MAX_QUOTED = 120


class UserError(Exception):
    """A user-fixable problem; the CLI prints it as one line and exits with status 2."""


def short(value: object) -> str:
    """`repr(value)`, cut to at most MAX_QUOTED characters (cheap for any size of value)."""
    r = _REPR.repr(value)
    return r if len(r) <= MAX_QUOTED else r[: MAX_QUOTED - 3] + "..."


def field_error(file: object, field: str, value: object, why: str) -> UserError:
    """An error that names the file, the field and the offending value (shortened)."""
    return UserError(f"{file}: {field}: {short(value)}: {why}")
