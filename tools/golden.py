"""Golden digests of the shipped scenarios' logs: the same seed must give the same log.

Every ``scenarios/*.yaml`` is flown for DURATION_S simulated seconds (``duration_s`` and
``t_settle_s`` overridden, everything else as shipped) with its MCAP log and no figure; the
log's messages are decoded and digested per topic: SHA-256 over each message's log time and
its decoded protobuf re-serialised deterministically, the messages of a topic sorted by (log
time, bytes). So the digest holds the content (every number, every event's text, the times)
and not the file's bytes: chunking, compression, the writer's batching or the order topics
are interleaved in do not count. The metadata records are not digested (the resolved scenario
YAML they hold grows with every new scenario key, which changes no physics).

    python tools/golden.py            # check every scenario against tests/golden_digests.json
    python tools/golden.py --update   # fly them all and write the digests anew
    python tools/golden.py --update low2010_auto   # only the scenarios named

Check exits 1 and names every topic whose digest moved; ``tests/e2e/test_golden.py`` runs the
check per scenario. Regenerate (``--update``) only where a change is MEANT to move the physics.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
GOLDEN = ROOT / "tests" / "golden_digests.json"
DURATION_S = 12.0  # simulated s per scenario: past the first GPS fixes and a few EKF updates


def scenario_paths(names: list[str] | None = None) -> list[Path]:
    """The shipped scenarios (or those named, by file stem)."""
    paths = sorted(SCENARIOS.glob("*.yaml"))
    if names:
        known = {p.stem: p for p in paths}
        missing = [n for n in names if n not in known]
        if missing:
            raise SystemExit(f"golden: no scenario named {', '.join(missing)} in {SCENARIOS}")
        paths = [known[n] for n in names]
    return paths


def digest_log(path: Path) -> dict[str, dict[str, object]]:
    """{topic: {"messages": n, "sha256": hex}} of the decoded messages of an MCAP log."""
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    per_topic: dict[str, list[tuple[int, bytes]]] = {}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _schema, channel, message, decoded in reader.iter_decoded_messages():
            body = decoded.SerializeToString(deterministic=True)
            per_topic.setdefault(channel.topic, []).append((message.log_time, body))
    out = {}
    for topic in sorted(per_topic):
        h = hashlib.sha256()
        for t_ns, body in sorted(per_topic[topic]):
            h.update(t_ns.to_bytes(8, "little"))
            h.update(len(body).to_bytes(4, "little"))
            h.update(body)
        out[topic] = {"messages": len(per_topic[topic]), "sha256": h.hexdigest()}
    return out


def fly_and_digest(scenario: Path, duration_s: float = DURATION_S) -> dict[str, dict]:
    """Fly ``scenario`` for ``duration_s`` with its log and digest the log."""
    from tracker.flight.run import run_scenario
    from tracker.sim.scenario import load_scenario

    # nominal: a fault scenario's events (later than the window) fly in tests/e2e/test_fault_runs
    ov = [("duration_s", duration_s), ("t_settle_s", duration_s / 2), ("events", [])]
    scn = load_scenario(scenario, ov)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        res = run_scenario(scn, out, progress=False, figure=False)
        if res.status != "completed":
            raise RuntimeError(f"{scenario.stem}: the flight {res.status}: {res.summary.reason}")
        return digest_log(out / "run.mcap")


def load_golden() -> dict:
    return json.loads(GOLDEN.read_text()) if GOLDEN.exists() else {}


def moved(name: str, got: dict, golden: dict) -> list[str]:
    """One phrase per topic whose digest differs from the golden one (empty: identical)."""
    want = golden.get(name)
    if want is None:
        return [f"{name}: no golden digest (run python tools/golden.py --update {name})"]
    out = []
    for topic in sorted(set(want) | set(got)):
        a, b = want.get(topic), got.get(topic)
        if a != b:
            na = a["messages"] if a else 0
            nb = b["messages"] if b else 0
            out.append(f"{name} {topic}: {na} -> {nb} messages, digest moved")
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("names", nargs="*", help="scenario file stems (default: every one)")
    p.add_argument("--update", action="store_true", help="write the digests anew")
    args = p.parse_args(argv)
    os.environ.setdefault("MPLCONFIGDIR", tempfile.mkdtemp())
    golden = load_golden()
    problems = []
    for path in scenario_paths(args.names):
        got = fly_and_digest(path)
        if args.update:
            golden[path.stem] = got
            print(f"{path.stem}: {sum(t['messages'] for t in got.values())} messages digested")
        else:
            problems += moved(path.stem, got, golden)
            print(f"{path.stem}: {'moved' if moved(path.stem, got, golden) else 'identical'}")
    if args.update:
        GOLDEN.write_text(json.dumps(dict(sorted(golden.items())), indent=1) + "\n")
        print(f"wrote {GOLDEN.relative_to(ROOT)}")
        return 0
    for line in problems:
        print(line, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
