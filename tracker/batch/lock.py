"""The batch folder's lock is the run folder's (``tracker.flight.lock``): one command at a time
per folder, whichever command it is."""

from tracker.flight.lock import LOCK_FILE, FolderLock

__all__ = ["LOCK_FILE", "FolderLock"]
