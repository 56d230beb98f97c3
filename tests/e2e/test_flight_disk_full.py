"""A flight on a full disk: a tiny tmpfs in a private mount namespace
(``unshare -m``, as root), so the real MCAP writer, summary.json and the real fig5 process
meet ENOSPC at whatever point the size allows. Whatever was not written is named in ONE
stderr line, the exit status is 1, no process prints a traceback, and no empty or half file
(summary.json, fig5.png) is left behind.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.helpers.paths import ROOT

K = ROOT / "scenarios" / "circle_kinematic.yaml"
SHORT = ("duration_s=6", "t_settle_s=2", "trajectory.segments.0.duration_s=6")
OUTPUTS = ("run.mcap", "summary.json", "fig5.png")


def _can_mount() -> bool:
    if os.geteuid() != 0:
        return False
    try:
        cmd = ["unshare", "-m", "sh", "-c", "mount -t tmpfs -o size=8k tmpfs /mnt"]
        return subprocess.run(cmd, capture_output=True, check=False).returncode == 0
    except OSError:
        return False


pytestmark = pytest.mark.skipif(
    not _can_mount(), reason="needs root and a private mount namespace (unshare -m) for tmpfs"
)


def _fly_on_tmpfs(tmp_path, size: str, *extra: str) -> tuple[subprocess.CompletedProcess, dict]:
    """Fly onto a tmpfs of ``size`` mounted at tmp_path/disk; the sizes of what it left."""
    disk = tmp_path / "disk"
    disk.mkdir()
    run = [sys.executable, "-m", "tracker.cli", "run", str(K), "--out", f"{disk}/r", "--set",
           *SHORT, *extra]  # fmt: skip
    quoted = " ".join(f"'{a}'" for a in run)
    # the sizes are read inside the namespace: the tmpfs is gone with it
    script = (
        f"mount -t tmpfs -o size={size} tmpfs '{disk}' && {quoted}; rc=$?; "
        f"for f in '{disk}'/r/* '{disk}'/r/.[!.]*; do [ -e \"$f\" ] && "
        f'echo "FILE $(basename "$f") $(stat -c %s "$f")" >&2; done; exit $rc'
    )
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    p = subprocess.run(["unshare", "-m", "sh", "-c", script], cwd=ROOT, env=env,
                       capture_output=True, text=True, check=False, timeout=300)  # fmt: skip
    files = {}
    for line in p.stderr.splitlines():
        if line.startswith("FILE "):
            _, name, n = line.split()
            files[name] = int(n)
    return p, files


@pytest.mark.parametrize("size", ["16k", "40k", "80k", "120k"])
@pytest.mark.parametrize("quiet", [True, False], ids=["quiet", "loud"])
def test_a_full_disk_is_one_line_exit_1_and_no_empty_file(tmp_path, size, quiet):
    p, files = _fly_on_tmpfs(tmp_path, size, *(("--quiet",) if quiet else ()))
    lines = [  # the design's warnings come before the flight, on lines of their own
        x
        for x in p.stderr.splitlines()
        if x.strip() and not x.startswith(("FILE ", "uavtrack-sim: warning: "))
    ]
    assert p.returncode == 1, p.stderr
    assert "Traceback" not in p.stderr and len(lines) == 1, p.stderr
    assert lines[0].startswith("uavtrack-sim: error: ") and "not written" in lines[0]
    assert "No space left on device" in lines[0]
    assert set(files) <= set(OUTPUTS), files  # no temporary file left over
    for name in ("summary.json", "fig5.png"):
        assert files.get(name, 1) > 0, files  # whole or absent, never empty
        if name not in files:
            assert name in lines[0]
    if size == "120k":  # the log and the summary fit, the figure does not
        assert "fig5.png" in lines[0]


def test_the_same_flight_on_a_roomy_tmpfs_writes_everything(tmp_path):
    """The control: the tmpfs itself is no fault."""
    p, files = _fly_on_tmpfs(tmp_path, "8m", "--quiet")
    assert p.returncode == 0, p.stderr
    assert set(files) == set(OUTPUTS) and min(files.values()) > 0, files
