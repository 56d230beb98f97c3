"""``uavtrack-sim recover BROKEN.mcap -o FIXED.mcap``: a cut log rewritten as a finalised one."""

from __future__ import annotations

import argparse
from pathlib import Path

from tracker.errors import UserError


def _cmd_recover(args: argparse.Namespace) -> int:
    from tracker.log.recover import recover
    from tracker.log.scan import LogScanError

    src, dst = _paths(args)
    try:
        r = recover(src, dst)
    except LogScanError as exc:
        raise UserError(str(exc)) from None
    except OSError as exc:  # the source unreadable, or the target's folder refused it
        where = exc.filename or dst
        raise UserError(f"recover: {where}: {exc.strerror or exc}") from None
    if r.was_finalised and not r.problems:
        state = "was whole (finalised)"
    elif r.was_cut:
        state = f"was cut ({r.problems[-1]})"
    else:
        state = "was damaged"
    skipped = [p for p in r.problems if not (r.was_cut and p == r.problems[-1])]
    lost = f"; skipped: {'; '.join(skipped[:3])}" if skipped else ""
    if r.orphans:
        lost += f"; {r.orphans} messages of a lost channel record dropped"
    print(
        f"{src} {state}: wrote {dst}, finalised, with {r.messages} messages on {r.channels} "
        f"channels and {r.metadata} metadata records{lost}"
    )
    return 0


def _paths(args: argparse.Namespace) -> tuple[Path, Path]:
    """The source and target, checked before anything is written."""
    if not args.log.strip() or not args.output.strip():
        raise UserError("recover: an empty path (give BROKEN.mcap -o FIXED.mcap)")
    src, dst = Path(args.log), Path(args.output)
    if not src.is_file():
        raise UserError(f"recover: {src}: no such file")
    if dst.exists() and dst.resolve() == src.resolve():
        raise UserError(f"recover: -o {dst} is the log itself: give another file")
    if dst.is_dir():
        raise UserError(f"recover: -o {dst} is a folder: give a file name")
    if dst.exists() and not args.force:
        raise UserError(f"recover: -o {dst} exists (use --force to replace it)")
    if not dst.parent.is_dir():
        raise UserError(f"recover: -o {dst}: no folder {dst.parent}")
    return src, dst


def add_recover(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "recover",
        help="rewrite a cut run.mcap (its writer killed) as a finalised file any MCAP reader takes",
    )
    p.add_argument("log", help="the cut or damaged MCAP file (required)")
    p.add_argument("-o", "--output", required=True, help="the finalised copy to write (required)")
    p.add_argument(
        "--force", action="store_true", help="replace the -o file if it exists (default: refuse)"
    )
    p.set_defaults(func=_cmd_recover)
