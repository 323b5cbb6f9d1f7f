"""SIGINT / SIGTERM handling of the command line: stop cleanly, never a traceback or a hang.

The numba integrator cannot see Python signals, so the simulation integrates in short chunks
and asks :func:`stop_requested` between them. The handler installed here has three modes:

``raise`` (start-up: imports, loading, trimming, JIT compilation)
    the first signal raises :class:`Interrupted` (a BaseException, like KeyboardInterrupt),
    which the CLI turns into one line and exit code 128 + signal number; nothing has been
    computed that could be kept.
``flag`` (integration and output writing)
    the first signal only records itself (:func:`stop_requested` becomes true); the driver stops
    at the end of the current chunk and the outputs of the states computed so far are written.
    Nothing is raised inside a file writer, so the netCDF library's locks are never left held
    (the deadlock of an exception raised during ``to_netcdf``).
any mode, second signal
    exits at once (``os._exit(128 + signum)``) after deleting the temporary output directories
    registered with :func:`register_temp_dir`; the target directory keeps its previous complete
    set (outputs are only moved into place when complete, dvpp.simulation.output_set).

Only the CLI installs the handler (:func:`install`); library calls leave the process's signal
handling alone. Standard library only.
"""

import os
import shutil
import signal
import sys
import threading

EXIT_CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}
NAMES = {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}

_state = {"mode": "raise", "signum": None, "installed": False, "on_flag": None}
_temp_dirs = []


class Interrupted(BaseException):
    """Raised by the handler in ``raise`` mode; ``signum`` is the signal received."""

    def __init__(self, signum):
        self.signum = signum
        super().__init__(NAMES.get(signum, str(signum)))

    @property
    def exit_code(self):
        """130 for SIGINT, 143 for SIGTERM (128 + signal number)."""
        return exit_code(self.signum)


def exit_code(signum):
    """Shell convention: 128 + signal number."""
    return EXIT_CODES.get(signum, 128 + int(signum))


def signal_name(signum):
    return NAMES.get(signum, f"signal {int(signum)}")


def _remove_temp_dirs():
    for path in list(_temp_dirs):
        shutil.rmtree(path, ignore_errors=True)


def _hard_exit(signum):
    _remove_temp_dirs()
    try:
        sys.stderr.write(f"{signal_name(signum)} again: stopped at once; temporary outputs "
                         f"removed, the output directory is unchanged\n")
        sys.stderr.flush()
    except Exception:  # noqa: BLE001 (stderr may be closed; exiting anyway)
        pass
    os._exit(exit_code(signum))


def _handler(signum, frame):
    if _state["signum"] is not None:
        _hard_exit(signum)
    _state["signum"] = signum
    if _state["mode"] == "raise":
        raise Interrupted(signum)
    callback = _state["on_flag"]
    if callback is not None:
        try:
            callback(signum)
        except Exception:  # noqa: BLE001 (a message must never break the stop)
            pass


def exit_before_any_result(exc):
    """End the process after :class:`Interrupted` reached the command line (``raise`` mode):
    one line on stderr and exit code 128 + signal number.

    ``os._exit`` after flushing, not ``sys.exit``: nothing is left to save (the output set's
    temporary directory was removed as the exception went up), and the interpreter's own
    shutdown, seconds with numba, xarray and dask loaded, begins by restoring the default
    signal handlers, so that a second signal during it killed the process by that signal
    instead of exiting at once with the documented code.

    A temporary output directory still registered is removed first: a signal that lands
    after the output set created it but before its ``with`` block was entered (in its
    constructor, or at the start of ``__enter__``) never reaches the set's own cleanup."""
    _remove_temp_dirs()
    try:
        sys.stderr.write(f"{exc}: interrupted before any result was computed; nothing was "
                         f"written\n")
        sys.stderr.flush()
        sys.stdout.flush()
    except Exception:  # noqa: BLE001 (stderr may be closed; exiting anyway)
        pass
    os._exit(exc.exit_code)


def interruption_in(exc):
    """The :class:`Interrupted` behind the error ``exc``: ``exc`` itself or one in its chain of
    causes and contexts, else None. A signal that arrives while a C extension initialises
    (scipy's HiGHS wrapper, during the imports of start-up) comes out as that module's own
    ``ImportError: initialization failed``, caused by the Interrupted the handler raised."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, Interrupted):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ if exc.__cause__ is not None else exc.__context__
    return None


def exit_if_caused_by_signal(exc):
    """:func:`exit_before_any_result` if a signal is behind the error ``exc``
    (:func:`interruption_in`); else return, for the caller to raise ``exc``."""
    interrupted = interruption_in(exc)
    if interrupted is not None:
        exit_before_any_result(interrupted)


_previous = {}


def install():
    """Install the handler for SIGINT and SIGTERM in ``raise`` mode (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        return
    _state.update(mode="raise", signum=None, installed=True, on_flag=None)
    for sig in EXIT_CODES:
        previous = signal.signal(sig, _handler)
        _previous.setdefault(sig, previous)


def uninstall():
    """Restore the handlers found by :func:`install` and forget any signal received."""
    for sig, previous in list(_previous.items()):
        signal.signal(sig, previous)
    _previous.clear()
    _state.update(mode="raise", signum=None, installed=False, on_flag=None)


def installed():
    return _state["installed"]


def set_mode(mode, on_flag=None):
    """``'raise'`` or ``'flag'``; ``on_flag(signum)`` is called when a signal is flagged.

    Switching to ``raise`` with a signal already flagged raises :class:`Interrupted` at once.
    """
    if mode not in ("raise", "flag"):
        raise ValueError(f"mode must be 'raise' or 'flag', got {mode!r}")
    _state["mode"] = mode
    _state["on_flag"] = on_flag
    if mode == "raise" and _state["signum"] is not None:
        raise Interrupted(_state["signum"])


def stop_requested():
    """True once a signal was received (the driver stops at the end of its chunk)."""
    return _state["signum"] is not None


def received():
    """The signal received, or None."""
    return _state["signum"]


def register_temp_dir(path):
    """Delete ``path`` on a hard (second-signal) exit."""
    _temp_dirs.append(str(path))


def unregister_temp_dir(path):
    try:
        _temp_dirs.remove(str(path))
    except ValueError:
        pass
