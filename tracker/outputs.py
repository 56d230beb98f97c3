"""Where a command writes: checked before anything is created.

``check_out_dir`` refuses, with one line naming the flag and the path, an output that is a
file, lies below a file, or whose nearest existing folder is not writable; it creates nothing,
so a command validates all its input first and only then calls ``make_out_dir``.
"""

from __future__ import annotations

import os
from pathlib import Path

from tracker.errors import UserError


def _nearest_existing(path: Path) -> Path:
    p = path.absolute()
    while not p.exists():
        if p.is_symlink():  # a dangling link: what it points at cannot be made
            raise UserError(f"{p} is a dangling symbolic link")
        p = p.parent
    return p


def check_out_dir(path: Path, flag: str = "--out") -> None:
    """``path`` is, or can be made as, a writable folder; UserError (one line) otherwise."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise UserError(f"{flag} {path}: exists and is not a folder")
    try:
        base = _nearest_existing(path)
    except UserError as exc:
        raise UserError(f"{flag} {path}: {exc}") from None
    if not base.is_dir():
        raise UserError(f"{flag} {path}: {base} is a file, not a folder")
    if not os.access(base, os.W_OK | os.X_OK):
        raise UserError(f"{flag} {path}: {base} is not writable")


def check_out_file(path: Path, flag: str) -> None:
    """A file to be written (``--rrd``, ``--plot``, ``--out PROFILE.yaml``): its folder must
    exist and be writable, and the path must not be a folder."""
    path = Path(path)
    if path.is_dir():
        raise UserError(f"{flag} {path}: is a folder, not a file")
    parent = path.absolute().parent
    if not parent.is_dir():
        raise UserError(f"{flag} {path}: folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UserError(f"{flag} {path}: folder {parent} is not writable")


def make_out_dir(path: Path, flag: str = "--out") -> Path:
    """Create the (checked) folder; a failure the check could not foresee is one line too."""
    path = Path(path)
    check_out_dir(path, flag)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{flag} {path}: cannot create ({exc.strerror})") from None
    return path


def write_json_whole(path: Path, data) -> None:
    """``data`` as JSON at ``path``, whole or not at all: written to a temporary name beside
    it, then renamed (a full disk leaves no empty or half file)."""
    import contextlib
    import json

    tmp = path.with_name(f".{path.name}.tmp")
    try:
        tmp.write_text(json.dumps(data, indent=2, default=float))
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink(missing_ok=True)
        raise
