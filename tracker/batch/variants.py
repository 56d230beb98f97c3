"""What ``compare`` compares: the values of one scenario key, each flown on the same runs.

A variant is a name (its folder in the compare folder, its label in the table, the figure and
the recording), the key's value, and the override that realises it. The laws (``--laws``) are
the variants of ``tracker.law``: each flies ``{kind: <law>}`` (that law's documented
defaults) and is named by the law. Any other key (``--over coordination.kind=none,
virtual_time``, ``--over coordination.loss=0,0.3,0.6``) takes each value as YAML, named by
the text it was written with (from Python: by the value, ``0.3`` -> ``0.3``).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

from tracker.errors import UserError, did_you_mean

LAW_KEY = "tracker.law"
NAME = re.compile(r"[A-Za-z0-9_+-][A-Za-z0-9_.+-]{0,63}")  # one path component, no hidden file
RESERVED = ("compare.json", "compare.png", "compare.rrd")  # the compare folder's own files


@dataclass(frozen=True)
class Variant:
    name: str
    value: object  # the key's value (a law's registry name for tracker.law)
    override: tuple[str, object]


@dataclass(frozen=True)
class Variants:
    """The variants of one key, in the order given."""

    key: str
    items: tuple[Variant, ...]

    @property
    def names(self) -> list[str]:
        return [v.name for v in self.items]

    @property
    def is_laws(self) -> bool:
        return self.key == LAW_KEY


def registered_laws() -> list[str]:
    """Every registered law, in registration order (the default of ``--laws``)."""
    from tracker.sim.registry import LAWS

    return list(LAWS)


def law_variants(names: Sequence[str], flag: str = "--laws") -> Variants:
    """The laws by name, each registered (one line naming the unknown one otherwise), once."""
    from tracker.sim.registry import law_entry

    out: list[str] = []
    for name in (str(n).strip() for n in names):
        if not name:
            continue
        try:
            law_entry(name)
        except ValueError as exc:
            raise UserError(f"{flag}: {exc}{did_you_mean(name, registered_laws())}") from None
        if name not in out:
            out.append(name)
    if not out:
        raise UserError(f"{flag}: name at least one law")
    return Variants(LAW_KEY, tuple(Variant(n, n, (LAW_KEY, {"kind": n})) for n in out))


def value_name(value: object) -> str:
    """The name of a value given from Python: its YAML spelling (``true``, ``0.3``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float) and math.isfinite(value):
        return repr(value)
    return str(value)


def key_variants(key: str, values: Sequence, names: Sequence[str] | None = None) -> Variants:
    """The variants of ``key`` (dotted, as ``--set``'s) taking ``values``, named by ``names``
    (default: ``value_name``); UserError naming ``--over`` on a name that cannot be a folder,
    or a value given twice."""
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise UserError(f"--over {key!r}: a dotted scenario key (e.g. coordination.kind)")
    names = list(names) if names is not None else [value_name(v) for v in values]
    if key == LAW_KEY:
        return law_variants(names, "--over")
    if not values:
        raise UserError(f"--over {key}: give at least one value")
    items = []
    for name, value in zip(names, values, strict=True):
        if not NAME.fullmatch(name) or name in RESERVED:
            raise UserError(
                f"--over {key}: the value {name!r} cannot name its folder (letters, digits and "
                "_ . + - only, not starting with a dot)"
            )
        if name in (v.name for v in items):
            raise UserError(f"--over {key}: the value {name!r} is given twice")
        items.append(Variant(name, value, (key, value)))
    return Variants(key, tuple(items))


def parse_over(text: str) -> Variants:
    """``KEY=V1,V2,...`` (the command line's ``--over``): each value read as YAML."""
    from tracker.sim.scenario import parse_overrides

    key, sep, values = text.partition("=")
    words = [w.strip() for w in values.split(",")] if sep else []
    if not sep or not key.strip() or not all(words):
        raise UserError(
            f"--over {text}: expected KEY=VALUE,VALUE,... (e.g. coordination.kind=none,"
            "virtual_time)"
        )
    parsed = [v for _k, v in parse_overrides([f"{key.strip()}={w}" for w in words])]
    return key_variants(key, parsed, words)
