"""Shared pieces of the validated configuration (scenario, profile, Monte-Carlo sections)."""

from __future__ import annotations

import yaml
from pydantic import BaseModel, ConfigDict, Field, model_validator

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: ~20x faster


def load_yaml(text: str):
    """yaml.safe_load, with the C loader when PyYAML has it."""
    return yaml.load(text, Loader=_LOADER)  # noqa: S506  (a safe loader)


class Frozen(BaseModel):
    """Immutable, and unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class EnvelopeSpec(Frozen):
    """Airspeed envelope, m/s."""

    v_min_mps: float = Field(gt=0)
    v_max_mps: float = Field(gt=0)

    @model_validator(mode="after")
    def _order(self) -> EnvelopeSpec:
        if self.v_min_mps >= self.v_max_mps:
            raise ValueError("v_min_mps must be below v_max_mps")
        return self
