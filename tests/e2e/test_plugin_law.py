"""A law from another package: ``examples/plugin_law`` installed into a scratch venv registers
``pure_pursuit`` through the entry-point group ``uavtrack_sim.laws``, and ``uavtrack-sim
compare`` flies it beside low2010 without any change to the package. Plus what a broken or
clashing plug-in gets: one line naming it (``tracker.plugins``).

The scratch venv reuses this venv's packages (a ``.pth`` adding its site-packages) and pip
installs the plug-in alone (``--no-deps``): the only download is its build backend.
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import subprocess
import sys
import sysconfig
import textwrap
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT
from tracker.plugins import PluginError, Registry
from tracker.sim.registry import LAWS, LawEntry

PLUGIN = ROOT / "examples" / "plugin_law"
KINEMATIC = ROOT / "scenarios" / "circle_kinematic.yaml"


def scratch_venv(where: Path) -> Path:
    """A venv whose site-packages also holds this venv's (the project and its dependencies)."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(where)], check=True)
    py = where / "bin" / "python"
    site = subprocess.run(
        [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    ours = sysconfig.get_paths()["purelib"]
    (Path(site) / "_uavtrack_project.pth").write_text(f"import site; site.addsitedir({ours!r})\n")
    return py


@pytest.mark.slow
def test_a_plugin_law_installed_from_its_own_package_flies_in_compare(tmp_path):
    py = scratch_venv(tmp_path / "venv")
    # --no-deps: uavtrack-sim is there already; the build backend (setuptools) comes from the
    # package index pip is configured with, as for any sdist
    src = tmp_path / "plugin_law"  # a copy: the build leaves nothing in the repository
    shutil.copytree(PLUGIN, src, ignore=shutil.ignore_patterns("build", "*.egg-info"))
    pip = [py, "-m", "pip", "install", "--quiet", "--no-deps"]
    subprocess.run([*pip, str(src)], check=True, cwd=tmp_path)
    # its own unit test, against the installed package
    tests = subprocess.run(
        [py, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(src / "tests")],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert tests.returncode == 0, tests.stdout + tests.stderr
    out = tmp_path / "cmp"
    argv = [py, "-m", "tracker.cli", "compare", str(KINEMATIC), "--laws", "low2010,pure_pursuit"]
    argv += ["--runs", "1", "--out", str(out), "--set", "duration_s=40", "t_settle_s=10"]
    run = subprocess.run(argv, capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr
    table = json.loads((out / "compare.json").read_text())
    assert table["laws"] == ["low2010", "pure_pursuit"]
    with sqlite3.connect(out / "pure_pursuit" / "results.sqlite") as db:
        (status,) = db.execute("SELECT status FROM runs").fetchone()
    assert status == "completed"
    row = table["pure_pursuit"]
    assert row["runs"] == 1 and row["completed"] == 1
    # it flew: a real error, not low2010's (the laws differ in nothing but the law)
    rms = {law: table[law]["metrics"]["rms_pos_err_m"]["p50"] for law in table["laws"]}
    assert 0 < rms["pure_pursuit"] < 1000 and rms["pure_pursuit"] != rms["low2010"]


def test_a_misspelt_law_is_unknown_and_the_nearest_is_named():
    with pytest.raises(ValueError, match="unknown law 'npgf'; known laws: .*; did you mean 'npfg'"):
        LAWS.get("npgf")


def _distribution(root: Path, name: str, group: str, line: str, module: str) -> None:
    """A distribution ``name`` on sys.path: its dist-info with one entry point, its module."""
    info = root / f"{name}-0.1.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(f"[{group}]\n{line}\n")
    (root / f"{name}_mod.py").write_text(textwrap.dedent(module))


@pytest.mark.parametrize(
    ("line", "module", "message"),
    [
        (
            "low2010 = clash_mod:ENTRY",
            "from tracker.sim.registry import LAWS\nENTRY = LAWS.get('low2010')\n",
            "clashes with the law 'low2010'",
        ),
        (
            "broken = broken_mod:ENTRY",
            "raise ImportError('no such thing')\n",
            "failed to load: ImportError",
        ),
        ("other = other_mod:ENTRY", "ENTRY = 3\n", "loads int, not a LawEntry"),
    ],
    ids=["clash", "broken", "not-an-entry"],
)
def test_a_bad_plugin_is_one_line_naming_its_distribution(
    tmp_path, monkeypatch, line, module, message
):
    name = line.split(":")[0].split("=")[1].strip().removesuffix("_mod")
    _distribution(tmp_path, name, "test_uavtrack.laws", line, module)
    monkeypatch.syspath_prepend(str(tmp_path))
    reg = Registry("law", LawEntry, "test_uavtrack.laws")
    reg.register(LAWS.get("low2010"))
    with pytest.raises(PluginError, match=f"plug-in {name}: entry point .*{message}") as err:
        reg.get("low2010")
    assert "\n" not in str(err.value)
    with pytest.raises(PluginError):  # and at every later lookup: never silently without it
        reg.get("low2010")


def test_a_broken_plugin_stops_the_command_with_one_line_and_exit_2(tmp_path):
    _distribution(
        tmp_path, "broken", "uavtrack_sim.laws", "broken = broken_mod:ENTRY", "import nowhere\n"
    )
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), str(ROOT)])}
    argv = [
        sys.executable,
        "-m",
        "tracker.cli",
        "run",
        str(KINEMATIC),
        "--out",
        str(tmp_path / "r"),
    ]
    run = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=tmp_path)
    assert run.returncode == 2, run.stderr
    (line,) = run.stderr.strip().splitlines()
    assert "plug-in broken: entry point 'broken' in uavtrack_sim.laws failed to load" in line
    assert "ModuleNotFoundError" in line and not (tmp_path / "r").exists()
