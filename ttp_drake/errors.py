"""The one exception type for mistakes a user can fix (bad file, bad field, bad value)."""


class UserError(Exception):
    """A user-fixable problem; the CLI prints it as one line and exits with status 2."""


def field_error(file: object, field: str, value: object, why: str) -> UserError:
    """An error that names the file, the field and the offending value."""
    return UserError(f"{file}: {field}: {value!r}: {why}")
