"""Rewrite a cut or damaged MCAP log into a finalised one: every readable record, kept as it was.

A log whose writer died (SIGKILL, the OOM killer, a power cut) ends inside a chunk, with no
summary section and no footer: the ``mcap`` readers, Foxglove's among them, refuse it. The Go
``mcap recover`` is the model: read the records until the cut, and write them again with the
same schemas and channels into a new file that has its chunk indexes, summary and footer.

The reading is ``tracker.log.scan.LogScan`` (one damaged record costs that record only; of a
chunk cut short, its whole messages are kept). Each channel keeps its topic, message encoding
and metadata, each schema its name, encoding and bytes; each message its channel, log time and
payload, in file order. Publish times are written equal to log times (``LogScan`` reads only
the log time; this project's writer writes them equal). The new file is written beside the
target under a temporary name and renamed when it is whole.
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass, field
from pathlib import Path

from tracker.log.scan import LogScan
from tracker.log.sink import CHUNK_BYTES


@dataclass(frozen=True)
class Recovered:
    """What ``recover`` kept and what it could not."""

    messages: int
    channels: int
    metadata: int
    was_finalised: bool  # the source's data section ended as written: nothing was missing
    was_cut: bool  # the source ends before its data section does
    orphans: int  # messages whose channel record was lost: not decodable, not written
    problems: list[str] = field(default_factory=list)  # what was skipped, a phrase each


def recover(src: Path, dst: Path) -> Recovered:
    """Copy every readable record of ``src`` into a finalised MCAP file ``dst``.

    ``LogScanError`` (a ValueError) when ``src`` is not MCAP at all; OSError when ``dst``
    cannot be written (then nothing is left at ``dst``)."""
    from mcap.writer import CompressionType, Writer

    scan = LogScan(Path(src))
    dst = Path(dst)
    tmp = dst.with_name(f".{dst.name}.tmp")
    schema_ids: dict[int, int] = {}
    channel_ids: dict[int, int] = {}
    n = 0
    try:
        with open(tmp, "wb") as f:
            w = Writer(f, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
            w.start(library="uavtrack-sim recover")

            def channel_id(ch) -> int:
                if ch.id not in channel_ids:
                    channel_ids[ch.id] = w.register_channel(
                        ch.topic, ch.message_encoding, _schema_id(ch.schema_id), dict(ch.metadata)
                    )
                return channel_ids[ch.id]

            def _schema_id(old: int) -> int:
                if old == 0 or old not in scan.schemas:  # schemaless, or its schema was lost
                    return 0
                if old not in schema_ids:
                    s = scan.schemas[old]
                    schema_ids[old] = w.register_schema(s.name, s.encoding, bytes(s.data))
                return schema_ids[old]

            for ch, t_ns, payload in scan.messages():
                w.add_message(channel_id(ch), log_time=t_ns, data=payload, publish_time=t_ns)
                n += 1
            for ch in scan.channels.values():  # a channel with no message left still exists
                channel_id(ch)
            for name, data in scan.metadata.items():
                w.add_metadata(name, data)
            w.finish()
        os.replace(tmp, dst)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        raise
    return Recovered(
        messages=n,
        channels=len(channel_ids),
        metadata=len(scan.metadata),
        was_finalised=scan.finalised,
        was_cut=scan.cut,
        orphans=scan.orphans,
        problems=list(scan.problems),
    )
