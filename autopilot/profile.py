"""Per-airframe autopilot profile (YAML with the airframe data): gains, limits, envelope, the
airframe's conventions and trim data, and the identified inner-loop bandwidths. Validated into
frozen pydantic models; unknown keys are errors.

Where a profile lives: ours and the bundled JSBSim airframes' shipped profiles in
``aircraft/models/<name>/autopilot.yaml``; for an aircraft XML path, ``autopilot.yaml`` beside
that file; any other file by ``--profile`` or the scenario's ``profile`` key (``uavtrack-sim
tune --out`` writes one wherever it is told).
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Literal

import yaml
from pydantic import Field, ValidationError

from aircraft.trim_spec import TrimSettings
from autopilot.kinds import AUTOPILOTS
from autopilot.profile_base import GuardSpec, PIDSpec, ProfileBase
from autopilot.profile_sections import (
    ActuatorSpec,
    AirframeRecord,
    FittedModel,
    Identified,
    SignSpec,
)
from tracker.config import Frozen, first_error, load_yaml, read_config_mapping
from tracker.plugins import resolve

PROFILE_NAME = AUTOPILOTS.get("python").profile_file  # the Python autopilot's profile file
# written into an airframe XML derived from another (its mass and inertia scaled), with the
# source's SHA-256 after it: the source's profile still belongs to it
DERIVED_MARK = "uavtrack-sim: derived from sha256:"
__all__ = [
    "AirframeRecord",
    "AutopilotProfile",
    "GuardSpec",
    "PIDSpec",
    "FittedModel",
    "Identified",
    "ProfileError",
    "load_profile",
    "profile_path",
    "write_identified",
]


class HeadingSpec(Frozen):
    """heading error -> bank command (P, optional I), bank limit, turn-rate feedforward."""

    kp: float = Field(gt=0)  # rad of bank per rad of heading error
    ki: float = Field(0.0, ge=0)
    bank_limit_deg: float = Field(gt=0, le=60)


class YawSpec(Frozen):
    """rudder = trim - k_beta beta + k_r (washed-out r - r_turn) + k_turn r_turn:
    coordination and yaw damping, with r_turn = g/V sin(phi) cos(theta) the turn's yaw rate.

    In the loops' convention positive rudder yaws left (``signs.rudder`` maps the airframe's),
    so positive k_beta, k_r stabilise; k_turn is the rudder a coordinated turn needs per rad/s
    of turn rate (from a trimmed turn: ``uavtrack-sim tune``), fed forward."""

    k_beta: float = 0.0
    k_r: float = 0.0
    washout_tau_s: float = Field(1.0, gt=0)
    k_turn: float = 0.0


class AltitudeSpec(Frozen):
    """altitude error -> pitch command; bank compensation adds k_bank (1/cos(phi) - 1)."""

    pid: PIDSpec
    pitch_limit_deg: float = Field(gt=0, le=45)
    k_bank: float = 0.0


class AutopilotProfile(ProfileBase):
    """The Python autopilot's profile: its loops' gains and limits over the base's sections."""

    kind: Literal["python"] = "python"
    # gains scheduled with airspeed: they are those at schedule_mps; the surface loops' (roll,
    # pitch, yaw damper) scale with (schedule_mps / V)^2, as the surfaces' effect grows with
    # the dynamic pressure, the heading loop's with V / schedule_mps, as the bank a turn rate
    # needs grows with V: each loop's bandwidth then stays about the same across the envelope
    # (the airspeed loop's gains stay fixed: scheduled as V / schedule_mps too, they gave 5 of
    # the bundled airframes' circles within 5 m instead of 6). None: fixed gains.
    schedule_mps: float | None = Field(None, gt=0)
    signs: SignSpec = SignSpec()
    actuators: ActuatorSpec = ActuatorSpec()
    airspeed: PIDSpec
    heading: HeadingSpec
    roll: PIDSpec
    yaw: YawSpec | None = None  # None: the airframe has no rudder, the yaw loop is off
    altitude: AltitudeSpec
    pitch: PIDSpec

    def surface_factor(self, airspeed_mps: float) -> float:
        """The surface loops' gain factor at ``airspeed_mps`` (1 without a schedule)."""
        if self.schedule_mps is None:
            return 1.0
        return (self.schedule_mps / max(airspeed_mps, 1.0)) ** 2

    def heading_factor(self, airspeed_mps: float) -> float:
        """The heading loop's gain factor at ``airspeed_mps`` (1 without a schedule)."""
        return 1.0 if self.schedule_mps is None else airspeed_mps / self.schedule_mps

    @property
    def bank_limit_rad(self) -> float:
        return math.radians(self.heading.bank_limit_deg)

    def trim_settings(self) -> TrimSettings:
        """The trim's airframe data: this profile's ``trim`` section, and no rudder to trim
        with when the yaw loop is off."""
        return self.trim.settings(rudder=self.yaw is not None)


def profile_path(aircraft: str, autopilot: str = "python") -> Path:
    """The default profile of ``aircraft``: ``autopilot.yaml`` (``own_autopilot.yaml`` for its
    own JSBSim autopilot) beside an aircraft XML path, else the shipped one in
    ``aircraft/models/<name>/`` (ours and bundled airframes alike)."""
    return AUTOPILOTS.get(autopilot).profile_path(aircraft)


class ProfileError(ValueError):
    """A profile that cannot be used: ``str()`` is one line naming the file, the key and the
    reason (the first of pydantic's errors and how many more)."""


def load_profile(path: Path):
    """The profile in ``path``: the Python autopilot's (``kind: python``, the default) or an
    airframe's own JSBSim autopilot (``kind: jsbsim``, ``autopilot.own_profile``); ProfileError
    (one line) when it cannot be read (at most 1 MiB of UTF-8 YAML) or is invalid."""
    path = Path(path)
    try:
        raw = read_config_mapping(path, "profile")
    except ValueError as exc:  # one line naming the file
        raise ProfileError(str(exc)) from None
    try:
        return _validate(raw)
    except ValidationError as exc:
        raise ProfileError(f"{path}: {first_error(exc, 'profile')}") from None


def _validate(raw: dict):
    """The profile of the autopilot kind ``raw["kind"]`` names (``autopilot.kinds``); an
    unknown kind is the Python autopilot's, whose model names the kinds it accepts."""
    kind = raw.get("kind", "python")
    if isinstance(kind, str) and kind in AUTOPILOTS:
        return resolve(AUTOPILOTS.get(kind).profile_model).model_validate(raw)
    return AutopilotProfile.model_validate(raw)


def dump_profile(profile, target: Path, header: str = "") -> None:
    """Write ``profile`` as YAML (with ``header``, comment lines, first)."""
    raw = profile.model_dump(mode="json", exclude_defaults=False)
    raw = {k: raw[k] for k in sorted(raw, key=lambda k: k in ("identified", "tuned"))}
    with open(target, "w") as f:
        f.write(header)
        yaml.safe_dump(raw, f, sort_keys=False, default_flow_style=None)


def write_identified(
    source: Path, identified: Identified | tuple[Identified, ...], target: Path | None = None
) -> None:
    """Write the profile ``source`` with its ``identified`` section replaced to ``target``
    (default: ``source`` itself), keeping everything else and the leading comments."""
    text = source.read_text()
    raw = load_yaml(text)
    if isinstance(identified, tuple):
        raw["identified"] = [p.model_dump() for p in identified]
    else:
        raw["identified"] = identified.model_dump()
    _validate(raw)
    header = "".join(line for line in text.splitlines(True) if line.startswith("#"))
    with open(target or source, "w") as f:
        f.write(header)
        yaml.safe_dump(raw, f, sort_keys=False, default_flow_style=None)


def airframe_record(aircraft: str) -> AirframeRecord:
    """The record of ``aircraft`` (ours, a bundled JSBSim name or an XML path) as it is now."""
    from aircraft.airframe_files import aircraft_xml

    xml = Path(aircraft_xml(aircraft))
    return AirframeRecord(name=xml.stem, xml_sha256=hashlib.sha256(xml.read_bytes()).hexdigest())


def airframe_mismatch(profile, aircraft: str) -> str | None:
    """Why ``profile`` is not for ``aircraft`` (one phrase), or None: it is (or it has no
    record to tell). A copy of the airframe that declares itself derived from the recorded
    XML (``DERIVED_MARK``: a Monte-Carlo run's scaled mass and inertia) is the airframe."""
    rec = profile.airframe
    if rec is None:
        return None
    now = airframe_record(aircraft)
    if now.name != rec.name:
        return f"it was made for the airframe {rec.name!r}, not {now.name!r}"
    if now.xml_sha256 == rec.xml_sha256:
        return None
    from aircraft.airframe_files import aircraft_xml

    if f"{DERIVED_MARK}{rec.xml_sha256}" in Path(aircraft_xml(aircraft)).read_text(
        errors="replace"
    ):
        return None
    return (
        f"it was made for {rec.name}.xml with SHA-256 {rec.xml_sha256[:12]}..., and that file "
        f"is now {now.xml_sha256[:12]}... (changed since it was tuned)"
    )
