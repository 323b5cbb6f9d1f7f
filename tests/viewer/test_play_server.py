"""``dvpp play``: loopback-only binding, the engine, two pages and a reload, clean exits.

The websocket clients here are the websockets package's own (a page's protocol: a 'hello'
then 'state' messages; commands as JSON)."""

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner
from websockets.sync.client import connect

from dvpp.cli import app
from dvpp.visual.play import PlayError, check_host
from dvpp.visual.view import build_view
from viewer_helpers import BOAT, free_port

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.20", "::", "8.8.8.8"])
def test_non_loopback_addresses_are_refused(host):
    with pytest.raises(PlayError, match="not a loopback address"):
        check_host(host)
    check_host(host, allow_remote=True)  # told explicitly


@pytest.mark.parametrize("host", ["127.0.0.1", "localhost", "::1", "127.0.0.2"])
def test_loopback_addresses_are_accepted(host):
    check_host(host)


def test_cli_refuses_a_public_bind_before_doing_anything():
    """One line naming --allow-remote, exit code 2, no trim computed (immediate)."""
    t0 = time.perf_counter()
    res = CliRunner().invoke(app, ["play", str(BOAT), "--host", "0.0.0.0"])
    assert res.exit_code == 2
    assert "--allow-remote" in res.output and len(res.output.strip().splitlines()) == 1
    assert time.perf_counter() - t0 < 5.0


def _messages(ws, kind, n=1, timeout=30.0):
    """The next ``n`` messages of type ``kind`` (others skipped)."""
    out, t0 = [], time.monotonic()
    while len(out) < n:
        assert time.monotonic() - t0 < timeout, f"no {kind} message within {timeout} s"
        m = json.loads(ws.recv(timeout=timeout))
        if m["type"] == kind:
            out.append(m)
    return out


def test_two_pages_share_the_boat_and_a_reload_finds_it(play_server):
    """Two pages receive the same session (the second page's rudder command shows in the
    first page's state); a page that closes and reconnects (a reload) finds the simulation
    where it was, time still increasing, not reset."""
    url, session, _ = play_server
    ws_url = url.replace("http", "ws") + "ws"
    with connect(ws_url) as a, connect(ws_url) as b:
        hello = _messages(a, "hello")[0]
        assert hello["boat"] == "ultime32" and hello["scene"]["hulls"]
        _messages(b, "hello")
        b.send(json.dumps({"cmd": "set", "rudder_deg": 3.0}))
        t_a = None
        for m in _messages(a, "state", 40):
            if abs(m["commands"]["rudder"] - math.radians(3.0)) < 1e-12:
                t_a = m["t"]
                assert m["clients"] >= 2  # (pages of other tests may be open)
                break
        assert t_a is not None, "page a never saw page b's command"
        b.send(json.dumps({"cmd": "set", "rudder_deg": 0.0}))
    with connect(ws_url) as c:  # the reload
        _messages(c, "hello")
        st = _messages(c, "state", 3)
        assert st[-1]["t"] > t_a and st[-1]["status"] == "running"
        assert st[-1]["t"] > st[0]["t"]


def test_record_writes_a_result_that_dvpp_view_opens(play_server, tmp_path):
    """Record for about 1.5 s of wall time: a result directory (timeseries.nc, summary.json
    with the boat file) whose replay page builds."""
    url, session, record_dir = play_server
    ws_url = url.replace("http", "ws") + "ws"
    with connect(ws_url) as ws:
        _messages(ws, "hello")
        ws.send(json.dumps({"cmd": "record"}))
        first = next(m for m in _messages(ws, "state", 10) if m["recording"])
        time.sleep(1.5)
        ws.send(json.dumps({"cmd": "record"}))
        path = Path(_messages(ws, "recorded")[0]["path"])
    assert path.parent == Path(record_dir)
    summary = json.loads((path / "summary.json").read_text())
    assert summary["boat_file"] == str(BOAT.resolve())
    assert summary["recorded_by"] == "dvpp play"
    assert summary["simulated_time_s"] > first["t"]
    page = build_view(path, out=tmp_path / "rec.html")
    assert page.stat().st_size > 1e6


def test_engine_steers_and_holds_a_heading():
    """The engine of a session: a positive rudder turns the boat to port (psi increases
    against the zero-rudder run); the heading hold brings psi back towards its target; the
    simulation runs faster than real time (wall/sim < 1)."""
    from dvpp.visual.play import load_session

    session = load_session(BOAT, None, "unused")
    eng = session.engine
    base = {"flat": session.commands["flat"], "rake": 0.0, "gust": 0}
    psi = {}
    assert session.commands["flat"] == eng.base[eng.i_flat[0]]  # the trim's sheet
    for rudder in (0.0, math.radians(5.0)):
        eng.reset()
        for _ in range(12):
            eng.step(dict(base, rudder=rudder, heading_hold=False), 0.25)
        psi[rudder] = eng.state()["pose"][5]
    assert psi[math.radians(5.0)] > psi[0.0] + math.radians(3.0)
    eng.reset()
    target = eng.state()["pose"][5]
    for _ in range(80):  # 20 s
        eng.step(dict(base, rudder=0.0, heading_hold=True, heading_target=target), 0.25)
    held = eng.state()["pose"][5]
    assert abs(held - target) < abs(psi[0.0] - target)
    assert eng.state()["status"] == "running"
    assert 0.0 < eng.realtime_margin() < 1.0


def _start_play(tmp_path, port):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "dvpp", "play", str(BOAT), "--port",
                             str(port), "--record-dir", str(tmp_path / "rec")],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            cwd=tmp_path, env=env)
    line = proc.stdout.readline()
    assert "dvpp play:" in line, line
    return proc


def _wait_listening(port, timeout=60.0):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            with connect(f"ws://127.0.0.1:{port}/ws", open_timeout=2) as ws:
                return json.loads(ws.recv(timeout=10))
        except OSError:
            time.sleep(0.2)
    raise AssertionError("the play server did not listen")


@pytest.mark.slow
def test_ctrl_c_stops_the_session_cleanly(tmp_path):
    """SIGINT (Ctrl-C) ends dvpp play within 10 s with 'stopped' or the interrupt's one line,
    never a traceback."""
    port = free_port()
    proc = _start_play(tmp_path, port)
    try:
        assert _wait_listening(port)["type"] == "hello"
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert "Traceback" not in out
    assert proc.returncode in (0, 130), out


@pytest.mark.slow
def test_session_ends_when_its_last_page_closes(tmp_path):
    """After the last page closes the session stops by itself (IDLE_EXIT_S), exit code 0."""
    from dvpp.visual.play import IDLE_EXIT_S

    port = free_port()
    proc = _start_play(tmp_path, port)
    try:
        _wait_listening(port)  # a page opens (hello) and closes
        out, _ = proc.communicate(timeout=IDLE_EXIT_S + 15)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, out
    assert "stopped" in out and "Traceback" not in out
