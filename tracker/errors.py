"""The errors of the testbench and the command's exit statuses, each defined once.

Every error the Python API raises is a ``TrackerError``: a ``UserError`` for input the user
can fix (a scenario key, a file, an untrimmable start: the CLI prints its one line and exits
``ExitStatus.USAGE``), a ``FlightError`` for a flight that did not end as asked (diverged,
crashed, interrupted, its log not written: ``ExitStatus.FAILED`` or ``INTERRUPTED``). Only the
CLI turns them into a line and an exit status; the API never exits.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from enum import IntEnum


class ExitStatus(IntEnum):
    """The process exit statuses of ``uavtrack-sim`` (and of a flight's ``RunResult``)."""

    OK = 0  # done as asked (a flight that lost its track still flew as asked)
    FAILED = 1  # a flight diverged or crashed, or a file the command owed was not written
    USAGE = 2  # bad input: a key, a flag, a file; one line on stderr
    INTERRUPTED = 130  # Ctrl-C or SIGTERM (128 + SIGINT, the shells' convention)


class TrackerError(Exception):
    """Base of every error the testbench raises on purpose."""


class UserError(TrackerError):
    """An error the user can fix (bad input, untrimmable point): printed as one line."""


class FlightError(TrackerError):
    """A flight that did not complete as asked: it diverged, crashed, was interrupted, or
    its files were not all written. ``flight`` is what it recorded up to there (a
    ``tracker.Flight``: its summary and every topic of its log), ``status`` how it ended."""

    def __init__(self, message: str, flight=None, status: str = "error", exit_code=None):
        super().__init__(message)
        self.flight = flight
        self.status = status
        self._exit_code = exit_code  # the flight's own (128 + N for the signal that ended it)

    @property
    def exit_status(self) -> int:
        if self._exit_code is not None:
            return self._exit_code
        return ExitStatus.INTERRUPTED if self.status == "interrupted" else ExitStatus.FAILED


def closest(word: str, known: Iterable[str], *, cutoff: float = 0.6) -> str | None:
    """The known name closest to ``word`` (``difflib``, case folded so ``j3cub`` finds
    ``J3Cub``), or None when none is close."""
    folded = {k.casefold(): k for k in known if isinstance(k, str)}
    near = difflib.get_close_matches(word.casefold(), list(folded), n=1, cutoff=cutoff)
    return folded[near[0]] if near else None


def did_you_mean(word: str, known: Iterable[str], *, cutoff: float = 0.6) -> str:
    """`` (did you mean X?)`` for the known name X closest to ``word`` (``closest``), or ""
    when none is close (or X is ``word`` itself)."""
    near = closest(word, known, cutoff=cutoff)
    return f" (did you mean {near}?)" if near is not None and near != word else ""


def one_line(text: str) -> str:
    """``text`` with every unprintable character (a newline, a control byte) escaped: a
    message that echoes a user's key or file name stays on one line."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
