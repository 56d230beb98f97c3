"""The MCAP writer's fast path for a Message record (``tracker.log.sink``): one ``struct.pack``
per message instead of the ``mcap`` library's record builder, the bytes written the library's."""

from __future__ import annotations

import struct
from collections.abc import Callable

_MESSAGE_HEAD = struct.Struct("<BQHIQQ")  # opcode, record length, channel, sequence, 2 times
_OP_MESSAGE = 0x05


def message_adder(w) -> Callable[[int, int, bytes], None]:
    """``add(channel_id, t_ns, data)``: what ``Writer.add_message(channel_id, t_ns, data,
    t_ns)`` does (the statistics, the chunk's message index, the Message record, the chunk
    closed past its size), in one function with one ``struct.pack`` per message instead of
    the library's record builder (a Message record there costs ~10 us, more than everything
    else a message costs here). The bytes written are the library's, byte for byte
    (``tests/unit/test_log`` compares the files). A library whose writer is not laid out as
    expected gets its own ``add_message``."""
    try:
        stats = w._Writer__statistics
        chunk_size = w._Writer__chunk_size
        finalize = w._Writer__finalize_chunk
        w._Writer__chunk_builder.record_writer._buffer.write  # noqa: B018  (the layout check)
        from mcap.records import MessageIndex
    except (AttributeError, ImportError):
        return lambda channel_id, t_ns, data: w.add_message(channel_id, t_ns, data, t_ns)
    counts = stats.channel_message_counts
    pack = _MESSAGE_HEAD.pack

    def add(channel_id: int, t_ns: int, data: bytes) -> None:
        if stats.message_count == 0 or t_ns < stats.message_start_time:
            stats.message_start_time = t_ns
        if t_ns > stats.message_end_time:
            stats.message_end_time = t_ns
        counts[channel_id] += 1
        stats.message_count += 1
        cb = w._Writer__chunk_builder  # a new one's buffer after every chunk
        if cb.num_messages == 0 or t_ns < cb.message_start_time:
            cb.message_start_time = t_ns
        if t_ns > cb.message_end_time:
            cb.message_end_time = t_ns
        buf = cb.record_writer._buffer
        index = cb.message_indices.get(channel_id)
        if not index:
            index = cb.message_indices[channel_id] = MessageIndex(channel_id=channel_id, records=[])
        offset = buf.tell()
        index.records.append((t_ns, offset))
        cb.num_messages += 1
        buf.write(pack(_OP_MESSAGE, 22 + len(data), channel_id, 0, t_ns, t_ns))
        buf.write(data)
        if offset + 31 + len(data) > chunk_size:
            finalize()

    return add
