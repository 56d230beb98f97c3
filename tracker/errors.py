"""Errors with a one-line message for the user (the CLI prints them and exits 2)."""


class UserError(Exception):
    """An error the user can fix (bad input, untrimmable point): printed as one line."""
