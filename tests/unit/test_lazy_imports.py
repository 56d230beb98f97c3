"""GIVEN a fresh interpreter, WHEN the package or the command line's parser is imported (what
``uavtrack-sim --help`` and every bad-flag error pay for), THEN no heavy library comes with
it: each command imports what it uses when it runs. Likewise a scenario is validated without
its flight model, a mistyped file name is refused before any model is built, and the first
step of a flight imports only the blocks it flies (the bench's start-up figure: imports of
modules, never wall time, are what a test holds)."""

from __future__ import annotations

import json
import subprocess
import sys

from tests.helpers.paths import ROOT

HEAVY = ("matplotlib", "scipy", "control", "rerun")
# the parser needs none of these either: a bad flag is refused before any model is built
PARSER_FREE = (*HEAVY, "numpy", "pydantic", "jsbsim", "mcap", "yaml")


SCENARIO = ROOT / "scenarios" / "low2010_auto.yaml"  # JSBSim, law low2010, estimator none
# the blocks that flight does not fly: other laws, the EKF, the kinematic aircraft
NOT_FLOWN = (
    "tracker.laws.l1",
    "tracker.laws.npfg",
    "tracker.laws.vector_field",
    "tracker.laws.kanayama",
    "tracker.laws.low2010_wind",
    "tracker.laws.guidance",
    "tracker.navigation.ekf",
    "tracker.navigation.ekf_design",
    "tracker.navigation.ekf_nav",
    "tracker.navigation.ekf_nav_py",
    "aircraft.kinematic",
)
# the flight model and what only it needs: a scenario is validated without them
FLIGHT_MODEL = ("jsbsim", "aircraft.jsbsim_load", "aircraft.trim", "tracker.sim.plant_jsbsim")


def _modules(code: str) -> set[str]:
    """Every module ``code`` leaves imported in a fresh interpreter (run from the root)."""
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    return set(json.loads(out.stdout.splitlines()[-1]))


def _imported(code: str) -> set[str]:
    return {m.split(".")[0] for m in _modules(code)}


def test_importing_tracker_brings_no_heavy_library():
    assert not _imported("import tracker") & set(HEAVY)


def test_the_cli_parser_imports_no_model_or_numerics():
    mods = _modules("from tracker.cli.main import build_parser\nbuild_parser()")
    top = {m.split(".")[0] for m in mods}
    assert not top & set(PARSER_FREE), sorted(top & set(PARSER_FREE))
    assert "importlib.metadata" not in mods  # --version looks the version up when asked


def test_a_missing_scenario_file_is_refused_before_any_model_is_built():
    mods = _imported(
        "from tracker.cli.main import main\n"
        "assert main(['no_such_scenario.yaml', '--set', 'duration_s=60']) == 2"
    )
    models = {"pydantic", "numpy", "jsbsim"}
    assert not mods & models, sorted(mods & models)


def test_validating_a_scenario_imports_no_flight_model():
    mods = _modules(
        f"from tracker.sim.scenario import load_scenario\nload_scenario({str(SCENARIO)!r})"
    )
    assert not mods & set(FLIGHT_MODEL), sorted(mods & set(FLIGHT_MODEL))


def test_the_first_step_imports_only_the_blocks_it_flies():
    """The bench's start-up (``tracker.bench.start_up.first_step``): a JSBSim flight of
    low2010 with estimator none, built and stepped once, imports no other law, no EKF, no
    kinematic aircraft."""
    mods = _modules(
        "from tracker.sim.build import build\n"
        "from tracker.sim.scenario import load_scenario\n"
        "from tracker.messages import AutopilotCommand\n"
        f"b = build(load_scenario({str(SCENARIO)!r}))\n"
        "b.aircraft.step(AutopilotCommand(25.0, 0.0, 300.0))"
    )
    assert "jsbsim" in mods and "tracker.laws.low2010" in mods  # it did fly
    assert not mods & set(NOT_FLOWN), sorted(mods & set(NOT_FLOWN))


def test_loading_a_scenario_brings_no_plotting_or_control_library():
    """Loading and building a flight (what `run` does before its first step) needs neither
    the figure's nor the identification's libraries."""
    mods = _imported(
        "from tracker.sim.scenario import load_scenario\n"
        "from tracker.sim.build import build\n"
        f"build(load_scenario({str(SCENARIO)!r}))"
    )
    assert not mods & set(HEAVY), sorted(mods & set(HEAVY))


def test_the_flights_process_writes_its_log_without_protobuf():
    """The flight frames its log's numbers; protobuf and MCAP are the writer process's."""
    mods = _imported("import tracker.flight.run")
    assert not mods & {"google", "foxglove_schemas_protobuf", "mcap", *HEAVY}
