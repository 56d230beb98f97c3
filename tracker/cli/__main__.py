"""``python -m tracker.cli``: the same as the ``uavtrack-sim`` command."""

from tracker.cli.main import entry

entry()
