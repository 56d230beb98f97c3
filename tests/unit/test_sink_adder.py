"""GIVEN the MCAP writer process's own Message-record path (``tracker.log.sink.message_adder``),
WHEN it writes the messages the library's ``Writer.add_message`` would (several channels, times
out of order, many chunks), THEN the file is the library's byte for byte."""

from __future__ import annotations

import io

import numpy as np
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from tracker.log.sink import message_adder


def _write(use_adder: bool) -> bytes:
    f = io.BytesIO()
    w = Writer(f, chunk_size=4096, compression=CompressionType.ZSTD)
    w.start(library="test")
    schema = w.register_schema("s", "protobuf", b"")
    chans = [w.register_channel(f"/t{i}", "protobuf", schema_id=schema) for i in range(3)]
    add = message_adder(w) if use_adder else None
    rng = np.random.default_rng(5)
    for k in range(3000):
        ch = chans[k % 3]
        t_ns = int(k * 1_000_000 + (rng.integers(-5, 5) * 10_000_000 if k % 97 == 0 else 0))
        data = rng.bytes(int(rng.integers(0, 300)))
        if use_adder:
            add(ch, t_ns, data)
        else:
            w.add_message(ch, t_ns, data, t_ns)
        if k == 1500:
            w.add_metadata("m", {"a": "b"})
    w.finish()
    return f.getvalue()


def test_adder_writes_the_library_bytes():
    ours, theirs = _write(True), _write(False)
    assert ours == theirs
    summary = make_reader(io.BytesIO(ours)).get_summary()
    assert summary.statistics.message_count == 3000
    assert summary.statistics.chunk_count > 10  # chunks were closed along the way


def test_adder_takes_the_fast_path():
    """The library's writer is laid out as the adder expects: not the fallback lambda."""
    w = Writer(io.BytesIO(), chunk_size=4096)
    w.start()
    assert message_adder(w).__name__ == "add"
