"""``uavtrack-sim replay RUN...``: MCAP logs into a Rerun recording."""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from tracker.errors import ExitStatus, UserError


def _cmd_replay(args: argparse.Namespace) -> int:
    # Rerun's own log says only errors (before it is imported: it reads this once): a file it
    # could not write is our one line, not that line plus its "Dropping data" warning
    os.environ.setdefault("RUST_LOG", "error")
    from tracker.viz.replay import replay
    from tracker.viz.rrd_out import RrdNotWritten

    if any(not r.strip() for r in args.runs) or (args.rrd is not None and not args.rrd.strip()):
        raise UserError("replay: an empty path (give a run.mcap, a run folder or a folder of runs)")
    for r in args.runs:
        _refuse_a_batch_without_logs(Path(r))
    t0 = time.perf_counter()
    try:
        rrd, logs = replay([Path(r) for r in args.runs], Path(args.rrd) if args.rrd else None)
    except RrdNotWritten as exc:  # created, then the disk refused it: exit 1, one line
        print(f"uavtrack-sim: error: {exc}", file=sys.stderr)
        return ExitStatus.FAILED
    dt = time.perf_counter() - t0
    for log in logs:
        counts = ", ".join(f"{k} {v}" for k, v in log.counts.items())
        print(f"{log.label}: {counts}")
        if log.skipped:  # a damaged log: what it holds was replayed, this was not
            print(f"uavtrack-sim: warning: {log.label}: {_skipped(log.skipped)}", file=sys.stderr)
    print(f"wrote {rrd} in {dt:.2f} s; open it with: rerun {rrd}")
    if args.spawn:
        exe = shutil.which("rerun")
        if exe is None:
            raise UserError("the rerun viewer is not on PATH (pip install rerun-sdk)")
        subprocess.Popen([exe, str(rrd)])
    return 0


def _refuse_a_batch_without_logs(folder: Path) -> None:
    """A batch folder whose runs kept no run.mcap: UserError saying which ``--logs`` keeps
    them (a resume flies only the missing runs, so it takes a new folder)."""
    if not (folder / "results.sqlite").is_file() or any(folder.glob("**/run.mcap")):
        return
    raise UserError(
        f"replay {folder}: this batch kept no run log (it ran with --logs none, or --logs failed "
        "and no run failed); batch --logs first keeps run 0's, --logs all every run's: fly "
        "it again into a new --out, since a resume flies only the runs still missing"
    )


def _skipped(what: list[str]) -> str:
    head = "; ".join(what[:3]) + (f"; and {len(what) - 3} more" if len(what) > 3 else "")
    return f"damaged log, replayed what could be read; skipped: {head}"


def add_replay(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("replay", help="replay run logs (MCAP) into a Rerun recording")
    p.add_argument(
        "runs",
        nargs="+",
        metavar="RUN",
        help="run.mcap files, run folders, batch or compare folders (one or more; no default)",
    )
    p.add_argument(
        "--rrd",
        help="the .rrd to write (default: beside the log; DIR/replay.rrd for a folder of runs, "
        "DIR/compare.rrd for a compare folder)",
    )
    p.add_argument(
        "--spawn", action="store_true", help="open the Rerun viewer on it (default: do not)"
    )
    p.set_defaults(func=_cmd_replay)
