"""The Python API as a user scripts it: the snippet of the API's documentation, run as
written (shorter flights); every topic of a flight the same in memory, read back from its
folder and as ``uavtrack-sim replay``'s reader reads it; a batch's DataFrame one row per run
of results.sqlite, and the CLI resuming the batch the API made."""

from __future__ import annotations

import json
import math
import os
import sqlite3
import sys

import numpy as np
import pytest

import tracker
from tests.helpers.paths import ROOT
from tracker.cli.main import main

pytestmark = pytest.mark.jsbsim
SHORT = {"duration_s": 20, "t_settle_s": 10}  # the snippet's 120 s, cut for the suite


@pytest.fixture
def in_a_project(tmp_path, monkeypatch):
    """A working folder where ``scenarios/`` is the shipped scenarios, as in the repository."""
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


def _same_metrics(m1: dict, m2: dict) -> bool:
    nan = lambda v: isinstance(v, float) and math.isnan(v)  # noqa: E731
    return m1.keys() == m2.keys() and all(m1[k] == m2[k] or nan(m1[k]) and nan(m2[k]) for k in m1)


def test_the_snippet_of_the_api_runs_as_written(in_a_project):
    scn = tracker.load_scenario("scenarios/low2010_auto.yaml", {**SHORT, "tracker.law": "npfg"})
    mine = tracker.load_scenario(
        {
            "name": "mine",
            "aircraft": "kinematic",
            "duration_s": 20,
            "t_settle_s": 10,
            "initial": {"tracking_error": {"x_e_m": 20.0}},
            "trajectory": {"segments": [{"duration_s": 20, "v_r_mps": 25.0}]},
        }
    )
    assert mine.name == "mine" and mine.aircraft == "kinematic"
    flight = tracker.fly(scn, seed=3)
    assert not list(in_a_project.glob("runs"))  # in memory: no file written
    assert flight.tracking in ("converged", "late", "not_converged", "lost")
    assert flight.summary.law["name"] == "npfg" and flight.summary.seed == 3
    assert flight.topics == (
        "/tracker",
        "/aircraft/state",
        "/aircraft/pose",
        "/reference/pose",
        "/tf",
        "/events",
        "/navigation",
        "/reference/path",
    )
    state = flight.topic("/aircraft/state")
    assert next(iter(state)) == "t_s" and np.all(np.diff(state["t_s"]) > 0)
    assert np.nanmax(np.abs(state["phi_rad"])) > 0.05  # the bank the turn needs, flown
    nav = flight.to_pandas("/navigation")
    assert list(nav.columns) == list(flight.topic("/navigation")) and len(nav) == 101

    flight = tracker.fly(scn, out="runs/x")
    assert {p.name for p in (in_a_project / "runs" / "x").iterdir()} == {
        "run.mcap",
        "summary.json",
        "fig5.png",
    }
    summary = json.loads((in_a_project / "runs" / "x" / "summary.json").read_text())
    assert _same_metrics(flight.metrics, summary["metrics"])
    assert flight.metrics["rms_pos_err_m"] == summary["metrics"]["rms_pos_err_m"]
    again = tracker.read_log("runs/x")
    assert again.topics == flight.topics and _same_metrics(again.metrics, flight.metrics)

    b = tracker.batch(scn, runs=2, jobs=2, out="runs/b")
    assert len(b.to_pandas()) == 2
    c = tracker.compare(scn, laws=["low2010", "npfg"], runs=1, jobs=2, out="runs/c")
    df = c.to_pandas()
    assert list(zip(df["law"], df["idx"], strict=True)) == [("low2010", 0), ("npfg", 0)]


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    """The same flight (JSBSim, every topic, bank and throttle) in memory and into a folder."""
    out = tmp_path_factory.mktemp("api") / "run"
    scn = tracker.load_scenario(ROOT / "scenarios" / "low2010_auto.yaml", SHORT)
    return tracker.fly(scn, seed=5), tracker.fly(scn, seed=5, out=out), out


def test_every_topic_in_memory_equals_the_log_read_back_and_replays_reader(flown, capsys):
    from tracker.viz import replay

    memory, written, out = flown
    back = tracker.read_log(out)
    (replayed,) = replay.read_logs(out / "run.mcap")  # what `uavtrack-sim replay` reads
    assert len(memory.topics) == 8 and memory.topics == back.topics == tuple(replayed.topics)
    for t in memory.topics:
        a, b, r = memory.topic(t), back.topic(t), replayed.topics[t]
        assert list(a) == list(b) == list(r) and next(iter(a)) == "t_s", t
        assert all(_same(a[k], b[k]) and _same(a[k], r[k]) for k in a), t
        assert all(_same(a[k], written.topic(t)[k]) for k in a), t
    assert _same_metrics(memory.metrics, back.metrics)
    assert memory.summary.log["file"] is None and back.summary.log["file"] == "run.mcap"
    # the replay command reads the same messages: its count per topic is the flight's
    assert main(["replay", str(out), "--rrd", str(out.parent / "r.rrd")]) == 0
    line = capsys.readouterr().out.splitlines()[0]
    assert line == "run: " + ", ".join(f"{t} {len(memory.topic(t)['t_s'])}" for t in memory.topics)


def test_a_flight_in_memory_writes_no_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scn = tracker.load_scenario(ROOT / "scenarios" / "circle_kinematic.yaml", SHORT)
    flight = tracker.fly(scn)
    assert flight.out is None and len(flight.topic("/tracker")["t_s"]) == 101
    assert list(tmp_path.iterdir()) == []


def test_a_flight_reads_its_log_when_asked_and_refuses_a_log_replaced_since(tmp_path):
    scn = tracker.load_scenario(ROOT / "scenarios" / "circle_kinematic.yaml", SHORT)
    first = tracker.fly(scn, seed=1, out=tmp_path / "run")
    assert first._read is not None  # nothing read yet: the CLI, which wants the summary, stops here
    n = len(first.topic("/tracker")["t_s"])
    assert first._read is None and n == 101
    stale = tracker.fly(scn, seed=2, out=tmp_path / "run2")
    tracker.fly(scn, seed=3, out=tmp_path / "run2", force=True)  # the same folder, flown again
    with pytest.raises(tracker.UserError, match="replaced or changed since this flight"):
        stale.topic("/tracker")
    assert tracker.read_log(tmp_path / "run2").summary.seed == 3


def test_a_figure_helper_started_in_another_folder_draws_where_the_flight_writes(
    tmp_path, monkeypatch
):
    from tracker.viz import fig5

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    monkeypatch.chdir(tmp_path / "a")
    fig5.prestart()  # as the CLI starts it, then left unadopted (a run refused, say)
    monkeypatch.chdir(tmp_path / "b")
    scn = tracker.load_scenario(ROOT / "scenarios" / "circle_kinematic.yaml", SHORT)
    tracker.fly(scn, out="runs/x")  # adopts the helper: the relative folder is b's
    assert (tmp_path / "b" / "runs" / "x" / "fig5.png").stat().st_size > 0
    assert not (tmp_path / "a" / "runs").exists()


def test_a_batch_frame_has_one_row_per_run_and_the_cli_resumes_the_apis_batch(tmp_path):
    scn_file = tmp_path / "mc.yaml"
    raw = {
        "name": "mc",
        "aircraft": "kinematic",
        "duration_s": 12,
        "t_settle_s": 6,
        "initial": {"tracking_error": {"x_e_m": 5.0}},
        "trajectory": {"segments": [{"duration_s": 12, "v_r_mps": 25.0}]},
        "montecarlo": {"runs": 3, "initial_error": {"y_e_m": {"dist": "normal", "std": 5.0}}},
    }
    scn_file.write_text(json.dumps(raw))  # JSON is YAML
    out = tmp_path / "b"
    b = tracker.batch(tracker.load_scenario(scn_file), jobs=2, out=out)
    df = b.to_pandas()
    db = sqlite3.connect(out / "results.sqlite")
    rows = db.execute("SELECT idx, params, metrics, tracking, failure FROM runs").fetchall()
    assert len(df) == len(rows) == 3 and list(df["idx"]) == [r[0] for r in rows]
    for (_, params, metrics, verdict, failure), (_, rec) in zip(rows, df.iterrows(), strict=True):
        assert rec["y_e_m"] == json.loads(params)["y_e_m"]  # the dispersed parameter
        assert rec["rms_pos_err_m"] == json.loads(metrics)["rms_pos_err_m"]
        assert rec["tracking"] == verdict and rec["failure"] == failure
    assert df["y_e_m"].nunique() == 3  # dispersed: each run its own draw
    # the CLI's batch of the same file finds the API's rows: nothing flown again
    assert main(["batch", str(scn_file), "--out", str(out), "--quiet", "--jobs", "1"]) == 0
    assert tracker.batch(scn_file, out=out).counts["ran_now"] == 0


def test_a_misspelt_key_or_a_missing_file_is_a_scenario_error_with_a_suggestion(in_a_project):
    with pytest.raises(tracker.ScenarioError, match=r"duraton_s: .*did you mean duration_s\?"):
        tracker.load_scenario("scenarios/circle_kinematic.yaml", {"duraton_s": 5})
    with pytest.raises(tracker.ScenarioError, match=r"did you mean scenarios/low2010_auto\.yaml"):
        tracker.load_scenario("low2010_auto")
    err = pytest.raises(tracker.UserError, tracker.load_scenario, {"name": "x"}).value
    assert isinstance(err, ValueError) and not isinstance(err, SystemExit)


def test_to_pandas_without_pandas_says_which_extra_to_install(flown, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # as if it were not installed
    with pytest.raises(tracker.MissingDependency, match=r"uavtrack-sim\[pandas\]"):
        flown[0].to_pandas("/tracker")
    with pytest.raises(KeyError, match=r"did you mean /tracker\?"):
        flown[0].topic("/trackr")


def test_import_tracker_loads_no_heavy_module():
    import subprocess

    code = (
        "import sys, tracker; assert callable(tracker.batch); "
        "print(sorted(m for m in ('matplotlib', 'scipy', 'rerun', 'jsbsim', 'pydantic', "
        "'tracker.api') if m in sys.modules))"
    )
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert res.returncode == 0 and res.stdout.strip() == "[]", res.stderr


def test_the_python_api_example_flies_plots_and_compares_two_laws(tmp_path):
    import subprocess

    out = tmp_path / "ex"
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "mpl"), TQDM_DISABLE="1")
    res = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python_api.py"), "--duration-s", "20"]
        + ["--runs", "1", "--out", str(out)],
        capture_output=True,
        text=True,
        env=env,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr
    assert "tracking converged" in res.stdout
    assert (out / "fly.png").stat().st_size > 10_000 and (out / "compare.png").stat().st_size
    rows = [
        line.split()
        for line in res.stdout.splitlines()
        if line.split()[:1] in (["low2010"], ["npfg"])
    ]
    assert [r[:2] for r in rows] == [["low2010", "0"], ["npfg", "0"]]  # one row per (law, run)


def test_a_flight_that_diverges_is_a_flight_error_holding_what_it_recorded(tmp_path, capsys):
    """Gusts at 2.5 m above the ground (the guard's limit is 2 m): the flight ends in ground
    contact; the API raises, the CLI prints the same flight's table and exits 1."""
    low = {**SHORT, "altitude_m": 2.5, "turbulence": {"severity": 7, "wind_at_20ft_mps": 30}}
    scn = ROOT / "scenarios" / "low2010_auto.yaml"
    with pytest.raises(tracker.FlightError, match="ground contact") as caught:
        tracker.fly(scn, overrides=low)
    err = caught.value
    assert err.status == "diverged" and err.exit_status == tracker.ExitStatus.FAILED
    t = err.flight.topic("/tracker")["t_s"]
    assert err.flight.status == "diverged" and 0 < t[-1] < SHORT["duration_s"]
    sets = ["altitude_m=2.5", "turbulence.severity=7", "turbulence.wind_at_20ft_mps=30"]
    sets += [f"{k}={v}" for k, v in SHORT.items()]
    rc = main(["run", str(scn), "--out", str(tmp_path / "d"), "--quiet", "--set", *sets])
    assert rc == tracker.ExitStatus.FAILED
    assert tracker.read_log(tmp_path / "d").status == "diverged"
