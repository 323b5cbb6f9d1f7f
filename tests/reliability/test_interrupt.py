"""dvpp.interrupt in-process: the handler's modes (docs/cli.md, "SIGINT (Ctrl-C) and SIGTERM").

The process sends SIGTERM to itself; the handlers found before are restored after each test.
The second-signal hard exit (os._exit) is tested in a subprocess (test_signals.py)."""

import os
import signal

import pytest

from dvpp import interrupt


@pytest.fixture
def handler():
    interrupt.install()
    yield
    interrupt.uninstall()


def _send(sig=signal.SIGTERM):
    os.kill(os.getpid(), sig)  # the Python handler runs before the next bytecode returns


def test_raise_mode_raises_interrupted_with_the_exit_code(handler):
    with pytest.raises(interrupt.Interrupted) as info:
        _send()
        for _ in range(1000):  # let the interpreter run the handler
            pass
    assert info.value.signum == signal.SIGTERM and info.value.exit_code == 143
    assert interrupt.stop_requested() and interrupt.received() == signal.SIGTERM


def test_flag_mode_only_records_and_calls_back(handler):
    seen = []
    interrupt.set_mode("flag", seen.append)
    assert not interrupt.stop_requested()
    _send(signal.SIGINT)
    for _ in range(1000):
        pass
    assert interrupt.stop_requested() and seen == [signal.SIGINT]
    assert interrupt.exit_code(interrupt.received()) == 130
    with pytest.raises(interrupt.Interrupted):  # back to raise mode with a signal pending
        interrupt.set_mode("raise")


def test_uninstall_restores_the_previous_handlers():
    before = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    interrupt.install()
    assert interrupt.installed()
    interrupt.uninstall()
    assert {s: signal.getsignal(s) for s in before} == before
    assert not interrupt.installed() and not interrupt.stop_requested()
