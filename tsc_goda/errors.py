"""User-facing errors: one line, no traceback, exit code 2 (see `tsc_goda.cli.run_main`)."""

from __future__ import annotations

from collections.abc import Iterable


class UsageError(Exception):
    """A bad value or file given by the user. The message is printed as one line."""


class StageFailed(RuntimeError):
    """A stage process (`python -m tsc_goda.<stage>`, run by the grid) that exited with an error: the message names
    its log; `tsc_goda.cli.run_main` prints it without a traceback and exits with code 1."""


def unknown(kind: str, value: str, valid: Iterable[str]) -> UsageError:
    """The standard 'unknown X' error naming the bad value and the valid ones."""
    return UsageError(f"unknown {kind} '{value}'; valid: {', '.join(sorted(valid))}")
