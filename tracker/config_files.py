"""Configuration files (scenarios, profiles) read as text and parsed as YAML, without pydantic:
a file that cannot be read, is not YAML or is not a mapping is refused before any model is
built (``tracker.config`` validates what they hold).

A configuration file is read by ``read_config_text``: at most ``MAX_CONFIG_BYTES`` (1 MiB: the
largest shipped scenario is 2 kB, and a 60 MB one took minutes to load and dump) of UTF-8 text.
"""

from __future__ import annotations

from pathlib import Path

import yaml

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: ~20x faster
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # and its dumper: ~30x faster
MAX_CONFIG_BYTES = 1 << 20  # 1 MiB: a scenario or a profile file above it is refused


def load_yaml(text: str):
    """yaml.safe_load, with the C loader when PyYAML has it."""
    return yaml.load(text, Loader=_LOADER)  # noqa: S506  (a safe loader)


def dump_yaml(data, **kwargs) -> str:
    """yaml.safe_dump, with the C dumper when PyYAML has it."""
    return yaml.dump(data, Dumper=_DUMPER, **kwargs)


def read_config_text(path: Path, what: str) -> str:
    """The text of the configuration file ``path`` (``what``: "scenario", "profile"); ValueError
    with one line naming the file when it cannot be read, is larger than MAX_CONFIG_BYTES or is
    not UTF-8 text."""
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_CONFIG_BYTES + 1)
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the {what} ({exc.strerror})") from None
    if len(data) > MAX_CONFIG_BYTES:
        raise ValueError(
            f"{path}: a {what} file is at most {MAX_CONFIG_BYTES // 1024} KiB "
            f"(1 MiB); this one is larger"
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(
            f"{path}: not UTF-8 text (byte {exc.start}: a {what} is a YAML text file)"
        ) from None


def read_config_mapping(path: Path, what: str) -> dict:
    """The YAML mapping in the configuration file ``path`` (``read_config_text``); ValueError
    with one line naming the file (and the line) when it is not YAML or not a mapping."""
    text = read_config_text(path, what)
    try:
        raw = load_yaml(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}:" if mark else ""
        raise ValueError(
            f"{path}:{where} not valid YAML ({getattr(exc, 'problem', None) or exc})"
        ) from None
    if not isinstance(raw, dict):
        raise ValueError(f"{path}: a {what} must be a mapping of keys")
    return raw
