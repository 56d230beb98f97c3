"""One registry of named entries per kind of block (laws, estimators, aircraft kinds, autopilot
kinds), open to other packages through entry points, the Gymnasium and pytest habit.

A registry maps a name to an entry (a frozen dataclass that declares what the block needs and
offers, and how to make it). The package registers its own entries when the registry's module
is imported; a plug-in distribution declares its entries in its ``pyproject.toml``::

    [project.entry-points."uavtrack_sim.laws"]
    pure_pursuit = "plugin_law:ENTRY"

and the registry loads them on first use (``importlib.metadata``): each entry point must load
to an entry of the registry's type (or a callable returning one) named as its entry point. A
plug-in that fails to import, loads to something else, or takes a name already registered is a
``PluginError`` naming the distribution and the entry point.

Finding the entry points reads every installed distribution's metadata (~5 ms for a hundred):
the registries share one scan (``_entry_points``), made when the first of them is used, and
made again only if ``sys.path`` changed since (a plug-in installed into a folder already on the
path by this same process, after that first use, is not seen).
"""

from __future__ import annotations

import difflib
import importlib
import sys
from collections.abc import Iterator
from operator import attrgetter
from typing import TYPE_CHECKING, Any, Generic, TypeVar

from tracker.errors import UserError

if TYPE_CHECKING:  # importlib.metadata costs ~20 ms to import: only when a registry scans
    from importlib.metadata import EntryPoint

E = TypeVar("E")
_SCAN: tuple[tuple[str, ...], Any] | None = None  # (the sys.path scanned, its entry points)


class PluginError(UserError):
    """A plug-in that cannot be used: ``str()`` is one line naming its distribution, its entry
    point and the reason (the CLI prints it and exits 2)."""


class UnknownName(ValueError):
    """A name no entry of the registry has: ``str()`` names the known ones (and the nearest)."""


def resolve(ref: Any) -> Any:
    """An entry's reference to code: ``"package.module:name"`` is imported now (as Gymnasium's
    ``entry_point`` strings: an entry whose code pulls in JSBSim or scipy costs nothing until
    a flight uses it), anything else is returned as it is."""
    if not isinstance(ref, str):
        return ref
    module, _, name = ref.partition(":")
    obj = importlib.import_module(module)
    return attrgetter(name)(obj) if name else obj


def did_you_mean(name: str, known: list[str]) -> str:
    """``"; did you mean X?"`` for the nearest of ``known`` (difflib), else ``""``."""
    near = difflib.get_close_matches(name, known, n=1)
    return f"; did you mean {near[0]!r}?" if near else ""


class Registry(Generic[E]):
    """Named entries of one type; ``group``: the entry-point group plug-ins register in (None:
    the package's own entries only). ``what`` names an entry in messages ("law")."""

    def __init__(self, what: str, entry_type: type, group: str | None = None) -> None:
        self.what, self.entry_type, self.group = what, entry_type, group
        self._entries: dict[str, E] = {}
        self._origin: dict[str, str] = {}  # name -> who registered it
        self._plugins_loaded = group is None
        self._failure: PluginError | None = None

    def register(self, entry: E, origin: str = "uavtrack-sim") -> E:
        """Add ``entry`` under its ``name``; ValueError if the name is taken."""
        if not isinstance(entry, self.entry_type):
            raise TypeError(f"a {self.what} entry must be a {self.entry_type.__name__}")
        name = entry.name
        if name in self._entries:
            raise ValueError(
                f"a {self.what} named {name!r} is registered already (by {self._origin[name]})"
            )
        self._entries[name] = entry
        self._origin[name] = origin
        return entry

    def __delitem__(self, name: str) -> None:
        """Remove ``name`` (a test's temporary entry)."""
        del self._entries[name]
        del self._origin[name]

    def get(self, name: str) -> E:
        """The entry ``name``; UnknownName listing the known ones otherwise."""
        self._load_plugins()
        try:
            return self._entries[name]
        except KeyError:
            known = sorted(self._entries)
            raise UnknownName(
                f"unknown {self.what} {name!r}; known {self.what}s: {', '.join(known)}"
                + did_you_mean(name, known)
            ) from None

    def __contains__(self, name: object) -> bool:
        self._load_plugins()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        self._load_plugins()
        return iter(list(self._entries))

    def __len__(self) -> int:
        self._load_plugins()
        return len(self._entries)

    def names(self) -> list[str]:
        """The registered names, the package's first, in registration order."""
        return list(self)

    def origin(self, name: str) -> str:
        """Who registered ``name``: "uavtrack-sim" or the plug-in's distribution."""
        self._load_plugins()
        return self._origin[name]

    def _load_plugins(self) -> None:
        """Load the group's entry points, once, on first use; a plug-in that failed is
        reported again at every later lookup (the registry is not silently without it)."""
        if self._failure is not None:
            raise self._failure
        if self._plugins_loaded:
            return
        self._plugins_loaded = True
        for ep in sorted(_entry_points(self.group), key=lambda e: e.name):
            try:
                entry = self._load(ep)
            except PluginError as exc:
                self._failure = exc
                raise
            self.register(entry, _dist(ep))

    def _load(self, ep: EntryPoint) -> E:
        where = f"plug-in {_dist(ep)}: entry point {ep.name!r} in {self.group}"
        try:
            obj = ep.load()
            entry = obj() if callable(obj) and not isinstance(obj, self.entry_type) else obj
        except Exception as exc:  # noqa: BLE001  (any failure of foreign code is the plug-in's)
            raise PluginError(f"{where} failed to load: {type(exc).__name__}: {exc}") from exc
        if not isinstance(entry, self.entry_type):
            raise PluginError(
                f"{where} loads {type(entry).__name__}, not a {self.entry_type.__name__}"
            )
        if entry.name != ep.name:
            raise PluginError(f"{where} registers the name {entry.name!r}; the two must match")
        if entry.name in self._entries:
            raise PluginError(
                f"{where} clashes with the {self.what} {entry.name!r} registered by "
                f"{self._origin[entry.name]}"
            )
        return entry


def _entry_points(group: str) -> Any:
    """The entry points of ``group``, from the one scan of the installed distributions that
    the registries share (made again when ``sys.path`` changed since)."""
    global _SCAN
    from importlib.metadata import entry_points

    path = tuple(sys.path)
    if _SCAN is None or _SCAN[0] != path:
        _SCAN = (path, entry_points())
    return _SCAN[1].select(group=group)


def _dist(ep: EntryPoint) -> str:
    return ep.dist.name if ep.dist is not None else "(unknown distribution)"
