"""``uavtrack-sim recover``: a real run's log cut as a killed writer leaves it, rewritten into a
finalised file that the ``mcap`` reader (and Rerun's importer) read whole, holding exactly the
messages the cut file still had, as they were."""

from __future__ import annotations

import os
import shlex
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader

from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tracker.log.scan import LogScan

CIRCLE = ROOT / "scenarios" / "circle_kinematic.yaml"
_BESIDE = Path(sys.executable).with_name("rerun")  # the venv's, when it is not on PATH
RERUN = shutil.which("rerun") or (str(_BESIDE) if _BESIDE.is_file() else None)


@pytest.fixture(scope="module")
def run_log(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "out"
    from tracker.cli.main import main

    rc = main(
        ["run", str(CIRCLE), "--out", str(out), "--quiet"]
        + ["--set", "duration_s=60", "--set", "t_settle_s=10"]
    )
    assert rc == 0
    return out / "run.mcap"


def _messages(path) -> list[tuple[str, int, bytes]]:
    """Every message through the ``mcap`` library's indexed reader: (topic, log time, data)."""
    with open(path, "rb") as f:
        r = make_reader(f)
        assert r.get_summary() is not None  # finalised: summary and footer present
        return [(ch.topic, m.log_time, m.data) for _s, ch, m in r.iter_messages()]


@pytest.mark.parametrize("keep", [0.35, 0.8])
def test_a_cut_log_recovered_is_read_whole_and_holds_the_messages_before_the_cut(
    capsys, tmp_path, run_log, keep
):
    """GIVEN the log of a real run cut at a fraction of its bytes (inside a chunk: what a
    SIGKILLed writer leaves) WHEN recovered THEN the ``mcap`` reader, which refuses the cut
    file, reads the copy whole; its messages are exactly the first ones of the original, in
    order, with their schemas, channels and metadata; nothing readable was lost."""
    data = run_log.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * keep)])
    with pytest.raises(Exception):  # noqa: B017  (the library's own error, whichever it is)
        _messages(cut)
    fixed = tmp_path / "fixed.mcap"
    res = cli_here(capsys, "recover", cut, "-o", fixed)
    assert res.rc == 0, res.err
    original, got = _messages(run_log), _messages(fixed)
    readable = sum(1 for _ in LogScan(cut).messages())
    assert len(got) == readable and 0 < len(got) < len(original)
    # each topic's messages are the first ones of the original's, in order (messages of one
    # log time on several topics may come in another order across the copy's chunks)
    for topic in {t for t, _, _ in got}:
        mine = [m for m in got if m[0] == topic]
        assert mine == [m for m in original if m[0] == topic][: len(mine)], topic
    assert [t for _, t, _ in got] == sorted(t for _, t, _ in got)
    assert f"with {len(got)} messages" in res.out and "was cut" in res.out
    with open(run_log, "rb") as a, open(fixed, "rb") as b:
        ra, rb = make_reader(a), make_reader(b)
        sa, sb = ra.get_summary(), rb.get_summary()
        assert sorted(c.topic for c in sa.channels.values()) == sorted(
            c.topic for c in sb.channels.values()
        )
        assert {s.name: s.data for s in sa.schemas.values()} == {
            s.name: s.data for s in sb.schemas.values()
        }
        assert {m.name: m.metadata for m in ra.iter_metadata()} == {
            m.name: m.metadata for m in rb.iter_metadata()
        }
    assert got[-1][1] > 0.2 * original[-1][1]  # a good part of the flight is back


def test_a_finalised_log_is_copied_whole(capsys, tmp_path, run_log):
    fixed = tmp_path / "copy.mcap"
    res = cli_here(capsys, "recover", run_log, "-o", fixed)
    assert res.rc == 0 and "was whole" in res.out, res
    assert _messages(fixed) == _messages(run_log)


@pytest.mark.skipif(RERUN is None, reason="no Rerun CLI")
def test_rerun_imports_the_recovered_log_without_error(capsys, tmp_path, run_log):
    data = run_log.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * 0.5)])
    fixed = tmp_path / "fixed.mcap"
    assert cli_here(capsys, "recover", cut, "-o", fixed).rc == 0
    env = dict(os.environ, XDG_CONFIG_HOME=str(tmp_path), XDG_DATA_HOME=str(tmp_path))
    rrd = tmp_path / "fixed.rrd"
    conv = [RERUN, "mcap", "convert", str(fixed), "-o", str(rrd)]
    conv += ["--application-id", "uavtrack", "--timeline-type", "duration"]
    done = subprocess.run(conv, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    verify = [RERUN, "rrd", "verify", str(rrd)]
    done = subprocess.run(verify, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and "without error" in done.stdout + done.stderr, done


def test_recover_refuses_bad_paths_with_one_line(capsys, tmp_path, run_log):
    not_mcap = tmp_path / "notes.txt"
    not_mcap.write_text("not a log")
    exists = tmp_path / "exists.mcap"
    exists.write_text("keep me")
    cases = [
        ((tmp_path / "nope.mcap", "-o", tmp_path / "a.mcap"), ("nope.mcap", "no such file")),
        ((not_mcap, "-o", tmp_path / "b.mcap"), ("notes.txt", "not an MCAP")),
        ((run_log, "-o", run_log), ("the log itself",)),
        ((run_log, "-o", exists), ("exists.mcap", "--force")),
        ((run_log, "-o", tmp_path / "no" / "c.mcap"), ("no folder",)),
    ]
    for args, names in cases:
        assert_bad_input(cli_here(capsys, "recover", *args), *names)
    assert exists.read_text() == "keep me"
    assert not (tmp_path / "b.mcap").exists() and not (tmp_path / ".b.mcap.tmp").exists()
    forced = cli_here(capsys, "recover", run_log, "-o", exists, "--force")
    assert forced.rc == 0, forced.err  # --force: the same target replaced by the copy
    assert _messages(exists) == _messages(run_log)


def test_a_flight_whose_writer_is_killed_names_the_command_that_recovers_its_log(tmp_path):
    """GIVEN a flight WHEN its MCAP writer is SIGKILLed THEN its one error line says the log
    was cut and gives the ``recover`` command, and that command, run as given, writes a
    finalised file holding the flight up to the kill."""
    from tests.e2e.test_batch_faults import cmdline, descendants
    from tests.e2e.test_signals import _flying, _long_run, _wait_for

    out = tmp_path / "out"
    flight = _long_run(out)
    _wait_for(_flying(out, 300_000), flight)
    sink = next(p for p in descendants(flight.pid) if "tracker.log.sink" in cmdline(p))
    os.kill(sink, signal.SIGKILL)
    _o, err = flight.communicate(timeout=120)
    assert flight.returncode == 1, err
    line = err.strip().splitlines()[-1]
    assert "not finalised" in line and "uavtrack-sim recover" in line, line
    command = line.split("`")[1].replace("FIXED.mcap", str(tmp_path / "fixed.mcap"))
    done = subprocess.run(
        [sys.executable, "-m", "tracker.cli", *shlex.split(command)[1:]],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0 and "was cut" in done.stdout, done
    got = _messages(tmp_path / "fixed.mcap")
    assert sum(topic == "/tracker" for topic, _t, _d in got) > 100
