"""Fixtures of the visual interface's tests (issue 22): short runs of ultime32 written as
result directories, the replay pages built from them, a headless Chromium (Debian's package,
driven by playwright; never a browser downloaded by the test tool) and a play server.

Screenshots go to tmp/artefacts/ at the repository root (not committed); with
DVPP_DOCS_FIGURES=1 the browser tests also write the documentation's screenshots into
docs/figures/.
"""

import shutil
import tempfile
import threading
import time
from pathlib import Path

import pytest

from viewer_helpers import (ARTEFACTS, BOAT, CHROMIUM, CHROMIUM_ARGS, free_port,  # noqa: F401
                            scenario_file, simulate_to)


@pytest.fixture(scope="session")
def short_run(tmp_path_factory):
    """12 s of the heave Dirac (at 5 s) from the flying trim: (result dir, scenario file)."""
    d = tmp_path_factory.mktemp("short_run")
    sc = scenario_file(d, "short_dirac", "12 s")
    return simulate_to(d, sc), sc


@pytest.fixture(scope="session")
def capsize_run(tmp_path_factory):
    """A 45 deg roll Dirac at 1 s: the run stops with a capsize event (result dir)."""
    d = tmp_path_factory.mktemp("capsize_run")
    sc = scenario_file(d, "capsize", "4 s",
                       [{"type": "dirac", "at": "1 s", "dof": "roll", "amount": "45 deg"}])
    return simulate_to(d, sc)


@pytest.fixture(scope="session")
def wave_run(tmp_path_factory):
    """8 s in a regular wave (1 m amplitude, 7 s, 2 s ramp): (result dir, scenario file)."""
    d = tmp_path_factory.mktemp("wave_run")
    sc = scenario_file(d, "regular_wave", "8 s", [],
                       {"kind": "regular", "amplitude": "0.6 m", "period": "7 s",
                        "direction": "-150 deg", "ramp": "2 s"})
    return simulate_to(d, sc), sc


@pytest.fixture(scope="session")
def artefacts():
    ARTEFACTS.mkdir(parents=True, exist_ok=True)
    return ARTEFACTS


@pytest.fixture(scope="session")
def browser_context():
    """A headless Debian chromium with a fresh profile (skips with a one-line reason when no
    browser or no playwright is installed: make test installs both)."""
    if not Path(CHROMIUM).is_file():
        pytest.skip(f"no browser: {CHROMIUM} is not installed (apt-get install chromium)")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[test]')")
    profile = tempfile.mkdtemp(prefix="dvpp-chromium-")
    with sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True,
            viewport={"width": 1400, "height": 860})
        yield ctx
        ctx.close()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="session")
def play_server(tmp_path_factory):
    """A play session of ultime32 (default scenario) served on 127.0.0.1 in a thread:
    (url, session, record_dir)."""
    from dvpp.visual.play import make_server

    record_dir = tmp_path_factory.mktemp("play_records")
    port = free_port()
    server, session = make_server(BOAT, None, host="127.0.0.1", port=port,
                                  record_dir=record_dir, idle_exit_s=None)
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    t0 = time.monotonic()
    while not server.started and time.monotonic() - t0 < 60:
        time.sleep(0.05)
    assert server.started, "the play server did not start within 60 s"
    yield f"http://127.0.0.1:{port}/", session, record_dir
    server.should_exit = True
    thread.join(timeout=10)
