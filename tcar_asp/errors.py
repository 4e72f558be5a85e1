"""Errors that end a command with a documented exit status and one line, never a traceback."""

from __future__ import annotations

# Exit statuses of the public contract (CONTRACT.md section 4).
EXIT_OK = 0
EXIT_USAGE = 2
EXIT_NEEDS_INPUT = 3
EXIT_INFEASIBLE = 4
EXIT_NOT_UNDERSTOOD = 5

STATUS_EXIT = {
    "planned": EXIT_OK,
    "answered": EXIT_OK,
    "needs_input": EXIT_NEEDS_INPUT,
    "infeasible": EXIT_INFEASIBLE,
    "not_understood": EXIT_NOT_UNDERSTOOD,
}


class TcarError(Exception):
    """An error the user can act on; its message is printed as one line."""

    exit_code = EXIT_USAGE

    def __init__(self, message: str, exit_code: int | None = None):
        super().__init__(message)
        if exit_code is not None:
            self.exit_code = exit_code


class InputError(TcarError):
    """Bad input: an unreadable or empty file, a malformed world, a bad query."""


class ConfigError(TcarError):
    """A missing resource or a setting that names something absent."""
