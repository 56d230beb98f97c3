"""A plain, non-editable install carries everything needed at run time (package data, the
compiled EKF arithmetic)."""

import importlib.machinery
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT


@pytest.mark.jsbsim
def _pip(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pip", *args], check=True, **kw)


def _clean_copy(dst: Path) -> Path:
    """The tracked files of the source tree (what a clean checkout has), so the build leaves
    nothing behind in the tree itself (setuptools builds in ./build)."""
    files = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout.split("\0")
    for name in filter(None, files):
        (dst / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, dst / name)
    return dst


def test_wheel_installs_and_flies_without_the_source_tree(tmp_path):
    wheels = tmp_path / "wheels"
    src = _clean_copy(tmp_path / "src")
    build = _pip(
        "wheel", "--no-deps", "-q", "-w", str(wheels), str(src), capture_output=True, text=True
    )
    # pyproject.toml is clean: no deprecated licence table, no data folder taken for a package
    assert "BuildBackendWarning" not in build.stdout + build.stderr, build.stderr
    (wheel,) = wheels.glob("uavtrack_sim-*.whl")
    with zipfile.ZipFile(wheel) as z:
        data = {n for n in z.namelist() if not n.endswith(".py") and ".dist-info/" not in n}
    compiled = "tracker/navigation/_ekfc" + importlib.machinery.EXTENSION_SUFFIXES[0]
    compiled_loops = "autopilot/_apc" + importlib.machinery.EXTENSION_SUFFIXES[0]
    assert data == {
        "aircraft/engine/aerosonde_motor.xml",
        "aircraft/engine/aerosonde_prop.xml",
        "aircraft/models/aerosonde/aerosonde.xml",
        "aircraft/models/aerosonde/autopilot.yaml",
        "aircraft/models/aerosonde/design_map.json",  # its measured design map (design-map)
        compiled,
        compiled_loops,
        "aircraft/models/aerosonde_elevon/aerosonde_elevon.xml",
        "aircraft/models/aerosonde_elevon/autopilot.yaml",
        "aircraft/models/J3Cub/autopilot.yaml",  # bundled JSBSim airframes: their profiles
        "aircraft/models/J3Cub/design_map.json",
        "aircraft/models/c172x/autopilot.yaml",
        "aircraft/models/c172x/own_autopilot.yaml",
        "tracker/py.typed",  # the package ships its annotations (PEP 561)
    }
    target = tmp_path / "site"
    _pip("install", "--no-deps", "-q", "--target", str(target), str(wheel))
    code = (
        "import aircraft, autopilot.profile as ap, tracker\n"
        "from tracker.navigation import _ekfc\n"
        f"assert _ekfc.__file__.startswith({str(target)!r}), _ekfc.__file__\n"
        "from autopilot import _apc\n"
        f"assert _apc.__file__.startswith({str(target)!r}), _apc.__file__\n"
        "from aircraft.jsbsim_plant import JSBSimPlant\n"
        "from aircraft.trim import trim\n"
        f"assert aircraft.__file__.startswith({str(target)!r}), aircraft.__file__\n"
        "prof = ap.load_profile(ap.profile_path('aerosonde'))\n"
        "assert prof.identified is not None\n"
        "assert ap.load_profile(ap.profile_path('c172x', 'jsbsim')).identified_points\n"
        "r = trim(JSBSimPlant('aerosonde'), 25.0, 300.0)\n"
        "assert callable(tracker.fly) and callable(tracker.batch)\n"
        "print(r.residual_max < 1e-3)\n"
    )
    run_dir = tmp_path / "elsewhere"
    run_dir.mkdir()
    env = {"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=run_dir, env=env, capture_output=True, text=True
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "True"
    assert not any(Path(run_dir).iterdir())


def test_the_benchmark_runs_and_reports_every_figure():
    """The bench is a tool, not a test of speed: this only checks that it measures all it
    promises (tiny runs; no figure is compared with a time)."""
    from tracker.bench.closed_loop import bench

    res = bench(seconds=5.0, repeats=1)
    for key in (
        "bare_jsbsim_steps_per_s",
        "loop_no_log_steps_per_s",
        "loop_mcap_steps_per_s",
        "kinematic_steps_per_s",
        "ratio_b_over_a",
        "ratio_c_over_a",
        "ratio_b_over_a_autopilot_fast",
        "mcap_bytes_per_sim_s",
        "start_to_first_step_s",
        "end_to_end_500s_wall_s",
        "peak_rss_mb_this_process",
    ):
        assert res[key] > 0, key
    peaks = res["end_to_end_500s_peak_rss_mb"]  # each process its own
    assert set(peaks) == {"flight", "mcap_sink", "fig5"}
    assert all(mb > 0 for mb in peaks.values())
