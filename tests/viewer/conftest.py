"""Fixtures of the visual interface's tests (issue 22): short runs of ultime32 written as
result directories, the replay pages built from them, a headless Chromium (Debian's package,
driven by playwright; never a browser downloaded by the test tool) and a play server.

Screenshots go to tmp/artefacts/ at the repository root (not committed); with
DVPP_DOCS_FIGURES=1 the browser tests also write the documentation's screenshots into
docs/figures/.
"""

import os
import shutil
import socket
import tempfile
import threading
import time
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
ARTEFACTS = REPO / "tmp" / "artefacts"
DOCS_FIGURES = REPO / "docs" / "figures"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]


def scenario_file(directory, name, duration, perturbations=None, waves=None, locked=("yaw",)):
    """A copy of scenarios/heave_dirac.yaml with another duration, perturbations, sea."""
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text())
    data["name"] = name
    data["simulation"]["duration"] = duration
    data["dofs"] = {"locked": list(locked)}
    if perturbations is not None:
        data["perturbations"] = perturbations
    if waves is not None:
        data["waves"] = waves
    path = Path(directory) / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def simulate_to(directory, scenario):
    """Run BOAT in ``scenario`` as dvpp simulate does; the result directory."""
    from dvpp.run import run_simulation, write_outputs

    out = Path(directory) / "result"
    _, result = run_simulation(BOAT, scenario)
    write_outputs(result, out)
    return out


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


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def artefacts():
    ARTEFACTS.mkdir(parents=True, exist_ok=True)
    return ARTEFACTS


def docs_figure(page, name):
    """Save a documentation screenshot when DVPP_DOCS_FIGURES=1 (docs/viewer.md)."""
    if os.environ.get("DVPP_DOCS_FIGURES") == "1":
        DOCS_FIGURES.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(DOCS_FIGURES / name))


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


class PageLog:
    """Console errors and page errors of a playwright page."""

    IGNORED = ("GL Driver Message", "GPU stall", "WebGL-", "willReadFrequently")

    def __init__(self, page):
        self.errors = []
        page.on("console", self._console)
        page.on("pageerror", lambda exc: self.errors.append(f"pageerror: {exc}"))

    def _console(self, msg):
        if msg.type == "error" and not any(s in msg.text for s in self.IGNORED):
            self.errors.append(f"console.error: {msg.text}")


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
