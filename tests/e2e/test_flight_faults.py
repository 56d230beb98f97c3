"""Faults of a flight's machinery and its output folder.

Real processes throughout: the flight is ``uavtrack-sim run`` in its own interpreter, the MCAP
writer is its real ``tracker.log.sink`` child, found by pid in /proc and killed there; the
folder is really removed mid-flight. As root (CI) ``chmod`` does not stop a write, so the
"folder turns unwritable" fault is proved by removing the folder (which stops every later
write as root too), and ``chmod`` is tried on a flight without root's privileges: run
directly when the tests are not root, else in a user namespace (``unshare -U``: the same files,
no capabilities, so permission bits hold); skipped only where neither is possible.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers.cli import (
    EXIT_FLIGHT,
    UNPRIVILEGED,
    Result,
    assert_bad_input,
    cli_here,
    needs_unprivileged,
)
from tests.helpers.paths import ROOT
from tracker.log.runlog import read_log

pytestmark = pytest.mark.jsbsim
FIG5 = ROOT / "scenarios" / "low2010_fig5.yaml"
LONG = ("--quiet", "--set", "duration_s=5000")
SHORT = ("--quiet", "--set", "duration_s=5", "--set", "t_settle_s=0")
DEADLINE_S = 120.0


def _start(out: Path, *extra: str, prefix: tuple[str, ...] = (), long=LONG) -> subprocess.Popen:
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    cmd = [sys.executable, "-m", "tracker.cli", "run", str(FIG5), "--out", str(out), *long]
    return subprocess.Popen(
        [*prefix, *cmd, *extra],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def _children(pid: int) -> list[int]:
    try:
        return [int(p) for p in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _sink_pid(flight: subprocess.Popen) -> int | None:
    for pid in _children(flight.pid):
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"tracker.log.sink" in cmd:
            return pid
    return None


def _wait_for_log(flight: subprocess.Popen, mcap: Path, size: int) -> None:
    """Until the flight's log holds ``size`` bytes (so it is well into the flight)."""
    t0 = time.monotonic()
    while not mcap.exists() or mcap.stat().st_size < size:
        assert flight.poll() is None, flight.communicate()
        assert time.monotonic() - t0 < DEADLINE_S
        time.sleep(0.1)


def _one_error_line(err: str, *names: str) -> str:
    assert "Traceback" not in err, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert lines[0].startswith("uavtrack-sim: error: "), lines
    for name in names:
        assert name in lines[0], (name, lines[0])
    return lines[0]


def test_a_killed_writer_ends_the_flight_as_an_error_with_a_summary(tmp_path):
    out = tmp_path / "out"
    flight = _start(out)
    _wait_for_log(flight, out / "run.mcap", 300_000)
    sink = _sink_pid(flight)
    assert sink is not None
    os.kill(sink, signal.SIGKILL)
    _o, err = flight.communicate(timeout=DEADLINE_S)
    assert flight.returncode == EXIT_FLIGHT, err
    _one_error_line(err, "MCAP writer", "killed by signal 9", "not written", "run.mcap")
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "error" and "MCAP writer process died" in s["reason"]
    assert 0 < s["sim_time_s"] < 5000
    assert (out / "fig5.png").is_file()  # the folder is fine: the figure is still drawn
    cut = read_log(out / "run.mcap")  # the log up to the kill replays (it is not finalised)
    assert cut.truncated and cut.counts["/tracker"] > 100


@pytest.mark.parametrize("how", ["removed", "replaced-by-a-file"])
def test_an_output_folder_gone_mid_flight_ends_it_with_one_line(tmp_path, how):
    """Root or not, a removed folder takes no file: the flight stops at its next flush, says
    on one line what it could not write and exits 1."""
    import shutil

    out = tmp_path / "out"
    flight = _start(out)
    _wait_for_log(flight, out / "run.mcap", 200_000)
    shutil.rmtree(out)
    if how == "replaced-by-a-file":
        out.write_text("not a folder any more")
    _o, err = flight.communicate(timeout=DEADLINE_S)
    assert flight.returncode == EXIT_FLIGHT, err
    line = _one_error_line(err, "output folder", "during the flight", "summary.json", "fig5.png")
    assert ("removed" if how == "removed" else "replaced by a file") in line
    assert out.exists() == (how != "removed")  # nothing was made again where it was


@needs_unprivileged
def test_an_output_folder_made_unwritable_mid_flight_records_the_error_on_events(tmp_path):
    out = tmp_path / "out"
    flight = _start(out, prefix=UNPRIVILEGED or ())
    _wait_for_log(flight, out / "run.mcap", 200_000)
    out.chmod(0o555)
    try:
        _o, err = flight.communicate(timeout=DEADLINE_S)
    finally:
        out.chmod(0o755)
    assert flight.returncode == EXIT_FLIGHT, err
    _one_error_line(err, "made unwritable", "summary.json")
    assert not (out / "summary.json").exists()
    log = read_log(out / "run.mcap")  # the writer held its file open: the error is on /events
    assert any(level == "ERROR" and "unwritable" in text for _t, level, text in log.events)


def test_the_writer_prints_no_broken_pipe_when_its_flight_dies(tmp_path):
    """The flight is killed the moment its writer exists, before the writer says READY on
    the pipe nobody reads any more: the writer's stderr (the flight's, inherited) stays clean
    and it still finalises its file."""
    out = tmp_path / "out"
    flight = _start(out)
    t0, sink = time.monotonic(), None
    while sink is None:
        assert flight.poll() is None and time.monotonic() - t0 < DEADLINE_S
        sink = _sink_pid(flight)
        time.sleep(0.002)
    flight.kill()
    _o, err = flight.communicate(timeout=DEADLINE_S)  # EOF once the writer has exited too
    assert "BrokenPipe" not in err and "Traceback" not in err, err
    t0 = time.monotonic()
    while Path(f"/proc/{sink}").exists() and time.monotonic() - t0 < 30:
        time.sleep(0.1)
    data = (out / "run.mcap").read_bytes()
    assert data.startswith(b"\x89MCAP0\r\n") and data.endswith(b"\x89MCAP0\r\n")  # finalised


def test_sigint_still_finalises_and_exits_130(tmp_path):
    out = tmp_path / "out"
    flight = _start(out)
    _wait_for_log(flight, out / "run.mcap", 200_000)
    flight.send_signal(signal.SIGINT)
    _o, err = flight.communicate(timeout=DEADLINE_S)
    assert flight.returncode == 130, err
    assert "Traceback" not in err
    assert json.loads((out / "summary.json").read_text())["status"] == "interrupted"
    log = read_log(out / "run.mcap")
    assert not log.truncated and not log.skipped


# --- --out: checked before the flight is built; --force replaces only a run's files ---------


def _out_cases(tmp: Path) -> dict[str, tuple[Path | str, tuple[str, ...], tuple[str, ...]]]:
    """Case id -> (--out, extra args, names the one line must hold)."""
    (tmp / "afile").write_text("x")
    busy = tmp / "busy"
    busy.mkdir()
    (busy / "notes.txt").write_text("mine")
    prev = tmp / "prev_plus"
    prev.mkdir()
    for name in ("run.mcap", "summary.json", "thesis.tex"):
        (prev / name).write_text("x")
    sub = tmp / "with_subfolder"
    (sub / "run.mcap").mkdir(parents=True)  # a folder named like a run file is not one
    return {
        "out-empty": ("", (), ("--out", "empty")),
        "out-is-a-device": ("/dev/null", (), ("--out", "/dev/null", "not a folder")),
        "out-below-a-device": ("/dev/null/run", (), ("--out", "/dev/null")),
        "out-is-a-file": (tmp / "afile", (), ("--out", "afile", "not a folder")),
        "out-below-a-file": (tmp / "afile" / "run", (), ("--out", "is a file")),
        "out-deep-below-a-file": (tmp / "afile" / "a" / "b", (), ("--out", "is a file")),
        "not-empty-without-force": (busy, (), ("--out", "busy", "--force")),
        "force-with-a-foreign-file": (busy, ("--force",), ("--out", "notes.txt", "--force")),
        "force-with-run-files-and-more": (prev, ("--force",), ("thesis.tex",)),
        "force-with-a-folder-named-run-mcap": (sub, ("--force",), ("run.mcap",)),
    }


OUT_CASES = [
    "out-empty",
    "out-is-a-device",
    "out-below-a-device",
    "out-is-a-file",
    "out-below-a-file",
    "out-deep-below-a-file",
    "not-empty-without-force",
    "force-with-a-foreign-file",
    "force-with-run-files-and-more",
    "force-with-a-folder-named-run-mcap",
]


@pytest.mark.parametrize("case", OUT_CASES)
def test_a_bad_out_exits_2_with_one_line_and_touches_nothing(capsys, tmp_path, case):
    out, extra, names = _out_cases(tmp_path)[case]
    before = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*"))
    res = cli_here(capsys, "run", FIG5, "--out", out, *SHORT, *extra)
    assert_bad_input(res, *names)
    assert sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*")) == before


@needs_unprivileged
@pytest.mark.parametrize("below", ["run", "a/b/run"])
def test_an_out_below_an_unwritable_folder_exits_2(tmp_path, below):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    flight = _start(ro / below, prefix=UNPRIVILEGED or (), long=SHORT)
    _o, err = flight.communicate(timeout=DEADLINE_S)
    res = Result(flight.returncode, _o, err)
    assert_bad_input(res, "--out", "not writable", nothing_at=ro)


def test_force_on_a_home_folder_deletes_nothing(capsys, tmp_path, monkeypatch):
    """``--out ~ --force`` (review H1): refused with one line, every file still there."""
    home = tmp_path / "home"
    (home / ".ssh").mkdir(parents=True)
    (home / ".ssh" / "id_ed25519").write_text("key")
    (home / "summary.json").write_text("a file of the user's, named like a run's")
    monkeypatch.setenv("HOME", str(home))
    res = cli_here(capsys, "run", FIG5, "--out", os.path.expanduser("~"), *SHORT, "--force")
    assert_bad_input(res, "--force", ".ssh")
    assert (home / ".ssh" / "id_ed25519").read_text() == "key"
    assert (home / "summary.json").read_text().startswith("a file of the user's")


def test_force_replaces_a_previous_run_and_keeps_nothing_stale(capsys, tmp_path):
    out = tmp_path / "out"
    assert cli_here(capsys, "run", FIG5, "--out", out, *SHORT).rc == 0
    (out / "run.rrd").write_text("a replay of the previous run")
    first = json.loads((out / "summary.json").read_text())["wall_time_s"]
    res = cli_here(capsys, "run", FIG5, "--out", out, *SHORT, "--force")
    assert res.rc == 0, res.err
    assert sorted(p.name for p in out.iterdir()) == ["fig5.png", "run.mcap", "summary.json"]
    assert json.loads((out / "summary.json").read_text())["wall_time_s"] != first
