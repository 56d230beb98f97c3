"""Batches on a Dask cluster (``--scheduler``), with TLS through Dask's own ``Security``.

Trust: tasks and results travel pickled, so whoever can join the scheduler can run code in
this process and in the workers. Use ``tls://`` with certificates (``--tls-ca-file``,
``--tls-cert``, ``--tls-key``: the CA that signed the cluster's certificates, and this
client's certificate and key; or Dask's own configuration, ``distributed.comm.tls.*``) on
any network that is not yours alone.

The scheduler is reached before the batch creates anything: an address that is not one, or a
scheduler that does not answer, is one line and exit 2 with nothing written. Whatever goes
wrong with a run on the cluster (a worker lost, the scheduler lost) is an infrastructure
failure of that run, which a resume flies again. Ctrl-C, SIGTERM and SIGHUP stop the batch
(its client closed, the cluster drops its runs); the same command resumes it.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path

from tracker.errors import UserError
from tracker.flight.signals import interrupting

TLS_FLAGS = ("--tls-ca-file", "--tls-cert", "--tls-key")
CONNECT_TIMEOUT = "10s"


def check_tls(scheduler: str | None, ca: str | None, cert: str | None, key: str | None):
    """The ``Security`` of the TLS flags (None without them); UserError on a bad set."""
    given = {f: v for f, v in zip(TLS_FLAGS, (ca, cert, key), strict=True) if v is not None}
    if not given:
        return None
    if not scheduler:
        raise UserError(f"{', '.join(given)}: only with --scheduler tls://HOST:PORT")
    if not scheduler.startswith("tls://"):
        raise UserError(f"{', '.join(given)}: the --scheduler must be tls://, not {scheduler}")
    if missing := [f for f in TLS_FLAGS if f not in given]:
        raise UserError(f"{', '.join(given)} also need {', '.join(missing)}")
    for flag, value in given.items():
        p = Path(value)
        if not p.is_file():
            raise UserError(f"{flag} {value}: no such file")
        if not os.access(p, os.R_OK):
            raise UserError(f"{flag} {value}: not readable")
    try:
        from distributed.security import Security
    except ImportError:
        raise UserError(
            "--scheduler needs dask's distributed: pip install 'uavtrack-sim[dask]'"
        ) from None
    return Security(
        tls_ca_file=ca, tls_client_cert=cert, tls_client_key=key, require_encryption=True
    )


def connect(scheduler: str, security=None):
    """A ``distributed.Client`` on ``scheduler``; UserError (one line) when it cannot be."""
    try:
        from distributed import Client
    except ImportError:
        raise UserError(
            "--scheduler needs dask's distributed: pip install 'uavtrack-sim[dask]'"
        ) from None
    kw = {"security": security} if security is not None else {}
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT, **kw)
    except (OSError, ValueError, TypeError) as exc:
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        hint = ""
        if scheduler.startswith("tls://") and security is None:
            hint = f"; a tls:// scheduler needs {', '.join(TLS_FLAGS)} (or Dask's TLS config)"
        raise UserError(f"--scheduler {scheduler}: cannot connect ({text}){hint}") from None


def run_dask(client, todo: list, fn: Callable, record: Callable, died: Callable) -> None:
    """Every job of ``todo`` on the cluster: ``record(row)`` for each run that ended,
    ``died(job, reason)`` for each the cluster lost."""
    from distributed import as_completed

    futures = {client.submit(fn, j, pure=False, key=f"run-{j.index}"): j for j in todo}
    # SIGTERM, SIGHUP: as Ctrl-C; the runs not collected have no row (the client's close
    # releases their futures, and the scheduler drops tasks nobody wants)
    with interrupting():
        for f in as_completed(futures):
            job = futures[f]
            try:
                row = f.result()
            except Exception as exc:  # noqa: BLE001  (a lost worker, a killed task, the scheduler)
                text = str(exc).splitlines()[0] if str(exc) else ""
                died(job, f"dask: {type(exc).__name__}: {text}")
            else:
                record(row)


@contextmanager
def quiet_logs():
    """No log records while the client is connected: a lost scheduler is one row per run it
    lost (and the batch's last line), not pages of Dask's reconnect tracebacks."""
    before = logging.root.manager.disable
    logging.disable(logging.CRITICAL)
    try:
        yield
    finally:
        logging.disable(before)
