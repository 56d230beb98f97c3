"""The key references of the docs, generated from the pydantic models that validate the files.

Each key of a scenario file (``tracker.sim.scenario.Scenario``) and of an autopilot profile
(``autopilot.profile.AutopilotProfile``, ``autopilot.own_profile.OwnAutopilotProfile``) becomes
one row: its dotted path, its type, its default, its range, its unit (read off the key's
suffix) and its meaning. The meaning is the field's pydantic ``description`` where it has one,
else the text of ``docs/reference/meanings.yaml``, else the comment beside the field in the
source; a key with none of these is an error (``missing``), and so is an entry of the
meanings file that names no key (``stale``). The tracking laws' own keys (``tracker.law:
{kind: NAME, ...}``) come from the law registry, one table per law.

Used by the Sphinx extension ``uavtrack_docs`` (which writes the pages at build time) and by
``tests/unit/test_docs_reference.py`` (which holds the pages to the keys the loader accepts).
"""

from __future__ import annotations

import ast
import inspect
import math
import textwrap
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path

import annotated_types as at
import yaml
from pydantic import BaseModel
from pydantic_core import PydanticUndefined

MEANINGS = Path(__file__).resolve().parents[1] / "reference" / "meanings.yaml"

# the unit a key's suffix names, longest suffix first (the project's naming convention)
UNITS = (
    ("_mps2_per_sqrt_hz", "m/s²/√Hz"),
    ("_mps2_per_sqrt_s", "m/s²/√s"),
    ("_radps_per_sqrt_hz", "rad/s/√Hz"),
    ("_radps_per_sqrt_s", "rad/s/√s"),
    ("_mps_per_sqrt_s", "m/s/√s"),
    ("_per_m2", "1/m²"),
    ("_per_m", "1/m"),
    ("_per_s", "1/s"),
    ("_radps", "rad/s"),
    ("_mps2", "m/s²"),
    ("_mps", "m/s"),
    ("_rad", "rad"),
    ("_deg", "deg"),
    ("_hz", "Hz"),
    ("_db", "dB"),
    ("_pct", "%"),
    ("_norm", "normalised"),
    ("_m", "m"),
    ("_s", "s"),
    ("_a", "A"),
)


@dataclass
class Row:
    key: str
    type: str
    default: str
    range: str
    unit: str
    meaning: str


@dataclass
class Table:
    title: str
    rows: list[Row] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)


def unit_of(name: str) -> str:
    for suffix, unit in UNITS:
        if name.endswith(suffix):
            return unit
    return ""


def _strip(ann):
    """The annotation without ``Annotated`` and ``None``: (members, is_tuple, is_dict)."""
    origin = typing.get_origin(ann)
    if origin is typing.Annotated:
        return _strip(typing.get_args(ann)[0])
    if origin in (typing.Union, types.UnionType):
        out = []
        for a in typing.get_args(ann):
            if a is not type(None):
                out.extend(_strip(a))
        return out
    return [ann]


def _models(ann) -> tuple[list[type[BaseModel]], str]:
    """The pydantic models an annotation holds and how: '' (one), '[]' (a list), '{}' (a map)."""
    found, how = [], ""
    for a in _strip(ann):
        origin = typing.get_origin(a)
        if origin is tuple:
            inner = [m for x in typing.get_args(a) if x is not Ellipsis for m in _strip(x)]
            sub = [m for m in inner if isinstance(m, type) and issubclass(m, BaseModel)]
            if sub:
                found += sub
                how = how or "[]"
        elif origin is dict:
            sub = [m for m in _strip(typing.get_args(a)[1]) if _is_model(m)]
            if sub:
                found += sub
                how = "{}"
        elif _is_model(a):
            found.append(a)
    return list(dict.fromkeys(found)), how


def _is_model(a) -> bool:
    return isinstance(a, type) and issubclass(a, BaseModel)


def type_text(ann) -> str:
    parts = []
    for a in _strip(ann):
        origin = typing.get_origin(a)
        if origin is typing.Literal:
            parts.append(" \\| ".join(f"`{v}`" for v in typing.get_args(a)))
        elif origin is tuple:
            inner = [x for x in typing.get_args(a) if x is not Ellipsis]
            parts.append(f"list of {type_text(inner[0])}")
        elif origin is dict:
            parts.append(f"map of {type_text(typing.get_args(a)[1])}")
        elif _is_model(a):
            parts.append("section")
        elif isinstance(a, type):
            parts.append(a.__name__)
        else:
            parts.append(str(a))
    return " or ".join(dict.fromkeys(parts))


def _num(x) -> str:
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "-∞"
    return f"{x:g}" if isinstance(x, float) else str(x)


def range_text(info) -> str:
    lo = hi = None
    lo_open = hi_open = False
    extra = []
    metadata = list(info.metadata)
    for a in _strip_annotated_metadata(info.annotation):
        metadata.extend(a)
    for m in metadata:
        if isinstance(m, at.Gt):
            lo, lo_open = m.gt, True
        elif isinstance(m, at.Ge):
            lo, lo_open = m.ge, False
        elif isinstance(m, at.Lt):
            hi, hi_open = m.lt, True
        elif isinstance(m, at.Le):
            hi, hi_open = m.le, False
        elif isinstance(m, at.MinLen):
            what = "character" if info.annotation is str else "item"
            extra.append(f"at least {m.min_length} {what}{'s' * (m.min_length != 1)}")
        elif isinstance(m, at.MaxLen):
            extra.append(f"at most {m.max_length} characters")
    out = []
    if lo is not None or hi is not None:
        left = "(" if lo is None or lo_open else "["
        right = ")" if hi is None or hi_open else "]"
        lo_t = "-∞" if lo is None else _num(lo)
        hi_t = "∞" if hi is None else _num(hi)
        out.append(f"{left}{lo_t}, {hi_t}{right}")
    return "; ".join(out + extra)


def _strip_annotated_metadata(ann):
    """The metadata of ``Annotated[...]`` items inside a tuple (``tuple[Annotated[float,
    Field(gt=0)], ...]``): the range of each item."""
    out = []
    for a in _strip(ann):
        if typing.get_origin(a) is tuple:
            for x in typing.get_args(a):
                if typing.get_origin(x) is typing.Annotated:
                    for m in typing.get_args(x)[1:]:
                        out.append(list(getattr(m, "metadata", [m])))
    return out


def default_text(info) -> str:
    if info.is_required():
        return "required"
    d = info.default
    if d is PydanticUndefined and info.default_factory is not None:
        d = info.default_factory()
    if isinstance(d, BaseModel):  # a section at its defaults says nothing; a value does
        try:
            if type(d)() == d and all(_is_model(a) for a in _strip(info.annotation)):
                return ""
        except ValueError:  # a model with required keys: its default is a value
            pass
        items = ", ".join(f"{k}: {_num(v)}" for k, v in d.model_dump().items())
        return f"`{{{items}}}`"
    if d is None:
        return "none"
    if isinstance(d, tuple):
        return "[" + ", ".join(_num(x) for x in d) + "]"
    if isinstance(d, bool):
        return f"`{str(d).lower()}`"
    if isinstance(d, str):
        return f"`{d}`" if d else '`""`'
    return _num(d)


def source_comments(model: type[BaseModel]) -> dict[str, str]:
    """The comment beside each field in the class body (on its lines, or the comment lines
    just above it)."""
    try:
        src = textwrap.dedent(inspect.getsource(model))
    except (OSError, TypeError):
        return {}
    lines = src.splitlines()
    out = {}
    for node in ast.parse(src).body[0].body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            texts = []
            i = node.lineno - 2
            above = []
            while i >= 0 and lines[i].strip().startswith("#"):
                above.insert(0, lines[i].strip().lstrip("#").strip())
                i -= 1
            texts += above
            for line in lines[node.lineno - 1 : node.end_lineno]:
                if "#" in line and not line.strip().startswith("#"):
                    texts.append(line.split("#", 1)[1].strip())
            if texts:
                out[node.target.id] = " ".join(texts)
    return out


def _first_sentence(doc: str | None) -> str:
    if not doc:
        return ""
    text = " ".join(doc.split())
    return text.split(". ")[0].rstrip(".")


class Walker:
    """Rows for every key under a model; ``meanings`` maps a dotted key to its text."""

    def __init__(self, meanings: dict[str, str], special=None):
        self.meanings = meanings
        self.used: set[str] = set()
        self.special = special or {}  # dotted key -> rows generator instead of recursing

    # a list whose items repeat the top level's keys for one of them (a fleet's vehicle): an
    # item's key means what the top-level key means, for that item
    ITEMS_OF_TOP = ("vehicles[].",)

    def meaning(self, model, name: str, path: str, info) -> str:
        if info.description:
            return info.description
        top = [path.removeprefix(p) for p in self.ITEMS_OF_TOP if path.startswith(p)]
        for key in (path, f"{model.__name__}.{name}", *top):  # this key, this model's, the top's
            if key in self.meanings:
                self.used.add(key)
                return " ".join(str(self.meanings[key]).split())
        comment = source_comments(model).get(name, "")
        if comment:
            return comment
        sub, _ = _models(info.annotation)
        if len(sub) == 1:
            return _first_sentence(sub[0].__doc__)
        return ""

    def walk(self, model: type[BaseModel], table: Table, prefix: str = "") -> None:
        for name, info in model.model_fields.items():
            path = prefix + name
            meaning = self.meaning(model, name, path, info)
            if not meaning:
                table.missing.append(path)
            sub, how = _models(info.annotation)
            table.rows.append(
                Row(
                    path,
                    type_text(info.annotation),
                    default_text(info),
                    range_text(info),
                    unit_of(name),
                    meaning,
                )
            )
            if path in self.special:
                self.special[path](table)
            elif len(sub) == 1:
                self.walk(sub[0], table, path + {"": ".", "[]": "[].", "{}": ".<name>."}[how])
            elif len(sub) > 1:
                table.rows[-1].type = "distribution (below)"

    def stale(self, prefix: str = "") -> list[str]:
        return sorted(k for k in self.meanings if k not in self.used)


def load_meanings() -> dict:
    return yaml.safe_load(MEANINGS.read_text())


def markdown_table(rows: list[Row]) -> str:
    """The rows as a MyST definition list: the key, then its type, default, range and unit on
    one line and its meaning below (a six-column table is too wide for the meanings)."""
    out = []
    for r in rows:
        facts = [r.type or "-", f"default {r.default}" if r.default else ""]
        facts += [f"range {r.range}" if r.range else "", r.unit]
        out.append(f"`{r.key}`\n: {' · '.join(f for f in facts if f)}\n\n  {r.meaning}\n\n")
    return "".join(out)
