"""One command at a time per output folder: an exclusive ``fcntl.flock`` on ``DIR/.lock``.

The holder writes who it is into the file (pid, host, command, since when); a second
``batch``, ``compare`` or ``run`` into the same folder is refused with one line naming it. The
lock is the kernel's and dies with the process that holds it, so a SIGKILLed batch never blocks
the resume. The holder removes the file when it lets go (a run leaves no stray file in its
folder); one a killed holder left is simply locked again. Removing a lock file races with a
command that opened it a moment before: so a command that got the lock checks that the file it
locked is still the one at ``DIR/.lock``, and locks the new one if it is not.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import shlex
import socket
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

from tracker.errors import UserError

LOCK_FILE = ".lock"
ATTEMPTS = 10  # a lock file replaced this many times in a row as we lock it: give up


def _holder_text() -> str:
    since = datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    cmd = shlex.join(["uavtrack-sim", *sys.argv[1:]]) if sys.argv else "?"
    return f"pid {os.getpid()} on {socket.gethostname()}, since {since}: {cmd}"


class FolderLock:
    """``with FolderLock(dir):`` holds ``dir/.lock`` exclusively or raises UserError."""

    def __init__(self, folder: Path):
        self.path = Path(folder) / LOCK_FILE
        self.fd: int | None = None

    def __enter__(self) -> FolderLock:
        for _ in range(ATTEMPTS):
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise UserError(
                    f"{self.path}: cannot open the lock file ({exc.strerror})"
                ) from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = _read_holder(fd)
                os.close(fd)
                raise _in_use(self.path, holder) from None
            if _is_at(fd, self.path):
                break
            os.close(fd)  # its holder removed it as we locked it: lock the one there now
        else:
            raise UserError(f"{self.path}: the lock file keeps being replaced; try again")
        os.ftruncate(fd, 0)
        os.pwrite(fd, (_holder_text() + "\n").encode(), 0)
        self.fd = fd
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    def release(self) -> None:
        """Remove the lock file (if it is still ours) and let go of the lock."""
        if self.fd is None:
            return
        if _is_at(self.fd, self.path):
            with contextlib.suppress(OSError):  # a folder gone or made unwritable: it stays
                self.path.unlink()
        os.close(self.fd)  # releases the flock
        self.fd = None


def _is_at(fd: int, path: Path) -> bool:
    """True if the file open on ``fd`` is the one at ``path``."""
    try:
        here, there = os.fstat(fd), os.stat(path)
    except OSError:
        return False
    return (here.st_dev, here.st_ino) == (there.st_dev, there.st_ino)


def check_free(folder: Path) -> None:
    """UserError naming the holder if another process holds ``folder``'s lock now (a probe
    that writes nothing: a run checks this before its build, then takes the lock)."""
    path = Path(folder) / LOCK_FILE
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return  # no lock file (or none readable): nobody can hold it through this name
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except BlockingIOError:
        raise _in_use(path, _read_holder(fd)) from None
    finally:
        os.close(fd)  # releases the shared probe


def _in_use(path: Path, holder: str) -> UserError:
    return UserError(
        f"{path.parent} is in use by another command ({holder}); wait for it to end or use "
        "another --out"
    )


def _read_holder(fd: int) -> str:
    """What the holder wrote (it may be writing it right now: a few tries)."""
    for _ in range(20):
        text = os.pread(fd, 4096, 0).decode(errors="replace").strip()
        if text:
            return text.splitlines()[0]
        time.sleep(0.05)
    return "a process that has not said who it is yet"
