"""``uavtrack-sim report`` on whatever rows a batch can leave (no JSBSim): null, NaN and
missing metrics, NaN series, a results.sqlite from before the tracking verdict."""

import json
import math

import pytest

from tracker.batch.report import summarise
from tracker.batch.results import Results
from tracker.cli.main import main

NAN = math.nan
GOOD = {
    "rms_pos_err_m": 1.3,
    "rms_xe_m": 0.5,
    "rms_ye_m": 1.1,
    "rms_psie_rad": 0.014,
    "max_pos_err_m": 3.7,
    "time_to_converge_s": 4.4,
    "vc_saturated_frac": 0.0,
    "bank_saturated_frac": 0.002,
    "tracking": "converged",
}


def row(idx, status="completed", metrics=None, tracking=None, series=None, params=None):
    return {
        "idx": idx,
        "status": status,
        "reason": "" if status == "completed" else "diverged at t = 3.00 s: stall",
        "params": {"seed": idx, "x_e_m": 20.0 + idx} if params is None else params,
        "metrics": metrics,
        "tracking": tracking,
        "series": series,
        "chi0_m": 28.3,
        "k_radps": 0.2,
        "duration_s": 1.0,
    }


ROWS = [
    row(0, metrics=GOOD, tracking="converged", series=[[0.0, 1.0, 2.0], [28.3, 10.0, 2.0]]),
    row(1, metrics=dict.fromkeys(GOOD, NAN) | {"tracking": "not_converged"}, tracking=None),
    row(2, metrics=None, tracking=None, series=[[0.0, 1.0], [NAN, None]]),  # null metrics
    row(3, metrics={}, tracking="lost"),  # every key missing
    row(4, metrics={"rms_pos_err_m": NAN, "rms_ye_m": 2.0}, tracking="lost", params={"a": NAN}),
    row(5, status="diverged", metrics=GOOD | {"rms_pos_err_m": NAN}, tracking="lost"),
    row(6, status="failed", metrics=None, tracking=None, params={}),
]


@pytest.fixture
def batch_dir(tmp_path):
    db = Results(tmp_path / "results.sqlite")
    for r in ROWS:
        db.add(r)
    db.db.close()
    return tmp_path


def test_report_of_rows_with_null_nan_or_missing_metrics_prints_and_draws(batch_dir, capsys):
    assert main(["report", str(batch_dir)]) == 0
    out = capsys.readouterr().out
    assert "tracking: converged 1" in out and "lost 3" in out and "not_converged 1" in out
    assert "Traceback" not in out
    for png in ("position_error.png", "histograms.png", "metric_vs_params.png"):
        assert (batch_dir / png).stat().st_size > 5000


def test_report_json_is_strict_json_and_counts_only_finite_values(batch_dir, capsys):
    assert main(["report", str(batch_dir), "--json", "--no-plots"]) == 0

    def no_nan(token):
        raise AssertionError(f"non-finite {token} in the JSON")

    s = json.loads(capsys.readouterr().out, parse_constant=no_nan)
    assert s["runs"] == 7 and s["completed"] == 5
    # the verdict from the row, else from its metrics, else "none"
    assert s["tracking"] == {"converged": 1, "late": 0, "not_converged": 1, "lost": 3, "none": 2}
    assert s["convergence_rate"] == pytest.approx(1 / 7)
    m = s["metrics"]
    assert m["rms_pos_err_m"]["n"] == 1 and m["rms_pos_err_m"]["p50"] == 1.3
    assert m["rms_ye_m"]["n"] == 2 and m["rms_ye_m"]["max"] == 2.0
    assert m["bank_saturated_frac"]["n"] == 1
    assert s["failures"] == {
        "diverged: diverged at t = 3.00 s: stall": 1,
        "failed: diverged at t = 3.00 s: stall": 1,
    }


def test_a_batch_of_only_unusable_rows_still_reports():
    s = summarise([row(0, metrics=None), row(1, metrics={"rms_pos_err_m": NAN})])
    assert s["metrics"]["rms_pos_err_m"] == {"n": 0, "p50": None, "p95": None, "max": None}
    assert s["tracking"]["none"] == 2 and s["converged"] == 0
