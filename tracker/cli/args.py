"""Command-line arguments shared by several commands: ``--set KEY=VALUE [KEY=VALUE ...]``.

``--set`` takes one or more overrides and may be repeated: ``--set a=1 b=2 --set c=3``. An
option with several values would swallow a positional argument that follows it
(``run --set a=1 scenario.yaml``), so ``split_set_values`` rewrites the command line first: the
words after ``--set`` that contain ``=`` become one ``--set=WORD`` each, and the first word
without ``=`` ends the list. ``tracker.cli.main`` applies it before parsing.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence

SET = "--set"


def add_set_argument(p: argparse.ArgumentParser) -> None:
    """``--set KEY=VALUE [KEY=VALUE ...]`` (repeatable), collected into ``args.set``."""
    p.add_argument(
        SET,
        action="extend",
        nargs="+",
        default=[],
        metavar="KEY=VALUE",
        help="override scenario keys (dotted, values parsed as YAML, in the key's own unit), "
        "e.g. --set duration_s=60 tracker.fc_hz=10; several after one --set, or --set "
        "repeated (default: none)",
    )


def parse_overrides(items: list[str]) -> list[tuple[str, object]]:
    """``--set`` words as (dotted key, YAML value) pairs; ScenarioError on a malformed one."""
    from tracker.sim.overrides import parse_overrides as parse  # not at start-up: yaml

    return parse(items)


def split_set_values(argv: Sequence[str]) -> list[str]:
    """``[..., '--set', 'a=1', 'b=2', 'x.yaml']`` -> ``[..., '--set=a=1', '--set=b=2',
    'x.yaml']``: each override its own option, so none swallows the word after the list.
    Nothing after ``--`` is touched; a ``--set`` followed by no ``KEY=VALUE`` is left for
    argparse to report."""
    out: list[str] = []
    i, n = 0, len(argv)
    while i < n:
        word = argv[i]
        if word == "--":
            out.extend(argv[i:])
            break
        if word == SET or word.startswith(SET + "="):
            values = [word[len(SET) + 1 :]] if word != SET else []
            j = i + 1
            while j < n and _is_override(argv[j]):
                values.append(argv[j])
                j += 1
            if values:
                out.extend(f"{SET}={v}" for v in values)
            else:
                out.append(word)
            i = j
            continue
        out.append(word)
        i += 1
    return out


def _is_override(word: str) -> bool:
    return "=" in word and not word.startswith("-")


class UsageError(Exception):
    """A command line argparse refuses: ``main`` prints it as one line and exits 2."""


class OneLineParser(argparse.ArgumentParser):
    """argparse with its errors as one line (the usage is ``COMMAND --help``), raised as
    UsageError instead of exiting, so ``main`` returns the exit status."""

    def error(self, message: str):  # argparse's hook; its default prints the usage and exits
        raise UsageError(f"{message} (see: {self.prog} --help)")


def _number(text: str, what: str, ok) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(x) or not ok(x):
        raise argparse.ArgumentTypeError(f"{text!r} is not {what}")
    return x


def finite(text: str) -> float:
    """Argparse type: a finite number."""
    return _number(text, "a finite number", lambda x: True)


def positive(text: str) -> float:
    """Argparse type: a finite number > 0."""
    return _number(text, "a finite number > 0", lambda x: x > 0)


def non_negative_up_to(limit: float, why: str):
    """Argparse type: a finite number in [0, limit] (``why``: the limit's reason)."""

    def check(text: str) -> float:
        return _number(text, f"in [0, {limit:g}] ({why})", lambda x: 0 <= x <= limit)

    check.__name__ = "non_negative_up_to"
    return check


def non_negative(text: str) -> float:
    """Argparse type: a finite number >= 0."""
    return _number(text, "a finite number >= 0", lambda x: x >= 0)


def whole_in(lo: int, hi: int):
    """Argparse type: a whole number in [lo, hi]."""

    def check(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not lo <= n <= hi:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number in [{lo}, {hi}]")
        return n

    check.__name__ = "whole_in"
    return check


def positive_up_to(limit: float, why: str):
    """Argparse type: a finite number in (0, limit] (``why``: the limit's reason)."""

    def check(text: str) -> float:
        return _number(text, f"in (0, {limit:g}] ({why})", lambda x: 0 < x <= limit)

    check.__name__ = "positive_up_to"
    return check


def within(limit: float, why: str):
    """Argparse type: a finite number in [-limit, limit] (``why``: the limit's reason)."""

    def check(text: str) -> float:
        return _number(text, f"in [-{limit:g}, {limit:g}] ({why})", lambda x: abs(x) <= limit)

    check.__name__ = "within"
    return check


def scenario_key(key: str, *, non_negative: bool = False, model: str = "scenario"):
    """Argparse type: a finite number within the range the scenario model gives ``key``
    (dotted, e.g. ``tracker.fc_hz``; ``tracker.sim.scenario.Scenario``), so a flag and the key
    it stands for have one limit, stated once, in the model. ``non_negative``: the lower end
    is 0 (a magnitude of a signed key, such as a wind component). ``model="profile"``: a key
    of the autopilot profile (``autopilot.profile_base.ProfileBase``). The model is read when
    the flag is parsed, not when the parser is built (start-up stays cheap)."""

    def check(text: str) -> float:
        lo, lo_in, hi, hi_in = key_range(key, model)
        if non_negative:
            lo, lo_in = 0.0, True

        def ok(x):
            return (x >= lo if lo_in else x > lo) and (x <= hi if hi_in else x < hi)

        span = f"{'[' if lo_in else '('}{lo:g}, {hi:g}{']' if hi_in else ')'}"
        return _number(text, f"in {span} (as {key})", ok)

    check.__name__ = "scenario_key"
    return check


def key_range(key: str, model: str = "scenario") -> tuple[float, bool, float, bool]:
    """(low, low included, high, high included) of ``key`` of the scenario (or the profile):
    its field's bounds."""
    from annotated_types import Ge, Gt, Le, Lt

    if model == "profile":
        from autopilot.profile_base import ProfileBase as root
    else:
        from tracker.sim.scenario import Scenario as root

    info = _field(root, key.split("."))
    lo, lo_in, hi, hi_in = -math.inf, False, math.inf, False
    for m in info.metadata:
        if isinstance(m, Gt | Ge):
            lo, lo_in = float(m.gt if isinstance(m, Gt) else m.ge), isinstance(m, Ge)
        elif isinstance(m, Lt | Le):
            hi, hi_in = float(m.lt if isinstance(m, Lt) else m.le), isinstance(m, Le)
    return lo, lo_in, hi, hi_in


def _field(model, parts: list[str]):
    """The pydantic FieldInfo of the dotted key ``parts`` under ``model`` (through optional
    sections and tuples of sections)."""
    import typing

    from pydantic import BaseModel

    info = model.model_fields[parts[0]]
    if len(parts) == 1:
        return info
    todo = [info.annotation]
    while todo:
        t = todo.pop()
        if isinstance(t, type) and issubclass(t, BaseModel) and parts[1] in t.model_fields:
            return _field(t, parts[1:])
        todo.extend(typing.get_args(t))
    raise KeyError(".".join(parts))


# The flags that stand for a scenario key take its range (``scenario_key``):
AIRSPEED = scenario_key("trajectory.segments.v_r_mps")  # subsonic
ALTITUDE = scenario_key("altitude_m")  # the band the airframes trim in
BANDWIDTH = scenario_key("kinematic.airspeed_bw_hz")  # an inner loop, not a servo
RATE = scenario_key("tracker.fc_hz")  # every rate of a scenario has sim_hz's limit


def add_trim_point_arguments(p: argparse.ArgumentParser) -> None:
    """``--aircraft``, ``--airspeed-mps`` and ``--altitude-m``: the trim point a command works
    at (``modes``, ``identify``)."""
    from aircraft import DEFAULT_AIRCRAFT

    p.add_argument(
        "--aircraft",
        default=DEFAULT_AIRCRAFT,
        help=f"ours, a bundled JSBSim name, or an .xml path (default: {DEFAULT_AIRCRAFT})",
    )
    p.add_argument(
        "--airspeed-mps", type=AIRSPEED, default=25.0, help="trim airspeed, m/s (default: 25)"
    )
    p.add_argument(
        "--altitude-m", type=ALTITUDE, default=300.0, help="trim altitude, m (default: 300)"
    )
