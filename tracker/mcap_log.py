"""The MCAP log: protobuf throughout, Foxglove well-known schemas wherever one fits.

Topics (log_time = sim time in ns from 0):
  /tracker           uavtrack.TrackerSample        every control sample (f_c)
  /aircraft/state    uavtrack.AircraftState        at log.state_hz (default: the sim rate)
  /aircraft/pose     foxglove.PoseInFrame          frame "ned", at log.pose_hz
  /reference/pose    foxglove.PoseInFrame          frame "ned", every control sample
  /tf                foxglove.FrameTransform       world(ENU)->ned once, ned->aircraft at pose_hz
  /events            foxglove.Log                  warnings and errors
Metadata "scenario": the resolved scenario YAML and the seed.
Frames: "ned" is x north, y east, z down in metres from the scenario origin (the paper's
eqs. 1-2 plus down); "world" is ENU (z up) for viewers.
"""

from __future__ import annotations

import math
from pathlib import Path

from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from mcap_protobuf.writer import Writer

from tracker.logproto import AircraftStateMsg, TrackerSampleMsg
from tracker.messages import AircraftState, AutopilotCommand, TrackerSample

NS = 1_000_000_000
SQRT_HALF = math.sqrt(0.5)
LEVELS = {"debug": Log.DEBUG, "info": Log.INFO, "warning": Log.WARNING, "error": Log.ERROR}


def quat_from_euler(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of the body attitude in NED from ZYX Euler angles."""
    cr, sr = math.cos(phi / 2), math.sin(phi / 2)
    cp, sp = math.cos(theta / 2), math.sin(theta / 2)
    cy, sy = math.cos(psi / 2), math.sin(psi / 2)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def _finite(v: float) -> float:
    return v if math.isfinite(v) else 0.0


class McapLogger:
    """An observer of the loop that streams everything into one MCAP file."""

    def __init__(
        self, path: Path, sim_hz: float, state_every: int, pose_every: int, ref_altitude_m: float
    ):
        self.path = Path(path)
        self._f = open(self.path, "wb")  # noqa: SIM115  (closed in close())
        self._w = Writer(self._f)
        self._sim_hz = sim_hz
        self._state_every = state_every
        self._pose_every = pose_every
        self._closed = False
        self._ref_z_m = -ref_altitude_m
        self.messages = 0
        tf = FrameTransform(parent_frame_id="world", child_frame_id="ned")
        tf.timestamp.SetInParent()
        # Zero translation, but serialised: proto3 drops 0.0 (and Rerun's importer reads an
        # empty Vector3 as null and fails verification); -0.0 is kept and means the same.
        tf.translation.SetInParent()
        tf.translation.z = -0.0
        tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w = SQRT_HALF, SQRT_HALF, 0, 0
        self._write("/tf", tf, 0)

    def _write(self, topic: str, msg, t_ns: int) -> None:
        self._w.write_message(topic, msg, log_time=t_ns, publish_time=t_ns)
        self.messages += 1

    def metadata(self, name: str, data: dict[str, str]) -> None:
        self._w.add_metadata(name, data)

    def event(self, t_s: float, level: str, message: str, name: str = "uavtrack") -> None:
        t_ns = round(t_s * NS)
        log = Log(level=LEVELS[level], message=message, name=name)
        log.timestamp.FromNanoseconds(t_ns)
        self._write("/events", log, t_ns)

    # --- observer interface --------------------------------------------------------------
    def on_control(self, s: TrackerSample) -> None:
        t_ns = round(s.t_s * NS)
        self._write("/tracker", TrackerSampleMsg(**s._asdict()), t_ns)
        self._write(
            "/reference/pose",
            self._pose(t_ns, s.x_r_m, s.y_r_m, self._ref_z_m, 0, 0, s.psi_r_rad),
            t_ns,
        )

    def on_tick(self, k: int, st: AircraftState, cmd: AutopilotCommand, surfaces) -> None:
        if k % self._state_every and k % self._pose_every:
            return
        t_ns = round(k * NS / self._sim_hz)
        if k % self._state_every == 0:
            vals = st._asdict()
            vals["airspeed_cmd_mps"] = cmd.airspeed_mps
            vals["heading_cmd_rad"] = cmd.heading_rad
            vals["altitude_cmd_m"] = cmd.altitude_m
            vals["bank_cmd_rad"] = surfaces.bank_cmd_rad if surfaces else math.nan
            vals["pitch_cmd_rad"] = surfaces.pitch_cmd_rad if surfaces else math.nan
            vals["t_s"] = k / self._sim_hz
            self._write("/aircraft/state", AircraftStateMsg(**vals), t_ns)
        if k % self._pose_every == 0:
            phi, theta = _finite(st.phi_rad), _finite(st.theta_rad)
            self._write(
                "/aircraft/pose",
                self._pose(t_ns, st.x_m, st.y_m, -st.altitude_m, phi, theta, st.psi_rad),
                t_ns,
            )
            tf = FrameTransform(parent_frame_id="ned", child_frame_id="aircraft")
            tf.timestamp.FromNanoseconds(t_ns)
            tf.translation.x, tf.translation.y, tf.translation.z = st.x_m, st.y_m, -st.altitude_m
            q = quat_from_euler(phi, theta, st.psi_rad)
            tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w = q
            self._write("/tf", tf, t_ns)

    @staticmethod
    def _pose(t_ns: int, x: float, y: float, z: float, phi: float, theta: float, psi: float):
        p = PoseInFrame(frame_id="ned")
        p.timestamp.FromNanoseconds(t_ns)
        p.pose.position.x, p.pose.position.y, p.pose.position.z = x, y, z
        q = quat_from_euler(phi, theta, psi)
        p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z = q[:3]
        p.pose.orientation.w = q[3]
        return p

    def close(self) -> None:
        """Finalise the file (summary, index, footer). Safe to call twice."""
        if not self._closed:
            self._closed = True
            self._w.finish()
            self._f.close()
