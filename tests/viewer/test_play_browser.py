"""``dvpp play`` in a real browser (headless Debian chromium driven by playwright): keys steer
the boat, the gauges update, the record button writes a result that dvpp view opens, and a
reload or a second page joins the same session. The page exposes ``window.dvpp``
(src/dvpp/viz/static/play.js): ``ready``, ``state`` (the last state message, SI), ``states``,
``draws``, ``recorded``."""

import json
import math
from pathlib import Path

import pytest

from dvpp.visual.view import build_view
from viewer_helpers import PageLog, docs_figure

pytestmark = pytest.mark.slow
TIMEOUT_MS = 180_000


def _open(ctx, url):
    page = ctx.new_page()
    log = PageLog(page)
    page.goto(url, timeout=TIMEOUT_MS)
    page.wait_for_function("window.dvpp && window.dvpp.ready && window.dvpp.states > 3 "
                           "&& window.dvpp.draws > 0", timeout=TIMEOUT_MS)
    return page, log


def _state(page):
    return page.evaluate("window.dvpp.state")


def test_keys_steer_gauges_update_and_record_opens(play_server, browser_context, artefacts,
                                                   tmp_path):
    """Left arrow x5: the rudder command is +5 deg, the rudders' control follows and the
    heading turns to port (psi grows against its value at the key press); the time and speed
    gauges show the state; R starts and stops a recording whose result dvpp view replays in
    the browser without errors."""
    url, session, _ = play_server
    page, log = _open(browser_context, url)
    page.wait_for_function("window.dvpp.state.t > 4.0", timeout=TIMEOUT_MS)
    t_before = _state(page)["t"]
    page.evaluate("window.dvpp.send({cmd: 'reset'})")  # back to the trim, t = 0
    page.wait_for_function(f"window.dvpp.state.t < {t_before} - 2.0", timeout=TIMEOUT_MS)
    t_gauge = page.text_content("#g_time")
    page.wait_for_timeout(600)
    assert page.text_content("#g_time") != t_gauge  # the gauges update
    shown, speed, heel = page.evaluate("""() => [document.getElementById('g_speed').textContent,
        window.dvpp.state.boat_speed, window.dvpp.state.heel]""")  # one message's gauges
    assert float(shown) == pytest.approx(speed * 3600 / 1852, abs=0.006)
    assert heel is not None
    page.focus("body")
    page.evaluate("window.dvpp.send({cmd: 'reset'})")  # at the trim: no yaw rate
    page.keyboard.press(" ")  # pause: the keys are applied while the boat waits
    page.wait_for_function("window.dvpp.state.paused", timeout=TIMEOUT_MS)
    for k in range(1, 6):  # one degree per press, seen by the session before the next
        page.keyboard.press("ArrowLeft")
        page.wait_for_function(f"Math.abs(window.dvpp.state.commands.rudder - {k} * Math.PI "
                               f"/ 180) < 1e-9", timeout=TIMEOUT_MS)
    st0 = _state(page)
    assert st0["t"] < 5.0
    page.keyboard.press(" ")
    page.wait_for_function(f"window.dvpp.state.t > {st0['t'] + 3.0}", timeout=TIMEOUT_MS)
    st1 = _state(page)
    i_rud = page.evaluate("window.dvpp.meta.controls").index("rudder_central.rudder_angle")
    base = session.engine.base[i_rud]  # the trim's rudder angle
    assert st1["controls"][i_rud] == pytest.approx(base + math.radians(5.0), abs=1e-9)
    # from the trim, +5 deg of rudder turns the boat to port: psi grows by about 10 deg in the
    # next 3 s (the yaw rate itself swings back within them: the yaw-sway mode of the trim,
    # docs/control.md; the zero-rudder run is compared in tests/viewer/test_play_server.py)
    assert st1["pose"][5] > st0["pose"][5] + math.radians(2.0)
    page.screenshot(path=str(artefacts / "play.png"))
    docs_figure(page, "viewer_play.png")
    page.keyboard.press("r")
    page.wait_for_function("window.dvpp.state.recording", timeout=TIMEOUT_MS)
    t_rec = _state(page)["t"]
    page.wait_for_function(f"window.dvpp.state.t > {t_rec + 2.0}", timeout=TIMEOUT_MS)
    page.keyboard.press("r")
    page.wait_for_function("window.dvpp.recorded.length === 1", timeout=TIMEOUT_MS)
    rec = Path(page.evaluate("window.dvpp.recorded[0]"))
    summary = json.loads((rec / "summary.json").read_text())
    assert summary["simulated_time_s"] >= t_rec + 2.0
    assert log.errors == []
    replay = build_view(rec, out=tmp_path / "recorded.html")
    rp = browser_context.new_page()
    rlog = PageLog(rp)
    rp.goto(replay.resolve().as_uri(), wait_until="commit", timeout=TIMEOUT_MS)
    rp.wait_for_function("window.dvpp && window.dvpp.ready", timeout=TIMEOUT_MS)
    assert rp.evaluate("window.dvpp.n") >= 40  # >= 2 s at 20 frames per second
    assert rlog.errors == []
    rp.close()
    for k in range(4, -1, -1):
        page.keyboard.press("ArrowRight")
        page.wait_for_function(f"Math.abs(window.dvpp.state.commands.rudder - {k} * Math.PI "
                               f"/ 180) < 1e-9", timeout=TIMEOUT_MS)
    page.close()


def test_reload_and_a_second_page_join_the_session(play_server, browser_context, artefacts):
    """A reloaded page finds the session running where it was (time not reset); a second
    page sees the first page's heading-hold toggle; both draw."""
    url, _, _ = play_server
    page, log = _open(browser_context, url)
    t0 = _state(page)["t"]
    page.reload()
    page.wait_for_function("window.dvpp && window.dvpp.ready && window.dvpp.states > 3",
                           timeout=TIMEOUT_MS)
    assert _state(page)["t"] >= t0
    other, log2 = _open(browser_context, url)
    page.focus("body")
    page.keyboard.press("h")
    other.wait_for_function("window.dvpp.state.commands.heading_hold === true",
                            timeout=TIMEOUT_MS)
    other.wait_for_function("document.getElementById('hold').checked", timeout=TIMEOUT_MS)
    assert other.evaluate("window.dvpp.state.clients") >= 2
    page.keyboard.press("h")
    other.wait_for_function("window.dvpp.state.commands.heading_hold === false",
                            timeout=TIMEOUT_MS)
    other.screenshot(path=str(artefacts / "play_second_page.png"))
    assert log.errors == [] and log2.errors == []
    other.close()
    page.close()
