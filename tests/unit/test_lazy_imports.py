"""GIVEN a fresh interpreter, WHEN the package or the command line's parser is imported (what
``uavtrack-sim --help`` and every bad-flag error pay for), THEN no heavy library comes with
it: each command imports what it uses when it runs."""

from __future__ import annotations

import json
import subprocess
import sys

from tests.helpers.paths import ROOT

HEAVY = ("matplotlib", "scipy", "control", "rerun")
# the parser needs none of these either: a bad flag is refused before any model is built
PARSER_FREE = (*HEAVY, "numpy", "pydantic", "jsbsim", "mcap", "yaml")


def _imported(code: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
        capture_output=True,
        text=True,
        check=True,
    )
    return {m.split(".")[0] for m in json.loads(out.stdout.splitlines()[-1])}


def test_importing_tracker_brings_no_heavy_library():
    assert not _imported("import tracker") & set(HEAVY)


def test_the_cli_parser_imports_no_model_or_numerics():
    mods = _imported("from tracker.cli.main import build_parser\nbuild_parser()")
    assert not mods & set(PARSER_FREE), sorted(mods & set(PARSER_FREE))


def test_loading_a_scenario_brings_no_plotting_or_control_library():
    """Loading and building a flight (what `run` does before its first step) needs neither
    the figure's nor the identification's libraries."""
    mods = _imported(
        "from tracker.sim.scenario import load_scenario\n"
        "from tracker.sim.build import build\n"
        f"build(load_scenario({str(ROOT / 'scenarios' / 'low2010_auto.yaml')!r}))"
    )
    assert not mods & set(HEAVY), sorted(mods & set(HEAVY))


def test_the_flights_process_writes_its_log_without_protobuf():
    """The flight frames its log's numbers; protobuf and MCAP are the writer process's."""
    mods = _imported("import tracker.flight.run")
    assert not mods & {"google", "foxglove_schemas_protobuf", "mcap", *HEAVY}
