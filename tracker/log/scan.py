"""Read an MCAP file record by record, keeping whatever can be read.

The ``mcap`` library's readers raise on the first damaged byte: a file cut inside a chunk or a
MessageIndex (``struct.error``), a bit flipped in a chunk (a zstd or CRC error). ``LogScan``
walks the top-level records itself (opcode, u64 length, body) and parses each body with the
library's record classes, so one bad record costs that record only:

- a chunk whose data does not decompress or fails its CRC is skipped whole (its messages
  cannot be trusted), and the scan goes on at the next record;
- a record whose length runs past the end of the file is either a cut (the file ends there:
  of a chunk cut short, the zstd stream is decompressed as far as it goes and its whole
  records are kept) or a damaged length (the scan looks for the next intact chunk and goes on
  there);
- the data section ends at DataEnd or the Footer; the summary section is not needed.

What was skipped is kept in ``problems``, one short phrase each, for the one line the caller
prints. Nothing here raises for a damaged file except ``LogScanError`` when it is not MCAP.
"""

from __future__ import annotations

import io
import struct
import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Metadata, Schema

MAGIC = b"\x89MCAP0\r\n"
_HEAD = struct.Struct("<BQ")  # opcode, record length
_MSG = struct.Struct("<HIQQ")  # channel id, sequence, log time, publish time
_KNOWN = {int(op) for op in Opcode}
# The bytes a chunk body holds at offset 28 (after three u64 and a u32): its compression's
# name, length-prefixed. Finding them again is how a scan resynchronises after a bad length.
_COMPRESSIONS = {"zstd": b"\x04\x00\x00\x00zstd", "lz4": b"\x03\x00\x00\x00lz4"}
_CHUNK_NAME_AT = _HEAD.size + 28


class LogScanError(ValueError):
    """The file is not MCAP at all (empty, or another format)."""


@dataclass
class LogScan:
    """The readable records of one MCAP file; iterate ``messages()`` once, then read
    ``problems`` (what was skipped), ``channels``, ``schemas``, ``metadata``."""

    path: Path  # or the file's bytes (a log held in memory): the same scan
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)
    finalised: bool = False  # the data section ended as written (DataEnd or Footer seen)
    cut: bool = False  # the file ends before its data section does
    orphans: int = 0  # messages on a channel whose record was lost: not decodable

    def __post_init__(self) -> None:
        if isinstance(self.path, bytes | bytearray | memoryview):
            self._data, self.path = bytes(self.path), Path("<memory>")
        else:
            self.path = Path(self.path)
            self._data = self.path.read_bytes()
        if not self._data:
            raise LogScanError(f"{self.path}: empty file, not an MCAP log")
        if self._data[: len(MAGIC)] != MAGIC:
            raise LogScanError(f"{self.path}: not an MCAP file")
        self._summary_records()

    def _summary_records(self) -> None:
        """The schemas and channels a finalised file repeats in its summary section: they
        decode the messages of later chunks when the chunk that first held them is damaged."""
        data, tail = self._data, _HEAD.size + 20 + len(MAGIC)
        if len(data) < len(MAGIC) + tail or data[-len(MAGIC) :] != MAGIC:
            return
        op, _length = _HEAD.unpack_from(data, len(data) - tail)
        (start,) = struct.unpack_from("<Q", data, len(data) - tail + _HEAD.size)
        if op != Opcode.FOOTER or not len(MAGIC) <= start < len(data) - tail:
            return
        for _ in self._inner(data[start : len(data) - tail], start):
            pass
        self.problems.clear()  # a damaged summary costs nothing: the data section is read

    def messages(self) -> Iterator[tuple[Channel, int, bytes]]:
        """(channel, log_time_ns, payload) of every readable message, in file order."""
        data, size, pos = self._data, len(self._data), len(MAGIC)
        while pos < size:
            if pos + _HEAD.size > size:
                self._cut_at(pos, "inside a record header")
                return
            op, length = _HEAD.unpack_from(data, pos)
            end = pos + _HEAD.size + length
            if op not in _KNOWN or end > size:
                nxt = self._next_chunk(pos + 1)
                if nxt is None and op in _KNOWN:  # nothing intact further on: a cut
                    if op == Opcode.CHUNK:
                        yield from self._partial_chunk(pos)
                    self._cut_at(pos, f"inside a {_name(op)} record")
                    return
                if nxt is None:
                    self.problems.append(f"bytes {pos}-{size} damaged (no record there)")
                    return
                self.problems.append(f"{nxt - pos} damaged bytes at byte {pos}")
                pos = nxt
                continue
            if op in (Opcode.DATA_END, Opcode.FOOTER):
                self.finalised = True
                return
            yield from self._record(op, memoryview(data)[pos + _HEAD.size : end], pos)
            pos = end
        self._cut_at(pos, "before its data section ended")

    def _record(self, op: int, body: memoryview, at: int) -> Iterator[tuple[Channel, int, bytes]]:
        try:
            if op == Opcode.CHUNK:
                chunk = Chunk.read(ReadDataStream(io.BytesIO(body)))
                yield from self._inner(_decompress(chunk), at)
            else:
                yield from self._top(op, body)
        except Exception as exc:  # noqa: BLE001  (a damaged record costs that record only)
            self.problems.append(f"a damaged {_name(op)} at byte {at} ({_why(exc)})")

    def _top(self, op: int, body: memoryview) -> Iterator[tuple[Channel, int, bytes]]:
        if op == Opcode.METADATA:
            m = Metadata.read(ReadDataStream(io.BytesIO(body)))
            self.metadata[m.name] = dict(m.metadata)
        else:
            yield from self._inner_one(op, body)

    def _inner(self, raw: bytes, at: int) -> Iterator[tuple[Channel, int, bytes]]:
        """The records of a decompressed chunk (the last one may be cut: it is dropped)."""
        view, pos, size = memoryview(raw), 0, len(raw)
        while pos + _HEAD.size <= size:
            op, length = _HEAD.unpack_from(raw, pos)
            end = pos + _HEAD.size + length
            if end > size:
                return
            try:
                yield from self._inner_one(op, view[pos + _HEAD.size : end])
            except Exception as exc:  # noqa: BLE001
                why = _why(exc)
                self.problems.append(f"a damaged {_name(op)} in the chunk at byte {at} ({why})")
            pos = end

    def _inner_one(self, op: int, body: memoryview) -> Iterator[tuple[Channel, int, bytes]]:
        if op == Opcode.MESSAGE:
            channel_id, _seq, log_time, _pub = _MSG.unpack_from(body)
            ch = self.channels.get(channel_id)
            if ch is None:
                self.orphans += 1
            else:
                yield ch, log_time, bytes(body[_MSG.size :])
        elif op == Opcode.CHANNEL:
            ch = Channel.read(ReadDataStream(io.BytesIO(body)))
            self.channels[ch.id] = ch
        elif op == Opcode.SCHEMA:
            s = Schema.read(ReadDataStream(io.BytesIO(body)))
            self.schemas[s.id] = s

    def _partial_chunk(self, at: int) -> Iterator[tuple[Channel, int, bytes]]:
        """The whole records at the start of a chunk the file cuts short."""
        start = at + _HEAD.size + 28
        data = self._data
        try:
            (n,) = struct.unpack_from("<I", data, start)
            compression = bytes(data[start + 4 : start + 4 + n]).decode()
            raw = data[start + 4 + n + 8 :]
            if compression == "zstd":
                import zstandard

                raw = zstandard.ZstdDecompressor().decompressobj().decompress(raw)
            elif compression:
                return
        except Exception:  # noqa: BLE001  (cut inside the chunk's own header: nothing to keep)
            return
        yield from self._inner(raw, at)

    def _next_chunk(self, start: int) -> int | None:
        """The offset of the next intact chunk at or after ``start`` (its CRC checks out)."""
        data = self._data
        for marker in _COMPRESSIONS.values():
            i = data.find(marker, start + _CHUNK_NAME_AT)
            while i >= 0:
                at = i - _CHUNK_NAME_AT
                if data[at] == Opcode.CHUNK and _intact_chunk(data, at):
                    return at
                i = data.find(marker, i + 1)
        return None

    def _cut_at(self, pos: int, where: str) -> None:
        self.cut = True
        self.problems.append(f"the file ends {where} at byte {pos} of {len(self._data)}")


def _intact_chunk(data: bytes, at: int) -> bool:
    (length,) = struct.unpack_from("<Q", data, at + 1)
    end = at + _HEAD.size + length
    if end > len(data):
        return False
    try:
        _decompress(Chunk.read(ReadDataStream(io.BytesIO(data[at + _HEAD.size : end]))))
    except Exception:  # noqa: BLE001
        return False
    return True


def _decompress(chunk: Chunk) -> bytes:
    """The chunk's records; ValueError if they do not decompress or fail the CRC."""
    if chunk.compression == "zstd":
        import zstandard

        raw = zstandard.ZstdDecompressor().decompress(
            chunk.data, max_output_size=chunk.uncompressed_size
        )
    elif chunk.compression == "lz4":
        import lz4.frame

        raw = lz4.frame.decompress(chunk.data)
    elif chunk.compression == "":
        raw = bytes(chunk.data)
    else:
        raise ValueError(f"unknown compression {chunk.compression!r}")
    if len(raw) != chunk.uncompressed_size:
        raise ValueError("wrong decompressed size")
    if chunk.uncompressed_crc and zlib.crc32(raw) != chunk.uncompressed_crc:
        raise ValueError("CRC mismatch")
    return raw


def _name(op: int) -> str:
    try:
        return Opcode(op).name.lower().replace("_", " ")
    except ValueError:
        return f"unknown (opcode {op:#x})"


def _why(exc: Exception) -> str:
    text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return text[:80]
