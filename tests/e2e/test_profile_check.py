"""A profile knows the airframe it was made for: flown on another (the c172x with the
Aerosonde's gains) it is refused with one line, ``profile_check: false`` flies it with a
warning; a profile whose loops missed their targets when tuned says so before the flight.
The shipped profiles' records match their airframes as they are."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
import yaml

from aircraft import MODELS_DIR
from autopilot.profile import (
    DERIVED_MARK,
    airframe_mismatch,
    airframe_record,
    load_profile,
)
from autopilot.profile_sections import TuneReport
from tests.helpers.cli import assert_bad_input, cli
from tests.helpers.paths import ROOT
from tracker.sim.scenario import ScenarioError, load_scenario

AEROSONDE_PROFILE = MODELS_DIR / "aerosonde" / "autopilot.yaml"
C172X = ROOT / "scenarios" / "c172x_circle.yaml"
SHORT = ["--set", "duration_s=6", "--set", "t_settle_s=0"]


@pytest.mark.parametrize("path", sorted(MODELS_DIR.glob("*/*autopilot.yaml")), ids=str)
def test_every_shipped_profile_records_its_airframe_as_it_is(path):
    """Fails when an airframe's XML changes without its profile being tuned again."""
    prof = load_profile(path)
    assert prof.airframe is not None and prof.airframe.name == path.parent.name
    assert airframe_mismatch(prof, path.parent.name) is None
    assert prof.airframe == airframe_record(path.parent.name)


def test_a_profile_on_another_airframe_or_a_changed_one_is_a_mismatch(tmp_path):
    prof = load_profile(AEROSONDE_PROFILE)
    assert "'aerosonde', not 'c172x'" in airframe_mismatch(prof, "c172x")
    src = MODELS_DIR / "aerosonde" / "aerosonde.xml"
    edited = tmp_path / "aerosonde" / "aerosonde.xml"
    edited.parent.mkdir()
    text = src.read_text()
    edited.write_text(text.replace("</fdm_config>", "<!-- edited --></fdm_config>"))
    assert "changed since it was tuned" in airframe_mismatch(prof, str(edited))
    # a copy that declares the recorded file its source (a Monte-Carlo run's scaled mass)
    derived = text.replace("?>\n", f"?>\n<!-- {DERIVED_MARK}{prof.airframe.xml_sha256} -->\n", 1)
    edited.write_text(derived.replace("</fdm_config>", "<!-- scaled --></fdm_config>"))
    assert airframe_mismatch(prof, str(edited)) is None


def test_the_monte_carlo_scaled_airframe_keeps_its_profile(tmp_path):
    from tracker.batch.montecarlo import scaled_airframe

    xml = scaled_airframe("aerosonde", 1.2, 0.9, tmp_path)
    assert xml.read_bytes() != (MODELS_DIR / "aerosonde" / "aerosonde.xml").read_bytes()
    assert airframe_mismatch(load_profile(AEROSONDE_PROFILE), str(xml)) is None


def test_a_report_that_claims_its_targets_met_while_a_loop_misses_is_refused():
    loop = {"limited_by": "x", "points": [], "missed": ["overshoot 123 % at 40 m/s"]}
    with pytest.raises(ValueError, match="targets_met"):
        TuneReport.model_validate({"speeds_mps": [40.0], "loops": {"pitch": loop}})
    rep = TuneReport.model_validate(
        {"speeds_mps": [40.0], "loops": {"pitch": loop}, "targets_met": False}
    )
    assert rep.misses() == ["the pitch loop misses overshoot 123 % at 40 m/s"]


def test_the_c172x_with_the_aerosondes_profile_is_refused_in_one_line(tmp_path):
    with pytest.raises(ScenarioError, match="profile_check=false"):
        load_scenario(C172X, [("profile", str(AEROSONDE_PROFILE))])
    out = tmp_path / "out"
    res = cli(C172X, "--out", out, "--quiet", "--set", f"profile={AEROSONDE_PROFILE}", *SHORT)
    assert_bad_input(res, "aerosonde", "c172x", "profile_check=false", nothing_at=out)


def _flight_output(*args) -> tuple[int, list[str]]:
    """Exit status and the lines of stdout and stderr merged, in the order written."""
    p = subprocess.run(
        [sys.executable, "-m", "tracker.cli", *map(str, args)],
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=300,
        env=dict(os.environ, TQDM_DISABLE="1", PYTHONWARNINGS="ignore"),
    )
    return p.returncode, p.stdout.splitlines()


@pytest.mark.jsbsim
def test_profile_check_false_flies_the_mismatch_with_a_warning_before_the_flight(tmp_path):
    out = tmp_path / "out"
    rc, lines = _flight_output(
        C172X, "--out", out, "--force", "--set", f"profile={AEROSONDE_PROFILE}",
        "--set", "profile_check=false", *SHORT,
    )  # fmt: skip
    assert rc == 0, lines
    warn = [i for i, line in enumerate(lines) if "flown anyway (profile_check: false)" in line]
    assert len(warn) == 1 and "'aerosonde', not 'c172x'" in lines[warn[0]], lines
    table = next(i for i, line in enumerate(lines) if line.startswith("status"))
    assert warn[0] < table  # said as the scenario loads, not after the flight
    assert (out / "summary.json").is_file()


@pytest.mark.jsbsim
def test_a_profile_tuned_short_of_its_targets_says_so_before_the_flight(tmp_path):
    raw = yaml.safe_load(AEROSONDE_PROFILE.read_text())
    loop = {"limited_by": "x", "points": [], "missed": ["overshoot 123 % at 25 m/s"]}
    raw["tuned"] = {"speeds_mps": [25.0], "loops": {"pitch": loop}, "targets_met": False}
    poor = tmp_path / "poor.yaml"
    poor.write_text(yaml.safe_dump(raw))
    scn = ROOT / "scenarios" / "low2010_fig5.yaml"
    rc, lines = _flight_output(scn, "--out", tmp_path / "out", "--set", f"profile={poor}", *SHORT)
    assert rc == 0, lines
    warn = [i for i, line in enumerate(lines) if "targets_met: false" in line]
    assert len(warn) == 1 and "the pitch loop misses overshoot 123 %" in lines[warn[0]], lines
    assert warn[0] < next(i for i, line in enumerate(lines) if line.startswith("status"))
