"""Property-based fuzz of the scenario loader: random mutations of the shipped
scenarios never produce a traceback; each either loads and flies or is refused with one line.

A mutation picks one node of a shipped scenario (a leaf, a section, a list item) and replaces
it by a value of another type, nan, +-inf, a huge or negative number, a random string or a
deeply nested list or mapping; or deletes it; or adds an unknown key beside it. The flight is
shortened first (``duration_s`` 2 s, so a mutation of it still acts), which keeps the fuzz
affordable on two busy cores: ``test_..._loads_builds_and_steps`` loads, builds (JSBSim: load
and trim) and steps a few ticks in this process, many examples; ``test_..._through_the_cli``
flies fewer through ``uavtrack-sim run`` (log, summary and figure included). Both are
deterministic (``derandomize``, no example database).
"""

from __future__ import annotations

import copy
import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.helpers.cli import EXIT_BAD_INPUT, cli_here
from tests.helpers.paths import SCENARIOS
from tracker.config import load_yaml
from tracker.sim.build import build
from tracker.sim.scenario import ScenarioError, load_scenario

RAW = {p.name: load_yaml(p.read_text()) for p in SCENARIOS}
FUZZ = settings(
    derandomize=True,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
NUMBERS = [float("nan"), float("inf"), float("-inf"), 1e300, -1e300, 1e12, -1.0, 0, 10**40]
OTHER = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=40),
    st.lists(st.integers(-5, 5), max_size=3),
    st.dictionaries(st.text(max_size=8), st.integers(), max_size=2),
    st.sampled_from(NUMBERS),
)


def _paths(node, here=()) -> list[tuple]:
    """Every node's path below the top (keys and list indices)."""
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node)
    for k, v in items:
        out.append((*here, k))
        if isinstance(v, dict | list):
            out += _paths(v, (*here, k))
    return out


def _nested(depth: int, mapping: bool):
    node = 1
    for _ in range(depth):
        node = {"a": node} if mapping else [node]
    return node


@st.composite
def mutated(draw) -> tuple[str, dict]:
    """(the shipped scenario's name, its raw mapping shortened and mutated once)."""
    name = draw(st.sampled_from(sorted(RAW)))
    raw = copy.deepcopy(RAW[name])
    raw["duration_s"], raw["t_settle_s"] = 2.0, 1.0
    path = draw(st.sampled_from(_paths(raw)))
    parent = raw
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1]
    old = parent[key]
    kind = draw(st.sampled_from(["other", "number", "negate", "delete", "unknown", "deep", "text"]))
    if kind == "delete":
        del parent[key]
    elif kind == "unknown" and isinstance(parent, dict):
        parent[draw(st.text(min_size=1, max_size=12))] = draw(OTHER)
    elif kind == "negate" and isinstance(old, int | float) and not isinstance(old, bool):
        parent[key] = -old * draw(st.sampled_from([1, 10, 1e6]))
    elif kind == "number":
        parent[key] = draw(st.sampled_from(NUMBERS))
    elif kind == "deep":
        parent[key] = _nested(draw(st.integers(1, 300)), draw(st.booleans()))
    elif kind == "text":
        parent[key] = draw(st.text(max_size=60))
    else:
        parent[key] = draw(OTHER)
    return name, raw


def _write(raw: dict, folder: Path) -> Path:
    path = folder / "mutated.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False, allow_unicode=True))
    return path


@settings(FUZZ, max_examples=120)
@given(case=mutated())
def test_GIVEN_a_mutated_shipped_scenario_WHEN_loaded_THEN_it_loads_builds_and_steps_or_one_line(
    case,
):
    name, raw = case
    with tempfile.TemporaryDirectory() as tmp:
        path = _write(raw, Path(tmp))
        try:
            scn = load_scenario(path)
            built = build(scn)
        except ScenarioError as exc:  # the only refusal: one line naming the key or file
            assert "\n" not in str(exc) and str(exc), (name, str(exc))
            return
        built.fly(min(scn.n_ticks, 24))


@settings(FUZZ, max_examples=20)
@given(case=mutated())
def test_GIVEN_a_mutated_shipped_scenario_WHEN_run_through_the_cli_THEN_it_flies_or_one_line(
    capsys, case
):
    name, raw = case
    with tempfile.TemporaryDirectory() as tmp:
        path, out = _write(raw, Path(tmp)), Path(tmp) / "out"
        res = cli_here(capsys, "run", path, "--quiet", "--out", out)
        assert "Traceback" not in res.err, (name, res.err)
        if res.rc == EXIT_BAD_INPUT:
            assert len(res.err_lines) == 1 and res.err_lines[0].startswith("uavtrack-sim: ")
            assert not out.exists(), (name, res.err)
        else:  # flown: converged or not (0), or diverged (1), with its summary
            assert res.rc in (0, 1), (name, res.rc, res.err)
            assert (out / "summary.json").is_file()
