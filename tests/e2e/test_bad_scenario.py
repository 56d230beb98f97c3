"""Bad scenarios get one line and exit 2, naming the key or the file, and nothing is written:
the table of cases below, run through the real CLI
in this process (``cli_here``). Each range a key gained has a case just outside it here and
one just inside it in ``test_GIVEN_a_value_just_inside_its_range_WHEN_loaded_THEN_it_loads``.

Over 300 lines: why: one table of the scenario's bad inputs, read (and counted) in one place.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from aircraft import MODELS_DIR
from tests.helpers.cli import assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tracker.config import MAX_CONFIG_BYTES
from tracker.sim.scenario import load_scenario, parse_overrides

KIN = ROOT / "scenarios" / "circle_kinematic.yaml"
JSB = ROOT / "scenarios" / "straight_line.yaml"
MC = ROOT / "scenarios" / "montecarlo_fig5.yaml"
PROFILE = MODELS_DIR / "aerosonde" / "autopilot.yaml"
SHORT = ("duration_s=3", "t_settle_s=1", "trajectory.segments.0.duration_s=3")

# (id, scenario, --set overrides, words the one line must name)
SET_CASES = [
    ("sigma-inf", KIN, ["navigation.gps.sigma_x_m=.inf"], ["navigation.gps.sigma_x_m"]),
    ("gps-bias-inf", KIN, ["navigation.gps.bias_x_m=.inf"], ["navigation.gps.bias_x_m"]),
    ("gps-bias-nan", KIN, ["navigation.gps.bias_y_m=.nan"], ["navigation.gps.bias_y_m"]),
    (
        "heading-sigma-inf",
        KIN,
        ["navigation.heading.sigma_rad=.inf"],
        ["navigation.heading.sigma_rad"],
    ),
    ("gps-bias-nan", KIN, ["navigation.gps.bias_x_m=.nan"], ["navigation.gps.bias_x_m"]),
    ("kx-inf", KIN, ["tracker.gains.k_x=.inf"], ["tracker.gains.k_x"]),
    ("kx-huge", KIN, ["tracker.gains.k_x=1e6"], ["tracker.gains.k_x"]),
    ("ky-nan", KIN, ["tracker.gains.k_y=.nan"], ["tracker.gains.k_y"]),
    (
        "vmax-inf",
        KIN,
        ["tracker.envelope={v_min_mps: 20, v_max_mps: .inf}"],
        ["tracker.envelope.v_max_mps"],
    ),
    (
        "vmax-supersonic",
        KIN,
        ["tracker.envelope={v_min_mps: 20, v_max_mps: 400}"],
        ["tracker.envelope.v_max_mps"],
    ),
    ("xe-1e9", KIN, ["initial.tracking_error.x_e_m=1.0e9"], ["initial.tracking_error.x_e_m"]),
    ("ye-neg-huge", KIN, ["initial.tracking_error.y_e_m=-1e5"], ["initial.tracking_error.y_e_m"]),
    ("psie-4", KIN, ["initial.tracking_error.psi_e_rad=4"], ["initial.tracking_error.psi_e_rad"]),
    ("airspeed-inf", KIN, ["initial.airspeed_mps=.inf"], ["initial.airspeed_mps"]),
    ("omega-nan", KIN, ["trajectory.segments.0.omega_r_radps=.nan"], ["omega_r_radps"]),
    ("omega-huge", KIN, ["trajectory.segments.0.omega_r_radps=50"], ["omega_r_radps"]),
    ("vr-1e5", KIN, ["trajectory.segments.0.v_r_mps=1e5"], ["trajectory.segments.0.v_r_mps"]),
    ("segment-1e9-s", KIN, ["trajectory.segments.0.duration_s=1e9"], ["segments.0.duration_s"]),
    ("delay-nan", KIN, ["kinematic.delay_s=.nan"], ["kinematic.delay_s"]),
    ("bw-inf", KIN, ["kinematic.heading_bw_hz=.inf"], ["kinematic.heading_bw_hz"]),
    ("w20-nan", JSB, ["turbulence.wind_at_20ft_mps=.nan"], ["turbulence.wind_at_20ft_mps"]),
    ("severity-name", JSB, ["turbulence.severity=extreme"], ["turbulence.severity"]),
    ("severity-no-w20", JSB, ["turbulence.severity=5"], ["turbulence", "wind_at_20ft_mps"]),
    ("shear-order", JSB, ["wind.shear={roughness_m: 10}"], ["wind.shear", "roughness_m"]),
    ("gust-still", JSB, ["turbulence.gust={start_s: 1, rise_s: 1, decay_s: 1}"], ["gust"]),
    ("wind-1e4", KIN, ["wind.north_mps=1e4"], ["wind.north_mps"]),
    ("wind-nan", KIN, ["wind.east_mps=.nan"], ["wind.east_mps"]),
    ("duration-inf", KIN, ["duration_s=.inf"], ["duration_s"]),
    ("duration-1e12", KIN, ["duration_s=1.0e12"], ["duration_s"]),
    ("sim-hz-inf", KIN, ["sim_hz=.inf"], ["sim_hz"]),
    ("sim-hz-0", KIN, ["sim_hz=0"], ["sim_hz"]),
    ("sim-hz-neg", KIN, ["sim_hz=-120"], ["sim_hz"]),
    (
        "ticks-above-limit",
        KIN,
        ["sim_hz=1000", "duration_s=36000", "trajectory.segments.0.duration_s=36000"],
        ["duration_s * sim_hz"],
    ),
    ("fs-inf", KIN, ["trajectory.fs_hz=.inf"], ["trajectory.fs_hz"]),
    ("fc-1e9", KIN, ["tracker.fc_hz=1e9"], ["tracker.fc_hz"]),
    ("pose-hz-nan", KIN, ["log.pose_hz=.nan"], ["log.pose_hz"]),
    ("radius-inf", KIN, ["metrics.converge_radius_m=.inf"], ["metrics.converge_radius_m"]),
    ("latency-inf", KIN, ["navigation.gps.latency_s=.inf"], ["navigation.gps.latency_s"]),
    ("t-settle-inf", KIN, ["t_settle_s=.inf"], ["t_settle_s"]),
    ("psi-deg-inf", KIN, ["trajectory.start.psi_deg=.inf"], ["trajectory.start.psi_deg"]),
    ("psi-deg-1e6", KIN, ["trajectory.start.psi_deg=1e6"], ["trajectory.start.psi_deg"]),
    ("start-x-1e9", KIN, ["trajectory.start.x_m=1e9"], ["trajectory.start.x_m"]),
    ("altitude-1e6", JSB, ["altitude_m=1e6"], ["altitude_m"]),
    ("altitude-neg", KIN, ["altitude_m=-5"], ["altitude_m"]),
    ("seed-neg", KIN, ["seed=-1"], ["seed"]),
    ("seed-huge", KIN, ["seed=1e30"], ["seed"]),
    ("unclosed-list", KIN, ["duration_s=[unclosed"], ["duration_s", "YAML"]),
    ("index-out-of-range", KIN, ["trajectory.segments.5.v_r_mps=30"], ["trajectory.segments.5"]),
    ("index-not-integer", KIN, ["trajectory.segments.x.v_r_mps=30"], ["trajectory.segments.x"]),
    ("below-a-scalar", KIN, ["duration_s.x=3"], ["duration_s"]),
    ("empty-key-part", KIN, ["tracker..fc_hz=3"], ["tracker..fc_hz"]),
    ("name-with-a-tab", KIN, ["name=a\tb"], ["name", "printable"]),
    ("name-too-long", KIN, ["name=" + "n" * 201], ["name", "200"]),
    ("unknown-key", KIN, ["tracker.nonsense=3"], ["tracker.nonsense"]),
    ("aircraft-missing-xml", KIN, ["aircraft=/nope/a/a.xml"], ["aircraft", "/nope/a/a.xml"]),
    ("aircraft-unknown", JSB, ["aircraft=not_an_airframe"], ["aircraft", "not_an_airframe"]),
    (
        "mc-mean-nan",
        MC,
        ["montecarlo.initial_error.x_e_m={dist: normal, mean: .nan, std: 1}"],
        ["montecarlo.initial_error.x_e_m", "mean"],
    ),
    (
        "mc-std-neg",
        MC,
        ["montecarlo.initial_error.x_e_m={dist: normal, mean: 0, std: -1}"],
        ["montecarlo.initial_error.x_e_m", "std"],
    ),
    (
        "mc-uniform-inf",
        MC,
        ["montecarlo.wind={speed_mps: {dist: uniform, low: 0, high: .inf}}"],
        ["montecarlo.wind.speed_mps", "high"],
    ),
    ("mc-gain-inf", MC, ["montecarlo.gains={k_x: [.inf], k_y: [0.005]}"], ["montecarlo.gains.k_x"]),
    ("mc-runs-0", MC, ["montecarlo.runs=0"], ["montecarlo.runs"]),
]


@pytest.mark.parametrize(
    ("scn", "sets", "names"), [c[1:] for c in SET_CASES], ids=[c[0] for c in SET_CASES]
)
def test_GIVEN_a_bad_override_WHEN_run_THEN_one_line_naming_the_key_and_nothing_written(
    capsys, tmp_path, scn, sets, names
):
    out = tmp_path / "out"
    short = SHORT if scn == KIN else ()
    res = cli_here(capsys, "run", scn, "--quiet", "--out", out, "--set", *short, *sets)
    assert_bad_input(res, *names, nothing_at=out)
    assert not out.exists()


def _airframe(tmp_path: Path, name: str, text: str | bytes) -> Path:
    """An aircraft file in JSBSim's layout ROOT/aircraft/NAME/NAME.xml."""
    d = tmp_path / "ROOT" / "aircraft" / name
    d.mkdir(parents=True)
    xml = d / f"{name}.xml"
    (xml.write_bytes if isinstance(text, bytes) else xml.write_text)(text)
    return xml


_LAUGHS = "".join(
    f'<!ENTITY {b} "{("&" + a + ";") * 10}">' for a, b in zip("abcdefg", "bcdefgh", strict=True)
)
BAD_AIRFRAMES = [
    ("empty", "", "no element found"),
    ("not-xml", "hello, this is not XML <", "not a JSBSim aircraft file"),
    ("binary", bytes(range(256)) * 4, "not a JSBSim aircraft file"),
    (
        "xxe",
        '<?xml version="1.0"?><!DOCTYPE fdm_config [<!ENTITY x SYSTEM "file:///etc/passwd">]>'
        '<fdm_config name="x">&x;</fdm_config>',
        "undefined entity",
    ),
    (
        "billion-laughs",
        f'<?xml version="1.0"?><!DOCTYPE fdm_config [<!ENTITY a "aaaaaaaaaa">{_LAUGHS}]>'
        '<fdm_config name="x">&h;</fdm_config>',
        "amplification",
    ),
    ("foreign-root", "<html><body/></html>", "<html>"),
    ("hollow", '<fdm_config name="hollow" version="2.0"></fdm_config>', "No metrics element"),
]


@pytest.mark.parametrize(("name", "text", "why"), BAD_AIRFRAMES, ids=[c[0] for c in BAD_AIRFRAMES])
def test_GIVEN_an_aircraft_file_jsbsim_cannot_load_WHEN_run_THEN_one_line_naming_it(
    capsys, tmp_path, name, text, why
):
    xml = _airframe(tmp_path, name.replace("-", "_"), text)
    out = tmp_path / "out"
    sets = (f"aircraft={xml}", f"profile={PROFILE}", "profile_check=false", "duration_s=2")
    sets += ("t_settle_s=1",)  # the Aerosonde's profile on a renamed copy: flown anyway
    res = cli_here(capsys, "run", JSB, "--quiet", "--out", out, "--set", *sets)
    assert_bad_input(res, "aircraft", str(xml), why, nothing_at=out)
    assert "root:" not in res.err  # the XXE's entity was not expanded


def _file_case(tmp_path: Path, kind: str) -> tuple[Path, str]:
    """A bad scenario file of ``kind`` and a word of the reason."""
    path = tmp_path / f"{kind}.yaml"
    if kind == "binary":
        path.write_bytes(b"name: x\n" + bytes(range(128, 256)))
        return path, "not UTF-8"
    if kind == "too-large":
        pad = "# " + "x" * 1000 + "\n"
        path.write_text(KIN.read_text() + pad * (MAX_CONFIG_BYTES // len(pad) + 1))
        return path, "1 MiB"
    if kind == "missing":
        return path, "cannot read"
    if kind == "folder":
        path.mkdir()
        return path, "cannot read"
    if kind == "malformed":
        path.write_text("name: x\nduration_s: [1, 2\n")
        return path, "not valid YAML"
    if kind == "a-list":
        path.write_text("- 1\n- 2\n")
        return path, "mapping"
    if kind == "deep":
        path.write_text("name: " + "[" * 5000 + "]" * 5000 + "\n")
        return path, "not valid YAML"
    if kind == "empty":
        path.write_text("")
        return path, "mapping"
    raise AssertionError(kind)


FILE_CASES = ["binary", "too-large", "missing", "folder", "malformed", "a-list", "deep", "empty"]


@pytest.mark.parametrize("kind", FILE_CASES)
def test_GIVEN_a_bad_scenario_file_WHEN_run_THEN_one_line_naming_the_file(capsys, tmp_path, kind):
    path, why = _file_case(tmp_path, kind)
    out = tmp_path / "out"
    res = cli_here(capsys, "run", path, "--quiet", "--out", out)
    assert_bad_input(res, str(path), why, nothing_at=out)


PROFILE_CASES = [
    ("malformed", "kind: python\nairspeed: {kp: [1\n", "not valid YAML"),
    ("invalid", "kind: python\nenvelope: {v_min_mps: 20}\n", "more)"),  # first error + a count
    ("nan-gain", None, "airspeed.kp"),
    ("binary", b"\xff\xfe\x00kind", "not UTF-8"),
    ("a-list", "- 1\n", "mapping"),
]


@pytest.mark.parametrize(("kind", "text", "why"), PROFILE_CASES, ids=[c[0] for c in PROFILE_CASES])
def test_GIVEN_a_bad_profile_WHEN_run_THEN_one_line_naming_the_profile_and_the_error(
    capsys, tmp_path, kind, text, why
):
    prof = tmp_path / "profile.yaml"
    if text is None:  # the shipped profile with one gain made nan
        text = PROFILE.read_text().replace("airspeed: {kp: 0.3,", "airspeed: {kp: .nan,", 1)
        assert "kp: .nan" in text
    (prof.write_bytes if isinstance(text, bytes) else prof.write_text)(text)
    out = tmp_path / "out"
    res = cli_here(capsys, "run", JSB, "--quiet", "--out", out, "--set", f"profile={prof}")
    assert_bad_input(res, "profile", str(prof), why, nothing_at=out)
    assert "validation error" not in res.err  # not pydantic's dump


def test_GIVEN_an_aircraft_with_an_output_directive_WHEN_flown_THEN_its_file_never_appears(
    capsys, tmp_path
):
    """Class 12a: JSBSim would create the file an ``<output name=...>`` names at each
    ``run_ic``; the adapter removes the directive before JSBSim reads the aircraft."""
    target = tmp_path / "elsewhere" / "written_by_jsbsim.csv"
    target.parent.mkdir()
    own = (MODELS_DIR / "aerosonde" / "aerosonde.xml").read_text()
    directive = f'<output name="{target}" type="CSV" rate="20"><rates>ON</rates></output>'
    xml = _airframe(tmp_path, "outputs", own.replace("</fdm_config>", directive + "</fdm_config>"))
    out = tmp_path / "out"
    sets = (f"aircraft={xml}", f"profile={PROFILE}", "profile_check=false", "duration_s=2")
    sets += ("t_settle_s=1",)  # the Aerosonde's profile on a renamed copy: flown anyway
    res = cli_here(capsys, "run", JSB, "--quiet", "--out", out, "--set", *sets)
    assert res.rc == 0, res.err
    assert json.loads((out / "summary.json").read_text())["sim_time_s"] == 2.0
    assert not target.exists()
    assert list(target.parent.iterdir()) == []


# Each new range: a value just inside it loads (the limits are the README's).
INSIDE = [
    "initial.tracking_error.x_e_m=10000",
    "initial.tracking_error.y_e_m=-10000",
    "initial.tracking_error.psi_e_rad=3.14159",
    "trajectory.start.psi_deg=-360",
    "trajectory.start.x_m=100000",
    "trajectory.segments.0.omega_r_radps=1.0",
    "trajectory.segments.0.v_r_mps=340",
    "wind.north_mps=100",
    "altitude_m=20000",
    "seed=9007199254740992",
    "tracker.gains={k_x: 100, k_y: 10}",
    "kinematic.delay_s=10",
    "kinematic.airspeed_bw_hz=50",
    "navigation.gps.sigma_x_m=1000",
    "navigation.gps.bias_x_m=-1000",
    "sim_hz=1000",
    "tracker.envelope={v_min_mps: 1, v_max_mps: 340}",
    "metrics.lost_radius_m=100000",
]


@pytest.mark.parametrize("override", INSIDE)
def test_GIVEN_a_value_just_inside_its_range_WHEN_loaded_THEN_it_loads(override):
    [(key, value)] = parse_overrides([override])
    node = load_scenario(KIN, [(key, value)]).model_dump()
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, list | tuple) else node[part]
    assert node == value


def test_GIVEN_the_longest_flight_WHEN_loaded_THEN_it_loads():
    """duration_s = 36000 s (10 h) at the default 120 Hz: 4.3 million ticks, under 10 million."""
    sets = ["duration_s=36000", "trajectory.segments.0.duration_s=36000"]
    assert load_scenario(KIN, parse_overrides(sets)).n_ticks == 4_320_000


def test_GIVEN_a_scenario_just_under_1_MiB_WHEN_loaded_THEN_it_loads(tmp_path):
    text = KIN.read_text()
    pad = "#" * 999 + "\n"
    path = tmp_path / "big.yaml"
    path.write_text(text + pad * ((MAX_CONFIG_BYTES - len(text.encode())) // len(pad)))
    assert path.stat().st_size <= MAX_CONFIG_BYTES
    assert load_scenario(path).name == "circle_kinematic"


def test_GIVEN_a_scenario_WHEN_dumped_THEN_it_loads_back_the_same(tmp_path):
    scn = load_scenario(MC)
    path = tmp_path / "again.yaml"
    path.write_text(scn.to_yaml())
    assert load_scenario(path) == scn


@pytest.mark.parametrize("command", ["batch", "compare"])
def test_GIVEN_a_bad_profile_WHEN_batched_THEN_refused_at_load_and_nothing_written(
    capsys, tmp_path, command
):
    """The profile is loaded with the scenario: a batch refuses it whole rather than fly every
    run into the same failure."""
    prof = tmp_path / "profile.yaml"
    prof.write_text("kind: python\nairspeed: {kp: [1\n")
    out = tmp_path / "out"
    sets = (f"profile={prof}", "duration_s=2", "t_settle_s=1")
    res = cli_here(capsys, command, MC, "--runs", "2", "--out", out, "--quiet", "--set", *sets)
    # one line, before any run, and the batch's folder is never made (class 4)
    assert_bad_input(res, "profile", str(prof), "not valid YAML")
    assert not out.exists()
