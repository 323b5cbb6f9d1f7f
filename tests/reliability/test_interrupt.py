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


def test_a_signal_inside_an_extensions_initialisation_is_still_the_interruption():
    """A signal during the import of a C extension comes out as the extension's own error
    (scipy's HiGHS wrapper: ImportError "initialization failed", caused by the Interrupted the
    handler raised; seen once in test_signals' start-up case): interruption_in finds it
    through causes and contexts, and finds nothing in an error no signal caused."""
    sigint = interrupt.Interrupted(signal.SIGINT)
    try:
        try:
            raise sigint
        except interrupt.Interrupted as cause:
            raise ImportError("initialization failed") from cause
    except ImportError as exc:
        assert interrupt.interruption_in(exc) is sigint
    try:
        try:
            raise sigint
        except interrupt.Interrupted:
            raise RuntimeError("while handling it")  # noqa: B904 (a context, not a cause)
    except RuntimeError as exc:
        assert interrupt.interruption_in(exc) is sigint
    assert interrupt.interruption_in(ImportError("no module named x")) is None
    assert interrupt.exit_if_caused_by_signal(ImportError("no module named x")) is None
    assert interrupt.interruption_in(sigint).exit_code == 130


def test_exit_before_any_result_removes_a_temporary_output_directory_left_registered(tmp_path):
    """A signal between the output set's mkdtemp and its ``with`` block leaves the temporary
    directory to exit_before_any_result (test_signals' fresh-target case left one once,
    under load): the process exits 143 with one line, and the directory is gone."""
    import subprocess
    import sys

    tmp = tmp_path / ".out.tmp-1-x"
    tmp.mkdir()
    code = ("import signal; from dvpp import interrupt; "
            f"interrupt.register_temp_dir({str(tmp)!r}); "
            "interrupt.exit_before_any_result(interrupt.Interrupted(signal.SIGTERM))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 143
    assert "Traceback" not in proc.stderr and "interrupted" in proc.stderr
    assert not tmp.exists()
