"""Loading a JSBSim model: ours, a bundled one, or an aircraft XML path, silently and safely.

JSBSim prints nothing (``JSBSIM_DEBUG=0``, set in ``aircraft/__init__.py`` before jsbsim is
imported) and its log records go to the ``uavtrack.jsbsim`` Python logger. It writes no file
and opens no socket: an aircraft's own ``<output>`` and ``<input>`` directives are removed
before it is loaded (``_without_io_directives``); inside ``thrust_loss_forces()`` every
thruster also gets the external force a loss of thrust sets (``aircraft/jsbsim_thrust.py``,
loaded from a copy then). Where an airframe's files are, and the check that its XML is a
JSBSim aircraft file (an unknown name gets "did you mean ...?"), are
``aircraft/airframe_files.py``'s: a scenario checks its aircraft without importing JSBSim.
"""

from __future__ import annotations

import logging
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path

import jsbsim

from aircraft.airframe_files import JSBSimError, check_airframe, model_dirs
from aircraft.jsbsim_thrust import add_thrust_loss_forces

log = logging.getLogger("uavtrack.jsbsim")


class _ToPythonLogging(jsbsim.FGLogger):
    """Routes JSBSim's log records to Python logging (nothing reaches the console)."""

    LEVELS = {0: logging.DEBUG, 1: logging.DEBUG, 2: logging.INFO, 3: logging.WARNING}

    def __init__(self) -> None:
        super().__init__()
        self._level = logging.INFO
        self._parts: list[str] = []

    def set_level(self, level) -> None:
        self._level = self.LEVELS.get(int(level), logging.ERROR)
        self._parts = []

    def file_location(self, filename: str, line: int) -> None:
        self._parts.append(f"{filename}:{line}: ")

    def message(self, message: str) -> None:
        self._parts.append(message)

    def format(self, format) -> None:  # noqa: A002  (JSBSim's callback name)
        pass

    def flush(self) -> None:
        text = "".join(self._parts).strip()
        if text:
            log.log(self._level, "%s", text)
        self._parts = []


_logger = _ToPythonLogging()


@contextmanager
def held_notices() -> Iterator[None]:
    """The ``uavtrack.jsbsim`` log records of the block (an ignored ``<output>``, JSBSim's own
    remarks) held back, and emitted after it only if it succeeds: a command that fails says
    one line, its error, and not the notices of the work it abandoned."""
    held: list[logging.LogRecord] = []

    class _Hold(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            held.append(record)

    hold, propagate = _Hold(), log.propagate
    log.addHandler(hold)
    log.propagate = False
    try:
        yield
    finally:
        log.removeHandler(hold)
        log.propagate = propagate
    for record in held:  # only reached without an exception
        log.handle(record)


IO_DIRECTIVES = ("output", "input")  # top-level elements of an aircraft file that JSBSim acts on


@contextmanager
def _without_io_directives(model: str, aircraft_dir: Path) -> Iterator[Path]:
    """The aircraft directory to load ``model`` from, with no ``<output>`` or ``<input>``.

    JSBSim creates the file of each ``<output name=...>`` (truncating it and writing a header;
    an absolute name is used as it is, a relative one lands in JSBSim's package directory) at
    every ``run_ic``: ``FGFDMExec::RunIC`` calls ``FGOutput::InitModel``, which opens every
    output whether or not ``disable_output()`` was called (that flag only stops the rows
    ``run()`` would add). Renaming the outputs before the first ``run_ic`` spares the file but
    not the socket kinds, and the re-open at each later ``run_ic`` logs an error. An ``<input>``
    opens a listening socket (the 737's: TCP 5137, UDP 5139, on all interfaces) through which
    anyone can set properties. So these directives are removed before JSBSim reads the file: if
    ``NAME.xml`` has any at its top level, the aircraft is loaded from a temporary copy of its
    directory (the other entries linked, not copied) whose ``NAME.xml`` lacks them; otherwise
    from ``aircraft_dir`` itself. JSBSim reads every file of the model while loading, so the
    copy is gone before the first step."""
    xml = aircraft_dir / model / f"{model}.xml"
    try:
        tree = ET.parse(xml)
    except (OSError, ET.ParseError) as exc:  # refused, not handed to JSBSim unchecked
        raise JSBSimError(f"cannot read aircraft file {xml}: {exc}") from None
    top = tree.getroot()
    found = [el for el in top if el.tag in IO_DIRECTIVES]
    forces = add_thrust_loss_forces(top) if _THRUST_LOSS.get() else 0
    if not found and not forces:
        yield aircraft_dir
        return
    for el in found:
        top.remove(el)
        attrs = " ".join(f'{k}="{v}"' for k, v in el.attrib.items())
        log.warning(
            "%s: ignored <%s %s> (the testbench writes and opens nothing but its own)",
            model,
            el.tag,
            attrs,
        )
    with tempfile.TemporaryDirectory(prefix="uavtrack-aircraft-") as tmp:
        copy = Path(tmp) / model
        copy.mkdir()
        for entry in (aircraft_dir / model).iterdir():
            if entry.name != xml.name:
                (copy / entry.name).symlink_to(entry.resolve())
        tree.write(copy / xml.name, encoding="utf-8", xml_declaration=True)
        yield Path(tmp)


_THRUST_LOSS: ContextVar[bool] = ContextVar("thrust_loss_forces", default=False)


@contextmanager
def thrust_loss_forces() -> Iterator[None]:
    """The models loaded inside carry the thrust-cancelling forces of a thrust_fraction."""
    token = _THRUST_LOSS.set(True)
    try:
        yield
    finally:
        _THRUST_LOSS.reset(token)


@contextmanager
def said_by_jsbsim() -> Iterator[list[str]]:
    """File descriptors 1 and 2 into a temporary file while JSBSim works (it writes a few
    complaints with C++ streams, past its logger: "No metrics element was found..." while
    loading, "Cannot modify angle 'alpha'..." while a trim searches): the lines are handed
    back (for an error message, or the log), and nothing reaches the console."""
    for stream in (sys.stdout, sys.stderr):
        if stream is not None:
            stream.flush()
    said: list[str] = []
    try:
        saved = [os.dup(1), os.dup(2)]
    except OSError:  # a closed descriptor: no console to keep clean, nothing to redirect
        yield said
        return
    with tempfile.TemporaryFile() as sink:
        try:
            os.dup2(sink.fileno(), 1)
            os.dup2(sink.fileno(), 2)
            yield said
        finally:
            for fd, copy in zip((1, 2), saved, strict=True):
                os.dup2(copy, fd)
                os.close(copy)
            sink.seek(0)
            text = sink.read(4096).decode("utf-8", "replace")
            said.extend(line.strip() for line in text.splitlines() if line.strip())


class _Heard(logging.Handler):
    messages: list[str]  # the warnings and errors logged while it is attached

    def emit(self, record: logging.LogRecord) -> None:
        if record.levelno >= logging.WARNING:
            self.messages.append(record.getMessage().strip())


def load_fdm(aircraft: str) -> jsbsim.FGFDMExec:
    """A JSBSim executive with ``aircraft`` loaded (its I/O directives removed); JSBSimError
    with a one-line reason when it cannot be loaded (``check_airframe`` first: JSBSim is
    handed only a well-formed aircraft file)."""
    jsbsim.set_logger(_logger)
    check_airframe(aircraft)
    model, models_dir, engine_dir, systems_dir = model_dirs(aircraft)
    root = Path(jsbsim.get_default_root_dir())
    fdm = jsbsim.FGFDMExec(str(root))
    said: list[str] = []
    heard = _Heard()  # what JSBSim's logger said meanwhile (its complaints come that way too)
    heard.messages = []
    log.addHandler(heard)
    try:
        with _without_io_directives(model, models_dir) as load_dir, said_by_jsbsim() as said:
            heard.messages.clear()  # not the notice of an ignored directive: JSBSim's own
            ok = fdm.load_model_with_paths(model, str(load_dir), str(engine_dir), str(systems_dir))
    except JSBSimError:
        raise
    except Exception as exc:  # JSBSim raises its own exception types
        why = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise JSBSimError(f"JSBSim could not load {aircraft!r}: {why}") from None
    finally:
        log.removeHandler(heard)
    if not ok:
        said = heard.messages + said
        why = f" ({said[0]})" if said else ""
        raise JSBSimError(f"JSBSim could not load {aircraft!r}{why}")
    for line in said:
        log.info("%s: %s", model, line)
    return fdm
