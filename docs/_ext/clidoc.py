"""The command line's parser for sphinx-argparse: ``tracker.cli.main.build_parser()`` itself,
with the reST markup characters of its help texts escaped (sphinx-argparse reads a help text
as reST, where ``|W|`` is a substitution and ``run_`` a link: ours are plain text)."""

from __future__ import annotations

import argparse
import re

from tracker.cli.main import build_parser

_MARKUP = re.compile(r"([\\`*|_])")


def _plain(text: str | None) -> str | None:
    if not text or text is argparse.SUPPRESS:
        return text
    return _MARKUP.sub(r"\\\1", text)


def _escape(parser: argparse.ArgumentParser) -> None:
    parser.description = _plain(parser.description)
    parser.epilog = _plain(parser.epilog)
    for action in parser._actions:
        action.help = _plain(action.help)
        if isinstance(action, argparse._SubParsersAction):
            for choice in action._choices_actions:
                choice.help = _plain(choice.help)
            for sub in dict.fromkeys(action.choices.values()):
                _escape(sub)


def parser() -> argparse.ArgumentParser:
    p = build_parser()
    _escape(p)
    return p
