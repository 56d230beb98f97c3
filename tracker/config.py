"""Shared pieces of the validated configuration (scenario, profile, Monte-Carlo sections).

Every float of every configuration model is finite unless its key says otherwise
(``allow_inf_nan=False`` in ``Frozen``; a PID's output limits and rate limit may be ``.inf``).
A configuration file is read by ``read_config_text`` (``tracker.config_files``, without
pydantic, and named here too).
"""

from __future__ import annotations

import re
import typing

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from tracker.config_files import (  # noqa: F401  (the loaders' names, here as they always were)
    MAX_CONFIG_BYTES,
    dump_yaml,
    load_yaml,
    read_config_mapping,
    read_config_text,
)
from tracker.errors import did_you_mean, one_line  # noqa: F401  (one_line: the loaders' too)

AIRSPEED_MAX_MPS = 340.0  # the speed of sound at sea level: the airframes here are subsonic


def _key(loc: tuple) -> str:
    """A pydantic location as the dotted key a user writes: without the union members'
    tags (``GainsSpec``, ``literal['auto']``, ``function-after[...]``)."""
    keep = [str(p) for p in loc if not (isinstance(p, str) and re.search(r"^[A-Z]|\[", p))]
    return ".".join(keep)


def first_error(exc: ValidationError, top: str = "scenario", model: type | None = None) -> str:
    """A pydantic error as one line: the key and reason of the first of the deepest errors
    (in a union, the member that got furthest), and how many more. With the ``model`` that
    was validated, a key it does not know gets "did you mean ...?" (its closest sibling)."""
    errs = exc.errors()
    err = max(errs, key=lambda e: len(_key(e["loc"]).split(".")) if e["loc"] else 0)
    loc = _key(err["loc"])
    msg = err["msg"].removeprefix("Value error, ")
    if err["type"] == "extra_forbidden" and model is not None and err["loc"]:
        siblings = _keys_at(model, [p for p in err["loc"][:-1] if isinstance(p, str)])
        msg += did_you_mean(str(err["loc"][-1]), siblings)
    more = f" (+{len(errs) - 1} more)" if len(errs) > 1 else ""
    return one_line(f"{loc}: {msg}{more}" if loc else f"{msg}{more}")


def _models_in(annotation) -> list[type[BaseModel]]:
    """The pydantic models an annotation names (through Optional, unions, tuples)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    return [m for a in typing.get_args(annotation) for m in _models_in(a)]


def _keys_at(model: type[BaseModel], path: list[str]) -> set[str]:
    """The keys a section at ``path`` (field names from ``model`` down) accepts: of every
    model a union there may hold. Unknown parts (a list index, a tag) are skipped."""
    models = [model]
    for part in path:
        inner = [
            m
            for mod in models
            if part in mod.model_fields
            for m in _models_in(mod.model_fields[part].annotation)
        ]
        models = inner or models
    return {name for m in models for name in m.model_fields}


class Frozen(BaseModel):
    """Immutable, unknown keys are errors, and floats are finite (a key may say otherwise)."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class EnvelopeSpec(Frozen):
    """Airspeed envelope, m/s (subsonic: below the speed of sound)."""

    v_min_mps: float = Field(gt=0, le=AIRSPEED_MAX_MPS)
    v_max_mps: float = Field(gt=0, le=AIRSPEED_MAX_MPS)

    @model_validator(mode="after")
    def _order(self) -> EnvelopeSpec:
        if self.v_min_mps >= self.v_max_mps:
            raise ValueError("v_min_mps must be below v_max_mps")
        return self
