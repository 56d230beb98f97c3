"""Errors with a one-line message for the user (the CLI prints them and exits 2)."""


class UserError(Exception):
    """An error the user can fix (bad input, untrimmable point): printed as one line."""


def one_line(text: str) -> str:
    """``text`` with every unprintable character (a newline, a control byte) escaped: a
    message that echoes a user's key or file name stays on one line."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
