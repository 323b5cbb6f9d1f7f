"""Benchmarks of the visual interface (issue 22), called from bench/run_bench.py.

* ``view_html_build_s`` [s], ``view_html_mb`` [MB]: dvpp view of the demo run (300 s of
  boats/ultime32.yaml in scenarios/heave_dirac.yaml recorded at 20 Hz);
* ``view_page_ready_s`` [s]: that page's time to interactive in headless Debian chromium
  (software WebGL, --disable-gpu), median of PAGE_RUNS fresh browsers: the wall time from
  navigation until the page's own ``window.dvpp.ready`` is seen. The page sets it once the 3D
  view has drawn frame 0 and the browser has shown that frame (two animation frames after
  plotly's drawing resolved), with the slider, keys and play button wired: the boat is drawn
  and the slider moves it. The goal (issue 22) is <= 3 s. ``view_page_complete_s``: the same
  until ``window.dvpp.complete`` (the time-series panels drawn too, after ready);
  ``view_page_ready_runs_s`` / ``view_page_complete_runs_s`` the runs; ``view_page_plotly``
  the plotly.js bundle inlined (dvpp.viz.replay.plotly_bundle);
* ``play_realtime_margin`` [-]: the play session's integration wall time per simulated second
  while it serves one page (a websocket client reading every state message) for PLAY_WALL_S;
  the goal is <= 0.1 (10x margin on real time).
"""

import json
import socket
import statistics
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BOAT = ROOT / "boats" / "ultime32.yaml"
SCENARIO = ROOT / "scenarios" / "heave_dirac.yaml"
PLAY_WALL_S = 10.0  # [s] of wall time served
PAGE_RUNS = 5  # fresh browsers per page timing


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


def page_ready_seconds(page_path, runs=PAGE_RUNS):
    """([ready], [complete]) wall times [s] from navigation to the replay page's
    ``window.dvpp.ready`` and ``window.dvpp.complete`` (module docstring), one fresh headless
    Debian chromium (new profile) per run; None without chromium or playwright."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        return None
    if not Path("/usr/bin/chromium").is_file():
        return None
    args = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync"]
    ready, complete = [], []
    with sync_playwright() as p:
        for _ in range(runs):
            with tempfile.TemporaryDirectory() as profile:
                ctx = p.chromium.launch_persistent_context(
                    profile, executable_path="/usr/bin/chromium", args=args, headless=True)
                page = ctx.new_page()
                t0 = time.perf_counter()
                page.goto(Path(page_path).resolve().as_uri(), wait_until="commit",
                          timeout=300_000)
                page.wait_for_function("window.dvpp && window.dvpp.ready", timeout=300_000)
                ready.append(time.perf_counter() - t0)
                page.wait_for_function("window.dvpp.complete", timeout=300_000)
                complete.append(time.perf_counter() - t0)
                ctx.close()
    return ready, complete


def viewer_figures():
    """The figures of the module docstring."""
    from dvpp.run import run_simulation, write_outputs
    from dvpp.visual.view import build_view
    from dvpp.viz.replay import plotly_bundle

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "demo"
        _, result = run_simulation(BOAT, SCENARIO)
        write_outputs(result, out)
        t0 = time.perf_counter()
        page = build_view(out, out=Path(tmp) / "demo.html")
        build_s = time.perf_counter() - t0
        mb = page.stat().st_size / 1e6
        timed = page_ready_seconds(page)
    ready, complete = timed if timed else (None, None)
    med = statistics.median
    return {"view_html_build_s": build_s, "view_html_mb": mb,
            "view_page_ready_s": med(ready) if ready else None,
            "view_page_complete_s": med(complete) if complete else None,
            "view_page_ready_runs_s": ready, "view_page_complete_runs_s": complete,
            "view_page_plotly": plotly_bundle()[0],
            "play_realtime_margin": play_margin()}


if __name__ == "__main__":
    print(json.dumps(viewer_figures(), indent=2))
