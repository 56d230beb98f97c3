"""Monte-Carlo batches: determinism across engines, bad input, resume, failing runs."""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest
import yaml

from tests.helpers.paths import ROOT
from tests.helpers.scenarios import wind_offset_bound_m
from tracker.batch.results import Results
from tracker.cli.main import main
from tracker.sim.verdict import VERDICTS

pytestmark = pytest.mark.jsbsim
KIN = {
    "name": "mc_kinematic",
    "aircraft": "kinematic",
    "duration_s": 60,
    "seed": 7,
    "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
    "trajectory": {"segments": [{"duration_s": 60, "v_r_mps": 25.0, "omega_r_radps": 0.05}]},
    "tracker": {"gains": "auto"},
    "navigation": {"gps": {"sigma_x_m": 3.0, "sigma_y_m": 3.0}, "heading": {"sigma_rad": 0.1}},
    "t_settle_s": 30,
    "montecarlo": {
        "runs": 6,
        "initial_error": {
            "x_e_m": {"dist": "normal", "mean": 20, "std": 10},
            "psi_e_rad": {"dist": "uniform", "low": -0.2, "high": 0.2},
        },
        "inner_bw_scale": {"dist": "uniform", "low": 0.8, "high": 1.5},
    },
}


def write(tmp_path, scn, name="mc.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(scn))
    return p


def metrics_by_run(out):
    return {
        r["idx"]: (r["status"], r["metrics"], r["params"])
        for r in Results(out / "results.sqlite").rows()
    }


def test_jobs_1_jobs_2_and_a_dask_cluster_give_identical_per_run_metrics(tmp_path):
    from distributed import LocalCluster

    scn = write(tmp_path, KIN)
    assert main(["batch", str(scn), "--jobs", "1", "--out", str(tmp_path / "j1"), "--quiet"]) == 0
    assert main(["batch", str(scn), "--jobs", "2", "--out", str(tmp_path / "j2"), "--quiet"]) == 0
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        assert (
            main(
                [
                    "batch",
                    str(scn),
                    "--scheduler",
                    cluster.scheduler_address,
                    "--out",
                    str(tmp_path / "dask"),
                    "--quiet",
                ]
            )
            == 0
        )
    j1, j2, dk = (metrics_by_run(tmp_path / d) for d in ("j1", "j2", "dask"))
    assert len(j1) == 6 and all(v[0] == "completed" for v in j1.values())
    assert j1 == j2 == dk
    seeds = {v[2]["seed"] for v in j1.values()}
    assert len(seeds) == 6  # one noise seed per run
    assert len({v[1]["rms_pos_err_m"] for v in j1.values()}) == 6
    rows = Results(tmp_path / "j1" / "results.sqlite").rows()
    assert all(
        r["tracking"] in VERDICTS and r["tracking"] == r["metrics"]["tracking"] for r in rows
    )


def test_the_shipped_montecarlo_scenario_runs_and_reports(tmp_path, capsys):
    out = tmp_path / "mc"
    args = [
        "batch",
        str(ROOT / "scenarios" / "montecarlo_fig5.yaml"),
        "--runs",
        "2",
        "--jobs",
        "2",
        "--out",
        str(out),
        "--quiet",
        "--set",
        "duration_s=20",
        "--set",
        "t_settle_s=10",
    ]
    assert main(args) == 0
    assert "; tracking: converged " in capsys.readouterr().out  # the batch counts each verdict
    assert main(["report", str(out), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["runs"] == 2 and s["completed"] == 2
    # up to 3 m/s of wind: the paper's law holds its crab and speed offsets (test_wind)
    from tracker.sim.build import build
    from tracker.sim.scenario import load_scenario

    d = build(load_scenario(ROOT / "scenarios" / "montecarlo_fig5.yaml")).design
    extra = wind_offset_bound_m(3.0, 25.0, d.kx, d.ky)
    assert sum(s["tracking"].values()) == 2 and set(s["tracking"]) == set(VERDICTS)
    assert s["metrics"]["rms_pos_err_m"]["p50"] < 5.0 + extra
    for png in ("position_error.png", "histograms.png", "metric_vs_params.png"):
        assert (out / png).stat().st_size > 5000


def test_the_wind_sweep_runs_and_reports_each_law_against_the_wind(tmp_path, capsys):
    """The shipped sweep, short: one run per (law, wind speed) cell, then the report's sweep
    table (2 laws x 5 speeds) and figure. At 10 m/s (V_r - |W| = 15 m/s, below the 20 m/s
    floor) the ground law holds the path far better than the paper's law even in 60 s."""
    out = tmp_path / "sweep"
    args = ["batch", str(ROOT / "scenarios" / "wind_sweep.yaml"), "--runs", "10", "--jobs", "2"]
    args += ["--out", str(out), "--quiet", "--set", "duration_s=60", "t_settle_s=30"]
    assert main(args) == 0
    capsys.readouterr()
    assert main(["report", str(out), "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["completed"] == 10 and s["sweep"]["parameter"] == "wind_speed_mps"
    cells = {(c["law"], c["wind_speed_mps"]): c for c in s["sweep"]["cells"]}
    laws, speeds = ("low2010", "low2010_wind"), (0.0, 2.5, 5.0, 7.5, 10.0)
    assert set(cells) == {(law, w) for law in laws for w in speeds}
    assert all(c["runs"] == 1 for c in cells.values())
    path = {k: c["rms_path_err_m"]["p50"] for k, c in cells.items()}
    assert path[("low2010_wind", 10.0)] < 5.0 < path[("low2010", 10.0)]
    assert (out / "sweep_wind_speed_mps.png").stat().st_size > 20_000


@pytest.mark.parametrize(
    "patch, needle",
    [
        ({"initial_error": {"x_e_m": {"dist": "lognormal", "mean": 1}}}, "x_e_m"),
        ({"initial_error": {"x_e_m": {"dist": "normal", "mean": 1, "std": -2}}}, "std"),
        ({"runs": 0}, "runs"),
    ],
    ids=["unknown distribution", "negative spread", "zero runs"],
)
def test_malformed_montecarlo_gets_one_line_and_status_2_before_any_run(tmp_path, patch, needle):
    scn = dict(KIN, montecarlo={**KIN["montecarlo"], **patch})
    path = write(tmp_path, scn)
    out = tmp_path / "out"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "tracker.cli.main",
            "batch",
            str(path),
            "--out",
            str(out),
            "--quiet",
        ],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("\n") == 1 and needle in proc.stderr
    assert not (out / "results.sqlite").exists()


def test_runs_zero_on_the_command_line_is_refused(tmp_path, capsys):
    assert (
        main(["batch", str(write(tmp_path, KIN)), "--runs", "0", "--out", str(tmp_path / "o")]) == 2
    )
    assert "--runs" in capsys.readouterr().err


def test_a_killed_batch_resumes_and_runs_only_what_is_missing(tmp_path):
    scn = dict(
        KIN,
        duration_s=400,
        trajectory={"segments": [{"duration_s": 400, "v_r_mps": 25.0, "omega_r_radps": 0.05}]},
    )
    path = write(tmp_path, scn)
    out = tmp_path / "out"
    cmd = [
        sys.executable,
        "-m",
        "tracker.cli.main",
        "batch",
        str(path),
        "--jobs",
        "1",
        "--out",
        str(out),
        "--quiet",
    ]
    proc = subprocess.Popen(
        cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    db = out / "results.sqlite"
    deadline = time.monotonic() + 120
    while True:
        assert time.monotonic() < deadline and proc.poll() is None
        if db.exists():
            with sqlite3.connect(db) as c:
                if c.execute("SELECT COUNT(*) FROM runs").fetchone()[0] >= 2:
                    break
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    first = {r["idx"]: r["finished_at"] for r in Results(db).rows()}
    assert 2 <= len(first) < 6
    assert main(["batch", str(path), "--jobs", "2", "--out", str(out), "--quiet"]) == 0
    rows = Results(db).rows()
    assert len(rows) == 6
    assert {r["idx"]: r["finished_at"] for r in rows if r["idx"] in first} == first


def test_a_failing_run_is_recorded_and_the_others_go_on(tmp_path):
    scn = yaml.safe_load((ROOT / "scenarios" / "low2010_auto.yaml").read_text())
    scn.update(
        duration_s=10,
        t_settle_s=0,
        montecarlo={"runs": 4, "mass_scale": {"dist": "choice", "values": [1.0, 4.0]}},
    )
    out = tmp_path / "out"
    assert (
        main(
            [
                "batch",
                str(write(tmp_path, scn)),
                "--jobs",
                "2",
                "--out",
                str(out),
                "--quiet",
                "--logs",
                "failed",
            ]
        )
        == 0
    )
    rows = Results(out / "results.sqlite").rows()
    assert len(rows) == 4
    heavy = [r for r in rows if r["params"]["mass_scale"] == 4.0]
    light = [r for r in rows if r["params"]["mass_scale"] == 1.0]
    assert heavy and light
    assert all(r["status"] == "failed" and "cannot trim" in r["reason"] for r in heavy)
    assert all(r["status"] == "completed" for r in light)
