"""``design-map`` end to end on the kinematic aircraft (second-order inner loops with a dead
time, no noise): the measured boundary brackets the linear one, a cell is what a fresh flight
of its gains says, and Ctrl-C leaves a map the same command finishes."""

import json
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from tests.helpers.cli import cli
from tracker.batch.design_map import Grid
from tracker.batch.design_map_run import run_design_map

SCENARIO = """
name: dm_kinematic
aircraft: kinematic
kinematic: {airspeed_bw_hz: 0.3, heading_bw_hz: 0.2, order: 2, zeta: 0.7, delay_s: 0.3}
sim_hz: 20
duration_s: 200
t_settle_s: 100
seed: 3
initial:
  tracking_error: {x_e_m: 20.0, y_e_m: 20.0, psi_e_rad: 0.1}
trajectory:
  fs_hz: 5
  segments:
    - {duration_s: 200, v_r_mps: 25.0, omega_r_radps: 0.05}
tracker:
  gains: {k_x: 0.377, k_y: 0.01}
  fc_hz: 5
  turn_rate_feedforward: true
"""
KX = KY = Grid(1.0, 16.0, 5)  # 1, 2, 4, 8, 16 times the rules' bounds
FC = Grid(0.2, 5.0, 3)


@pytest.fixture(scope="module")
def flown(tmp_path_factory):
    d = tmp_path_factory.mktemp("dm")
    scn = d / "dm.yaml"
    scn.write_text(SCENARIO)
    m, counts, js, png = run_design_map(
        scn, d / "map", KX, KY, FC, runs_per_cell=1, jobs=2, progress=False
    )
    return scn, d / "map", m, counts, js, png


def test_the_map_is_written_whole(flown):
    _, _, m, counts, js, png = flown
    assert counts["finished"] == counts["runs"] == 5 * 5 + 3
    assert json.loads(js.read_text()) == m
    assert png.stat().st_size > 10_000
    assert {c["class"] for c in m["cells"]} <= {"converged", "oscillating", "not_converged", "lost"}


@pytest.mark.parametrize("axis", ["kx", "ky"])
def test_the_measured_boundary_brackets_the_linear_one(flown, axis):
    """Where the linear model is the plant (the kinematic aircraft), the first cell past the
    linear boundary oscillates and the last one before it converges."""
    _, _, m, *_ = flown
    lin = m["linear"][f"{axis}_factor"]
    f = KX.values()
    below = max(x for x in f if x < lin)
    above = min(x for x in f if x > lin)
    seed0 = m["measured"][f"{axis}_factor"]["per_seed"][0]
    assert seed0["kind"] == "between"
    assert seed0["factor"] == pytest.approx((below * above) ** 0.5)
    assert m["conservatism"][axis] == pytest.approx(seed0["factor"])


def test_a_cell_is_what_a_fresh_flight_of_its_gains_says(flown):
    """The map's row against the same flight flown here and classified from its samples."""
    from tracker.flight.run import run_scenario
    from tracker.sim.limit_cycle import classify
    from tracker.sim.scenario import load_scenario

    scn_path, _, m, *_ = flown
    cell = next(c for c in m["cells"] if c["kind"] == "gain" and c["i"] == 3 and c["j"] == 0)
    ov = [
        ("tracker.gains", {"k_x": cell["k_x"], "k_y": cell["k_y"]}),
        ("seed", m["cells"][0] and _seed0()),
    ]
    scn = load_scenario(scn_path, ov)
    res = run_scenario(scn, None, progress=False, figure=False, keep_samples=True)
    c = res.samples
    b = classify(c["t_s"], c["x_e_true_m"], c["y_e_true_m"], 100.0, 10.0, 100.0)
    assert b.cls == cell["classes"][0] == "oscillating"
    assert res.summary.metrics.rms_pos_err_m == pytest.approx(cell["rms_pos_err_m"][0])


def _seed0() -> int:
    from tracker.batch.montecarlo import run_seed

    return run_seed(3, 0)


def test_the_design_lines_go_through_the_design(flown):
    _, _, m, *_ = flown
    i0, j0 = m["measured"]["along"]["ky_at_kx_factor"], m["measured"]["along"]["kx_at_ky_factor"]
    assert i0 == 1.0 and j0 == 1.0  # the design's own gains sit on the rules' bounds


def test_given_ctrl_c_mid_map_then_the_same_command_finishes_it(tmp_path):
    scn = tmp_path / "dm.yaml"
    scn.write_text(SCENARIO)
    out = tmp_path / "map"
    args = [sys.executable, "-m", "tracker.cli", "design-map", str(scn), "--out", str(out)]
    args += ["--kx-factors", "1:16:5", "--ky-factors", "1:16:5", "--fc-hz", "none"]
    args += ["--jobs", "1", "--runs-per-cell", "1", "--quiet"]
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    db = out / "results.sqlite"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if db.exists() and _rows(db) >= 3:
            break
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    so, _ = p.communicate(timeout=60)
    assert p.returncode == 130, so
    assert "resumes" in so
    done = _rows(db)
    assert 3 <= done < 25
    res = cli(
        "design-map",
        scn,
        "--out",
        out,
        "--kx-factors",
        "1:16:5",
        "--ky-factors",
        "1:16:5",
        "--fc-hz",
        "none",
        "--jobs",
        "2",
        "--runs-per-cell",
        "1",
        "--quiet",
    )
    assert res.rc == 0, res.err
    assert f"({25 - done} flown now" in res.out
    assert (out / "map.json").is_file()


def _rows(db) -> int:
    try:
        with sqlite3.connect(db) as c:
            return c.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.Error:
        return 0


def test_a_bad_grid_is_one_line(tmp_path):
    scn = tmp_path / "dm.yaml"
    scn.write_text(SCENARIO)
    res = cli("design-map", scn, "--kx-factors", "4:1:3", "--out", tmp_path / "o")
    assert res.rc == 2 and len(res.err.strip().splitlines()) == 1
    assert "--kx-factors" in res.err and "Traceback" not in res.err
