"""Helper processes of a run (the MCAP writer, the figure): ``python -m`` a module of ours."""

from __future__ import annotations

import atexit
import contextlib
import os
import subprocess
import sys
from pathlib import Path

SRC = str(Path(__file__).resolve().parents[1])  # where our packages are imported from


def spawn_module(module: str, *args: str, stdout=None) -> subprocess.Popen:
    """Start ``python -m module args`` fed through an unbuffered stdin pipe, in its own
    session: Ctrl-C reaches only the flight, which ends its helpers by closing their input."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [SRC, env.get("PYTHONPATH")]))
    return subprocess.Popen(
        [sys.executable, "-m", module, *args],
        stdin=subprocess.PIPE,
        stdout=stdout,
        bufsize=0,
        env=env,
        start_new_session=True,
    )


def write_all(pipe, data) -> None:
    """Write every byte to an unbuffered pipe (a raw write may take only part of them). Every
    view is released before returning, so a bytearray can be cleared afterwards."""
    with memoryview(data) as whole:
        done, size = 0, len(whole)
        while done < size:
            with whole[done:] as rest:
                done += pipe.write(rest)


def widen_pipe(pipe, nbytes: int) -> None:
    """Let the writer of ``pipe`` run up to ``nbytes`` ahead of its reader (Linux's default pipe
    holds 64 KiB): a reader scheduled late on a busy machine then no longer stops the writer at
    every full pipe. Where the system refuses (another OS, a lower ``fs.pipe-max-size``), the
    pipe stays as it is: only the waiting changes."""
    try:
        import fcntl
    except ImportError:  # not on Windows
        return
    set_size = getattr(fcntl, "F_SETPIPE_SZ", None)
    if set_size is not None:
        with contextlib.suppress(OSError):
            fcntl.fcntl(pipe.fileno(), set_size, nbytes)


def exit_now(code: int) -> None:
    """End this process with ``code`` without the interpreter's teardown of its modules
    (matplotlib, protobuf, numpy, JSBSim: 30-100 ms on this project's machine, which the
    process waiting for this one would wait through for nothing): the standard streams are
    flushed and the atexit handlers run first. Only for a process whose files are all closed
    and that has no thread left to finish: a run's helpers once their file is written, and
    ``uavtrack-sim run`` (``tracker.cli.main.entry``)."""
    for stream in (sys.stdout, sys.stderr):  # None when the shell closed it
        with contextlib.suppress(OSError, ValueError, AttributeError):
            stream.flush()
    atexit._run_exitfuncs()
    os._exit(code)
