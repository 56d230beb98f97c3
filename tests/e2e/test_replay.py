"""Log review in Rerun: our replay and Rerun's own MCAP importer, from real runs."""

import shutil
import subprocess
from collections import Counter
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT, SCENARIOS
from tracker.cli.main import main
from tracker.log.reader import iter_messages

pytestmark = pytest.mark.jsbsim
RERUN = shutil.which("rerun") or str(Path(__import__("sys").executable).parent / "rerun")


def fly(tmp_path, scenario, name, seconds=30):
    out = tmp_path / name
    assert (
        main(
            [
                "run",
                str(scenario),
                "--out",
                str(out),
                "--quiet",
                "--set",
                f"duration_s={seconds}",
                "--set",
                "t_settle_s=0",
                "events=[]",  # the nominal flight (a fault scenario's events: test_fault_runs)
            ]
        )
        == 0
    )
    return out


def rrd_counts(path: Path) -> Counter:
    from rerun.chunk import RrdReader

    counts = Counter()
    for chunk in RrdReader(str(path)).stream():
        if not chunk.is_static:
            counts[chunk.entity_path] += chunk.num_rows
    return counts


def verify(path: Path) -> None:
    proc = subprocess.run([RERUN, "rrd", "verify", str(path)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_replay_writes_a_verified_rrd_with_one_sample_per_logged_message(tmp_path, capsys):
    run = fly(tmp_path, ROOT / "scenarios" / "low2010_auto.yaml", "auto")
    assert main(["replay", str(run)]) == 0
    assert "rerun " in capsys.readouterr().out
    rrd = run / "run.rrd"
    verify(rrd)
    n = Counter(t for t, _, _ in iter_messages(run / "run.mcap"))
    c = rrd_counts(rrd)
    assert c["/world/auto/reference"] == n["/tracker"]
    assert c["/world/auto/gps"] == n["/tracker"]
    assert c["/plots/auto/x_e/true"] == n["/tracker"]
    assert c["/world/auto/aircraft"] == n["/aircraft/state"]
    assert c["/plots/auto/altitude/h"] == n["/aircraft/state"]
    assert c["/events/auto"] == n["/events"]


def test_several_runs_share_one_recording(tmp_path):
    a = fly(tmp_path, ROOT / "scenarios" / "low2010_auto.yaml", "a", 10)
    b = fly(tmp_path, ROOT / "scenarios" / "circle_kinematic.yaml", "b", 10)
    rrd = tmp_path / "both.rrd"
    assert main(["replay", str(a), str(b / "run.mcap"), "--rrd", str(rrd)]) == 0
    verify(rrd)
    c = rrd_counts(rrd)
    assert c["/plots/a/y_e/true"] > 0 and c["/plots/b/y_e/true"] > 0


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda p: p.stem)
def test_rerun_imports_every_scenarios_mcap_natively_with_poses(tmp_path, scenario):
    run = fly(tmp_path, scenario, scenario.stem, 10)
    rrd = tmp_path / "native.rrd"
    subprocess.run(
        [
            RERUN,
            "mcap",
            "convert",
            str(run / "run.mcap"),
            "-o",
            str(rrd),
            "--application-id",
            "uavtrack",
            "--timeline-type",
            "duration",
        ],
        check=True,
        capture_output=True,
    )
    verify(rrd)
    from rerun.chunk import RrdReader

    columns = {}
    for chunk in RrdReader(str(rrd)).stream():
        columns.setdefault(chunk.entity_path, set()).update(chunk.to_record_batch().schema.names)
    assert "InstancePoses3D:translations" in columns["/aircraft/pose"]
    assert "InstancePoses3D:quaternions" in columns["/reference/pose"]
    assert "Transform3D:translation" in columns["/tf"]
    assert "TextLog:text" in columns["/events"]


def test_a_truncated_log_replays_up_to_its_last_complete_chunk(tmp_path):
    run = fly(tmp_path, ROOT / "scenarios" / "low2010_fig5.yaml", "cut", 120)
    data = (run / "run.mcap").read_bytes()
    cut = tmp_path / "killed" / "run.mcap"
    cut.parent.mkdir()
    cut.write_bytes(data[: int(len(data) * 0.6)])
    assert main(["replay", str(cut)]) == 0
    c = rrd_counts(cut.with_suffix(".rrd"))
    full = sum(1 for t, _, _ in iter_messages(run / "run.mcap", ["/tracker"]))
    assert 0 < c["/plots/killed/x_e/true"] < full


def test_not_mcap_or_not_ours_gets_one_line_and_status_2(tmp_path, capsys):
    junk = tmp_path / "junk.mcap"
    junk.write_text("hello")
    assert main(["replay", str(junk)]) == 2
    assert capsys.readouterr().err.count("\n") == 1
    from mcap.writer import Writer

    other = tmp_path / "other.mcap"
    with open(other, "wb") as f:
        w = Writer(f)
        w.start()
        w.finish()
    assert main(["replay", str(other)]) == 2
    assert "not a uavtrack log" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "missing")]) == 2
