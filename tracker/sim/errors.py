"""The error of a malformed scenario, below every module that validates or builds one."""

from __future__ import annotations

from tracker.errors import UserError, one_line


class ScenarioError(UserError, ValueError):
    """A malformed scenario: ``str()`` is one line naming the key and the reason."""

    def __init__(self, message: str) -> None:
        super().__init__(one_line(message))
