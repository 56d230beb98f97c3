"""A fleet from the command line, a thin client of ``tracker.fly`` as a single flight is: its
table is the API's ``FleetFlight.text()`` (read back from the folder, the same), a vehicle
that rolls past the guard's bank ends its own flight and the command exits 1 with the table
printed, and SIGTERM ends a fleet as Ctrl-C does (summary.json says interrupted, 128 + N)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

import tracker
from tests.helpers.fleet import FLEET, circles
from tests.helpers.paths import ROOT
from tracker.cli.main import main


@pytest.mark.jsbsim
def test_a_fleet_whose_vehicle_diverges_prints_its_table_and_exits_1(tmp_path, capsys):
    p = tmp_path / "stuck.yaml"
    p.write_text(json.dumps(circles(stuck=True)))
    out = tmp_path / "out"
    capsys.readouterr()
    assert main(["run", str(p), "--out", str(out)]) == 1
    printed = capsys.readouterr().out
    words = [line.split() for line in printed.splitlines()]
    rows = {w[0]: w[1] for w in words if w and w[0] in ("uav1", "uav2", "uav3")}
    assert rows == {"uav1": "completed", "uav2": "diverged", "uav3": "completed"}
    assert "fleet: LOST (vehicle uav2 ended its flight early" in printed
    again = tracker.read_log(out)  # the folder read back gives the same table
    assert printed.strip().splitlines()[:-2] == again.text().splitlines()[:-2]  # not wall time
    assert again.status == "diverged" and again.vehicles["uav2"].status == "diverged"


@pytest.mark.skipif(not os.path.exists("/proc/self/stat"), reason="needs Linux /proc")
def test_sigterm_ends_a_fleet_as_ctrl_c_does(tmp_path):
    raw = json.loads(json.dumps(FLEET))
    raw["duration_s"] = 20000  # flying still when the signal comes
    p = tmp_path / "long.yaml"
    p.write_text(json.dumps(raw))
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONWARNINGS="ignore", TQDM_DISABLE="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "tracker.cli", "run", str(p), "--out", str(out), "--quiet"],
        cwd=ROOT,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    mcap, deadline = out / "run.mcap", time.monotonic() + 120
    while not (mcap.is_file() and mcap.stat().st_size > 200_000):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _o, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, (proc.returncode, err)
    assert "Traceback" not in err, err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "interrupted" and "SIGTERM" in s["reason"]
    assert all(v["status"] == "interrupted" for v in s["vehicles"])
    assert 0 < s["sim_time_s"] < 20000
