"""A run's output folder: checked before the flight is built, prepared after.

``--out`` must be, or be makeable as, a writable folder (``tracker.outputs``). An existing,
non-empty one is refused unless ``--force``, and ``--force`` replaces only the files a run
writes (``RUN_FILES``): a folder holding anything else is refused with one line, so
``--out ~ --force`` can never delete a home folder.
"""

from __future__ import annotations

from pathlib import Path

from tracker import outputs
from tracker.errors import UserError
from tracker.flight.lock import LOCK_FILE, FolderLock, check_free

RUN_FILES = ("run.mcap", "summary.json", "fig5.png", "run.rrd")  # all a run (and replay) write


def check_out_dir(out: Path, force: bool, *, locked: bool = False) -> None:
    """The output folder can be made and written, and an existing, non-empty one is never
    overwritten silently: ``force`` replaces only the files a run writes (``RUN_FILES``) and
    refuses a folder that holds anything else, so it can never delete a home folder."""
    outputs.check_out_dir(out, "--out")
    present = sorted(p for p in out.iterdir() if p.name != LOCK_FILE) if out.is_dir() else []
    if out.is_dir() and not locked:  # (our own lock would refuse us: flock is per open file)
        check_free(out)
    if present and not force:
        raise UserError(
            f"--out {out}: exists and is not empty (use --force to replace a previous run "
            "there, or another --out)"
        )
    other = [p.name for p in present if not _run_file(p)]
    if other:
        more = f" and {len(other) - 3} more" if len(other) > 3 else ""
        raise UserError(
            f"--out {out}: --force replaces only a previous run's files "
            f"({', '.join(RUN_FILES)}), and the folder also holds {', '.join(other[:3])}{more}"
        )


def _run_file(p: Path) -> bool:
    return p.name in RUN_FILES and (p.is_symlink() or p.is_file())


def prepare_out_dir(out: Path, force: bool) -> FolderLock:
    """The folder made, locked and emptied of a previous run's files; the lock, held, is the
    caller's to ``release()`` when the run's files are written."""
    check_out_dir(out, force)
    outputs.make_out_dir(out, "--out")
    lock = FolderLock(out).__enter__()
    try:
        check_out_dir(out, force, locked=True)  # again, now that no other run can write there
        for name in RUN_FILES:
            try:
                (out / name).unlink(missing_ok=True)
            except OSError as exc:
                raise UserError(f"--out {out}: cannot replace {name} ({exc.strerror})") from None
    except BaseException:
        lock.release()
        raise
    return lock
