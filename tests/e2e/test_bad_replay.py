"""``replay`` on damaged, foreign and missing logs.

A damaged log (cut at a random byte, a bit flipped in a chunk) replays every message that can
be read, says on ONE stderr line what was skipped and exits 0; a log with nothing readable, a
foreign schema, a file that is not MCAP, or an unusable path exits 2 with one line. Every case
is the real CLI on a real flight's log.

Over 300 lines: why: one table of cases over one flight's log (a module fixture); split in
two, each part would fly it again.
"""

from __future__ import annotations

import random
import struct
from pathlib import Path

import pytest

from tests.helpers.cli import EXIT_OK, assert_bad_input, cli_here
from tests.helpers.paths import ROOT
from tracker.log.reader import iter_messages
from tracker.log.runlog import read_log

pytestmark = pytest.mark.jsbsim
FIG5 = ROOT / "scenarios" / "low2010_fig5.yaml"
N_CUTS, N_CUTS_COUNTED, N_FLIPS = 60, 120, 12
SEED = 14


@pytest.fixture(scope="module")
def log(tmp_path_factory) -> Path:
    """A 120 s flight's run.mcap (several zstd chunks)."""
    from tracker.cli.main import main

    out = tmp_path_factory.mktemp("replay") / "flight"
    assert main(["run", str(FIG5), "--out", str(out), "--quiet", "--set", "duration_s=120"]) == 0
    return out / "run.mcap"


@pytest.fixture(scope="module")
def full(log) -> int:
    return sum(1 for _ in iter_messages(log, ["/tracker"]))


def _chunks(data: bytes) -> list[tuple[int, int]]:
    """(start, end) of each top-level chunk record of an intact file."""
    out, pos = [], 8
    while pos + 9 <= len(data):
        op, length = struct.unpack_from("<BQ", data, pos)
        if op == 0x06:
            out.append((pos, pos + 9 + length))
        if op in (0x0F, 0x02):  # DataEnd, Footer
            break
        pos += 9 + length
    return out


def _data_end(data: bytes) -> int:
    return _chunks(data)[-1][1]


def _replay(capsys, path: Path, tmp_path: Path):
    return cli_here(capsys, "replay", path, "--rrd", tmp_path / "out.rrd")


def _damaged_ok(res, expect_warning: bool) -> None:
    """Exit 0, no traceback, and exactly one stderr line saying what was skipped."""
    assert "Traceback" not in res.err, res.err
    assert res.rc == EXIT_OK, res.err
    if expect_warning:
        assert len(res.err_lines) == 1, res.err
        assert res.err_lines[0].startswith("uavtrack-sim: warning: ") and "skipped" in res.err


CUTS = random.Random(SEED).sample(range(1, 10**6), N_CUTS)  # per million of the file's size


@pytest.mark.parametrize("per_million", CUTS, ids=lambda c: f"cut-{c / 1e4:.2f}%")
def test_a_cut_log_replays_what_it_holds_with_one_line_or_exits_2_with_one_line(
    capsys, tmp_path, log, full, per_million
):
    data = log.read_bytes()
    cut = len(data) * per_million // 10**6
    path = tmp_path / "run.mcap"
    path.write_bytes(data[:cut])
    res = _replay(capsys, path, tmp_path)
    if res.rc == 2:  # only a cut before the first whole zstd block leaves nothing
        assert_bad_input(res, str(path), "nothing to replay", nothing_at=None)
        assert cut < _chunks(data)[0][1] and not (tmp_path / "out.rrd").exists()
        return
    _damaged_ok(res, expect_warning=cut < _data_end(data))
    n = int(res.out.split("/tracker ")[1].split(",")[0])
    assert 0 < n <= full
    if cut >= _data_end(data):  # only the summary section lost: every message is there
        assert n == full


def test_the_messages_replayed_grow_with_the_cut_and_every_whole_chunk_is_kept(log, full):
    """Over many cut points: a longer prefix never yields fewer /tracker messages, and a cut
    after a chunk keeps at least every message of the chunks before it."""
    data = log.read_bytes()
    ends = [end for _s, end in _chunks(data)]
    whole = {}  # /tracker messages in the file up to each chunk's end
    cuts = sorted(random.Random(SEED + 1).sample(range(1, len(data)), N_CUTS_COUNTED) + ends)
    path = log.parent.parent / "cut.mcap"
    counts = []
    for cut in cuts:
        path.write_bytes(data[:cut])
        try:
            counts.append(read_log(path).counts["/tracker"])
        except Exception as exc:  # only the one-line refusal of a log with nothing readable
            assert type(exc).__name__ == "UserError" and "nothing to replay" in str(exc)
            counts.append(0)
        if cut in ends:
            whole[cut] = counts[-1]
    assert counts == sorted(counts), "a longer prefix of the log yielded fewer messages"
    assert counts[-1] == full and all(whole[e] > 0 for e in ends)
    assert sum(c == 0 for c in counts) < len(counts) // 4


ZSTD_DATA_AT = 9 + 8 + 8 + 8 + 4 + 4 + len("zstd") + 8  # after a chunk's header fields


@pytest.mark.parametrize("seed", range(N_FLIPS), ids=lambda s: f"flip-in-chunk-{s}")
def test_a_bit_flipped_chunk_is_skipped_and_the_rest_replays(capsys, tmp_path, log, full, seed):
    rng = random.Random(SEED * 1000 + seed)
    data = bytearray(log.read_bytes())
    start, end = rng.choice(_chunks(bytes(data)))
    at = rng.randrange(start + ZSTD_DATA_AT, end)  # inside the compressed records
    data[at] ^= 1 << rng.randrange(8)
    path = tmp_path / "run.mcap"
    path.write_bytes(bytes(data))
    res = _replay(capsys, path, tmp_path)
    _damaged_ok(res, expect_warning=True)
    assert "chunk" in res.err_lines[0]
    n = int(res.out.split("/tracker ")[1].split(",")[0])
    assert 0 < n < full


@pytest.mark.parametrize("seed", range(6), ids=lambda s: f"flip-anywhere-{s}")
def test_a_bit_flipped_anywhere_never_raises(capsys, tmp_path, log, seed):
    rng = random.Random(seed)
    data = bytearray(log.read_bytes())
    at = rng.randrange(len(data))
    data[at] ^= 1 << rng.randrange(8)
    path = tmp_path / "run.mcap"
    path.write_bytes(bytes(data))
    res = _replay(capsys, path, tmp_path)
    assert "Traceback" not in res.err and res.rc in (0, 2), res.err
    assert len(res.err_lines) <= 1, res.err


def _foreign_mcap(path: Path, *, encoding: str, schema_name: str, schema: bytes) -> None:
    from mcap.writer import Writer

    with open(path, "wb") as f:
        w = Writer(f)
        w.start()
        kind = "protobuf" if encoding == "protobuf" else "jsonschema"
        sid = w.register_schema(schema_name, kind, schema)
        ch = w.register_channel("/tracker", encoding, sid)
        w.add_message(ch, 0, b'{"t_s": 0}' if encoding == "json" else b"\x08\x01", 0)
        w.finish()


def _fds(message_name: str, fields: list[str]) -> bytes:
    from google.protobuf import descriptor_pb2

    fd = descriptor_pb2.FileDescriptorProto(name="x.proto", package="uavtrack", syntax="proto3")
    m = fd.message_type.add(name=message_name)
    for i, name in enumerate(fields, 1):
        m.field.add(name=name, number=i, type=1, label=1)
    return descriptor_pb2.FileDescriptorSet(file=[fd]).SerializeToString()


FOREIGN = [
    ("json-tracker", dict(encoding="json", schema_name="Tracker", schema=b"{}"), "/tracker"),
    (
        "other-protobuf-name",
        dict(encoding="protobuf", schema_name="uavtrack.Other", schema=_fds("Other", ["a"])),
        "uavtrack.Other",
    ),
    (
        "our-name-other-fields",
        dict(
            encoding="protobuf",
            schema_name="uavtrack.TrackerSample",
            schema=_fds("TrackerSample", ["t_s", "something_else"]),
        ),
        "differs",
    ),
]


@pytest.mark.parametrize("case", FOREIGN, ids=lambda c: c[0])
def test_a_tracker_topic_with_another_schema_exits_2_naming_it(capsys, tmp_path, case):
    _id, kw, needle = case
    path = tmp_path / "run.mcap"
    _foreign_mcap(path, **kw)
    res = _replay(capsys, path, tmp_path)
    assert_bad_input(res, "/tracker", needle)
    assert not (tmp_path / "out.rrd").exists()


NOT_MCAP = [
    ("empty", b"", "empty"),
    ("text", b"hello, not a log\n", "not an MCAP file"),
    ("png", b"\x89PNG\r\n\x1a\n" + bytes(200), "not an MCAP file"),
    ("magic-only", b"\x89MCAP0\r\n", "nothing to replay"),
    ("magic-and-garbage", b"\x89MCAP0\r\n" + bytes(range(256)) * 4, "nothing to replay"),
]


@pytest.mark.parametrize("case", NOT_MCAP, ids=lambda c: c[0])
def test_a_file_that_is_not_a_log_exits_2_with_one_line(capsys, tmp_path, case):
    _id, content, needle = case
    path = tmp_path / "run.mcap"
    path.write_bytes(content)
    res = _replay(capsys, path, tmp_path)
    assert_bad_input(res, str(path), needle)
    assert not (tmp_path / "out.rrd").exists()


def _paths(tmp: Path, log: Path) -> dict[str, tuple[list, tuple[str, ...], Path]]:
    (tmp / "afile").write_text("x")
    (tmp / "empty_dir").mkdir()
    return {
        "missing-log": ([tmp / "nope.mcap"], ("nope.mcap", "no run.mcap"), tmp / "nope.rrd"),
        "a-device": ([Path("/dev/null")], ("/dev/null", "not a regular file"), tmp / "null.rrd"),
        "dir-without-logs": ([tmp / "empty_dir"], ("empty_dir", "no run.mcap"), tmp / "e.rrd"),
        "rrd-missing-folder": (
            [log, "--rrd", tmp / "no" / "such" / "x.rrd"],
            ("--rrd", "does not exist"),
            tmp / "no",
        ),
        "rrd-onto-folder": ([log, "--rrd", tmp], ("--rrd", "is a folder"), tmp / "x.rrd"),
        "rrd-below-file": (
            [log, "--rrd", tmp / "afile" / "x.rrd"],
            ("--rrd", "does not exist"),
            tmp / "afile.rrd",
        ),
        "rrd-onto-the-log": ([log, "--rrd", log], ("--rrd", "overwritten"), tmp / "x.rrd"),
        "rrd-checked-before-logs": (
            [tmp / "afile", "--rrd", tmp / "no" / "x.rrd"],
            ("--rrd",),
            tmp / "no",
        ),
    }


@pytest.mark.parametrize(
    "name",
    [
        "missing-log",
        "a-device",
        "dir-without-logs",
        "rrd-missing-folder",
        "rrd-onto-folder",
        "rrd-below-file",
        "rrd-onto-the-log",
        "rrd-checked-before-logs",
    ],
)
def test_a_wrong_path_exits_2_with_one_line_and_writes_nothing(capsys, tmp_path, log, name):
    before = log.read_bytes()
    args, names, absent = _paths(tmp_path, log)[name]
    res = cli_here(capsys, "replay", *args)
    assert_bad_input(res, *names)
    assert not absent.exists() and log.read_bytes() == before


def test_a_directory_of_runs_replays_into_it_with_a_label_per_run_path(capsys, tmp_path, log):
    """Review M8: two runs both in a folder called ``x`` get the labels ``a/x`` and ``b/x``,
    and the recording goes into the given directory, not into the first log's folder."""
    from rerun.chunk import RrdReader

    for name in ("a", "b"):
        (tmp_path / "runs" / name / "x").mkdir(parents=True)
        (tmp_path / "runs" / name / "x" / "run.mcap").write_bytes(log.read_bytes())
    res = cli_here(capsys, "replay", tmp_path / "runs")
    assert res.rc == 0, res.err
    rrd = tmp_path / "runs" / "replay.rrd"
    assert rrd.is_file() and not list((tmp_path / "runs").glob("*/x/run.rrd"))
    entities = {c.entity_path for c in RrdReader(str(rrd)).stream()}
    assert "/world/a/x/aircraft" in entities and "/world/b/x/aircraft" in entities
    assert "a/x: /tracker" in res.out and "b/x: /tracker" in res.out


def _recompress(src: Path, dst: Path, compression) -> None:
    """The same messages, schemas and metadata in chunks of another compression."""
    from mcap.reader import make_reader
    from mcap.writer import Writer

    with open(src, "rb") as f, open(dst, "wb") as g:
        reader = make_reader(f)
        summary = reader.get_summary()
        w = Writer(g, chunk_size=64 * 1024, compression=compression)
        w.start()
        for s in summary.schemas.values():
            w.register_schema(s.name, s.encoding, s.data)
        for c in summary.channels.values():
            w.register_channel(c.topic, c.message_encoding, c.schema_id)
        for m in reader.iter_metadata():
            w.add_metadata(m.name, m.metadata)
        for _s, c, m in reader.iter_messages(log_time_order=False):
            w.add_message(c.id, m.log_time, m.data, m.publish_time)
        w.finish()


@pytest.mark.parametrize("compression", ["LZ4", "NONE"])
@pytest.mark.parametrize("keep", [0.37, 0.81])
def test_a_cut_log_of_another_compression_replays_its_whole_chunks(
    capsys, tmp_path, log, full, compression, keep
):
    from mcap.writer import CompressionType

    other = tmp_path / "other.mcap"
    _recompress(log, other, getattr(CompressionType, compression))
    assert read_log(other).counts["/tracker"] == full and not read_log(other).skipped
    data = other.read_bytes()
    path = tmp_path / "run.mcap"
    path.write_bytes(data[: int(len(data) * keep)])
    res = _replay(capsys, path, tmp_path)
    _damaged_ok(res, expect_warning=True)
    n = int(res.out.split("/tracker ")[1].split(",")[0])
    assert 0 < n < full


@pytest.mark.parametrize("compression", ["ZSTD", "LZ4"])
def test_a_damaged_record_length_resynchronises_at_the_next_intact_chunk(
    capsys, tmp_path, log, full, compression
):
    """A flipped high bit in a chunk's length sends a plain reader past the end of the file;
    the scan finds the next intact chunk and goes on from there."""
    from mcap.writer import CompressionType

    other = tmp_path / "other.mcap"
    _recompress(log, other, getattr(CompressionType, compression))
    data = bytearray(other.read_bytes())
    chunks = _chunks(bytes(data))
    assert len(chunks) >= 3
    start, _end = chunks[1]
    data[start + 1 + 5] ^= 0x10  # a byte of the u64 length: now far beyond the file
    path = tmp_path / "run.mcap"
    path.write_bytes(bytes(data))
    res = _replay(capsys, path, tmp_path)
    _damaged_ok(res, expect_warning=True)
    assert "damaged bytes" in res.err_lines[0]
    n = int(res.out.split("/tracker ")[1].split(",")[0])
    assert 0 < n < full
