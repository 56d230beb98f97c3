"""The command line as a user meets it, for the bad-input and fault tables.

``cli`` runs ``uavtrack-sim ARGS`` in a fresh process (what the user sees: stderr, exit status,
a traceback from any process it spawned); ``cli_here`` runs ``tracker.cli.main.main`` in this
process (fast: no interpreter start; an exception that escapes is a failing test).
``assert_bad_input`` is the contract for bad input: exit 2, ONE line on stderr that names every
given word (the key or the file), no traceback, and nothing created where the output would go.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT

EXIT_OK, EXIT_FLIGHT, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130


def _unprivileged() -> tuple[str, ...] | None:
    """The prefix that runs a command without root's privileges (``()`` when not root), or
    None where there is no way: as root (CI) a ``chmod``ed folder is still writable, so the
    command runs in a new user namespace (``unshare -U``: the same files, no capabilities
    over them)."""
    if os.geteuid() != 0:
        return ()
    try:
        ok = subprocess.run(["unshare", "-U", "true"], capture_output=True, check=False)
    except OSError:
        return None
    return ("unshare", "-U") if ok.returncode == 0 else None


UNPRIVILEGED = _unprivileged()
needs_unprivileged = pytest.mark.skipif(
    UNPRIVILEGED is None, reason="root, and no user namespace to drop its privileges in"
)


@dataclass(frozen=True)
class Result:
    rc: int
    out: str
    err: str

    @property
    def err_lines(self) -> list[str]:
        return [line for line in self.err.splitlines() if line.strip()]


def cli(
    *args: str | Path,
    cwd: Path | None = None,
    timeout_s: float = 300.0,
    prefix: tuple[str, ...] = (),
) -> Result:
    """``uavtrack-sim ARGS`` in a new interpreter (after ``prefix``, e.g. ``UNPRIVILEGED``);
    its stdout, stderr and exit status."""
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    p = subprocess.run(
        [*prefix, sys.executable, "-m", "tracker.cli", *map(str, args)],
        cwd=cwd or ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout_s,
        check=False,
    )
    return Result(p.returncode, p.stdout, p.stderr)


def cli_here(capsys, *args: str | Path) -> Result:
    """``tracker.cli.main.main(ARGS)`` in this process (capsys: pytest's fixture)."""
    from tracker.cli.main import main

    capsys.readouterr()
    rc = main([str(a) for a in args])
    got = capsys.readouterr()
    return Result(rc, got.out, got.err)


def assert_bad_input(res: Result, *names: str, nothing_at: Path | None = None) -> None:
    """Exit 2, one line on stderr naming each of ``names``, no traceback, and (when given)
    nothing created at ``nothing_at``."""
    assert "Traceback" not in res.err, res.err
    assert res.rc == EXIT_BAD_INPUT, (res.rc, res.err)
    assert len(res.err_lines) == 1, res.err
    line = res.err_lines[0]
    assert line.startswith("uavtrack-sim: "), line
    for name in names:
        assert name in line, (name, line)
    if nothing_at is not None:
        assert not nothing_at.exists() or not any(nothing_at.iterdir()), list(nothing_at.iterdir())
