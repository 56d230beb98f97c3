"""Where an airframe's files are (ours, a bundled JSBSim one, or an aircraft XML path), and
whether its XML is a JSBSim aircraft file: without importing JSBSim for our own airframes and
XML paths (a scenario's ``aircraft`` key and its profile's airframe record are checked at load,
before any flight model is needed). Loading the model is ``aircraft/jsbsim_load.py``'s.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

from aircraft import ENGINE_DIR, MODELS_DIR, SYSTEMS_DIR, our_airframes
from tracker.errors import did_you_mean


class JSBSimError(RuntimeError):
    """The flight model could not be loaded or driven."""


def jsbsim_root() -> Path:
    """JSBSim's own root (its bundled aircraft, engines and systems): imports JSBSim."""
    import jsbsim

    return Path(jsbsim.get_default_root_dir())


def resolve_model(aircraft: str) -> tuple[str, Path | None]:
    """(model name, its aircraft directory or None) for our airframe, a bundled one, or an
    XML path. A path must follow JSBSim's layout, ``ROOT/aircraft/NAME/NAME.xml``: its engines
    and systems are then looked for in ``ROOT/engine`` and ``ROOT/systems``."""
    path = Path(aircraft)
    if aircraft.endswith(".xml"):
        if not path.is_file():
            raise JSBSimError(f"aircraft file {aircraft} does not exist")
        if path.parent.name != path.stem:
            raise JSBSimError(
                f"aircraft file {aircraft}: JSBSim's layout is ROOT/aircraft/NAME/NAME.xml "
                f"(its folder is named {path.parent.name!r}, the file {path.name!r})"
            )
        return path.stem, path.resolve().parent.parent
    if aircraft in our_airframes():
        return aircraft, MODELS_DIR
    bundled = jsbsim_root() / "aircraft" / aircraft / f"{aircraft}.xml"
    if bundled.is_file():
        return aircraft, None
    near = did_you_mean(aircraft, [*our_airframes(), *os.listdir(bundled.parents[1]), "kinematic"])
    raise JSBSimError(
        f"unknown aircraft {aircraft!r}{near}: not one of ours ({', '.join(our_airframes())}), "
        "not a bundled JSBSim aircraft, not an .xml path"
    )


def model_dirs(aircraft: str) -> tuple[str, Path, Path, Path]:
    """(model name, aircraft, engine and systems directories) of ours, a bundled aircraft
    (JSBSim's own engines and systems) or an XML path (``ROOT/engine``, ``ROOT/systems``
    beside its ``ROOT/aircraft``, or ours when it has none)."""
    model, models_dir = resolve_model(aircraft)
    if models_dir is None:
        root = jsbsim_root()
        return model, root / "aircraft", root / "engine", root / "systems"
    if models_dir == MODELS_DIR:
        return model, models_dir, ENGINE_DIR, SYSTEMS_DIR
    top = models_dir.parent
    engine_dir, systems_dir = top / "engine", top / "systems"
    return (
        model,
        models_dir,
        engine_dir if engine_dir.is_dir() else ENGINE_DIR,
        systems_dir if systems_dir.is_dir() else SYSTEMS_DIR,
    )


def aircraft_xml(aircraft: str) -> Path:
    """The aircraft's own XML file."""
    model, models_dir, _, _ = model_dirs(aircraft)
    return models_dir / model / f"{model}.xml"


def has_actuator_hysteresis(aircraft: str) -> bool:
    """Whether an FCS actuator of the aircraft file has a ``<hysteresis_width>`` (free play:
    its position then depends on the way it was reached, see ``aircraft/trim.py``)."""
    try:
        top = ET.parse(aircraft_xml(aircraft)).getroot()
    except (OSError, ET.ParseError):
        return False
    return any(a.find("hysteresis_width") is not None for a in top.iter("actuator"))


def has_retractable_gear(aircraft: str) -> bool:
    """Whether a landing-gear unit of the aircraft file is retractable (flown up: a gear left
    down is the drag of a landing approach, measured on the OV10: 90 % throttle then holds
    only 65 m/s)."""
    try:
        top = ET.parse(aircraft_xml(aircraft)).getroot()
    except (OSError, ET.ParseError):
        return False
    return any((r.text or "").strip() == "1" for r in top.iter("retractable"))


def airframe_facts(aircraft: str) -> tuple[bool, bool]:
    """(an actuator has free play, a gear unit is retractable), from the aircraft file."""
    return has_actuator_hysteresis(aircraft), has_retractable_gear(aircraft)


def check_airframe(aircraft: str) -> Path:
    """The aircraft's XML file, after checking that it resolves (``resolve_model``) and is a
    JSBSim aircraft file: well-formed XML (expat: no external entity is fetched, an entity
    expansion bomb is refused) whose root is ``<fdm_config>``. JSBSimError, one line naming
    the file, otherwise. Cheap: a scenario's ``aircraft`` key is checked at load."""
    xml = aircraft_xml(aircraft)
    try:
        top = ET.parse(xml).getroot()
    except ET.ParseError as exc:
        raise JSBSimError(f"aircraft file {xml}: not a JSBSim aircraft file ({exc})") from None
    except OSError as exc:
        raise JSBSimError(f"aircraft file {xml}: cannot read ({exc.strerror})") from None
    if top.tag != "fdm_config":
        raise JSBSimError(
            f"aircraft file {xml}: not a JSBSim aircraft file (its root element is "
            f"<{top.tag}>, not <fdm_config>)"
        )
    return xml
