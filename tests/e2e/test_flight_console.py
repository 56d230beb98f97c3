"""A flight whose console fails: stderr or stdout closed, on a full disk
(/dev/full) or a pipe whose reader is gone. The progress bar, the table and the verdict are
only text: none of them may end the flight, which still exits 0 with its summary.json, a
finalised run.mcap and fig5.png. Real processes: ``uavtrack-sim run`` in its own interpreter
with its descriptors set up by the shell or by ``subprocess``, the progress bar on (no
TQDM_DISABLE).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT
from tracker.log.runlog import read_log

K = ROOT / "scenarios" / "circle_kinematic.yaml"
SHORT = ("duration_s=6", "t_settle_s=2", "trajectory.segments.0.duration_s=6")
# how the shell sets up the flight's stdout / stderr ("-" = leave it to the pipe of the test)
REDIRECTS = {
    "stderr-dev-full": "2>/dev/full",
    "stdout-dev-full": ">/dev/full",
    "both-dev-full": ">/dev/full 2>/dev/full",
    "stderr-closed": "2>&-",
    "stdout-closed": ">&-",
    "both-closed": ">&- 2>&-",
    "all-closed": "<&- >&- 2>&-",
    "stderr-dev-full-quiet": "2>/dev/full",
}


def _cmd(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "tracker.cli", "run", str(K), "--out", str(out), "--set",
            *SHORT, *extra]  # fmt: skip


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "TQDM_DISABLE"}
    return dict(env, PYTHONWARNINGS="ignore")


def _assert_whole_run(out: Path) -> None:
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "completed" and s["log"]["messages"] > 100, s
    log = read_log(out / "run.mcap")
    assert not log.truncated and log.counts["/tracker"] == 31  # 6 s at 5 Hz, both ends
    assert (out / "fig5.png").stat().st_size > 0


@pytest.mark.parametrize("how", list(REDIRECTS))
def test_a_console_that_fails_does_not_end_the_flight(tmp_path, how):
    out = tmp_path / "out"
    extra = ("--quiet",) if how.endswith("quiet") else ()
    line = " ".join(f"'{a}'" for a in _cmd(out, *extra))
    p = subprocess.run(
        ["sh", "-c", f"exec {line} {REDIRECTS[how]}"],
        cwd=ROOT, env=_env(), capture_output=True, check=False, timeout=300,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    _assert_whole_run(out)


@pytest.mark.parametrize("stream", ["stderr", "stdout", "both"])
def test_a_console_pipe_whose_reader_is_gone_does_not_end_the_flight(tmp_path, stream):
    out = tmp_path / "out"
    r, w = os.pipe()
    os.close(r)  # every write to w fails with EPIPE
    try:
        p = subprocess.run(
            _cmd(out),
            cwd=ROOT,
            env=_env(),
            stdout=w if stream != "stderr" else subprocess.DEVNULL,
            stderr=w if stream != "stdout" else subprocess.DEVNULL,
            check=False,
            timeout=300,
        )
    finally:
        os.close(w)
    assert p.returncode == 0
    _assert_whole_run(out)


def test_a_reader_that_stops_after_ten_bytes_does_not_end_the_flight(tmp_path):
    """``uavtrack-sim run ... 2>&1 | head -c 10``: the reader goes mid-way."""
    out = tmp_path / "out"
    line = " ".join(f"'{a}'" for a in _cmd(out))
    p = subprocess.run(
        ["bash", "-c", f"{line} 2>&1 | head -c 10 >/dev/null; exit ${{PIPESTATUS[0]}}"],
        cwd=ROOT, env=_env(), capture_output=True, check=False, timeout=300,
    )  # fmt: skip
    assert p.returncode == 0, p.stderr
    _assert_whole_run(out)
