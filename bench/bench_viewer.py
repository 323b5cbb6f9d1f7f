"""Benchmarks of the visual interface (issue 22), called from bench/run_bench.py.

* ``view_html_build_s`` [s], ``view_html_mb`` [MB]: dvpp view of the demo run (300 s of
  boats/ultime32.yaml in scenarios/heave_dirac.yaml recorded at 20 Hz);
* ``play_realtime_margin`` [-]: the play session's integration wall time per simulated second
  while it serves one page (a websocket client reading every state message) for PLAY_WALL_S;
  the goal is <= 0.1 (10x margin on real time).
"""

import json
import socket
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BOAT = ROOT / "boats" / "ultime32.yaml"
SCENARIO = ROOT / "scenarios" / "heave_dirac.yaml"
PLAY_WALL_S = 10.0  # [s] of wall time served


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def play_margin(wall_s=PLAY_WALL_S):
    """Integration wall time per simulated second of a served play session [-]."""
    from websockets.sync.client import connect

    from dvpp.visual.play import make_server

    port = _free_port()
    with tempfile.TemporaryDirectory() as tmp:
        server, session = make_server(BOAT, None, port=port, record_dir=tmp, idle_exit_s=None)
        thread = threading.Thread(target=server.run, daemon=True)
        thread.start()
        while not server.started:
            time.sleep(0.05)
        try:
            with connect(f"ws://127.0.0.1:{port}/ws") as ws:
                t0 = time.monotonic()
                while time.monotonic() - t0 < wall_s:
                    json.loads(ws.recv(timeout=10))
            return session.engine.realtime_margin()
        finally:
            server.should_exit = True
            thread.join(timeout=10)


def page_ready_seconds(page_path):
    """Wall time [s] from navigation to the replay page's ``window.dvpp.ready`` in headless
    Debian chromium (None without chromium or playwright)."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    if not Path("/usr/bin/chromium").is_file():
        return None
    args = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync"]
    with tempfile.TemporaryDirectory() as profile, sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(profile, executable_path="/usr/bin/chromium",
                                                   args=args, headless=True)
        page = ctx.new_page()
        t0 = time.perf_counter()
        page.goto(Path(page_path).resolve().as_uri(), wait_until="commit", timeout=300_000)
        page.wait_for_function("window.dvpp && window.dvpp.ready", timeout=300_000)
        ready = time.perf_counter() - t0
        ctx.close()
    return ready


def viewer_figures():
    """{'view_html_build_s', 'view_html_mb', 'play_realtime_margin'} (module docstring) and
    ``view_page_ready_s``, the demo page's time to interactive in headless chromium [s]."""
    from dvpp.run import run_simulation, write_outputs
    from dvpp.visual.view import build_view

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "demo"
        _, result = run_simulation(BOAT, SCENARIO)
        write_outputs(result, out)
        t0 = time.perf_counter()
        page = build_view(out, out=Path(tmp) / "demo.html")
        build_s = time.perf_counter() - t0
        mb = page.stat().st_size / 1e6
        ready = page_ready_seconds(page)
    return {"view_html_build_s": build_s, "view_html_mb": mb, "view_page_ready_s": ready,
            "play_realtime_margin": play_margin()}


if __name__ == "__main__":
    print(json.dumps(viewer_figures(), indent=2))
