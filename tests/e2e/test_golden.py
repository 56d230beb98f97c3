"""GIVEN a shipped scenario and its seed, WHEN it is flown (shortened) with its log, THEN the
decoded messages of every topic are those of the golden digests (tools/golden.py): a speed-up
or a refactor must not move a single logged number. A change meant to move the physics
regenerates them: ``python tools/golden.py --update NAME``."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT

_spec = importlib.util.spec_from_file_location("golden", ROOT / "tools" / "golden.py")
golden = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(golden)

GOLDEN = golden.load_golden()


@pytest.mark.parametrize("path", golden.scenario_paths(), ids=lambda p: p.stem)
def test_shipped_scenario_log_matches_its_golden_digest(path: Path):
    got = golden.fly_and_digest(path)
    assert got, f"{path.stem}: an empty log"
    assert golden.moved(path.stem, got, GOLDEN) == []


def test_digest_sees_one_changed_number(tmp_path):
    """The digest is of the content: one logged number changed moves its topic's digest,
    and only that topic's."""
    from tracker.log.writer import McapLogger

    def log(x_m: float) -> dict:
        path = tmp_path / f"{x_m}.mcap"
        m = McapLogger(path, 120.0, 6, 6, 300.0)
        m.event(0.0, "info", "hello")
        from tracker.messages import AircraftState, AutopilotCommand

        st = AircraftState(*([0.0] * len(AircraftState._fields)))._replace(x_m=x_m)
        m.on_tick(0, st, AutopilotCommand(25.0, 0.0, 300.0), None)
        m.close()
        return golden.digest_log(path)

    a, b, a2 = log(1.0), log(1.0 + 1e-12), log(1.0)
    assert a == a2
    assert a["/events"] == b["/events"]
    assert a["/aircraft/state"] != b["/aircraft/state"]
    assert a["/aircraft/pose"] != b["/aircraft/pose"]
