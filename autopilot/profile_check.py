"""Is this profile fit to fly this airframe? Said once, before the flight.

A profile records the airframe it was made for (``airframe``: its name and the SHA-256 of its
XML). Flown on another airframe, or on this one changed since, it is refused with one line
(``ProfileMismatch``, a ValueError: exit 2 from the command line), unless the scenario says
``profile_check: false``, when it flies with a warning. A profile that ``tune --accept`` wrote
although its loops miss their targets (``tuned.targets_met: false``) flies with a warning that
names the loops.

The warnings go to the ``uavtrack.profile`` logger at WARNING: on a terminal, to stderr as the
scenario loads (before the build and the flight); each one once per process, however often
the scenario is loaded (a batch loads it to validate, then in every run).
"""

from __future__ import annotations

import logging
from pathlib import Path

from autopilot.profile import airframe_mismatch

log = logging.getLogger("uavtrack.profile")
_said: set[str] = set()


class ProfileMismatch(ValueError):
    """The profile was made for another airframe (one line naming both, and the way out)."""


def check_profile(profile, path: Path, aircraft: str, enforce: bool = True) -> list[str]:
    """Refuse (``ProfileMismatch``) or warn about ``profile`` flown on ``aircraft``; the
    warnings said (each also logged once)."""
    said = []
    why = airframe_mismatch(profile, aircraft)
    if why is not None:
        if enforce:
            raise ProfileMismatch(
                f"profile: {path}: {why}; tune one for it (uavtrack-sim tune --aircraft "
                f"{aircraft}) or fly it anyway with --set profile_check=false"
            )
        said.append(f"profile: {path}: {why}; flown anyway (profile_check: false)")
    rep = getattr(profile, "tuned", None)
    if rep is not None and not rep.targets_met:
        said.append(
            f"profile: {path}: its loops missed their targets when tuned (targets_met: false): "
            + "; ".join(rep.misses())
        )
    for text in said:
        if text not in _said:
            _said.add(text)
            log.warning("uavtrack-sim: warning: %s", text)
    return said
