"""Bad arguments of the single-shot commands (``design``, ``trim``, ``modes``, ``identify``,
``tune``, ``bench``) get one line naming the flag or the file and exit 2, before any work and
with nothing written: the table below, through the real CLI in this
process (``cli_here``)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers.cli import UNPRIVILEGED, assert_bad_input, cli, cli_here, needs_unprivileged

DESIGN = ("design", "--airspeed-bw-hz", "0.3", "--heading-bw-hz", "0.2", "--vr-mps", "25")


def _with(base: tuple[str, ...], flag: str, value: str) -> tuple[str, ...]:
    """``base`` with ``flag``'s value replaced (or the flag added)."""
    args = list(base)
    if flag in args:
        args[args.index(flag) + 1] = value
    else:
        args += [flag, value]
    return tuple(args)


# (id, argv, words the one line must name); "{tmp}" is the test's own folder
CASES = [
    ("design-bw-nan", _with(DESIGN, "--airspeed-bw-hz", "nan"), ["--airspeed-bw-hz", "nan"]),
    ("design-bw-neg", _with(DESIGN, "--airspeed-bw-hz", "-1"), ["--airspeed-bw-hz"]),
    ("design-bw-zero", _with(DESIGN, "--heading-bw-hz", "0"), ["--heading-bw-hz"]),
    ("design-bw-inf", _with(DESIGN, "--heading-bw-hz", "inf"), ["--heading-bw-hz"]),
    ("design-vr-inf", _with(DESIGN, "--vr-mps", "inf"), ["--vr-mps"]),
    ("design-vr-text", _with(DESIGN, "--vr-mps", "fast"), ["--vr-mps", "fast"]),
    ("design-kx-neg", _with(DESIGN, "--kx", "-0.5"), ["--kx"]),
    ("design-fc-nan", _with(DESIGN, "--fc-hz", "nan"), ["--fc-hz"]),
    ("design-fraction-inf", _with(DESIGN, "--fraction", "inf"), ["--fraction"]),
    ("design-wind-neg", _with(DESIGN, "--wind-mps", "-3"), ["--wind-mps"]),
    ("design-omega-nan", _with(DESIGN, "--omega-r-max-radps", "nan"), ["--omega-r-max-radps"]),
    ("design-envelope-inf", (*DESIGN, "--envelope-mps", "20", "inf"), ["--envelope-mps"]),
    ("design-bw-huge", _with(DESIGN, "--airspeed-bw-hz", "1e300"), ["--airspeed-bw-hz", "50"]),
    ("design-bank-limit-huge", _with(DESIGN, "--bank-limit-deg", "1e300"), ["--bank-limit-deg"]),
    ("design-fraction-2", _with(DESIGN, "--fraction", "2"), ["fraction"]),
    ("design-envelope-reversed", (*DESIGN, "--envelope-mps", "30", "20"), ["envelope"]),
    ("design-missing-vr", DESIGN[:5], ["--vr-mps", "required"]),
    ("design-unknown-flag", (*DESIGN, "--bogus", "1"), ["--bogus"]),
    ("trim-airspeed-nan", ("trim", "--airspeed-mps", "nan"), ["--airspeed-mps"]),
    ("trim-airspeed-neg", ("trim", "--airspeed-mps", "-5"), ["--airspeed-mps"]),
    ("trim-airspeed-huge", ("trim", "--airspeed-mps", "1e300"), ["--airspeed-mps"]),
    (
        "trim-altitude-inf",
        ("trim", "--airspeed-mps", "25", "--altitude-m", "inf"),
        ["--altitude-m"],
    ),
    (
        "trim-altitude-neg",
        ("trim", "--airspeed-mps", "25", "--altitude-m", "-10"),
        ["--altitude-m"],
    ),
    (
        "trim-heading-nan",
        ("trim", "--airspeed-mps", "25", "--heading-deg", "nan"),
        ["--heading-deg"],
    ),
    ("trim-bank-huge", ("trim", "--airspeed-mps", "25", "--bank-deg", "1e300"), ["--bank-deg"]),
    (
        "trim-turn-rate-huge",
        ("trim", "--airspeed-mps", "25", "--turn-rate-deg-s=-1e300"),
        ["--turn-rate-deg-s"],
    ),
    ("trim-bank-inf", ("trim", "--airspeed-mps", "25", "--bank-deg", "inf"), ["--bank-deg"]),
    (
        "trim-bank-and-rate",
        ("trim", "--airspeed-mps", "25", "--bank-deg", "10", "--turn-rate-deg-s", "3"),
        ["--turn-rate-deg-s", "--bank-deg"],
    ),
    (
        "trim-aircraft-missing",
        ("trim", "--airspeed-mps", "25", "--aircraft", "{tmp}/a/a.xml"),
        ["{tmp}/a/a.xml"],
    ),
    (
        "trim-aircraft-unknown",
        ("trim", "--airspeed-mps", "25", "--aircraft", "zeppelin"),
        ["zeppelin"],
    ),
    ("trim-aircraft-empty", ("trim", "--airspeed-mps", "25", "--aircraft", "{empty}"), ["{empty}"]),
    (
        "trim-profile-missing",
        ("trim", "--airspeed-mps", "25", "--profile", "{tmp}/p.yaml"),
        ["--profile", "{tmp}/p.yaml"],
    ),
    (
        "trim-profile-malformed",
        ("trim", "--airspeed-mps", "25", "--profile", "{bad_profile}"),
        ["profile", "{bad_profile}"],
    ),
    (
        "trim-far-turn",
        ("trim", "--airspeed-mps", "200", "--bank-deg", "60"),
        ["cannot trim", "bank"],
    ),
    ("modes-airspeed-zero", ("modes", "--airspeed-mps", "0"), ["--airspeed-mps"]),
    ("modes-altitude-nan", ("modes", "--altitude-m", "nan"), ["--altitude-m"]),
    ("modes-untrimmable", ("modes", "--airspeed-mps", "340"), ["cannot trim at 340 m/s"]),
    ("identify-airspeed-inf", ("identify", "--airspeed-mps", "inf"), ["--airspeed-mps"]),
    ("identify-plot-folder", ("identify", "--plot", "{tmp}"), ["--plot", "folder"]),
    (
        "identify-plot-no-folder",
        ("identify", "--plot", "{tmp}/no/fig.png"),
        ["--plot", "does not exist"],
    ),
    (
        "identify-write-folder",
        ("identify", "--write-profile", "{tmp}"),
        ["--write-profile", "folder"],
    ),
    (
        "identify-write-no-folder",
        ("identify", "--write-profile", "{tmp}/no/p.yaml"),
        ["--write-profile", "does not exist"],
    ),
    (
        "identify-profile-malformed",
        ("identify", "--profile", "{bad_profile}"),
        ["profile", "{bad_profile}"],
    ),
    ("tune-out-folder", ("tune", "--aircraft", "c172x", "--out", "{tmp}"), ["--out", "folder"]),
    (
        "tune-out-no-folder",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/no/p.yaml"),
        ["--out", "does not exist"],
    ),
    (
        "tune-rate-zero",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--rate-hz", "0"),
        ["--rate-hz"],
    ),
    (
        "tune-speeds-neg",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--speeds", "-1"),
        ["--speeds"],
    ),
    (
        "tune-speeds-text",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--speeds", "x"),
        ["--speeds"],
    ),
    (
        "tune-altitude-nan",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--altitude-m", "nan"),
        ["--altitude-m"],
    ),
    (
        "tune-aircraft-unknown",
        ("tune", "--aircraft", "zeppelin", "--out", "{tmp}/p.yaml", "--quiet"),
        ["--aircraft", "zeppelin"],
    ),
    (
        "tune-speeds-two",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--speeds", "2"),
        ["--speeds", "[3, 20]"],
    ),
    (
        "tune-rate-huge",
        ("tune", "--aircraft", "c172x", "--out", "{tmp}/p.yaml", "--rate-hz", "1e9"),
        ["--rate-hz"],
    ),
    ("bench-seconds-nan", ("bench", "--seconds", "nan"), ["--seconds"]),
    ("bench-seconds-neg", ("bench", "--seconds", "-1"), ["--seconds"]),
    ("bench-seconds-inf", ("bench", "--seconds", "inf"), ["--seconds"]),
    ("bench-repeats-zero", ("bench", "--repeats", "0"), ["--repeats"]),
    ("run-seed-text", ("run", "scenarios/circle_kinematic.yaml", "--seed", "x"), ["--seed"]),
    ("no-such-scenario", ("{tmp}/nope.yaml",), ["{tmp}/nope.yaml"]),
]


@pytest.fixture
def files(tmp_path: Path) -> dict[str, str]:
    """The test's folder and a few bad files in it (a folder of its own for the outputs)."""
    work = tmp_path / "work"
    work.mkdir()
    empty = tmp_path / "ROOT" / "aircraft" / "empty" / "empty.xml"
    empty.parent.mkdir(parents=True)
    empty.write_text("")
    bad_profile = tmp_path / "bad_profile.yaml"
    bad_profile.write_text("kind: python\nairspeed: {kp: [1\n")
    return {"tmp": str(work), "empty": str(empty), "bad_profile": str(bad_profile)}


@pytest.mark.parametrize(("argv", "names"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_GIVEN_a_bad_argument_WHEN_the_command_runs_THEN_one_line_naming_it_and_nothing_written(
    capsys, files, argv, names
):
    res = cli_here(capsys, *(a.format(**files) for a in argv))
    assert_bad_input(res, *(n.format(**files) for n in names), nothing_at=Path(files["tmp"]))


@needs_unprivileged
@pytest.mark.parametrize(
    "argv",
    [
        ("tune", "--aircraft", "c172x", "--out", "{ro}/p.yaml"),
        ("identify", "--plot", "{ro}/fig.png"),
        ("identify", "--write-profile", "{ro}/p.yaml"),
    ],
)
def test_GIVEN_an_unwritable_folder_WHEN_written_to_THEN_one_line_and_nothing_flown(tmp_path, argv):
    """In a real process without root's privileges (``UNPRIVILEGED``), so it runs as root."""
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        res = cli(*(a.format(ro=ro) for a in argv), prefix=UNPRIVILEGED)
        assert_bad_input(res, str(ro), "not writable", nothing_at=ro)
    finally:
        ro.chmod(0o700)


def test_GIVEN_help_WHEN_asked_THEN_exit_0_and_the_usage_on_stdout(capsys):
    res = cli_here(capsys, "trim", "--help")
    assert res.rc == 0 and "--airspeed-mps" in res.out and res.err == ""


# What the user's terminal gets, from a fresh process: JSBSim writes some complaints with C++
# streams straight to file descriptor 2, which only a real process shows. The c172x at 5 m/s:
# without ``held_notices`` its ignored-<output> notice came before the error line.
IN_A_PROCESS = [
    ("far-turn", ("trim", "--airspeed-mps", "25", "--bank-deg", "80"), ["cannot trim"]),
    ("c172x-too-slow", ("trim", "--aircraft", "c172x", "--airspeed-mps", "5"), ["cannot trim"]),
    ("hollow-airframe", ("trim", "--airspeed-mps", "25", "--aircraft", "{hollow}"), ["No metrics"]),
]


@pytest.mark.parametrize(
    ("argv", "names"), [c[1:] for c in IN_A_PROCESS], ids=[c[0] for c in IN_A_PROCESS]
)
def test_GIVEN_a_failure_inside_jsbsim_WHEN_run_in_a_process_THEN_stderr_is_one_line(
    tmp_path, argv, names
):
    hollow = tmp_path / "ROOT" / "aircraft" / "hollow" / "hollow.xml"
    hollow.parent.mkdir(parents=True)
    hollow.write_text('<fdm_config name="hollow" version="2.0"></fdm_config>')
    res = cli(*(a.format(hollow=hollow) for a in argv), cwd=tmp_path)
    assert_bad_input(res, *names)
    assert res.out == ""


WARN_THEN = """
import sys, warnings
import tracker.laws.design as design
from tracker.cli.main import main

def design_gains(*args, **kwargs):
    warnings.warn("a warning of the work", RuntimeWarning)
    if sys.argv[1] == "fail":
        raise ValueError("fraction must be in (0, 1), got 2.0")
    return ORIGINAL(*args, **kwargs)

ORIGINAL, design.design_gains = design.design_gains, design_gains
sys.exit(main("design --airspeed-bw-hz 0.3 --heading-bw-hz 0.2 --vr-mps 25 --json".split()))
"""


@pytest.mark.parametrize("outcome", ["fail", "succeed"])
def test_GIVEN_a_python_warning_WHEN_the_command_fails_THEN_only_the_error_line(outcome):
    """Python's warnings (numpy's, matplotlib's) are held back: said after a command that
    did not end in bad input, dropped with the work a bad input abandoned."""
    env = dict(os.environ, PYTHONWARNINGS="default")
    p = subprocess.run(
        [sys.executable, "-c", WARN_THEN, outcome], capture_output=True, text=True, env=env
    )
    if outcome == "fail":
        assert p.returncode == 2
        assert p.stderr.splitlines() == ["uavtrack-sim: error: fraction must be in (0, 1), got 2.0"]
    else:
        assert p.returncode == 0 and "a warning of the work" in p.stderr
