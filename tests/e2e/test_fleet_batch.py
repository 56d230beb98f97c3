"""A fleet's Monte-Carlo batch on a real Dask scheduler (a LocalCluster of two worker
processes): every row, fleet metrics and verdict included, equal to the local batch's for the
same seeds, whichever engine flew it."""

from __future__ import annotations

import copy
import json

import pytest

from tests.helpers.fleet import FLEET
from tracker.batch.results import Results
from tracker.cli.main import main

pytest.importorskip("distributed")

RUNS = 3


def _rows(out) -> dict[int, tuple]:
    """(status, tracking, params, metrics) of each run, as JSON text (NaN compares equal)."""
    return {
        r["idx"]: (
            r["status"],
            r["tracking"],
            json.dumps(r["params"], sort_keys=True),
            json.dumps(r["metrics"], sort_keys=True),
        )
        for r in Results(out / "results.sqlite").rows()
    }


def test_a_fleet_batch_on_a_dask_cluster_gives_the_local_batchs_rows(tmp_path):
    from distributed import LocalCluster

    raw = copy.deepcopy(FLEET)
    raw.update(duration_s=50, t_settle_s=20)  # the paths end at t = 40 s
    raw["montecarlo"] = {
        "runs": RUNS,
        "wind": {"speed_mps": {"dist": "uniform", "low": 0.0, "high": 4.0}},
    }
    p = tmp_path / "fleet.yaml"
    p.write_text(json.dumps(raw))
    local, dask = tmp_path / "local", tmp_path / "dask"
    assert main(["batch", str(p), "--jobs", "1", "--out", str(local), "--quiet"]) == 0
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        args = ["batch", str(p), "--scheduler", cluster.scheduler_address, "--out", str(dask)]
        assert main([*args, "--quiet"]) == 0
    a, b = _rows(local), _rows(dask)
    assert sorted(a) == list(range(RUNS)) and a == b
    assert all(status == "completed" for status, *_ in a.values())
    assert all(tracking in ("coordinated", "not_coordinated") for _, tracking, *_ in a.values())
    seeds = {json.loads(params)["seed"] for _, _, params, _ in a.values()}
    winds = {json.loads(params)["wind_speed_mps"] for _, _, params, _ in a.values()}
    assert len(seeds) == len(winds) == RUNS  # each run its own noise and wind
    spreads = {json.loads(m)["arrival_spread_s"] for *_, m in a.values()}
    assert len(spreads) == RUNS and all(json.loads(m)["vehicles"] == 3 for *_, m in a.values())
