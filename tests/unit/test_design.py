"""Gain and sample-rate design, eqs. (26)-(28), and its CLI."""

import json
import math

import pytest

from tracker.cli.main import main
from tracker.laws.design import design_gains


def test_paper_numbers_give_the_bounds_and_flag_the_papers_kx():
    d = design_gains(0.3, 0.2, 25.0, kx=0.54, ky=0.005, fc_hz=5.0, fs_hz=50.0)
    assert d.ky_max == pytest.approx(0.01005, rel=1e-3)
    assert d.kx_max == pytest.approx(0.377, rel=1e-3)
    assert d.bh_radps == pytest.approx(0.54)
    assert d.fc_min_hz == pytest.approx(2.578, rel=1e-3)
    assert d.lateral_bw_radps == pytest.approx(0.125)
    assert len(d.violations) == 1 and "k_x" in d.violations[0] and "eq. 26" in d.violations[0]


def test_auto_design_takes_the_stated_fraction_of_each_bound_and_satisfies_the_rules():
    d = design_gains(0.3, 0.2, 25.0, fraction=0.5)
    assert d.kx == pytest.approx(0.5 * d.kx_max) and d.ky == pytest.approx(0.5 * d.ky_max)
    assert d.violations == ()
    assert 2 * math.pi * d.fc_min_hz == pytest.approx(30 * d.bh_radps)


def test_factors_are_parameters():
    d = design_gains(0.3, 0.2, 25.0, separation=10.0, sampling_factor=20.0)
    assert d.kx_max == pytest.approx(0.3 * 2 * math.pi / 10)
    assert d.fc_min_hz == pytest.approx(20 * d.bh_radps / (2 * math.pi))


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(fc_hz=5.0, fs_hz=12.0), "natural number"),
        (dict(fc_hz=5.0, fs_hz=2.5), "natural number"),
        (dict(fc_hz=0.5), "eq. 28"),
        (dict(ky=0.02), "eq. 27"),
        (dict(omega_r_max_radps=1.5), "omega_r"),
    ],
)
def test_each_rule_reports_a_readable_violation_and_nothing_is_corrected(kwargs, needle):
    d = design_gains(0.3, 0.2, 25.0, kx=0.1, **{"ky": 0.005, **kwargs})
    assert any(needle in v for v in d.violations), d.violations
    assert d.ky == kwargs.get("ky", 0.005)  # never silently corrected


def test_cli_json_has_the_documented_keys(capsys):
    rc = main(
        "design --airspeed-bw-hz 0.3 --heading-bw-hz 0.2 --vr-mps 25 "
        "--kx 0.54 --ky 0.005 --fc-hz 5 --fs-hz 50 --json".split()
    )
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("kx_max", "ky_max", "kx", "ky", "bh_radps", "fc_min_hz", "violations"):
        assert key in out
    assert out["kx"] == 0.54 and len(out["violations"]) == 1


def test_cli_table_and_bad_input(capsys):
    assert main("design --airspeed-bw-hz 0.3 --heading-bw-hz 0.2 --vr-mps 25".split()) == 0
    assert "all design rules hold" in capsys.readouterr().out
    assert main("design --airspeed-bw-hz 0 --heading-bw-hz 0.2 --vr-mps 25".split()) == 2
    err = capsys.readouterr().err
    # the flag the user typed is named
    assert err.count("\n") == 1 and "--airspeed-bw-hz" in err


def test_cli_checks_the_references_feasibility_when_given_the_aircraft_limits(capsys):
    args = (
        "design --airspeed-bw-hz 0.6 --heading-bw-hz 0.338 --vr-mps 25 --omega-r-max-radps 0.22 "
        "--bank-limit-deg 35 --envelope-mps 20 35 --wind-mps 12"
    ).split()
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    v = out["violations"]
    assert len(v) == 3 and "29.3 deg" in v[0] and "V_r - |W|" in v[1] and "V_r + |W|" in v[2]
    assert out["airspeed_needed_mps"] == [13.0, 37.0] and out["wind_mps"] == 12.0
    assert main(args) == 0
    table = capsys.readouterr().out
    assert "29.3 deg (limit 35 deg)" in table and "13 to 37 m/s" in table
    assert main([*args[:-5], "--envelope-mps", "35", "20"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "envelope_mps" in err
