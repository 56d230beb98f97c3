"""``uavtrack-sim schema``: the JSON Schema of the scenario format, for editors.

``uavtrack-sim schema > scenario.schema.json``, then a scenario file's first line
``# yaml-language-server: $schema=scenario.schema.json`` gives it completion and checks
(docs: "Editor support"). The schema is ``Scenario.model_json_schema()`` with ``tracker.law``
written as a scenario writes it (a law's name, or ``{kind: NAME, ...its own keys}`` for every
registered law).
"""

from __future__ import annotations

import argparse
import json
import sys

DIALECT = "https://json-schema.org/draft/2020-12/schema"
FLEET_FILLED = ("initial", "trajectory")  # a fleet's top level takes its first vehicle's


def _law_schema(defs: dict) -> dict:
    """``tracker.law``: a registered name, or a mapping of ``kind`` and that law's own keys."""
    from tracker.sim.registry import LAWS, law_entry  # the models: when the command runs

    names = sorted(LAWS)
    forms = []
    for name in names:
        entry = law_entry(name)
        params = entry.params.model_json_schema(ref_template="#/$defs/{model}")
        defs.update(params.pop("$defs", {}))
        props = {"kind": {"const": name, "description": entry.summary}}
        props.update(params.get("properties", {}))
        forms.append(
            {
                "type": "object",
                "title": name,
                "properties": props,
                "required": ["kind"],
                "additionalProperties": False,
            }
        )
    return {
        "description": "the tracking law: a registered name, or {kind: NAME, ...its own keys}",
        "default": "low2010",
        "anyOf": [{"type": "string", "enum": names}, {"oneOf": forms}],
    }


def scenario_json_schema() -> dict:
    """The JSON Schema (draft 2020-12) of a scenario file as the loader reads it."""
    from tracker.sim.scenario import Scenario  # the models: when the command runs

    schema = Scenario.model_json_schema(ref_template="#/$defs/{model}")
    defs = schema["$defs"]
    defs["LawSpec"] = _law_schema(defs)
    defs["TrackerSpec"]["properties"]["law"] = {"$ref": "#/$defs/LawSpec"}
    defs.pop("Frozen", None)  # only the untyped params of LawSpec pointed at it
    # a fleet may leave initial and trajectory to its vehicles (fleet_sections.fill_top_level)
    per_vehicle = [k for k in FLEET_FILLED if k in schema.get("required", [])]
    schema["required"] = [k for k in schema.get("required", []) if k not in per_vehicle]
    if per_vehicle:
        schema["anyOf"] = [{"required": per_vehicle}, {"required": ["vehicles"]}]
    return {"$schema": DIALECT, **schema, "title": "uavtrack-sim scenario"}


def _cmd_schema(args: argparse.Namespace) -> int:
    sys.stdout.write(json.dumps(scenario_json_schema(), indent=2) + "\n")
    return 0


def add_schema(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "schema",
        help="print the JSON Schema of the scenario format (for an editor's YAML language server)",
        description="Print the JSON Schema of the scenario format on stdout: "
        "`uavtrack-sim schema > scenario.schema.json`, then name it on a scenario's first line "
        "as `# yaml-language-server: $schema=scenario.schema.json`.",
    )
    p.set_defaults(func=_cmd_schema)
