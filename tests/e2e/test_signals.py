"""What a cluster or a terminal sends, with real processes and real signals: SIGTERM and SIGHUP
end a run as Ctrl-C does (the log finalised, summary.json, exit 128 + N), a batch under
SIGTERM stops its workers and leaves a folder the same command resumes, and a second
``run --force`` into a folder a run holds is refused naming the holder.

The kinematic aircraft throughout: the signals are the point, not JSBSim."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.e2e.test_batch_faults import alive, cmdline, descendants, kin, rows, write
from tests.helpers.cli import assert_bad_input, cli
from tests.helpers.paths import ROOT
from tracker.log.runlog import read_log

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")
CIRCLE = ROOT / "scenarios" / "circle_kinematic.yaml"
DEADLINE_S = 120.0


def _start(*args, session: bool = False) -> subprocess.Popen:
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    return subprocess.Popen(
        [sys.executable, "-m", "tracker.cli", *map(str, args)],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=session,
    )


def _long_run(out: Path) -> subprocess.Popen:
    """A kinematic circle long enough to be flying still when the signal comes."""
    return _start("run", CIRCLE, "--out", out, "--quiet", "--set", "duration_s=20000")


def _wait_for(what, proc: subprocess.Popen):
    deadline = time.monotonic() + DEADLINE_S
    while not (got := what()):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)
    return got


def _flying(out: Path, size: int = 200_000):
    mcap = out / "run.mcap"
    return lambda: mcap.is_file() and mcap.stat().st_size >= size


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_or_sighup_ends_a_run_as_ctrl_c_does(tmp_path, sig):
    """GIVEN a flight well under way WHEN the cluster (or a closed terminal) signals it THEN
    the flight stops at once, the log is finalised and whole, summary.json says interrupted
    and names the signal, /events has the error, and the exit status is 128 + N."""
    out = tmp_path / "out"
    flight = _long_run(out)
    _wait_for(_flying(out), flight)
    flight.send_signal(sig)
    _o, err = flight.communicate(timeout=DEADLINE_S)
    assert flight.returncode == 128 + sig, (flight.returncode, err)
    assert "Traceback" not in err, err
    s = json.loads((out / "summary.json").read_text())
    name = signal.Signals(sig).name
    assert s["status"] == "interrupted" and name in s["reason"], s["reason"]
    assert 0 < s["sim_time_s"] < 20000
    log = read_log(out / "run.mcap")
    assert not log.truncated and not log.skipped
    last_t = log.counts["/tracker"] / 5.0  # f_c 5 Hz from t = 0
    assert abs(last_t - s["sim_time_s"]) <= 0.2 + 1e-9  # every sample up to the stop is kept
    assert any(level == "ERROR" and name in text for _t, level, text in log.events)
    assert (out / "fig5.png").is_file()


def test_a_batch_under_sigterm_stops_its_workers_and_the_same_command_resumes(tmp_path):
    """GIVEN a batch with two workers flying WHEN SIGTERM reaches only its main process (as
    Kubernetes or ``kill`` sends it) THEN it exits 143 saying the same command resumes, no
    worker or writer is left behind, the runs it was flying have no row, and the same
    command flies them to the end."""
    scn = write(tmp_path, kin(400, 2))
    out = tmp_path / "out"
    batch = _start("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all")
    logs = [out / "logs" / f"run_{i:05d}" / "run.mcap" for i in (0, 1)]
    _wait_for(lambda: all(p.is_file() and p.stat().st_size > 50_000 for p in logs), batch)
    tree = descendants(batch.pid)
    assert len([p for p in tree if "multiprocessing.spawn" in cmdline(p)]) == 2
    batch.send_signal(signal.SIGTERM)
    stdout, stderr = batch.communicate(timeout=60)
    assert batch.returncode == 143 and "resumes the batch" in stdout, (stdout, stderr)
    assert "Traceback" not in stderr, stderr
    deadline = time.monotonic() + 10
    while any(alive(p) for p in tree) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [cmdline(p) for p in tree if alive(p)]
    assert not (out / "results.sqlite").exists() or not rows(out)
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and "(2 run now, 0 failed" in again.out, again
    assert all(r["status"] == "completed" for r in rows(out).values())


def test_a_batch_whose_process_group_gets_sigterm_resumes_too(tmp_path):
    """Slurm signals every process of the job step: the workers leave it to the batch (no
    infrastructure row blamed on a worker the signal killed), exit 143, resumable."""
    scn = write(tmp_path, kin(400, 2))
    out = tmp_path / "out"
    batch = _start(
        "batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all", session=True
    )
    logs = [out / "logs" / f"run_{i:05d}" / "run.mcap" for i in (0, 1)]
    _wait_for(lambda: all(p.is_file() and p.stat().st_size > 50_000 for p in logs), batch)
    os.killpg(batch.pid, signal.SIGTERM)
    stdout, stderr = batch.communicate(timeout=60)
    assert batch.returncode == 143 and "resumes the batch" in stdout, (stdout, stderr)
    assert not (out / "results.sqlite").exists() or not rows(out)
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and "(2 run now, 0 failed" in again.out, again


def test_a_second_run_force_into_a_folder_a_run_holds_is_refused_naming_it(tmp_path):
    """GIVEN a run flying into DIR WHEN another ``run --force`` targets DIR THEN it is refused
    with one line naming the holder (pid, command), exit 2, and the first run's files are
    untouched: it completes as if alone."""
    out = tmp_path / "out"
    first = _start("run", CIRCLE, "--out", out, "--quiet", "--force", "--set", "duration_s=3000")
    _wait_for(_flying(out, 50_000), first)
    second = cli("run", CIRCLE, "--out", out, "--force", "--quiet", "--set", "duration_s=150")
    assert first.poll() is None, "the first run ended before the second tried"
    assert_bad_input(second, "in use", f"pid {first.pid}", "run", "--force")
    _o, err = first.communicate(timeout=DEADLINE_S)
    assert first.returncode == 0, err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "completed" and s["sim_time_s"] == pytest.approx(3000, abs=0.2)
    # the lock died with its holder: a run --force now replaces the folder's run
    again = cli("run", CIRCLE, "--out", out, "--force", "--quiet", "--set", "duration_s=150")
    assert again.rc == 0, again
    assert json.loads((out / "summary.json").read_text())["sim_time_s"] == pytest.approx(
        150, abs=0.2
    )
