"""The run's MCAP log held in memory: what ``tracker.fly`` without ``out`` records.

The same frames as ``McapLogger`` (the same observer, the same ``struct.pack`` per message),
kept in this process instead of piped to the writer process, and turned into MCAP bytes at
``close`` by the writer's own ``tracker.log.sink.sink`` writing into an ``io.BytesIO``. The
bytes are read back by the same reader as a file (``tracker.log.runlog.read_log``), so a
flight in memory and its log on disk give the same arrays for every topic, by construction:
one writer, one reader, no second code path to drift. No file is written.

Cost: the frames are held until the flight ends (measured: 0.5 MB per simulated minute on
the Aerosonde, whose state is logged at its 20 Hz step; several times that at a 120 Hz state
rate), and the encoding happens after the flight, in this process (the writer process does it
during the flight, on another core). For long flights, ``out=`` streams to disk instead.
"""

from __future__ import annotations

import io
from pathlib import Path

from tracker.log.sink import sink
from tracker.log.writer import McapLogger


class MemoryMcapLogger(McapLogger):
    """``McapLogger`` into memory: ``data`` holds the finalised MCAP bytes after ``close``."""

    def __init__(self, sim_hz: float, state_every: int, pose_every: int, ref_altitude_m: float):
        self._frames = io.BytesIO()
        self.data: bytes | None = None
        super().__init__(Path("run.mcap"), sim_hz, state_every, pose_every, ref_altitude_m)

    def _start(self, vehicles: tuple[str, ...]) -> None:
        self._proc = None  # no writer process: the frames stay here
        self._pipe = None

    def wait_ready(self) -> None:
        return None

    def _flush(self) -> None:
        self._frames.write(self._buf)
        self._buf.clear()

    def check_folder(self) -> bool:
        return True  # no folder

    def close(self) -> None:
        """Encode every frame into one finalised MCAP (``data``). Safe to call twice."""
        if self._closed:
            return
        self._closed = True
        self._flush()
        out = io.BytesIO()
        self._frames.seek(0)
        sink(self._frames, out)
        self._frames = io.BytesIO()
        self.data = out.getvalue()
