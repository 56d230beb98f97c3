"""The generated log reference against a real flight's ``summary.json`` (the kinematic
aircraft, 20 s): every key it writes is documented, and nothing more."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from tests.unit.test_docs_reference import page_sections
from tracker.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import refpages  # noqa: E402

pytestmark = pytest.mark.e2e


def test_the_log_page_lists_every_key_of_a_real_summary_json(tmp_path):
    out = tmp_path / "run"
    argv = ["run", str(ROOT / "scenarios" / "circle_kinematic.yaml"), "--out", str(out)]
    assert main([*argv, "--quiet", "--set", "duration_s=20", "t_settle_s=5"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    sections = page_sections(refpages.log_page()[0])
    assert sections["`summary.json`"] == set(summary)
    assert sections["`summary.json` `metrics`"] == set(summary["metrics"])
