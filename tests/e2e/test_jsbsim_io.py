"""JSBSim writes no file and opens no socket of its own: an aircraft's <output> and <input>
directives are removed before it is loaded (aircraft/jsbsim_plant.py)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import jsbsim
import pytest

from aircraft import MODELS_DIR
from aircraft.jsbsim_plant import JSBSimPlant
from tests.helpers.paths import ROOT

pytestmark = pytest.mark.jsbsim
JSBSIM_DIR = Path(jsbsim.__file__).parent
PROFILE = MODELS_DIR / "aerosonde" / "autopilot.yaml"
PRECIOUS = "precious, not a JSBSim log\n"


def _evil_aircraft(tmp_path: Path) -> tuple[Path, Path]:
    """Our airframe in a JSBSim layout ROOT/aircraft/evil/evil.xml, with an <output> that
    names a file outside it by its absolute path. Returns (the XML, the file it names)."""
    victim = tmp_path / "victim.csv"
    victim.write_text(PRECIOUS)
    d = tmp_path / "ROOT" / "aircraft" / "evil"
    d.mkdir(parents=True)
    xml = (MODELS_DIR / "aerosonde" / "aerosonde.xml").read_text()
    directive = f'<output name="{victim}" type="CSV" rate="10"><rates>ON</rates></output>\n'
    (d / "evil.xml").write_text(xml.replace("</fdm_config>", directive + "</fdm_config>"))
    return d / "evil.xml", victim


def _files(directory: Path) -> dict[str, int]:
    """Name -> mtime of each entry (Python's own bytecode cache aside)."""
    return {p.name: p.stat().st_mtime_ns for p in directory.iterdir() if p.name != "__pycache__"}


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run(
        [sys.executable, "-m", "tracker.cli.main", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
    )


def test_GIVEN_an_aircraft_with_an_output_directive_WHEN_it_flies_THEN_the_named_file_is_untouched(
    tmp_path,
):
    xml, victim = _evil_aircraft(tmp_path)
    work = tmp_path / "cwd"
    work.mkdir()
    jsbsim_before = _files(JSBSIM_DIR)
    proc = _cli(
        "run",
        str(ROOT / "scenarios" / "straight_line.yaml"),
        "--set",
        f"aircraft={xml}",
        f"profile={PROFILE}",
        "profile_check=false",  # the Aerosonde's profile on a renamed copy: flown anyway
        "duration_s=4",
        "t_settle_s=1",
        "--out",
        str(tmp_path / "out"),
        "--quiet",
        cwd=work,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["sim_time_s"] == 4.0
    assert victim.read_text() == PRECIOUS  # without the fix: truncated to a CSV header
    assert proc.stdout == ""  # --quiet: nothing of JSBSim's either
    assert "ignored <output" in proc.stderr  # said once, on stderr
    assert list(work.iterdir()) == []
    assert _files(JSBSIM_DIR) == jsbsim_before


def test_GIVEN_the_same_aircraft_WHEN_trimmed_with_json_THEN_stdout_is_json_and_no_file_is_written(
    tmp_path,
):
    xml, victim = _evil_aircraft(tmp_path)
    work = tmp_path / "cwd"
    work.mkdir()
    proc = _cli("trim", "--aircraft", str(xml), "--airspeed-mps", "25", "--json", cwd=work)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["residual_max"] < 1e-3
    assert victim.read_text() == PRECIOUS
    assert list(work.iterdir()) == []


def test_GIVEN_the_bundled_c172x_WHEN_trimmed_with_json_THEN_no_JSBout_and_stdout_json_or_empty(
    tmp_path,
):
    """The c172x declares <output name="JSBout172B.csv">: a relative name, which JSBSim puts
    in its own package directory. Whether the trim succeeds is another matter (exit 0 or 2)."""
    work = tmp_path / "cwd"
    work.mkdir()
    jsbsim_before = _files(JSBSIM_DIR)
    proc = _cli("trim", "--aircraft", "c172x", "--airspeed-mps", "50", "--json", cwd=work)
    assert proc.returncode in (0, 2), proc.stderr
    if proc.stdout:
        json.loads(proc.stdout)
    assert _files(JSBSIM_DIR) == jsbsim_before
    assert list(work.iterdir()) == []
    assert len(proc.stderr.splitlines()) <= 3  # was 367 lines of "unable to open the file"


def test_GIVEN_an_aircraft_with_an_input_socket_WHEN_loaded_THEN_it_is_removed_and_nothing_listens(
    tmp_path,
):
    """The bundled 737 declares <input port="5137"/> (a property server on every interface)."""
    plant = JSBSimPlant("737")
    plant.fdm["ic/h-sl-ft"] = 10000.0
    plant.fdm["ic/vt-fps"] = 400.0
    plant.fdm.run_ic()
    listening = Path("/proc/net/tcp").read_text().splitlines()[1:]
    ports = {int(line.split()[1].split(":")[1], 16) for line in listening}
    assert 5137 not in ports


def test_GIVEN_our_own_airframe_WHEN_loaded_THEN_it_is_loaded_from_its_own_directory():
    """No <output>/<input> in our XML: no temporary copy (its path is the model's)."""
    plant = JSBSimPlant("aerosonde")
    assert Path(plant.fdm.get_full_aircraft_path()).resolve() == (MODELS_DIR / "aerosonde")
