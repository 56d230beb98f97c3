"""``compare --over KEY=V1,V2``: the values of any scenario key on the same runs, end to end on
the kinematic fleet of three (uav2 300 m behind its reference): ``coordination.kind:
none,virtual_time`` gives the arrival spread the late vehicle's lag predicts uncoordinated and
under 0.5 s coordinated, on the same seeds; rows and ``to_pandas`` carry the variant,
``report`` and ``replay`` read the folder, the same command resumes, a numeric key's values
name their folders; bad ``--over`` is one line and exit 2."""

from __future__ import annotations

import copy
import json
import math

import pytest

import tracker
from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.fleet import FLEET, V_R
from tracker.batch.results import Results
from tracker.cli.main import main
from tracker.sim.plants import PAPER_ENVELOPE

KINDS = "coordination.kind=none,virtual_time"


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    raw = copy.deepcopy(FLEET)
    raw.update(duration_s=50, t_settle_s=20, montecarlo={"runs": 2})
    p = tmp_path_factory.mktemp("over") / "fleet.yaml"
    p.write_text(json.dumps(raw))
    return p


@pytest.fixture(scope="module")
def compared(scenario):
    out = scenario.parent / "cmp"
    assert main(["compare", str(scenario), "--over", KINDS, "--out", str(out), "--quiet"]) == 0
    return out


def test_none_and_virtual_time_fly_the_same_runs_and_the_spread_is_as_predicted(compared):
    """Uncoordinated, uav2 closes at most (v_max - V_R) x 40 s of its 300 m before the others
    arrive at t = 40 s, and arrives the rest over v_max later; coordinated, the others wait."""
    table = json.loads((compared / "compare.json").read_text())
    assert table["key"] == "coordination.kind" and table["fleet"] is True
    assert table["variants"] == table["values"] == ["none", "virtual_time"]
    assert "laws" not in table
    rows = {k: Results(compared / k / "results.sqlite").rows() for k in table["variants"]}
    seeds = {k: [r["params"]["seed"] for r in v] for k, v in rows.items()}
    assert seeds["none"] == seeds["virtual_time"] and len(set(seeds["none"])) == 2
    for k, v in rows.items():
        assert all(r["status"] == "completed" for r in v)
        assert all(r["params"]["compared"] == "coordination.kind" for r in v)
        assert all(r["params"]["coordination.kind"] == k for r in v)
    v_max = PAPER_ENVELOPE.v_max_mps
    predicted = (300.0 - (v_max - V_R) * 40.0) / v_max  # 2.86 s
    spread = {k: [r["metrics"]["arrival_spread_s"] for r in v] for k, v in rows.items()}
    assert all(abs(s - predicted) < 0.3 for s in spread["none"]), spread
    assert all(s < 0.5 for s in spread["virtual_time"]), spread
    assert [r["tracking"] for r in rows["none"]] == ["not_coordinated"] * 2
    assert [r["tracking"] for r in rows["virtual_time"]] == ["coordinated"] * 2
    s = table["virtual_time"]
    assert s["tracking"]["coordinated"] == 2 and s["metrics"]["arrival_spread_s"]["n"] == 2
    assert s["metrics"]["arrival_spread_s"]["max"] == pytest.approx(max(spread["virtual_time"]))
    assert (compared / "compare.png").stat().st_size > 10_000


def test_the_api_reads_the_same_folder_resumed_and_to_pandas_carries_the_variant(
    scenario, compared
):
    before = [r["finished_at"] for r in Results(compared / "none" / "results.sqlite").rows()]
    c = tracker.compare(
        scenario, out=compared, over={"coordination.kind": ["none", "virtual_time"]}, jobs=1
    )
    after = [r["finished_at"] for r in Results(compared / "none" / "results.sqlite").rows()]
    assert after == before  # nothing flown again
    assert c.key == "coordination.kind" and c.variants == ("none", "virtual_time")
    assert c.laws == ()
    df = c.to_pandas()
    assert list(df["variant"]) == ["none", "none", "virtual_time", "virtual_time"]
    assert list(df["coordination.kind"]) == list(df["variant"])
    by = df.groupby("variant")["arrival_spread_s"].max()
    assert by["none"] > 5 * by["virtual_time"]


def test_report_and_replay_read_the_compare_folder(compared, capsys, tmp_path):
    from rerun.chunk import RrdReader

    capsys.readouterr()
    assert main(["report", str(compared), "--no-plots"]) == 0
    out = capsys.readouterr().out
    assert "coordination.kind none (" in out and "coordination.kind virtual_time (" in out
    assert "coordinated 2 (100%)" in out and "not_coordinated 2 (100%)" in out
    assert "arrival_spread_s" in out
    assert main(["report", str(compared), "--json", "--no-plots"]) == 0
    j = json.loads(capsys.readouterr().out)
    assert j["virtual_time"]["tracking"]["coordinated"] == 2
    entities = {c.entity_path for c in RrdReader(str(compared / "compare.rrd")).stream()}
    for name in ("none", "virtual_time"):
        for vid in ("uav1", "uav2", "uav3"):
            assert any(e.startswith(f"/world/{name}/{vid}") for e in entities), (name, vid)


def test_a_numeric_key_names_its_folders_by_its_values(scenario, tmp_path):
    """coordination.loss 0 and 1: every message delivered, then none."""
    out = tmp_path / "loss"
    args = ["compare", str(scenario), "--over", "coordination.loss=0,1", "--runs", "1"]
    assert main([*args, "--out", str(out), "--quiet"]) == 0
    table = json.loads((out / "compare.json").read_text())
    assert table["variants"] == ["0", "1"] and table["values"] == [0, 1]
    got = {k: Results(out / k / "results.sqlite").rows()[0]["metrics"] for k in ("0", "1")}
    assert got["0"]["messages_lost"] == 0 < got["0"]["messages_delivered"]
    assert got["1"]["messages_delivered"] == 0 < got["1"]["messages_lost"]
    assert got["1"]["arrival_spread_s"] > 2.0 > 0.5 > got["0"]["arrival_spread_s"]
    assert not math.isnan(got["1"]["coordination_rms_s"])


@pytest.mark.parametrize(
    ("over", "names"),
    [
        ("coordination.kind=none,nosuch", ["coordination.kind", "nosuch"]),
        ("coordination.kind", ["--over", "KEY=VALUE"]),
        ("coordination.kind=none,none", ["--over", "twice"]),
        ("coordination.kind=none,.hidden", ["--over", ".hidden"]),
        ("coordination.nosuch=1,2", ["coordination.nosuch"]),
    ],
    ids=["bad-value", "no-values", "twice", "not-a-folder", "unknown-key"],
)
def test_a_bad_over_is_one_line_exit_2_before_anything_flies(
    scenario, tmp_path, capsys, over, names
):
    out = tmp_path / "bad"
    res = cli_here(capsys, "compare", scenario, "--over", over, "--out", out)
    assert_bad_input(res, *names, nothing_at=out)


def test_laws_and_over_together_are_refused(scenario, tmp_path, capsys):
    out = tmp_path / "both"
    res = cli_here(capsys, "compare", scenario, "--laws", "low2010", "--over", KINDS, "--out", out)
    assert_bad_input(res, "--over", "--laws", nothing_at=out)
