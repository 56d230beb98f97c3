"""`tune` that misses its targets is not silent: on the bundled c172p (coarse grids, no
identification) the pitch loop, with every loop closed, overshoots by far more than its 10 %;
the table and stderr say so, the profile says ``targets_met: false`` and records the airframe,
and the command exits 1 unless ``--accept``."""

from __future__ import annotations

import pytest

from autopilot.profile import airframe_record, load_profile
from tracker.cli.main import main
from tracker.cli.tune import _verdict

pytestmark = [pytest.mark.jsbsim, pytest.mark.slow]


def test_a_tune_that_misses_its_targets_warns_marks_the_profile_and_exits_1(tmp_path, capsys):
    out = tmp_path / "c172p.yaml"
    rc = main(["tune", "--aircraft", "c172p", "--coarse", "--no-identify", "--out", str(out)])
    got = capsys.readouterr()
    assert rc == 1, got.err
    assert out.is_file()  # written, to be looked at
    prof = load_profile(out)
    rep = prof.tuned
    assert rep.targets_met is False and rep.loops["pitch"].missed
    assert prof.airframe == airframe_record("c172p")
    assert any(m.startswith("overshoot") for m in rep.loops["pitch"].missed)
    table_warnings = [line for line in got.out.splitlines() if line.startswith("warning: ")]
    assert any("the pitch loop misses" in line for line in table_warnings), got.out
    err = got.err.strip().splitlines()
    assert err[-1].startswith("uavtrack-sim: error: ") and "--accept" in err[-1], got.err
    assert any("the pitch loop misses" in line for line in err[:-1])
    # --accept: the same report, exit 0, still said
    assert _verdict(rep, out, accept=True) == 0
    said = capsys.readouterr().err
    assert "the pitch loop misses" in said and "targets_met: false (--accept)" in said
    assert _verdict(rep.model_copy(update={"loops": {}, "targets_met": True}), out, False) == 0
