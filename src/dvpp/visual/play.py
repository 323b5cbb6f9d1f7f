"""``dvpp play BOAT.yaml``: sail the boat by hand in the browser (starlette + uvicorn).

The simulation runs on this machine (dvpp.viz.play_engine, the loads of every run) in real
time or a multiple; every connected page receives the state about STATE_HZ times a second
over a websocket and sends commands (rudder, sheet, rake, heading hold, pause, reset, gust,
record). Commands are held by the server, so two pages steer the same boat and a reloaded page
finds it where it was.

Served on the loopback interface only unless ``allow_remote`` (there is no authentication).
The session stops on Ctrl-C (uvicorn's signal handling) and IDLE_EXIT_S after the last page
closed (a reload reconnects well within that). Recording writes a normal result directory
(dvpp.run.write_outputs) that ``dvpp view`` replays.

Why starlette + uvicorn + websockets: the page is one static HTML file plus one websocket, so
a small ASGI toolkit is all that is needed; its async loop runs the simulation and serves any
number of pages in one process with no callback framework between the numba core and the
page (Dash or Bokeh server would re-render through their own state machinery at every tick),
and the page reuses the replay's plotly view unchanged.
"""

import asyncio
import ipaddress
import json
import math
import socket
import time
from datetime import datetime, timezone
from pathlib import Path

from dvpp.config import check_scenario_against_boat, default_scenario, load_boat, load_scenario
from dvpp.config import ConfigError
from dvpp.run import source_files, write_outputs
from dvpp.simulation.model import build_model
from dvpp.viz.play_engine import RUDDER_MAX, PlayEngine, play_scenario
from dvpp.viz.replay import plotly_js, sea_components
from dvpp.viz.scene import boat_scene, scene_json

STATE_HZ = 20.0  # [1/s] simulation ticks and state messages per wall second
IDLE_EXIT_S = 5.0  # [s] the session ends this long after its last page closed
STATIC = Path(__file__).resolve().parent.parent / "viz" / "static"


class PlayError(ValueError):
    """A session that cannot start (one line, for the CLI)."""


def check_host(host, allow_remote=False):
    """Raise PlayError unless ``host`` is a loopback address (or ``allow_remote``)."""
    if allow_remote:
        return
    try:
        infos = {ai[4][0] for ai in socket.getaddrinfo(host, None)}
    except socket.gaierror as exc:
        raise PlayError(f"--host {host}: cannot be resolved ({exc})") from None
    bad = [a for a in infos if not ipaddress.ip_address(a.split("%")[0]).is_loopback]
    if bad:
        raise PlayError(f"--host {host}: {bad[0]} is not a loopback address; dvpp play has no "
                        f"authentication, so it binds to the loopback interface only unless "
                        f"--allow-remote is given")


class Session:
    """The engine, the commands shared by every page, and the connected pages."""

    def __init__(self, built, record_dir, speed=1.0):
        self.built = built
        self.engine = PlayEngine(speed=speed)
        self.engine.start(built)
        self.record_dir = Path(record_dir)
        self.commands = {"rudder": 0.0, "rake": 0.0, "heading_hold": False, "gust": 0}
        self.commands["flat"] = self.trim_flat()
        self.paused = False
        self.clients = set()
        self.ever_connected = False
        self.last_client_left = time.monotonic()
        self.messages = []  # (text) notices for the pages (recordings written, errors)
        scen = built.scenario
        self.meta = {
            "type": "hello", "boat": built.boat.name, "scenario": scen.name,
            "scene": scene_json(boat_scene(built.boat, built.sail_names)),
            "sea": sea_components(scen, built.boat.environment.gravity),
            "controls": list(built.control_names), "elements": list(built.element_names),
            "element_kinds": list(built.element_kinds), "tack_sign": built.tack_sign,
            "psi_ref": float(self.engine.x[5]), "dt": self.engine.dt,
            "limits": {"rudder_max_deg": math.degrees(RUDDER_MAX)},
        }

    def trim_flat(self):
        """The trimmed flat of the sails [-] (1 when the boat has no flat control)."""
        flats = [self.engine.base[i] for i in self.engine.i_flat]
        return float(flats[0]) if flats else 1.0

    def command(self, msg):
        """Apply one page message (a dict; angles in degrees from the page)."""
        kind = msg.get("cmd")
        if kind == "set":
            if "rudder_deg" in msg:
                self.commands["rudder"] = math.radians(float(msg["rudder_deg"]))
            if "rake_deg" in msg:
                self.commands["rake"] = math.radians(float(msg["rake_deg"]))
            if "flat" in msg:
                self.commands["flat"] = min(max(float(msg["flat"]), 0.0), 1.0)
            if "heading_hold" in msg:
                self.commands["heading_hold"] = bool(msg["heading_hold"])
                self.commands.pop("heading_target", None)
            if "heading_target_deg" in msg:
                self.commands["heading_target"] = math.radians(float(msg["heading_target_deg"]))
        elif kind == "pause":
            self.paused = bool(msg.get("on", not self.paused))
        elif kind == "reset":
            self.engine.reset()
            self.commands.update(rudder=0.0, rake=0.0, heading_hold=False,
                                 flat=self.trim_flat())
            self.commands.pop("heading_target", None)
        elif kind == "gust":
            self.commands["gust"] += 1
        elif kind == "speed":
            self.engine.speed = min(max(float(msg["value"]), 0.1), 20.0)
        elif kind == "record":
            if self.engine.recording is None:
                self.engine.start_recording()
            else:
                return self.write_recording()
        return None

    def write_recording(self):
        """Write the recording as a result directory under record_dir; its path."""
        result = self.engine.stop_recording()
        if result is None or len(result.dataset["time"]) < 2:
            self.messages.append("recording too short: nothing written")
            return None
        result.dataset.attrs.update(source_files(self.built.boat, self.built.scenario))
        stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
        out = self.record_dir / f"play-{stamp}"
        k = 1
        while out.exists():
            k += 1
            out = self.record_dir / f"play-{stamp}-{k}"
        self.record_dir.mkdir(parents=True, exist_ok=True)
        write_outputs(result, out, extra={"recorded_by": "dvpp play"})
        self.messages.append(f"recorded {out}")
        return out

    def state_message(self):
        st = self.engine.state()
        st.update(type="state", paused=self.paused,
                  commands={k: v for k, v in self.commands.items()},
                  clients=len(self.clients), messages=list(self.messages))
        return st


def make_app(session, on_idle=None, idle_exit_s=IDLE_EXIT_S):
    """The starlette app of a session: / (the page), /plotly.js, /ws (the websocket)."""
    from starlette.applications import Starlette
    from starlette.responses import HTMLResponse, Response
    from starlette.routing import Route, WebSocketRoute
    from starlette.websockets import WebSocketDisconnect

    page = ((STATIC / "play.html").read_text()
            .replace("{{VIEWER_JS}}", (STATIC / "viewer3d.js").read_text())
            .replace("{{PLAY_JS}}", (STATIC / "play.js").read_text()))
    pjs = plotly_js()

    async def index(request):
        return HTMLResponse(page)

    async def plotly(request):
        return Response(pjs, media_type="application/javascript",
                        headers={"Cache-Control": "max-age=3600"})

    async def ws(websocket):
        await websocket.accept()
        session.clients.add(websocket)
        session.ever_connected = True
        try:
            await websocket.send_text(json.dumps(session.meta))
            while True:
                msg = json.loads(await websocket.receive_text())
                try:
                    path = session.command(msg)
                except Exception as exc:  # noqa: BLE001 - a bad command must not end the session
                    session.messages.append(f"{msg.get('cmd')}: {exc}")
                    path = None
                if path is not None:
                    await websocket.send_text(json.dumps({"type": "recorded",
                                                          "path": str(path)}))
        except WebSocketDisconnect:
            pass
        finally:
            session.clients.discard(websocket)
            if not session.clients:
                session.last_client_left = time.monotonic()

    async def ticker():
        last = time.perf_counter()
        while True:
            await asyncio.sleep(1.0 / STATE_HZ)
            now = time.perf_counter()
            wall_dt, last = now - last, now
            if session.clients:
                if not session.paused:
                    session.engine.step(session.commands, wall_dt)
                text = json.dumps(session.state_message())
                session.messages.clear()
                for c in list(session.clients):
                    try:
                        await c.send_text(text)
                    except Exception:  # noqa: BLE001 - a page closing mid-send
                        session.clients.discard(c)
            elif (session.ever_connected and on_idle is not None
                  and time.monotonic() - session.last_client_left > idle_exit_s):
                on_idle()
                return

    from contextlib import asynccontextmanager

    @asynccontextmanager
    async def lifespan(app):
        task = asyncio.create_task(ticker())
        try:
            yield
        finally:
            task.cancel()
            if session.engine.recording is not None:
                session.write_recording()  # a recording in progress is kept on exit

    return Starlette(routes=[Route("/", index), Route("/plotly.js", plotly),
                             WebSocketRoute("/ws", ws)], lifespan=lifespan)


def load_session(boat_path, scenario_path=None, record_dir="play-records", speed=1.0):
    """A Session of a boat file (and scenario file, default the default scenario), trimmed."""
    boat = load_boat(boat_path)
    scenario = load_scenario(scenario_path) if scenario_path else default_scenario()
    lines = check_scenario_against_boat(boat, scenario)
    if lines:
        raise ConfigError(lines)
    return Session(build_model(boat, play_scenario(scenario)), record_dir, speed)


def make_server(boat_path, scenario_path=None, host="127.0.0.1", port=8050,
                allow_remote=False, speed=1.0, record_dir="play-records", idle_exit_s=IDLE_EXIT_S):
    """(uvicorn.Server, Session) of a play session, not started (``server.run()`` serves
    until Ctrl-C, ``server.should_exit = True`` or ``idle_exit_s`` [s] after the last page
    closed; None: never).
    PlayError for a non-loopback ``host`` without ``allow_remote``."""
    import uvicorn

    check_host(host, allow_remote)
    session = load_session(boat_path, scenario_path, record_dir, speed)
    holder = {}

    def on_idle():
        holder["server"].should_exit = True

    app = make_app(session, on_idle=on_idle if idle_exit_s is not None else None,
                   idle_exit_s=idle_exit_s)
    config = uvicorn.Config(app, host=host, port=port,
                            log_level="warning", ws="websockets-sansio", lifespan="on")
    server = holder["server"] = uvicorn.Server(config)
    return server, session


def serve(boat_path, scenario_path=None, host="127.0.0.1", port=8050, allow_remote=False,
          speed=1.0, record_dir="play-records", open_page=False):
    """Run a play session until Ctrl-C or IDLE_EXIT_S after its last page closed; the
    Session (its recordings are in ``record_dir``)."""
    server, session = make_server(boat_path, scenario_path, host, port, allow_remote, speed,
                                  record_dir)
    url = f"http://{host}:{port}/"
    print(f"dvpp play: {session.meta['boat']} at {url} (Ctrl-C to stop)", flush=True)
    if open_page:
        import threading
        import webbrowser

        def announce():
            while not server.started and not server.should_exit:
                time.sleep(0.05)
            if server.started:
                webbrowser.open(url)
        threading.Thread(target=announce, daemon=True).start()
    server.run()
    print("dvpp play: stopped", flush=True)
    return session
