"""``uavtrack-sim compare`` end to end on a short scenario: every registered law on the same
runs (same seeds and dispersions), one table (text and JSON), compare.png, one Rerun recording
with every law's flight, resumable like ``batch``; an unknown law is one line and exit 2."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from tests.helpers.paths import ROOT
from tracker.batch.results import Results
from tracker.cli.main import main
from tracker.sim.registry import LAWS
from tracker.sim.verdict import VERDICTS

pytestmark = pytest.mark.jsbsim
RERUN = shutil.which("rerun") or str(Path(sys.executable).parent / "rerun")


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    """compare_circle cut to 40 s (metrics over its last 20 s), two runs per law."""
    d = tmp_path_factory.mktemp("cmp")
    raw = yaml.safe_load((ROOT / "scenarios" / "compare_circle.yaml").read_text())
    raw.update(duration_s=40, t_settle_s=20)
    raw["montecarlo"]["runs"] = 2
    p = d / "short.yaml"
    p.write_text(yaml.safe_dump(raw))
    return p


@pytest.fixture(scope="module")
def compared(short, tmp_path_factory):
    out = tmp_path_factory.mktemp("out") / "cmp"
    assert main(["compare", str(short), "--jobs", "2", "--out", str(out), "--quiet"]) == 0
    return out


def test_every_registered_law_flies_the_same_runs_and_gets_one_row(compared):
    table = json.loads((compared / "compare.json").read_text())
    assert table["laws"] == list(LAWS)
    params = None
    for law in LAWS:
        rows = Results(compared / law / "results.sqlite").rows()
        assert [r["status"] for r in rows] == ["completed", "completed"]
        # the same seed and the same dispersed initial error for run i of every law; each
        # row carries its law (the variant compared)
        assert all(r["params"].pop("compared") == "tracker.law" for r in rows)
        assert all(r["params"].pop("tracker.law") == law for r in rows)
        p = [r["params"] for r in rows]
        params = params or p
        assert p == params
        s = table[law]
        assert s["runs"] == 2 and set(VERDICTS) <= set(s["tracking"])
        assert sum(s["tracking"].values()) == 2
        for m in ("rms_pos_err_m", "max_pos_err_m", "rms_path_err_m", "rms_bank_rate_radps"):
            d = s["metrics"][m]
            assert d["n"] == 2 and d["p10"] <= d["p50"] <= d["p90"] <= d["max"]
        summary = json.loads((compared / law / "logs" / "run_00000" / "summary.json").read_text())
        assert summary["law"]["name"] == law
    assert (compared / "compare.png").stat().st_size > 20_000


def test_the_recording_holds_every_laws_flight_and_replay_of_the_folder_rebuilds_it(compared):
    from rerun.chunk import RrdReader

    rrd = compared / "compare.rrd"
    proc = subprocess.run([RERUN, "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    entities = {c.entity_path for c in RrdReader(str(rrd)).stream()}
    for law in LAWS:
        assert f"/world/{law}/aircraft" in entities and f"/plots/{law}/y_e/true" in entities
    again = compared / "again.rrd"
    assert main(["replay", str(compared), "--rrd", str(again)]) == 0
    assert {c.entity_path for c in RrdReader(str(again)).stream()} == entities


def test_the_same_command_resumes_and_json_prints_the_table_keyed_by_law(short, compared, capsys):
    before = {
        law: [r["finished_at"] for r in Results(compared / law / "results.sqlite").rows()]
        for law in LAWS
    }
    capsys.readouterr()
    assert main(["compare", str(short), "--jobs", "2", "--out", str(compared), "--json"]) == 0
    table = json.loads(capsys.readouterr().out)
    for law in LAWS:
        rows = Results(compared / law / "results.sqlite").rows()
        assert [r["finished_at"] for r in rows] == before[law]  # nothing flown again
        assert table[law]["metrics"]["rms_pos_err_m"]["p50"] is not None
        assert table[law]["tracking"]["converged"] + table[law]["tracking"]["not_converged"] <= 2
        # the path verdict beside the trajectory's, counted from each run's own metrics
        path = [(r["metrics"] or {}).get("path_tracking") or "none" for r in rows]
        assert table[law]["path_tracking"] == {
            **{k: 0 for k in ("converged", "late", "not_converged", "lost")},
            **{v: path.count(v) for v in set(path)},
        }


def test_an_unknown_law_is_one_line_and_exit_2_before_anything_flies(short, tmp_path, capsys):
    out = tmp_path / "bad"
    assert main(["compare", str(short), "--laws", "low2010,nosuch", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nosuch" in err[0] and "known laws" in err[0]
    assert not out.exists()


def test_a_law_that_commands_bank_is_refused_on_the_kinematic_aircraft(tmp_path, capsys):
    scn = ROOT / "scenarios" / "circle_kinematic.yaml"
    args = ["run", str(scn), "--out", str(tmp_path / "k"), "--set", "tracker.law=l1"]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "commands bank" in err[0]


def test_set_applies_after_the_law_is_chosen_to_every_law(short, tmp_path):
    out = tmp_path / "pure"
    args = ["compare", str(short), "--laws", "l1,npfg", "--runs", "1", "--out", str(out)]
    assert main([*args, "--quiet", "--set", "tracker.law.speed_loop=false"]) == 0
    for law in ("l1", "npfg"):
        s = json.loads((out / law / "logs" / "run_00000" / "summary.json").read_text())
        assert s["law"]["params"]["speed_loop"] == 0.0
