"""The generated reference pages hold every key the loaders accept, and the JSON Schema of
``uavtrack-sim schema`` accepts the shipped files.

Two routes to the keys: the pages walk the pydantic models' fields (``docs/_ext/keyref.py``);
these tests walk the JSON Schema pydantic writes for the same models. A key added to a model
and not documented (no meaning), a meaning left for a key that is gone, or a page that drops a
key fails here, as it fails ``make docs``.
"""

from __future__ import annotations

import json
import re
import shlex
import sys
from pathlib import Path

import pytest
import yaml
from pydantic import Field

from tracker.cli.main import main
from tracker.cli.schema import scenario_json_schema
from tracker.log.schema import AircraftStateMsg, NavigationSampleMsg, TrackerSampleMsg
from tracker.sim.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import keyref  # noqa: E402
import refpages  # noqa: E402

pytestmark = pytest.mark.unit
ROW = re.compile(r"^\| `([^`]+)` \|", re.M)  # a table's row
TERM = re.compile(r"^`([^`]+)`$", re.M)  # a definition list's term


def _resolve(node: dict, defs: dict) -> dict:
    while "$ref" in node:
        node = defs[node["$ref"].rsplit("/", 1)[1]]
    return node


def schema_keys(node: dict, defs: dict, prefix: str = "") -> set[str]:
    """Every dotted key a JSON Schema node accepts; a discriminated union (a ``montecarlo``
    distribution) is one key, and a list's items are ``key[]``."""
    node = _resolve(node, defs)
    if "discriminator" in node:
        return set()
    out: set[str] = set()
    for alt in node.get("anyOf", []) + node.get("oneOf", []):
        out |= schema_keys(alt, defs, prefix)
    if node.get("type") == "array" and isinstance(node.get("items"), dict):
        out |= schema_keys(node["items"], defs, prefix + "[]")
    if isinstance(node.get("additionalProperties"), dict):
        out |= schema_keys(node["additionalProperties"], defs, prefix + ".<name>")
    for name, sub in node.get("properties", {}).items():
        key = f"{prefix}.{name}" if prefix else name
        out.add(key)
        out |= schema_keys(sub, defs, key)
    return out


def page_sections(md: str) -> dict[str, set[str]]:
    """The keys of each ``##``/``###`` part of a generated page, by its heading."""
    parts = re.split(r"^#{2,3} (.+)$", md, flags=re.M)
    return {
        parts[i]: set(ROW.findall(parts[i + 1]) + TERM.findall(parts[i + 1]))
        for i in range(1, len(parts), 2)
    }


@pytest.fixture(scope="module")
def schema() -> dict:
    return scenario_json_schema()


def test_the_scenario_page_lists_every_key_the_loader_accepts(schema):
    md, problems = refpages.scenario_page()
    assert problems == []
    sections = page_sections(md)
    documented = sections["Every key"] | {
        k for name, keys in sections.items() if name.startswith("`") for k in keys
    }
    accepted = schema_keys(schema, schema["$defs"])
    # a vehicle's law keys are the top level's (one law table for both)
    vehicle_law = "vehicles[].tracker.law."
    documented |= {
        vehicle_law + k.removeprefix("tracker.law.")
        for k in documented
        if k.startswith("tracker.law.")
    }
    assert documented == accepted, (
        f"undocumented: {sorted(accepted - documented)}; not keys: {sorted(documented - accepted)}"
    )


def test_each_law_table_lists_exactly_that_laws_own_keys(schema):
    md, _ = refpages.scenario_page()
    sections = page_sections(md)
    forms = schema["$defs"]["LawSpec"]["anyOf"][1]["oneOf"]
    assert forms, "no registered law"
    for form in forms:
        keys = {f"tracker.law.{k}" for k in form["properties"] if k != "kind"}
        assert sections[f"`{form['title']}`"] == keys, form["title"]


def test_the_distribution_table_lists_every_distributions_keys(schema):
    md, _ = refpages.scenario_page()
    defs = schema["$defs"]
    union = defs["WindDisp"]["properties"]["speed_mps"]
    keys = set().union(*(schema_keys(_resolve(alt, defs), defs) for alt in union["oneOf"]))
    assert page_sections(md)["Distributions (`montecarlo`)"] == keys


def test_a_key_added_to_a_model_without_a_meaning_is_reported():
    class Extended(Scenario):
        brand_new_key_m: float = Field(1.0, ge=0)

    base, table = keyref.Table("scenario"), keyref.Table("extended")
    keyref.Walker(keyref.load_meanings()["scenario"]).walk(Scenario, base)
    keyref.Walker(keyref.load_meanings()["scenario"]).walk(Extended, table)
    assert set(table.missing) - set(base.missing) == {"brand_new_key_m"}
    row = next(r for r in table.rows if r.key == "brand_new_key_m")
    assert (row.unit, row.default, row.range) == ("m", "1", "[0, ∞)")


def test_a_meaning_for_a_key_that_is_gone_is_reported():
    walker = keyref.Walker({"duration_s": "flight time", "no_such_key": "gone"})
    walker.walk(Scenario, keyref.Table("s"))
    assert walker.stale() == ["no_such_key"]


def test_the_profile_page_lists_every_key_of_both_profile_kinds():
    from autopilot.own_profile import OwnAutopilotProfile
    from autopilot.profile import AutopilotProfile

    md, problems = refpages.profile_page()
    assert problems == []
    sections = page_sections(md)
    for model, heading in ((AutopilotProfile, "python"), (OwnAutopilotProfile, "jsbsim")):
        js = model.model_json_schema()
        (section,) = [v for k, v in sections.items() if k.startswith(f"`kind: {heading}`")]
        # ``identified`` is one point or a list of them: the page writes the list's spelling
        flat = {k.replace("[]", "") for k in schema_keys(js, js.get("$defs", {}))}
        assert {k.replace("[]", "") for k in section} == flat, heading


def test_the_log_page_lists_every_field_of_every_message():
    md, _ = refpages.log_page()
    sections = page_sections(md)
    for msg in (TrackerSampleMsg, AircraftStateMsg, NavigationSampleMsg):
        fields = [f.name for f in sorted(msg.DESCRIPTOR.fields, key=lambda f: f.number)]
        assert sections[f"`{msg.DESCRIPTOR.full_name}`"] == set(fields)


def test_the_hand_written_topic_table_names_every_logged_field():
    text = (ROOT / "docs" / "reference" / "log_format.md").read_text()
    table = text[: text.index("```{include}")]
    for msg in (TrackerSampleMsg, AircraftStateMsg, NavigationSampleMsg):
        missing = [f.name for f in msg.DESCRIPTOR.fields if f"`{f.name}`" not in table]
        assert missing == [], msg.DESCRIPTOR.full_name


def yaml_keys(value, prefix: str = "") -> set[str]:
    """The dotted keys of a YAML document, as ``schema_keys`` spells them (a law given as a
    mapping holds its own keys; a distribution is one key)."""
    out: set[str] = set()
    if isinstance(value, dict):
        if "dist" in value and prefix.startswith("montecarlo.") and prefix != "montecarlo.law":
            return out
        for k, v in value.items():
            key = f"{prefix}.{k}" if prefix else str(k)
            out.add(key)
            out |= yaml_keys(v, key)
    elif isinstance(value, list):
        for item in value:
            out |= yaml_keys(item, prefix + "[]")
    return out


SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_every_shipped_scenario_uses_only_keys_of_the_schema(path, schema):
    raw = yaml.safe_load(path.read_text())
    accepted = schema_keys(schema, schema["$defs"])
    assert yaml_keys(raw) - accepted == set()
    assert set(schema["required"]) <= set(raw)
    assert any(set(alt["required"]) <= set(raw) for alt in schema["anyOf"])  # or a fleet's


def test_a_misspelt_key_is_outside_the_schema(schema):
    raw = yaml.safe_load((ROOT / "scenarios" / "low2010_auto.yaml").read_text())
    raw["duraton_s"] = raw.pop("duration_s")
    accepted = schema_keys(schema, schema["$defs"])
    assert yaml_keys(raw) - accepted == {"duraton_s"}
    assert "duration_s" in schema["required"]


def test_the_schema_command_prints_the_schema(capsys):
    assert main(["schema"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed == json.loads(json.dumps(scenario_json_schema()))
    assert printed["$schema"].endswith("2020-12/schema")
    assert printed["additionalProperties"] is False  # unknown keys are errors, as at load


def doc_commands() -> list[tuple[str, str]]:
    """(page, command) of every ``uavtrack-sim`` line of the pages' ``sh`` blocks and every
    inline command that names a shipped scenario."""
    out = []
    for page in sorted((ROOT / "docs").rglob("*.md")):
        text, name = page.read_text(), str(page.relative_to(ROOT))
        for block in re.findall(r"```sh\n(.*?)```", text, re.S):
            lines = (line.split("#")[0].strip() for line in block.splitlines())
            out += [(name, line) for line in lines if line.startswith("uavtrack-sim ")]
        spans = re.findall(r"`(uavtrack-sim [^`]+)`", text.replace("\n", " "))
        out += [(name, s) for s in spans if "scenarios/" in s]
    return out


def test_every_command_the_pages_show_parses():
    from tracker.cli.args import UsageError, split_set_values
    from tracker.cli.main import build_parser

    parser = build_parser()
    commands = set(parser._subparsers._group_actions[0].choices)
    shown = doc_commands()
    assert len(shown) > 10
    for page, line in shown:
        argv = shlex.split(line.split(">")[0])[1:]
        if argv and argv[0] not in commands:
            argv.insert(0, "run")  # `uavtrack-sim scenario.yaml`
        try:
            parser.parse_args(split_set_values(argv))
        except UsageError as exc:
            pytest.fail(f"{page}: {line}: {exc}")
        for word in argv:
            if word.startswith("scenarios/"):
                assert (ROOT / word).is_file(), f"{page}: {line}: no {word}"


def test_the_readmes_links_into_the_docs_resolve():
    text = (ROOT / "README.md").read_text()
    links = re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text)
    local = [link for link in links if "://" not in link]
    assert len(local) > 10
    assert [link for link in local if not (ROOT / link).exists()] == []
    assert len(text.splitlines()) <= 300  # a front page


def test_the_schema_command_refuses_an_argument_in_one_line(capsys):
    assert main(["schema", "scenarios/low2010_auto.yaml"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.count("\n") == 1 and "unrecognized arguments" in captured.err
