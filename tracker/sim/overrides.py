"""A scenario's overrides: ``--set`` words parsed as (dotted key, YAML value) pairs, and a
dotted key set in a scenario's raw mapping, before it is validated (``tracker.sim.scenario``).
Without pydantic: a malformed ``--set`` is refused before any model is built.
"""

from __future__ import annotations

import re

import yaml

from tracker.config_files import load_yaml
from tracker.sim.errors import ScenarioError


def set_dotted(raw: dict, dotted: str, value) -> None:
    """Set ``raw[a][b]...`` from ``a.b...``; ScenarioError naming the key when a part is not a
    section, an index is not a whole number or is out of range."""
    keys = dotted.split(".")
    node = raw
    for i, k in enumerate(keys):
        last = i == len(keys) - 1
        where = ".".join(keys[: i + 1])
        if isinstance(node, list):
            if not re.fullmatch(r"-?[0-9]+", k):
                raise ScenarioError(f"--set {dotted}: {where}: a list index must be an integer")
            j = int(k)
            if not -len(node) <= j < len(node):
                raise ScenarioError(
                    f"--set {dotted}: {where}: index {j} out of range (the list has "
                    f"{len(node)} item{'s' * (len(node) != 1)})"
                )
            if last:
                node[j] = value
            else:
                node = node[j]
        elif isinstance(node, dict):
            if last:
                node[k] = value
            else:
                if node.get(k) is None:  # absent, or a section left empty (``wind:``)
                    node[k] = {}
                node = node[k]
        else:
            parent = ".".join(keys[:i]) or dotted
            raise ScenarioError(f"--set {dotted}: {parent} is a value, not a section")


def parse_overrides(items: list[str]) -> list[tuple[str, object]]:
    out = []
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key or any(not part for part in key.split(".")):
            raise ScenarioError(f"--set {item}: expected dotted.key=value")
        try:
            out.append((key, load_yaml(value)))
        except yaml.YAMLError as exc:
            why = getattr(exc, "problem", None) or "not a YAML value"
            raise ScenarioError(f"--set {key}: {value!r} is not a YAML value ({why})") from None
    return out
