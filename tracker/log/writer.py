"""The MCAP log: protobuf throughout, Foxglove well-known schemas wherever one fits.

Topics (log_time = sim time in ns from 0):
  /tracker           uavtrack.TrackerSample        every control sample (f_c)
  /aircraft/state    uavtrack.AircraftState        at log.state_hz (default: the aircraft step rate)
  /aircraft/pose     foxglove.PoseInFrame          frame "ned", at log.pose_hz
  /reference/pose    foxglove.PoseInFrame          frame "ned", every control sample
  /tf                foxglove.FrameTransform       world(ENU)->ned once, ned->aircraft at pose_hz
  /events            foxglove.Log                  warnings and errors
  /navigation        uavtrack.NavigationSample     every control sample: estimate, truth, std
  /reference/path    foxglove.SceneUpdate          once at t = 0: the planned path, labelled
Metadata "scenario": the resolved scenario YAML and the seed.
Frames: "ned" is x north, y east, z down in metres from the scenario origin (the paper's
eqs. 1-2 plus down); "world" is ENU (z up) for viewers.

Over 300 lines: one observer whose hot path (a frame per message, packed in one call) stays
in one class with the writer process it feeds.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import signal
import struct
import subprocess
import threading
from contextlib import contextmanager
from pathlib import Path

from tracker.log.schema import NAVIGATION_FIELDS, STATE_FIELDS, TRACKER_FIELDS
from tracker.log.sink import (
    EXIT_UNWRITTEN,
    FRAME,
    KIND_DOUBLES,
    KIND_EVENT,
    KIND_METADATA,
    KIND_PATH,
    KIND_POSE,
    KIND_POSE_TF,
    KIND_PROTOBUF,
    LEVELS,
    POSE_DOUBLES,
    READY,
    frame,
    topics_for,
)
from tracker.log.wire import TransformEncoder
from tracker.messages import (
    NAV_ESTIMATE_HEAD,
    AircraftState,
    AutopilotCommand,
    NavEstimate,
    TrackerSample,
)
from tracker.navigation.wind import true_wind_ne
from tracker.sim.loop import Observer
from tracker.subproc import spawn_module, widen_pipe, write_all
from tracker.units import NS_PER_S

# frames go to the writer process in pieces this size (~9 sim s at the default rates): each
# hand-over costs ~150 us of the flight (the write, the signals held over it, the folder check),
# 5 % of the loop at 16 KiB, a quarter of that at 64 KiB
FLUSH_BYTES = 64 * 1024
SQRT_HALF = math.sqrt(0.5)
WORLD_TO_NED_Q = (SQRT_HALF, SQRT_HALF, 0.0, 0.0)  # ENU -> NED: 180 deg about (1, 1, 0)/sqrt 2


@contextmanager
def _sigint_deferred():
    """Hold a SIGINT (and a SIGTERM or SIGHUP that Python handles: ``tracker.flight.signals``)
    that arrives inside the block and deliver it to its handler after it. Only the main thread
    receives signals; elsewhere this does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held = [
        s for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP) if callable(signal.getsignal(s))
    ]
    caught: list[int] = []
    previous = {s: signal.signal(s, lambda signum, frame: caught.append(signum)) for s in held}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    for signum in caught[:1]:  # the first: it raises (KeyboardInterrupt, Terminated)
        signal.raise_signal(signum)


class LogWriterError(RuntimeError):
    """The log can no longer be written: the MCAP writer process died, or the output folder
    went away or became unwritable. The flight stops and records it where it still can."""


class OutputFolderLost(LogWriterError):
    """The run's output folder was removed or made unwritable while the flight ran (the
    writer still holds its open file, so /events takes the error; summary.json cannot)."""


def _doubles_frame(n: int):
    """(``pack(kind, topic_index, t_ns, size, *n doubles)``, size): a whole frame of n doubles
    in one call of the bound ``struct`` method (hot path: no Python frame around it)."""
    return struct.Struct(FRAME.format + f"{n}d").pack, 8 * n


PIPE_BYTES = 1 << 20  # the pipe to the writer: ~140 simulated s of log at the default rates


def _finite(v: float) -> float:
    return v if math.isfinite(v) else 0.0


class McapLogger(Observer):
    """An observer of the loop that streams everything into one MCAP file.

    Here a message costs one ``struct.pack`` of its numbers into a framed buffer; every
    FLUSH_BYTES the buffer goes down a pipe to the writer process (``tracker.log.sink``), which
    encodes the protobuf, does the MCAP work on another core and finalises the file when the
    pipe closes. Memory does not grow with the run. The writer runs in its own session, so
    Ctrl-C reaches only the flight, which then closes the log in order.
    """

    per_tick = True  # /aircraft/state, /aircraft/pose and /tf are sampled per aircraft step

    def __init__(self, path: Path, sim_hz: float, state_every: int, pose_every: int,
                 ref_altitude_m: float, vehicles: tuple[str, ...] = ()):  # fmt: skip
        self.path = Path(path)
        self.topic_index = idx = {t: i for i, t in enumerate(topics_for(vehicles))}
        self._start(vehicles)
        self._buf = bytearray()
        self._flushing = False  # True while a flush is under way (an interrupt may cut it)
        self._i_tracker, self._i_state = idx.get("/tracker"), idx.get("/aircraft/state")
        self._i_pose, self._i_ref = idx.get("/aircraft/pose"), idx.get("/reference/pose")
        self._i_tf, self._i_nav = idx["/tf"], idx.get("/navigation")
        self._i_path = idx.get("/reference/path")
        self._nav_frame, self._nav_size = _doubles_frame(len(NAVIGATION_FIELDS))
        self._tracker_frame, self._tracker_size = _doubles_frame(len(TRACKER_FIELDS))
        self._state_frame, self._state_size = _doubles_frame(len(STATE_FIELDS))
        self._pose_frame, self._pose_size = _doubles_frame(POSE_DOUBLES)
        self._ns_per_tick = NS_PER_S / sim_hz
        self._sim_hz = sim_hz
        self._state_every = state_every
        self._pose_every = pose_every
        self._closed = False
        self.dead: str | None = None  # why the writer stopped taking messages, once it has
        self.folder_lost: str | None = None  # what happened to the output folder, if anything
        self._dir = self.path.parent
        self._ref_z_m = -ref_altitude_m
        self.messages = 0
        # Zero translation, but serialised: Rerun's importer reads an empty Vector3 as null
        # and fails verification. The encoder writes every component, -0.0 included.
        world = TransformEncoder("world", "ned").encode(0, (0.0, 0.0, -0.0), WORLD_TO_NED_Q)
        self._put(frame(KIND_PROTOBUF, self._i_tf, 0, world))

    def _start(self, vehicles: tuple[str, ...]) -> None:
        """Start the writer process (``tracker.log.memory`` keeps the log in memory instead);
        a fleet's vehicle ids go to it (``sink.topics_for``)."""
        fleet = (",".join(vehicles),) if vehicles else ()
        self._proc = spawn_module(
            "tracker.log.sink", str(self.path), *fleet, stdout=subprocess.PIPE
        )
        self._pipe = self._proc.stdin
        widen_pipe(self._pipe, PIPE_BYTES)  # a busy machine schedules the writer late

    def wait_ready(self) -> None:
        """Block until the writer process is set up (it starts in the background: a run does
        not wait for it, a benchmark of the per-step cost does)."""
        if self._proc.stdout.read(1) != READY:
            raise LogWriterError(f"the MCAP writer for {self.path} did not start")

    def _put(self, framed: bytes) -> None:
        self._buf += framed
        self.messages += 1
        if len(self._buf) >= FLUSH_BYTES:
            self._flush()

    def _flush(self) -> None:
        # A Ctrl-C mid-write would cut a frame in two: it is held until the buffer is written
        # and cleared. Anything else that stops a write leaves _flushing set for close().
        self._flushing = True
        with _sigint_deferred():
            try:
                write_all(self._pipe, self._buf)
            except BrokenPipeError:
                self._die(self._writer_died())
            self._buf.clear()
            self._flushing = False
        if not self.folder_lost and not self.check_folder():
            raise OutputFolderLost(self.folder_lost)

    def check_folder(self) -> bool:
        """Is the log's folder still there and writable? If not, ``folder_lost`` says so."""
        if self._dir.is_dir() and os.access(self._dir, os.W_OK | os.X_OK):
            return True
        if not self._dir.exists():
            state = "removed"
        else:
            state = "made unwritable" if self._dir.is_dir() else "replaced by a file"
        self.folder_lost = f"the output folder {self._dir} was {state} during the flight"
        return False

    def _writer_died(self) -> str:
        try:
            code = self._proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            code = None
        if code == EXIT_UNWRITTEN:  # the disk or the folder refused: its reason on stdout
            try:
                why = self._proc.stdout.read().lstrip(READY).decode(errors="replace").strip()
            except (OSError, ValueError):
                why = ""
            return f"the MCAP writer could not write {self.path.name} ({why or 'an OS error'})"
        how = f"killed by signal {-code}" if code is not None and code < 0 else f"status {code}"
        return f"the MCAP writer process died ({how})"

    def _die(self, why: str) -> None:
        """No more messages: they are dropped from here on (the flight stops on the error)."""
        self.dead = why
        self._buf.clear()
        self._put = lambda framed: None  # the hot path ends here, no check per message
        self._flushing = False
        raise LogWriterError(why)

    def metadata(self, name: str, data: dict[str, str]) -> None:
        if self.dead:
            return
        payload = json.dumps({"name": name, "data": data}).encode()
        self._buf += frame(KIND_METADATA, 0, 0, payload)

    def reference_path(self, meta: dict[str, str], z_m: float) -> None:
        """The planned path, once (``tracker.log.path_record``): the metadata record, and its
        SceneUpdate made by the writer process from a PATH frame."""
        self.metadata("reference_path", meta)
        payload = json.dumps({"meta": meta, "z_m": z_m}).encode()
        self._put(frame(KIND_PATH, self._i_path, 0, payload))

    def event(self, t_s: float, level: str, message: str, name: str = "uavtrack") -> None:
        if level not in LEVELS:
            raise ValueError(f"an event's level is one of {LEVELS}, not {level!r}")
        t_ns = round(t_s * NS_PER_S)
        event = json.dumps({"level": level, "message": message, "name": name}).encode()
        self._put(frame(KIND_EVENT, self.topic_index["/events"], t_ns, event))  # a foxglove.Log

    # --- observer interface (hot path) ---------------------------------------------------
    def on_control(self, s: TrackerSample, state: AircraftState, nav: NavEstimate) -> None:
        t_ns = round(s.t_s * NS_PER_S)
        self._put(self._tracker_frame(KIND_DOUBLES, self._i_tracker, t_ns, self._tracker_size, *s))
        w_n, w_e = true_wind_ne(state)
        self._put(
            self._nav_frame(
                KIND_DOUBLES,
                self._i_nav,
                t_ns,
                self._nav_size,
                s.t_s,
                *nav[:NAV_ESTIMATE_HEAD],
                state.x_m,
                state.y_m,
                state.psi_rad,
                state.v_north_mps,
                state.v_east_mps,
                state.airspeed_mps,
                w_n,
                w_e,
                *nav[NAV_ESTIMATE_HEAD:],
            )
        )
        ref = (s.x_r_m, s.y_r_m, self._ref_z_m, 0.0, 0.0, s.psi_r_rad)
        self._put(self._pose_frame(KIND_POSE, self._i_ref, t_ns, self._pose_size, *ref))

    def on_tick(self, k: int, st: AircraftState, cmd: AutopilotCommand, surfaces) -> None:
        state_due, pose_due = k % self._state_every == 0, k % self._pose_every == 0
        if not (state_due or pose_due):
            return
        t_ns = round(k * self._ns_per_tick)
        if state_due:
            self._put(
                self._state_frame(
                    KIND_DOUBLES,
                    self._i_state,
                    t_ns,
                    self._state_size,
                    k / self._sim_hz,  # t_s on the tick clock
                    *st[1:],
                    cmd.airspeed_mps,
                    cmd.heading_rad,
                    cmd.altitude_m,
                    surfaces.bank_cmd_rad if surfaces else math.nan,
                    surfaces.pitch_cmd_rad if surfaces else math.nan,
                )
            )
        if pose_due:  # /aircraft/pose and /tf from one frame (the writer makes both)
            pose = (st.x_m, st.y_m, -st.altitude_m, _finite(st.phi_rad), _finite(st.theta_rad))
            self.messages += 1  # and one more in _put
            self._put(
                self._pose_frame(
                    KIND_POSE_TF, self._i_pose, t_ns, self._pose_size, *pose, st.psi_rad
                )
            )

    def close(self) -> None:
        """Hand over what is buffered and wait until the writer has finalised the file (summary,
        index, footer). Safe to call twice. If an interrupt cut a flush short, the rest is
        dropped: the writer keeps every whole frame before the cut. LogWriterError if the
        writer died (``dead`` says how); a lost output folder is the caller's to find."""
        if self._closed:
            return
        self._closed = True
        try:
            if not self._flushing and not self.dead and self._proc.poll() is None:
                with contextlib.suppress(OutputFolderLost):  # the rest still goes to the file
                    self._flush()
        finally:
            with contextlib.suppress(BrokenPipeError):
                self._pipe.close()
            code = self._proc.wait()
            if code != 0 and not self.dead:
                self.dead = self._writer_died()
            self._proc.stdout.close()
        if self.dead:
            raise LogWriterError(self.dead)
