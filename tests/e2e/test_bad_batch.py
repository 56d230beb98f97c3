"""Bad input to ``batch``, ``compare`` and ``report``: exit 2, one
line on stderr naming the flag, key or file, no traceback, and nothing created: no output
folder, no results.sqlite, no lock; a database that ``report`` (or a resume) refuses is left
byte for byte and mtime as it was.

Over 300 lines: the tables of the three commands that share the batch folder, kept together.
"""

from __future__ import annotations

import copy
import os
import sqlite3

import pytest
import yaml

from tests.helpers.cli import UNPRIVILEGED, assert_bad_input, cli, cli_here, needs_unprivileged

KIN = {
    "name": "bad_batch",
    "aircraft": "kinematic",
    "duration_s": 6,
    "seed": 7,
    "t_settle_s": 3,
    "initial": {"tracking_error": {"x_e_m": 20.0, "y_e_m": 20.0, "psi_e_rad": 0.1}},
    "trajectory": {"segments": [{"duration_s": 6, "v_r_mps": 25.0, "omega_r_radps": 0.05}]},
    "tracker": {"gains": "auto"},
    "montecarlo": {
        "runs": 2,
        "initial_error": {"x_e_m": {"dist": "normal", "mean": 20, "std": 10}},
    },
}


def mc(**patch) -> dict:
    raw = copy.deepcopy(KIN)
    raw["montecarlo"].update(patch)
    return raw


def top(**patch) -> dict:
    return {**copy.deepcopy(KIN), **patch}


def run(capsys, *args):
    """``main(args)`` in this process; argparse's own exit (SystemExit) counts as the status."""
    try:
        return cli_here(capsys, *args)
    except SystemExit as exc:
        from tests.helpers.cli import Result

        got = capsys.readouterr()
        return Result(int(exc.code), got.out, got.err)


@pytest.fixture
def where(tmp_path):
    """Paths the cases fill in: the scenario, the output folder and a few hostile places."""
    (tmp_path / "a_file").write_text("not a folder")
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere" / "at_all")
    for name in ("logs", "work"):  # a batch folder whose DIR/logs or DIR/work is a file
        (tmp_path / f"{name}_a_file").mkdir()
        (tmp_path / f"{name}_a_file" / name).write_text("not a folder")
    return {
        "logs_file": tmp_path / "logs_a_file",
        "work_file": tmp_path / "work_a_file",
        "scn": tmp_path / "scn.yaml",
        "out": tmp_path / "out",
        "file": tmp_path / "a_file",
        "below": tmp_path / "a_file" / "out",
        "dangling": tmp_path / "dangling",
        "proc": "/proc/uavtrack-sim-test/out",  # not creatable, even by root
        "missing": tmp_path / "no_such.yaml",
    }


def fill(args, where) -> list[str]:
    return [str(a).format(**{k: str(v) for k, v in where.items()}) for a in args]


# (id, scenario written to {scn}, arguments, names the one line must hold, where nothing is)
BATCH = [
    ("runs 0", KIN, ["--runs", "0"], ["--runs"]),
    ("runs -3", KIN, ["--runs", "-3"], ["--runs"]),
    ("runs not a number", KIN, ["--runs", "three"], ["--runs"]),
    ("seed not a number", KIN, ["--seed", "1.5"], ["--seed"]),
    ("jobs 0", KIN, ["--jobs", "0"], ["--jobs"]),
    ("jobs -1", KIN, ["--jobs", "-1"], ["--jobs"]),
    ("jobs 10000", KIN, ["--jobs", "10000"], ["--jobs", "per core"]),
    ("runs 10**9", KIN, ["--runs", "1000000000"], ["--runs", "100000"]),
    ("seed -1", KIN, ["--seed", "-1"], ["--seed"]),
    ("scenario seed -1", top(seed=-1), [], ["seed"]),
    ("logs unknown", KIN, ["--logs", "some"], ["--logs", "some"]),
    ("montecarlo runs 0", mc(runs=0), [], ["runs"]),
    ("unknown distribution", mc(initial_error={"x_e_m": {"dist": "lognormal"}}), [], ["x_e_m"]),
    (
        "negative std",
        mc(initial_error={"x_e_m": {"dist": "normal", "mean": 1, "std": -2}}),
        [],
        ["std"],
    ),
    (
        "nan mean",
        mc(initial_error={"x_e_m": {"dist": "normal", "mean": float("nan"), "std": 1}}),
        [],
        ["x_e_m"],
    ),
    (
        "inf high",
        mc(turbulence_severity={"dist": "uniform", "low": 0, "high": float("inf")}),
        [],
        ["turbulence_severity"],
    ),
    ("pid gains on kinematic", mc(pid_gain_scale={"dist": "fixed", "value": 1.1}), [], ["pid"]),
    ("unknown law", mc(law={"dist": "choice", "values": ["nosuch"]}), [], ["nosuch"]),
    ("error without initial", top(initial={}), [], ["tracking_error"]),
    ("scenario missing", None, [], ["{missing}"]),
    ("out is a file", KIN, ["--out", "{file}"], ["--out", "{file}"]),
    ("out below a file", KIN, ["--out", "{below}"], ["--out", "{below}"]),
    ("out a dangling link", KIN, ["--out", "{dangling}"], ["--out"]),
    ("out not creatable", KIN, ["--out", "{proc}"], ["--out"]),
    ("out logs a file", KIN, ["--out", "{logs_file}", "--logs", "all"], ["--out", "logs"]),
    ("out logs a file, logs none", KIN, ["--out", "{logs_file}", "--logs", "none"], ["logs"]),
    ("out work a file", KIN, ["--out", "{work_file}"], ["--out", "work"]),
    ("out empty", KIN, ["--out", ""], ["--out", "empty"]),
    ("out blank", KIN, ["--out", "  "], ["--out", "empty"]),
    ("seed above 2**53", KIN, ["--seed", str(2**53 + 1)], ["--seed", "2**53"]),
    ("seed huge", KIN, ["--seed", "9" * 23], ["--seed", "2**53"]),
    ("scenario seed above 2**53", top(seed=2**60), [], ["seed"]),
    ("scheduler not a url", KIN, ["--scheduler", "not a url"], ["--scheduler", "not a url"]),
    ("scheduler http", KIN, ["--scheduler", "http://127.0.0.1:8786"], ["--scheduler"]),
    ("scheduler and jobs", KIN, ["--scheduler", "tcp://h:1", "--jobs", "2"], ["--jobs"]),
    ("tls without scheduler", KIN, ["--tls-cert", "{file}"], ["--tls-cert"]),
    ("tls on tcp", KIN, ["--scheduler", "tcp://127.0.0.1:1", "--tls-key", "{file}"], ["tls://"]),
    (
        "tls half given",
        KIN,
        ["--scheduler", "tls://127.0.0.1:1", "--tls-cert", "{file}"],
        ["--tls-ca-file", "--tls-key"],
    ),
    (
        "tls file missing",
        KIN,
        ["--scheduler", "tls://127.0.0.1:1", "--tls-ca-file", "{missing}"]
        + ["--tls-cert", "{file}", "--tls-key", "{file}"],
        ["--tls-ca-file", "{missing}"],
    ),
]


@pytest.mark.parametrize("scn, args, names", [c[1:] for c in BATCH], ids=[c[0] for c in BATCH])
def test_bad_batch_input_is_one_line_and_creates_nothing(
    capsys, monkeypatch, where, scn, args, names
):
    monkeypatch.chdir(where["file"].parent)  # where an empty --out's default would go
    if scn is not None:
        where["scn"].write_text(yaml.safe_dump(scn))
    scn_path = where["scn"] if scn is not None else where["missing"]
    argv = fill(["batch", scn_path, "--quiet", *args], where)
    if "--out" not in args:
        argv += ["--out", str(where["out"])]
    assert_bad_input(run(capsys, *argv), *fill(names, where), nothing_at=where["out"])
    assert not where["out"].exists()
    assert not (where["file"].parent / "proc").exists()
    assert not (where["file"].parent / "runs").exists()  # an empty --out is not the default
    for name in ("logs", "work"):  # the batch folders with a file in the way: untouched
        assert [p.name for p in where[f"{name}_file"].iterdir()] == [name]


@needs_unprivileged
def test_an_unwritable_out_is_refused_before_anything(where, tmp_path):
    """In a real process without root's privileges (``UNPRIVILEGED``), so it runs as root."""
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o500)
    where["scn"].write_text(yaml.safe_dump(KIN))
    res = cli("batch", where["scn"], "--out", ro / "out", "--quiet", prefix=UNPRIVILEGED)
    assert_bad_input(res, "--out", "not writable", nothing_at=ro / "out")


def test_an_unreachable_scheduler_creates_nothing(where):
    """A real connection attempt (nothing listens on the port): exit 2 after the timeout."""
    where["scn"].write_text(yaml.safe_dump(KIN))
    res = cli("batch", where["scn"], "--out", where["out"], "--scheduler", "tcp://127.0.0.1:9")
    assert_bad_input(res, "--scheduler", "cannot connect", nothing_at=where["out"])
    assert not where["out"].exists()


def foreign_db(path):
    c = sqlite3.connect(path)
    c.execute("CREATE TABLE photos (name TEXT, taken REAL)")
    c.execute("INSERT INTO photos VALUES ('a', 1.0)")
    c.commit()
    c.close()


def other_schema(path):
    c = sqlite3.connect(path)
    c.executescript("CREATE TABLE meta (k TEXT); CREATE TABLE runs (id INTEGER, result TEXT);")
    c.close()


def batch_db(path, **bad):
    """A real batch database of one row, with the columns of ``bad`` set to raw text."""
    from tracker.batch.results import Results

    db = Results(path)
    db.check_meta({"scenario_sha256": "x", "root_seed": "1", "scenario": "s"})
    db.add({"idx": 0, "status": "completed", "params": {"seed": 1}, "metrics": {"a": 1.0}})
    for col, text in bad.items():
        db.db.execute(f"UPDATE runs SET {col} = ?", (text,))
    db.db.commit()
    db.db.close()


def corrupt(path):
    batch_db(path)
    data = bytearray(path.read_bytes())
    data[:16] = b"not sqlite at al"  # the header
    path.write_bytes(bytes(data))


def truncated(path):
    batch_db(path)
    path.write_bytes(path.read_bytes()[:1500])


# (id, how results.sqlite is made, names the one line must hold)
REPORT = [
    ("empty file", lambda p: p.write_bytes(b""), ["results.sqlite", "not a batch database"]),
    ("other tables", foreign_db, ["not a batch database"]),
    ("another schema", other_schema, ["not a batch database", "idx"]),
    ("params not json", lambda p: batch_db(p, params="{nope"), ["run 0", "params"]),
    ("metrics a list", lambda p: batch_db(p, metrics="[1, 2]"), ["run 0", "metrics"]),
    ("series a number", lambda p: batch_db(p, series="3"), ["run 0", "series"]),
    ("status not text", lambda p: batch_db(p, status=b"\x00"), ["run 0", "status"]),
    ("corrupt header", corrupt, ["results.sqlite"]),
    ("truncated", truncated, ["results.sqlite"]),
    ("random bytes", lambda p: p.write_bytes(os.urandom(4096)), ["results.sqlite"]),
    ("a text file", lambda p: p.write_text("idx,status\n0,completed\n"), ["results.sqlite"]),
]


def snapshot(folder):
    return {
        p.name: (p.read_bytes(), p.stat().st_mtime_ns) if p.is_file() else "folder"
        for p in folder.iterdir()
    }


@pytest.mark.parametrize("make, names", [c[1:] for c in REPORT], ids=[c[0] for c in REPORT])
def test_report_refuses_what_is_not_a_batch_database_and_changes_nothing(
    capsys, tmp_path, make, names
):
    folder = tmp_path / "batch"
    folder.mkdir()
    make(folder / "results.sqlite")
    before = snapshot(folder)
    res = run(capsys, "report", folder)
    assert_bad_input(res, *names)
    assert snapshot(folder) == before  # read-only: no table, no journal, no figure


RESUME_INTO = [("other tables", foreign_db), ("another schema", other_schema), ("corrupt", corrupt)]


@pytest.mark.parametrize("make", [c[1] for c in RESUME_INTO], ids=[c[0] for c in RESUME_INTO])
def test_a_batch_does_not_resume_into_a_foreign_database(capsys, tmp_path, make):
    """The same files under a batch's --out: refused before the lock or any row."""
    folder = tmp_path / "batch"
    folder.mkdir()
    make(folder / "results.sqlite")
    before = snapshot(folder)
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(KIN))
    res = run(capsys, "batch", scn, "--out", folder, "--quiet")
    assert_bad_input(res, "results.sqlite")
    assert snapshot(folder) == before


def test_a_batch_of_another_scenario_in_the_folder_is_refused(capsys, tmp_path):
    folder = tmp_path / "batch"
    folder.mkdir()
    batch_db(folder / "results.sqlite")
    before = snapshot(folder)
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(KIN))
    res = run(capsys, "batch", scn, "--out", folder, "--quiet")
    assert_bad_input(res, "scenario_sha256", "another --out")
    assert snapshot(folder) == before


@pytest.mark.parametrize(
    "setup, names",
    [
        ("missing", ["no such batch folder"]),
        ("a file", ["not a folder"]),
        ("empty", ["no results.sqlite"]),
        ("db a folder", ["no results.sqlite"]),
        ("bad flag", ["--bogus"]),
        ("empty DIR", ["DIR", "empty"]),
    ],
)
def test_report_on_no_database(capsys, tmp_path, setup, names):
    folder = tmp_path / "batch"
    if setup == "a file":
        folder.write_text("x")
    elif setup != "missing":
        folder.mkdir()
    if setup == "db a folder":
        (folder / "results.sqlite").mkdir()
    extra = ["--bogus"] if setup == "bad flag" else []
    res = run(capsys, "report", "" if setup == "empty DIR" else folder, *extra)
    assert_bad_input(res, *names)
    if setup in ("missing", "a file"):
        assert not folder.is_dir()
    else:
        assert [p.name for p in folder.iterdir()] == (
            ["results.sqlite"] if setup == "db a folder" else []
        )


# compare: every law's batch is validated before the first flies
COMPARE = [
    ("unknown law", ["--laws", "low2010,nosuch"], ["nosuch"]),
    ("no law", ["--laws", ","], ["--laws"]),
    ("runs 0", ["--runs", "0"], ["--runs"]),
    ("jobs 0", ["--jobs", "0"], ["--jobs"]),
    ("jobs 10000", ["--jobs", "10000"], ["--jobs"]),
    ("seed -1", ["--laws", "low2010", "--seed", "-1"], ["--seed"]),
    ("out is a file", ["--laws", "low2010", "--out", "{file}"], ["--out"]),
    ("out below a file", ["--laws", "low2010", "--out", "{below}"], ["--out"]),
    ("out not creatable", ["--laws", "low2010", "--out", "{proc}"], ["--out"]),
    ("second law cannot fly it", ["--laws", "low2010,l1"], ["commands bank"]),
    ("unknown flag", ["--scheduler", "tcp://h:1"], ["--scheduler"]),
    ("out empty", ["--laws", "low2010", "--out", ""], ["--out", "empty"]),
    ("out blank", ["--laws", "low2010", "--out", " "], ["--out", "empty"]),
]


@pytest.mark.parametrize("args, names", [c[1:] for c in COMPARE], ids=[c[0] for c in COMPARE])
def test_bad_compare_input_is_one_line_and_flies_nothing(capsys, monkeypatch, where, args, names):
    monkeypatch.chdir(where["file"].parent)
    where["scn"].write_text(yaml.safe_dump(KIN))
    argv = fill(["compare", where["scn"], "--quiet", *args], where)
    if "--out" not in args:
        argv += ["--out", str(where["out"])]
    assert_bad_input(run(capsys, *argv), *fill(names, where), nothing_at=where["out"])
    assert not where["out"].exists()
    assert not (where["file"].parent / "runs").exists()


def test_compare_into_a_foreign_law_database_is_refused_before_any_law_flies(capsys, tmp_path):
    out = tmp_path / "cmp"
    (out / "l1").mkdir(parents=True)
    foreign_db(out / "l1" / "results.sqlite")
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(dict(KIN, aircraft="aerosonde")))
    res = run(capsys, "compare", scn, "--laws", "low2010,l1", "--out", out, "--quiet")
    assert_bad_input(res, "l1", "not a batch database")
    assert sorted(p.name for p in out.iterdir()) == ["l1"]  # low2010 did not fly


def test_a_resume_into_a_batch_with_a_damaged_row_is_refused_before_anything(capsys, tmp_path):
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(KIN))
    folder = tmp_path / "batch"
    assert run(capsys, "batch", scn, "--out", folder, "--quiet", "--runs", "1").rc == 0
    c = sqlite3.connect(folder / "results.sqlite")
    c.execute("UPDATE runs SET metrics = '{broken'")
    c.commit()
    c.close()
    before = snapshot(folder)
    res = run(capsys, "batch", scn, "--out", folder, "--quiet", "--runs", "2")
    assert_bad_input(res, "run 0", "metrics")
    assert snapshot(folder) == before


@needs_unprivileged
@pytest.mark.parametrize("what", ["folder", "figure"])
def test_report_in_an_unwritable_folder_refuses_before_the_table(capsys, tmp_path, what):
    """A batch folder (or one of its figures) readable but not writable: without --no-plots
    one line naming it and --no-plots, exit 2, no table; with --no-plots the table."""
    folder = tmp_path / "batch"
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(mc(runs=1)))
    assert run(capsys, "batch", scn, "--out", folder, "--quiet", "--jobs", "1").rc == 0
    (folder / ".lock").unlink(missing_ok=True)
    if what == "figure":
        (folder / "position_error.png").write_bytes(b"old")
        (folder / "position_error.png").chmod(0o444)
    else:
        folder.chmod(0o555)
    try:
        before = snapshot(folder)
        res = cli("report", folder, prefix=UNPRIVILEGED)
        assert_bad_input(res, "not writable", "--no-plots")
        assert res.out == ""
        assert snapshot(folder) == before
        res = cli("report", folder, "--no-plots", prefix=UNPRIVILEGED)
        assert res.rc == 0 and "Traceback" not in res.err and res.out, res
    finally:
        folder.chmod(0o755)
