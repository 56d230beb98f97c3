"""Help that helps: every flag and positional of every command says its unit and default (or
that it is required), ``--version`` prints the installed version, a misspelt key, law,
aircraft or scenario file gets "did you mean ...?", ``report`` on a compare folder reports
every law, and ``replay`` on a batch that kept no log says which ``--logs`` keeps them."""

from __future__ import annotations

import argparse
import json
from importlib.metadata import version

import pytest

from tests.helpers.cli import EXIT_OK, assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tracker.cli.main import build_parser

UNITS = ("_mps", "_m", "_hz", "_deg", "_deg_s", "_s", "_radps")  # a flag's unit suffix


def _actions(parser: argparse.ArgumentParser, name: str):
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sub, p in a.choices.items():
                yield from _actions(p, f"{name} {sub}")
        elif a.dest not in ("help", "version"):
            yield name, a


def test_every_flag_and_positional_says_its_default_or_that_it_is_required():
    found = list(_actions(build_parser(), "uavtrack-sim"))
    assert len(found) > 60  # every command's, not the top parser's alone
    for command, a in found:
        flag = "/".join(a.option_strings) or a.dest
        text = a.help or ""
        assert "default" in text or "required" in text, (command, flag, text)
        unit = next((u for u in UNITS if flag.replace("-", "_").endswith(u)), None)
        if unit is not None and a.type is not None:  # a number with a unit: said in words
            assert any(w in text for w in ("m/s", " m", "Hz", "deg", " s", "rad/s", "s,")), (
                command,
                flag,
                text,
            )


def test_version_prints_the_installed_version(capsys):
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"uavtrack-sim {version('uavtrack-sim')}"
    res = cli_here(capsys, "--version")
    assert res.rc == EXIT_OK and res.out.strip().endswith(version("uavtrack-sim"))


def test_a_scenario_file_named_without_its_folder_gets_the_shipped_one(
    capsys, tmp_path, monkeypatch
):
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    monkeypatch.chdir(tmp_path)
    res = cli_here(capsys, "run", "low2010_auto")
    assert_bad_input(res, "low2010_auto", "did you mean scenarios/low2010_auto.yaml?")
    assert not (tmp_path / "runs").exists()


def test_a_misspelt_key_law_or_aircraft_gets_the_known_name(capsys, tmp_path):
    scn = ROOT / "scenarios" / "circle_kinematic.yaml"
    res = cli_here(capsys, "run", scn, "--set", "duraton_s=5", "--out", tmp_path / "o")
    assert_bad_input(res, "duraton_s", "did you mean duration_s?", nothing_at=tmp_path / "o")
    res = cli_here(capsys, "compare", scn, "--laws", "low2010,npgf", "--out", tmp_path / "c")
    assert_bad_input(res, "npgf", "did you mean npfg?", nothing_at=tmp_path / "c")
    res = cli_here(capsys, "trim", "--aircraft", "j3cub", "--airspeed-mps", "25")
    assert_bad_input(res, "j3cub", "did you mean J3Cub?")
    res = cli_here(capsys, "run", scn, "--set", "aircraft=c172", "--out", tmp_path / "o")
    assert_bad_input(res, "c172", "did you mean c172x?")


def _kinematic(tmp_path, runs: int) -> str:
    raw = {
        "name": "k",
        "aircraft": "kinematic",
        "duration_s": 12,
        "t_settle_s": 6,
        "initial": {"tracking_error": {"y_e_m": 10.0}},
        "trajectory": {"segments": [{"duration_s": 12, "v_r_mps": 25.0}]},
        "montecarlo": {"runs": runs},
    }
    path = tmp_path / "k.yaml"
    path.write_text(json.dumps(raw))
    return str(path)


@pytest.mark.jsbsim
def test_report_on_a_compare_folder_reports_every_law(capsys, tmp_path):
    scn, out = _kinematic(tmp_path, 1), tmp_path / "cmp"
    laws = ("low2010", "low2010_wind")  # both fly the kinematic aircraft
    res = cli_here(capsys, "compare", scn, "--laws", ",".join(laws), "--out", out, "--quiet")
    assert res.rc == EXIT_OK, res.err
    res = cli_here(capsys, "report", out, "--no-plots")
    assert res.rc == EXIT_OK, res.err
    heads = [line for line in res.out.splitlines() if line.startswith("law ")]
    assert heads == [f"law {law} ({out / law}):" for law in laws]
    assert res.out.count("runs 1, completed 1") == 2
    res = cli_here(capsys, "report", out, "--json", "--no-plots")
    table = json.loads(res.out)
    assert list(table) == list(laws) and all(table[law]["runs"] == 1 for law in laws)


@pytest.mark.jsbsim
def test_replay_of_a_batch_that_kept_no_log_says_which_logs_option_keeps_them(capsys, tmp_path):
    out = tmp_path / "b"
    res = cli_here(capsys, "batch", _kinematic(tmp_path, 1), "--logs", "none", "--out", out)
    assert res.rc == EXIT_OK, res.err
    res = cli_here(capsys, "replay", out)
    assert_bad_input(res, str(out), "--logs first", "--logs all", "new --out")
    assert not list(out.glob("*.rrd"))
