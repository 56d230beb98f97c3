"""Local worker processes for a batch, each run's fate known exactly.

Each worker is a ``spawn`` process with its own pipe: the pool sends it one job at a time and
knows which run every worker is flying, so a worker that dies (segfault, OOM kill, SIGKILL)
is blamed on its own run (an infrastructure failure: a resume flies it again), it is replaced,
and the other workers fly on untouched.

A worker never outlives the batch: on Linux the kernel sends it SIGKILL when its parent dies
(``prctl(PR_SET_PDEATHSIG)``), and a thread watching the parent's pid is the fallback
elsewhere. Workers ignore Ctrl-C, SIGTERM and SIGHUP (a terminal or a cluster sends them to
the whole process group): the batch takes them as one Ctrl-C (``tracker.flight.signals``),
stops its workers (SIGKILL to the busy ones, whose MCAP writers still finalise what they were
given) and the runs they were flying have no row, so the resume flies them.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time
from collections import deque
from collections.abc import Callable
from multiprocessing.connection import wait

from tracker.errors import UserError
from tracker.flight.signals import ignore_in_worker, interrupting

PR_SET_PDEATHSIG = 1
PARENT_POLL_S = 0.5


def die_with_parent(parent_pid: int) -> None:
    """Exit when the process ``parent_pid`` is gone (this process's parent)."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            pass  # the watch below still holds
    if os.getppid() != parent_pid:  # it died before the prctl
        os._exit(1)

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name="parent-watch", daemon=True).start()


def _worker(conn, parent_pid: int, fn: Callable) -> None:
    """A worker's life: jobs in, rows out, until the pipe closes or a None arrives."""
    die_with_parent(parent_pid)
    ignore_in_worker()  # Ctrl-C, SIGTERM, SIGHUP are the batch's to handle
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return
        if job is None:
            return
        conn.send(fn(job))


class _Worker:
    def __init__(self, ctx, fn: Callable):
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker, args=(child, os.getpid(), fn), daemon=False)
        self.proc.start()
        child.close()
        self.job = None


def _signal_name(code: int | None) -> str:
    if code is not None and code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit status {code}"


class Pool:
    """``Pool(n, fn).run(jobs, record, died)``: ``record(row)`` for each run that ended,
    ``died(job, reason)`` for each run whose worker died under it."""

    def __init__(self, n: int, fn: Callable):
        import multiprocessing as mp

        self.ctx = mp.get_context("spawn")  # no inherited JSBSim or thread state
        self.fn = fn
        self.workers = [_Worker(self.ctx, fn) for _ in range(n)]

    def run(self, jobs: list, record: Callable, died: Callable) -> None:
        pending = deque(jobs)
        try:
            with interrupting():  # SIGTERM, SIGHUP: as Ctrl-C (KeyboardInterrupt) here
                while pending or any(w.job is not None for w in self.workers):
                    self._dispatch(pending)
                    busy = [w for w in self.workers if w.job is not None]
                    if not busy:  # every worker died before it could take a job
                        raise UserError("the batch's worker processes die as they start")
                    ready = set(wait([w.conn for w in busy] + [w.proc.sentinel for w in busy]))
                    for w in busy:
                        if w.conn in ready or w.proc.sentinel in ready:
                            self._collect(w, record, died)
        finally:
            self.close()

    def _dispatch(self, pending: deque) -> None:
        """A job to every idle worker (one that died idle is replaced, the job kept)."""
        for i in range(len(self.workers)):
            for _ in range(3):
                w = self.workers[i]
                if w.job is not None or not pending:
                    break
                try:
                    w.conn.send(pending[0])
                    w.job = pending.popleft()
                except OSError:
                    w.conn.close()
                    self.workers[i] = _Worker(self.ctx, self.fn)

    def _collect(self, w: _Worker, record: Callable, died: Callable) -> None:
        """The row of ``w``'s run, or its death blamed on that run (and a fresh worker)."""
        try:
            if w.conn.poll():
                row = w.conn.recv()
                w.job = None
                record(row)
                return
        except (EOFError, OSError):
            pass
        w.proc.join(5)
        job, w.job = w.job, None
        pid, how = w.proc.pid, _signal_name(w.proc.exitcode)
        died(job, f"worker process {pid} died ({how}) while flying run {job.index}")
        w.conn.close()
        self.workers[self.workers.index(w)] = _Worker(self.ctx, self.fn)

    def close(self) -> None:
        """Stop every worker: a None to the idle ones, SIGKILL to the rest."""
        for w in self.workers:
            try:
                if w.job is None:
                    w.conn.send(None)
                else:  # it ignores SIGTERM (the batch's to handle): its run has no row
                    w.proc.kill()
            except OSError:
                pass
        deadline = time.monotonic() + 5
        for w in self.workers:
            w.proc.join(max(0.0, deadline - time.monotonic()))
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join(1)
            w.conn.close()
