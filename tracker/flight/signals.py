"""SIGTERM and SIGHUP end a flight or a batch as Ctrl-C does.

A cluster stops work with SIGTERM (Slurm, Kubernetes, systemd, ``kill``) and SIGKILL a grace
period later; a closed terminal sends SIGHUP. Python's default for both is to die on the spot:
no finalised log, no summary.json, a batch's workers left to the kernel. Inside
``interrupting()`` each raises ``Terminated``, a ``KeyboardInterrupt`` that names its signal,
so every path that already ends a flight or a batch cleanly on Ctrl-C ends it cleanly on these,
with the shell's exit status for a signal, 128 + N (SIGTERM 143, SIGHUP 129; Ctrl-C is 130).

Only the first signal raises, and only while the block is armed: one that arrives after the
flight (``disarm()``), or a second one while the flight finalises its log, is dropped: the grace
period is for finishing the files, not for a second interruption. A handler someone
else installed (a program that embeds the package) is left alone, and outside the main thread
(where Python receives no signals) the block does nothing.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager

SIGNALS = (signal.SIGTERM, signal.SIGHUP)
SIGNAL_EXIT_BASE = 128  # the shell's exit status for a process ended by signal N is 128 + N


class Terminated(KeyboardInterrupt):
    """SIGTERM or SIGHUP, raised where the flight (or the batch) was when it arrived."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum
        self.name = signal.Signals(signum).name
        self.exit_code = SIGNAL_EXIT_BASE + signum


def exit_code(exc: KeyboardInterrupt) -> int:
    """128 + N for the signal that raised ``exc`` (a bare KeyboardInterrupt is SIGINT: 130)."""
    return exc.exit_code if isinstance(exc, Terminated) else SIGNAL_EXIT_BASE + signal.SIGINT


def describe(exc: KeyboardInterrupt) -> str:
    """How ``exc`` interrupted: ``Ctrl-C`` or the signal's name."""
    return exc.name if isinstance(exc, Terminated) else "Ctrl-C"


class Trap:
    """The state of one ``interrupting()`` block: armed until the first signal or ``disarm``."""

    def __init__(self) -> None:
        self.armed = True
        self.received: list[str] = []  # every signal's name, in order

    def disarm(self) -> None:
        """From here on a signal is recorded (``received``) and does not interrupt."""
        self.armed = False

    def handler(self, signum: int, frame) -> None:
        self.received.append(signal.Signals(signum).name)
        if self.armed:
            self.armed = False
            raise Terminated(signum)


@contextmanager
def interrupting() -> Iterator[Trap]:
    """SIGTERM and SIGHUP raise ``Terminated`` inside the block (once, while armed); the
    previous handlers come back after it."""
    trap = Trap()
    if threading.current_thread() is not threading.main_thread():
        yield trap
        return
    previous = {}
    for sig in SIGNALS:
        if signal.getsignal(sig) == signal.SIG_DFL:  # not ignored, not someone else's
            previous[sig] = signal.signal(sig, trap.handler)
    try:
        yield trap
    finally:
        for sig, before in previous.items():
            signal.signal(sig, before)


def ignore_in_worker() -> None:
    """A batch worker leaves Ctrl-C, SIGTERM and SIGHUP to the batch, which stops it."""
    for sig in (signal.SIGINT, *SIGNALS):
        signal.signal(sig, signal.SIG_IGN)
