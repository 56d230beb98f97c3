"""Faults of a batch with real processes and real signals: two
batches into one folder, a worker SIGKILLed mid-run, the batch itself SIGKILLed or Ctrl-C'd.
Process trees are read from /proc (Linux). Also: a run's own log folder that cannot be made,
a resume through another spelling of the scenario's path, a full disk (a tmpfs).

Over 300 lines: the batch's faults share the process and folder helpers above."""

from __future__ import annotations

import copy
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from tests.helpers.cli import Result, assert_bad_input, cli
from tests.helpers.paths import ROOT
from tracker.batch.results import INFRA, Results

pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs Linux /proc")


def kin(duration_s: float, runs: int) -> dict:
    """The kinematic circle with a dispersed initial error: cheap, several seconds per run."""
    return {
        "name": "faults",
        "aircraft": "kinematic",
        "duration_s": duration_s,
        "seed": 11,
        "t_settle_s": duration_s / 2,
        "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
        "trajectory": {
            "segments": [{"duration_s": duration_s, "v_r_mps": 25.0, "omega_r_radps": 0.05}]
        },
        "tracker": {"gains": "auto"},
        "montecarlo": {
            "runs": runs,
            "initial_error": {"x_e_m": {"dist": "normal", "mean": 20, "std": 5}},
        },
    }


def write(tmp_path, raw) -> Path:
    p = tmp_path / "scn.yaml"
    p.write_text(yaml.safe_dump(copy.deepcopy(raw)))
    return p


def start(*args, **kw) -> subprocess.Popen:
    """``uavtrack-sim ARGS`` in its own session (a terminal's process group of its own)."""
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    return subprocess.Popen(
        [sys.executable, "-m", "tracker.cli", *map(str, args)],
        cwd=ROOT,
        env=env,
        start_new_session=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        **kw,
    )


# ---- /proc -----------------------------------------------------------------------------


def stat(pid: int) -> tuple[str, int] | None:
    """(state, ppid) of ``pid``, None when it is gone."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except (FileNotFoundError, ProcessLookupError):
        return None
    fields = text[text.rindex(")") + 2 :].split()
    return fields[0], int(fields[1])


def alive(pid: int) -> bool:
    s = stat(pid)
    return s is not None and s[0] not in ("Z", "X")


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def descendants(pid: int) -> set[int]:
    kids: dict[int, list[int]] = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit() and (s := stat(int(d.name))) is not None:
            kids.setdefault(s[1], []).append(int(d.name))
    out, todo = set(), [pid]
    while todo:
        for k in kids.get(todo.pop(), []):
            if k not in out:
                out.add(k)
                todo.append(k)
    return out


def wait_for(what, timeout_s: float = 120.0, proc: subprocess.Popen | None = None):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if got := what():
            return got
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"the batch ended first: {proc.communicate()}")
        time.sleep(0.05)
    raise AssertionError("timed out")


def sink_of(batch_pid: int, run: int) -> int | None:
    """The pid of the MCAP writer of ``run`` below the batch (its parent is the worker)."""
    tag = f"run_{run:05d}"
    for p in descendants(batch_pid):
        c = cmdline(p)
        if "tracker.log.sink" in c and tag in c:
            return p
    return None


def workers_of(batch_pid: int) -> list[int]:
    return [p for p in descendants(batch_pid) if "multiprocessing.spawn" in cmdline(p)]


def rows(out: Path) -> dict[int, dict]:
    return {r["idx"]: r for r in Results.open_read_only(out / "results.sqlite").rows()}


# ---- the tests -------------------------------------------------------------------------


def test_a_second_batch_into_the_same_folder_is_refused_naming_the_first(tmp_path):
    scn = write(tmp_path, kin(600, 6))  # long enough to be running still on a busy machine
    out = tmp_path / "out"
    first = start("batch", scn, "--jobs", "1", "--out", out, "--quiet", "--logs", "none")
    wait_for(lambda: (out / ".lock").is_file() and (out / ".lock").read_text(), proc=first)
    others = [  # both at once, while the first flies
        start("batch", scn, "--jobs", "1", "--out", out, "--quiet"),
        start("compare", scn, "--laws", "low2010", "--out", out, "--quiet"),
    ]
    done = [Result(p.wait(120), *p.communicate()) for p in others]
    assert first.poll() is None, "the first batch ended before the others tried"
    assert_bad_input(done[0], "in use", f"pid {first.pid}", "batch", "since")
    assert_bad_input(done[1], "in use", f"pid {first.pid}")
    assert first.wait(300) == 0, first.communicate()
    got = rows(out)
    assert sorted(got) == [0, 1, 2, 3, 4, 5]
    assert all(r["status"] == "completed" and r["failure"] is None for r in got.values())
    again = cli("batch", scn, "--jobs", "1", "--out", out, "--quiet")
    assert again.rc == 0 and "(0 run now, 0 failed" in again.out, again


def test_a_killed_worker_is_blamed_on_its_own_run_and_the_resume_flies_it_again(tmp_path):
    scn = write(tmp_path, kin(300, 4))
    out = tmp_path / "out"
    batch = start("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all")
    sink = wait_for(lambda: sink_of(batch.pid, 2), proc=batch)
    worker = stat(sink)[1]
    assert worker in workers_of(batch.pid)  # the sink's parent is one of the batch's workers
    os.kill(worker, signal.SIGKILL)
    assert batch.wait(300) == 0, batch.communicate()
    got = rows(out)
    assert sorted(got) == [0, 1, 2, 3]
    assert got[2]["status"] == "failed" and got[2]["failure"] == INFRA
    assert f"worker process {worker} died" in got[2]["reason"] and "SIGKILL" in got[2]["reason"]
    assert "run 2" in got[2]["reason"]
    assert all(got[i]["status"] == "completed" for i in (0, 1, 3))  # no innocent blamed
    report = cli("report", out, "--json", "--no-plots")
    assert report.rc == 0 and '"infrastructure_failures": 1' in report.out
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all")
    assert again.rc == 0 and "(1 run now, 0 failed" in again.out, again
    after = rows(out)
    assert all(r["status"] == "completed" for r in after.values()) and len(after) == 4
    assert all(after[i]["finished_at"] == got[i]["finished_at"] for i in (0, 1, 3))


def test_a_killed_log_writer_is_an_infrastructure_failure_the_resume_flies_again(tmp_path):
    scn = write(tmp_path, kin(300, 2))
    out = tmp_path / "out"
    batch = start("batch", scn, "--jobs", "1", "--out", out, "--quiet", "--logs", "all")
    sink = wait_for(lambda: sink_of(batch.pid, 1), proc=batch)
    time.sleep(0.5)
    os.kill(sink, signal.SIGKILL)
    assert batch.wait(300) == 0, batch.communicate()
    got = rows(out)
    assert got[0]["status"] == "completed" and got[0]["failure"] is None
    assert got[1]["status"] != "completed" and got[1]["failure"] == INFRA, got[1]
    again = cli("batch", scn, "--jobs", "1", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and "(1 run now, 0 failed" in again.out, again


def test_a_sigkilled_batch_leaves_no_process_behind_and_resumes(tmp_path):
    scn = write(tmp_path, kin(400, 2))
    out = tmp_path / "out"
    batch = start("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all")
    wait_for(lambda: sink_of(batch.pid, 0) and sink_of(batch.pid, 1), proc=batch)
    tree = descendants(batch.pid)  # 2 workers, their MCAP writers, the resource tracker
    assert len(workers_of(batch.pid)) == 2 and len(tree) >= 4, [cmdline(p) for p in tree]
    os.kill(batch.pid, signal.SIGKILL)  # the main process only, as the OOM killer would
    batch.wait()
    deadline = time.monotonic() + 10
    while any(alive(p) for p in tree) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [cmdline(p) for p in tree if alive(p)]
    # the lock died with its holder: the resume is not blocked and flies both runs
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and "2/2 runs" in again.out, again
    assert all(r["status"] == "completed" for r in rows(out).values())


def test_ctrl_c_stops_the_workers_and_the_resume_completes(tmp_path):
    scn = write(tmp_path, kin(2400, 2))  # long enough to be flying still on a quiet machine
    out = tmp_path / "out"
    batch = start("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "all")
    wait_for(lambda: sink_of(batch.pid, 0) and sink_of(batch.pid, 1), proc=batch)
    logs = [out / "logs" / f"run_{i:05d}" / "run.mcap" for i in (0, 1)]
    wait_for(lambda: all(p.is_file() and p.stat().st_size for p in logs), proc=batch)
    time.sleep(1.0)  # both flying, their MCAP writers past their start-up
    tree = descendants(batch.pid)
    os.killpg(batch.pid, signal.SIGINT)  # what a terminal sends to its foreground group
    stdout, stderr = batch.communicate(timeout=60)
    assert batch.returncode == 130 and "resumes the batch" in stdout, (stdout, stderr)
    assert "Traceback" not in stderr, stderr
    deadline = time.monotonic() + 10
    while any(alive(p) for p in tree) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [cmdline(p) for p in tree if alive(p)]
    assert not (out / "results.sqlite").exists() or not rows(out)  # an interrupted run: no row
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and "(2 run now, 0 failed" in again.out, again


SCHEDULER = """
import time
from distributed import LocalCluster
if __name__ == "__main__":
    c = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                     dashboard_address=None)
    print(c.scheduler_address, flush=True)
    time.sleep(600)
"""


def test_a_lost_scheduler_is_an_infrastructure_failure_the_resume_flies_again(tmp_path):
    script = tmp_path / "cluster.py"
    script.write_text(SCHEDULER)
    cluster = subprocess.Popen(
        [sys.executable, str(script)], stdout=subprocess.PIPE, text=True, start_new_session=True
    )
    try:
        address = cluster.stdout.readline().strip()
        assert address.startswith("tcp://"), address
        scn = write(tmp_path, kin(400, 2))
        out = tmp_path / "out"
        batch = start("batch", scn, "--scheduler", address, "--out", out, "--quiet")
        wait_for(lambda: (out / ".lock").is_file() and (out / ".lock").read_text(), proc=batch)
        time.sleep(1.0)
    finally:
        os.killpg(cluster.pid, signal.SIGKILL)
        cluster.wait()
    stdout, stderr = batch.communicate(timeout=180)
    assert batch.returncode == 0 and "Traceback" not in stderr, (stdout, stderr)
    got = rows(out)
    assert sorted(got) == [0, 1]
    lost = [i for i, r in got.items() if r["failure"] == INFRA]
    assert lost and all(got[i]["status"] == "completed" for i in got if i not in lost)
    assert all(got[i]["reason"].startswith("dask: ") for i in lost)
    again = cli("batch", scn, "--jobs", "2", "--out", out, "--quiet", "--logs", "none")
    assert again.rc == 0 and f"({len(lost)} run now, 0 failed" in again.out, again


def test_a_run_whose_log_folder_cannot_be_made_is_infrastructure_and_resumes(tmp_path):
    """DIR/logs/run_00001 a file: that run's own folder cannot be made, which is the batch's
    machinery, not the flight: an infrastructure row, flown again by the resume."""
    scn = write(tmp_path, kin(6, 2))
    out = tmp_path / "out"
    (out / "logs").mkdir(parents=True)
    (out / "logs" / "run_00001").write_text("in the way")
    res = cli("batch", scn, "--jobs", "1", "--out", out, "--quiet", "--logs", "all")
    assert res.rc == 0 and "1 of them infrastructure" in res.out, res
    got = rows(out)
    assert got[0]["status"] == "completed" and got[0]["failure"] is None
    assert got[1]["status"] == "failed" and got[1]["failure"] == INFRA, got[1]
    assert "run_00001" in got[1]["reason"]
    (out / "logs" / "run_00001").unlink()
    again = cli("batch", scn, "--jobs", "1", "--out", out, "--quiet", "--logs", "all")
    assert again.rc == 0 and "(1 run now, 0 failed" in again.out, again


def test_a_resume_compares_the_scenario_not_how_its_path_is_spelled(tmp_path):
    rel = tmp_path / "rel"
    rel.mkdir()
    write(rel, kin(6, 3))
    (tmp_path / "copy.yaml").write_bytes((rel / "scn.yaml").read_bytes())
    first = cli("batch", "scn.yaml", "--runs", "1", "--jobs", "1", "--out", "b", cwd=rel)
    assert first.rc == 0, first
    for i, (scn, out, cwd) in enumerate(
        [("rel/scn.yaml", "rel/b", tmp_path), (tmp_path / "copy.yaml", rel / "b", None)]
    ):
        res = cli("batch", scn, "--runs", i + 2, "--jobs", "1", "--out", out, cwd=cwd)
        assert res.rc == 0 and "(1 run now, 0 failed" in res.out, res
    other = cli("batch", rel / "scn.yaml", "--out", rel / "b", "--set", "duration_s=7")
    assert_bad_input(other, "scenario_sha256", "another --out")
    assert sorted(rows(rel / "b")) == [0, 1, 2]


def _can_mount() -> bool:
    probe = ["unshare", "-m", "sh", "-c", "mount -t tmpfs tmpfs /mnt"]
    try:
        return subprocess.run(probe, capture_output=True).returncode == 0
    except OSError:
        return False


@pytest.mark.skipif(not _can_mount(), reason="needs unshare -m and mount (root)")
def test_a_full_disk_is_one_line_and_exit_1_and_the_same_command_resumes(tmp_path):
    """A 150 kB tmpfs in a private mount namespace: results.sqlite cannot be written; the
    batch says so in one line (no sqlite traceback), exits 1, and once space is freed the same
    command completes the batch."""
    scn = write(tmp_path, kin(6, 3))
    mnt = tmp_path / "mnt"
    mnt.mkdir()
    cmd = f"{sys.executable} -m tracker.cli batch {scn} --jobs 1 --out {mnt}/b --quiet"
    script = (
        f"mount -t tmpfs -o size=150k tmpfs {mnt} || exit 99; cd {ROOT}; "
        f"{cmd} --logs all >{tmp_path}/o1 2>{tmp_path}/e1; echo $? >{tmp_path}/rc1; "
        f"rm -rf {mnt}/b/logs; "
        f"{cmd} --logs none >{tmp_path}/o2 2>{tmp_path}/e2; echo $? >{tmp_path}/rc2; "
        f"cp {mnt}/b/results.sqlite {tmp_path}/results.sqlite"
    )
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    done = subprocess.run(["unshare", "-m", "sh", "-c", script], env=env, timeout=600)
    assert done.returncode == 0
    err = (tmp_path / "e1").read_text()
    assert (tmp_path / "rc1").read_text().strip() == "1", err
    last = err.strip().splitlines()[-1]
    assert last.startswith("uavtrack-sim: error: ") and "could not be written" in last, err
    assert "resumes" in last and "OperationalError" not in err, err
    assert (tmp_path / "rc2").read_text().strip() == "0", (tmp_path / "e2").read_text()
    assert "3/3 runs" in (tmp_path / "o2").read_text()
    got = Results.open_read_only(tmp_path / "results.sqlite").rows()
    assert [r["status"] for r in got] == ["completed"] * 3
