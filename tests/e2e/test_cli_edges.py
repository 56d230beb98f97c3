"""The edges an adversarial review found: a stdout that cannot take the output, a
current folder that is gone, no arguments at all, numbers in range that cannot be computed
with, a figure format matplotlib lacks, and tune told to write over the airframe it reads."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from tests.helpers.cli import EXIT_BAD_INPUT, EXIT_FLIGHT, assert_bad_input, cli, cli_here
from tests.helpers.paths import ROOT

DESIGN = ("design", "--airspeed-bw-hz", "0.3", "--heading-bw-hz", "0.2", "--vr-mps", "25")


def _into(cmd: list[str], stdout, cwd=ROOT) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONWARNINGS="ignore")
    return subprocess.run(
        [sys.executable, "-m", "tracker.cli", *cmd],
        cwd=cwd,
        env=env,
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        timeout=120,
        check=False,
    )


@pytest.mark.parametrize("argv", [(*DESIGN, "--json"), DESIGN, ("modes", "--json")])
def test_a_full_stdout_is_one_line_and_exit_1(argv):
    with open("/dev/full", "w") as full:
        p = _into(list(argv), full)
    assert "Traceback" not in p.stderr, p.stderr
    assert p.returncode == EXIT_FLIGHT
    assert p.stderr.strip() == "uavtrack-sim: error: stdout: cannot write (No space left on device)"


def test_a_closed_pipe_on_stdout_is_one_line_and_exit_1():
    """``| head -c 1``: the reader is gone before the output is written."""
    r, w = os.pipe()
    os.close(r)
    with os.fdopen(w, "w") as pipe:
        p = _into([*DESIGN, "--json"], pipe)
    assert "Traceback" not in p.stderr, p.stderr
    assert p.returncode == EXIT_FLIGHT
    assert p.stderr.strip() == "uavtrack-sim: error: stdout: cannot write (Broken pipe)"


def test_a_current_folder_that_is_gone_is_one_line(tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()

    def leave_a_removed_folder() -> None:  # in the child, before the interpreter starts
        os.chdir(gone)
        os.rmdir(gone)

    p = subprocess.run(
        [sys.executable, "-m", "tracker.cli", "run", "x.yaml"],
        env=dict(os.environ, PYTHONPATH=str(ROOT)),
        preexec_fn=leave_a_removed_folder,  # noqa: PLW1509  (no threads to worry about here)
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert "Traceback" not in p.stderr, p.stderr
    assert p.returncode == EXIT_BAD_INPUT
    assert p.stderr.strip() == "uavtrack-sim: error: the current folder no longer exists"


def test_no_arguments_is_one_line_on_stderr_and_the_usage_on_stdout():
    res = cli()
    assert res.rc == EXIT_BAD_INPUT
    assert res.err_lines == [
        "uavtrack-sim: error: give a command or a scenario file (the list above)"
    ]
    assert "usage: uavtrack-sim" in res.out


@pytest.mark.parametrize(
    ("extra", "names"),
    [
        (("--heading-bw-hz", "5e-324"), ["too close to 0", "--heading-bw-hz"]),
        (("--separation", "1e308"), ["--separation", "1000"]),
        (("--sampling-factor", "1e308"), ["--sampling-factor", "1000"]),
    ],
)
@pytest.mark.parametrize("json_flag", [(), ("--json",)], ids=["table", "json"])
def test_design_numbers_in_range_that_cannot_be_computed_are_one_line(
    capsys, extra, names, json_flag
):
    res = cli_here(capsys, *DESIGN, *extra, *json_flag)
    assert_bad_input(res, *names)


@pytest.mark.parametrize("seconds", ["0.004", "1e-5", "0.5"])
def test_bench_refuses_a_run_too_short_to_time(capsys, seconds):
    res = cli_here(capsys, "bench", "--seconds", seconds, "--repeats", "1")
    assert_bad_input(res, "--seconds", "[1, 36000]")


@pytest.mark.parametrize("name", ["fig.txt", "fig", "profile.yaml"])
def test_identify_refuses_a_figure_format_before_identifying(capsys, tmp_path, name):
    res = cli_here(capsys, "identify", "--plot", tmp_path / name)
    assert_bad_input(res, "--plot", "png", nothing_at=tmp_path)


def test_tune_never_writes_over_the_airframe_it_reads(capsys, tmp_path):
    from aircraft.airframe_files import check_airframe

    src = check_airframe("c172x")
    root = tmp_path / "aircraft" / "c172x"
    shutil.copytree(src.parent, root)
    xml = root / src.name
    before = xml.read_bytes()
    res = cli_here(capsys, "tune", "--aircraft", xml, "--out", xml, "--quiet", "--coarse")
    assert_bad_input(res, "--out", "airframe's own file")
    assert xml.read_bytes() == before


@pytest.mark.parametrize("argv", [("replay", ""), ("replay", " "), ("replay", ".", "--rrd", "")])
def test_replay_refuses_an_empty_path_instead_of_reading_the_current_folder(capsys, argv):
    res = cli_here(capsys, *argv)
    assert_bad_input(res, "empty path")


@pytest.mark.jsbsim
def test_a_log_rate_that_is_not_whole_aircraft_steps_is_refused_for_a_flight_and_a_fleet(
    capsys, tmp_path
):
    """log.state_hz = 40 Hz on the aerosonde's 20 Hz step: one vehicle's run and a fleet's
    are refused alike, naming the key and the step rate, nothing flown."""
    from tests.helpers.fleet import CIRCLES
    from tracker.flight.run import run_scenario
    from tracker.sim.scenario import ScenarioError, load_scenario

    sets = ("log.state_hz=40", "duration_s=20", "t_settle_s=0")
    res = cli_here(capsys, "run", ROOT / "scenarios" / "low2010_auto.yaml", "--out",
                   tmp_path / "one", "--quiet", "--set", *sets)  # fmt: skip
    assert_bad_input(res, "log: state_hz", "(20 Hz)", nothing_at=tmp_path / "one")
    fleet = load_scenario({**CIRCLES, "log": {"state_hz": 40}})
    with pytest.raises(ScenarioError, match=r"log: state_hz and pose_hz .* \(20 Hz\)"):
        run_scenario(fleet, tmp_path / "fleet", progress=False)
