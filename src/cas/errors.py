"""Errors a user can cause. The CLI turns each into a one-line message and an exit code."""


class CasError(Exception):
    """Base class of every error a user can cause; `exit_code` is what the CLI exits with."""

    exit_code = 1


class BadInputError(CasError):
    """The user's input (a command, a sequence, an option) is not acceptable."""

    exit_code = 2


def checked_option(option: str, value: str, choices: tuple[str, ...]) -> str:
    """`value` of a `+OPTION=` spec setting, or BadInputError naming the choices: the one message the
    library and the CLI give for `+arrive`, `+fetch`, `+order`, `+runnable`."""
    if value not in choices:
        raise BadInputError(f"+{option}={value}: use {', '.join(choices)}")
    return value


class DomainError(CasError):
    """A domain file is missing, malformed or inconsistent.

    `problems` holds each problem found (`file:line: what`) when a file has several, all reported at
    once; the message then lists them one a line."""

    exit_code = 2

    def __init__(self, message: str, problems: tuple[str, ...] = ()):
        super().__init__(message)
        self.problems = problems


class BackendError(CasError):
    """An LLM backend failed: unreachable server, missing key, bad model file."""

    exit_code = 3


class DatasetError(CasError):
    """A dataset is unknown or a data file is malformed."""

    exit_code = 2


class DatabaseError(CasError):
    """The SQLite database cannot be used: not a database, written by a newer CAS, locked too long, disk full."""

    exit_code = 4
