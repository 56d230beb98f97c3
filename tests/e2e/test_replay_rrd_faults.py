"""``replay --rrd`` onto a file it cannot write, or onto a log.

The real CLI in its own interpreter (Rerun's own logging is what it would add to stderr):
a file that cannot be created is bad input (exit 2, one line naming --rrd and the reason), a
device that refuses the bytes (/dev/full) fails mid-write (exit 1, one line), and an --rrd that
is one of the logs under another name (a hard link, a symlink) is refused, the log untouched.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.helpers.cli import EXIT_BAD_INPUT, EXIT_FLIGHT, cli
from tests.helpers.paths import ROOT

K = ROOT / "scenarios" / "circle_kinematic.yaml"
SHORT = ("duration_s=6", "t_settle_s=2", "trajectory.segments.0.duration_s=6")


@pytest.fixture(scope="module")
def log(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("rrd") / "flight"
    res = cli("run", K, "--out", out, "--quiet", "--set", *SHORT)
    assert res.rc == 0, res.err
    return out / "run.mcap"


def _one_line(res, rc: int, *words: str) -> None:
    assert res.rc == rc, res.err
    lines = [x for x in res.err.splitlines() if x.strip()]
    assert len(lines) == 1 and "Traceback" not in res.err, res.err
    assert lines[0].startswith("uavtrack-sim: error: --rrd"), lines
    for w in words:
        assert w in lines[0], lines


def test_a_full_device_is_one_line_exit_1(log):
    _one_line(cli("replay", log, "--rrd", "/dev/full"), EXIT_FLIGHT, "No space left on device")


@pytest.mark.skipif(not Path("/sys").is_dir(), reason="no /sys")
def test_a_file_that_cannot_be_created_is_one_line_exit_2(log):
    res = cli("replay", log, "--rrd", "/sys/x.rrd")
    _one_line(res, EXIT_BAD_INPUT, "/sys/x.rrd", "cannot create")


@pytest.mark.parametrize("how", ["hard-link", "symlink", "relative-symlink"])
def test_an_rrd_that_is_the_log_under_another_name_is_refused(tmp_path, log, how):
    before = log.read_bytes()
    other = tmp_path / "other.rrd"
    if how == "hard-link":
        os.link(log, other)
    elif how == "symlink":
        other.symlink_to(log)
    else:
        other.symlink_to(os.path.relpath(log, tmp_path))
    res = cli("replay", log, "--rrd", other)
    _one_line(res, EXIT_BAD_INPUT, str(other), "same file")
    assert log.read_bytes() == before


def test_an_rrd_that_is_the_log_of_a_run_folder_is_refused(tmp_path, log):
    other = tmp_path / "other.rrd"
    os.link(log, other)
    _one_line(cli("replay", log.parent, "--rrd", other), EXIT_BAD_INPUT, "same file")


def test_a_good_rrd_still_replays(tmp_path, log):
    res = cli("replay", log, "--rrd", tmp_path / "ok.rrd")
    assert res.rc == 0 and not res.err.strip(), res.err
    assert (tmp_path / "ok.rrd").stat().st_size > 0
