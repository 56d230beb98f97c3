"""``tracker.flight.signals``: SIGTERM and SIGHUP raise ``Terminated`` (a KeyboardInterrupt)
inside the block, once and only while armed, with the shell's exit status 128 + N; a handler
someone else installed is left alone, and the default comes back after the block."""

from __future__ import annotations

import signal

import pytest

from tracker.flight.signals import Terminated, describe, exit_code, interrupting


@pytest.mark.parametrize(("sig", "code"), [(signal.SIGTERM, 143), (signal.SIGHUP, 129)])
def test_a_signal_in_the_block_raises_once_with_its_name_and_exit_status(sig, code):
    before = signal.getsignal(sig)
    assert before == signal.SIG_DFL  # (else raising it below would not be ours to catch)
    with interrupting() as trap:
        assert signal.getsignal(sig) == trap.handler
        with pytest.raises(Terminated) as info:
            signal.raise_signal(sig)
        assert isinstance(info.value, KeyboardInterrupt)
        assert exit_code(info.value) == code and describe(info.value) == sig.name
        signal.raise_signal(sig)  # a second one while the flight finishes: recorded only
        assert trap.received == [sig.name, sig.name]
    assert signal.getsignal(sig) == before


def test_after_disarm_a_signal_is_recorded_and_does_not_interrupt():
    with interrupting() as trap:
        trap.disarm()
        signal.raise_signal(signal.SIGTERM)
        assert trap.received == ["SIGTERM"]


def test_a_handler_someone_else_installed_is_left_alone():
    got = []
    previous = signal.signal(signal.SIGTERM, lambda signum, frame: got.append(signum))
    try:
        with interrupting():
            signal.raise_signal(signal.SIGTERM)  # theirs: no Terminated
        assert got == [signal.SIGTERM]
    finally:
        signal.signal(signal.SIGTERM, previous)


def test_ctrl_c_is_130_as_before():
    assert exit_code(KeyboardInterrupt()) == 130 and describe(KeyboardInterrupt()) == "Ctrl-C"
