"""The replay page in a real browser (headless Debian chromium driven by playwright).

The page exposes ``window.dvpp`` (src/dvpp/viz/static/replay.js): ``ready`` (the 3D view
drawn at frame 0 and shown, the slider wired), ``complete`` (the time-series panels drawn
too), ``frame``, ``setFrame(i)``, ``pose()`` (the frame's state, the drawn first vertex of
every appendage and hull and each appendage's colour intensity there, read back from the
plotly traces: one mesh3d per kind of element) and ``seaAt(X, Y)``. The expected drawing is
computed here from the netCDF and dvpp.viz.scene with dvpp.core.frames.rotation_matrix.
"""

import json
import math
import time

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.core.frames import rotation_matrix
from dvpp.visual.view import build_view
from dvpp.viz.replay import read_result
from dvpp.viz.scene import boat_scene, place_appendage

from viewer_helpers import BOAT, PageLog, docs_figure

pytestmark = pytest.mark.slow
READY_TIMEOUT_MS = 180_000  # a loaded 2-core machine with software WebGL


def _open(ctx, path, until="complete"):
    """(page, console log, seconds from navigation to ``window.dvpp[until]``)."""
    page = ctx.new_page()
    log = PageLog(page)
    t0 = time.perf_counter()
    page.goto(path.resolve().as_uri(), wait_until="commit", timeout=READY_TIMEOUT_MS)
    page.wait_for_function(f"window.dvpp && window.dvpp.{until}", timeout=READY_TIMEOUT_MS)
    return page, log, time.perf_counter() - t0


def _cursor_time(page):
    return page.evaluate("document.getElementById('series').layout.shapes[0].x0")


def _expected_drawing(ds, k, scene, psi_ref):
    """Display-frame position of the first vertex of each appendage and hull at row k."""
    x = {v: float(ds[v].values[k]) for v in ("x0", "y0", "z0", "phi", "theta", "psi")}
    m = rotation_matrix(x["phi"], x["theta"], x["psi"] - psi_ref)
    ctrl = dict(zip([str(c) for c in ds["control"].values], ds["control_value"].values[k]))
    apps = []
    for geo in scene["appendages"]:
        r_b = place_appendage(geo, [geo["verts"][0]], rudder=ctrl.get(f"{geo['name']}.rudder_angle", 0.0),
                              rake=ctrl.get(f"{geo['name']}.rake", 0.0),
                              extension=ctrl.get(f"{geo['name']}.extension", 1.0))[0]
        apps.append(m @ r_b + [0.0, 0.0, x["z0"]])
    hulls = [m @ h["verts"][0] + [0.0, 0.0, x["z0"]] for h in scene["hulls"]]
    return x, np.array(apps), np.array(hulls)


def _check_pose(page, ds, k, scene):
    got = page.evaluate("window.dvpp.pose()")
    x, apps, hulls = _expected_drawing(ds, k, scene, got["psi_ref"])
    for name, v in x.items():
        assert got[name] == pytest.approx(v, abs=1e-9), name
    # float32 transport of the controls and the page's rounding (0.1 mm) of the geometry
    np.testing.assert_allclose(got["appendages"], apps, atol=1e-3)
    np.testing.assert_allclose(got["hulls"], hulls, atol=1e-3)
    return got


def test_replay_page_loads_poses_and_follows_the_slider(short_run, browser_context, artefacts):
    """No console error; as soon as the page says it is ready (before the time-series panels
    are drawn, maybe) the pose drawn at t = 0 and at the end is the netCDF's (state to 1e-9,
    every appendage's and hull's drawn vertex within 1 mm); moving the slider moves the boat
    (the heave Dirac at 5 s shows at 5.1 s: 19 cm at the CG) and the panels' cursor; the arrow key steps one
    frame."""
    out, _ = short_run
    page_path = build_view(out, out=artefacts / "replay_short.html")
    ds, _ = read_result(out)
    scene = boat_scene(load_boat(BOAT), [str(s) for s in ds["sail"].values])
    page, log, ready_s = _open(browser_context, page_path, until="ready")
    n = page.evaluate("window.dvpp.n")
    assert n == len(ds["time"])
    first = _check_pose(page, ds, 0, scene)
    page.evaluate(f"window.dvpp.setFrame({n - 1})")
    page.wait_for_function(f"window.dvpp.frame === {n - 1}")
    _check_pose(page, ds, n - 1, scene)
    page.wait_for_function("window.dvpp.complete", timeout=READY_TIMEOUT_MS)
    timing = page.evaluate("window.dvpp.timing")
    (artefacts / "replay_timing.json").write_text(json.dumps(
        dict(timing, wall_ready_s=ready_s, html_mb=page_path.stat().st_size / 1e6), indent=2))
    assert 0 < timing["ready_ms"] <= timing["complete_ms"]
    assert _cursor_time(page) == pytest.approx(float(ds["time"].values[n - 1]))
    page.evaluate("window.dvpp.setFrame(0)")
    page.wait_for_function("window.dvpp.frame === 0")
    page.wait_for_timeout(300)
    assert _cursor_time(page) == pytest.approx(float(ds["time"].values[0]))
    page.screenshot(path=str(artefacts / "replay.png"))
    k = int(np.argmin(np.abs(ds["time"].values - 5.1)))
    page.evaluate(f"""() => {{ const s = document.getElementById('slider');
                      s.value = '{k}'; s.dispatchEvent(new Event('input')); }}""")
    page.wait_for_function(f"window.dvpp.frame === {k}")
    page.wait_for_timeout(300)
    moved = _check_pose(page, ds, k, scene)
    assert _cursor_time(page) == pytest.approx(float(ds["time"].values[k]))
    assert abs(moved["z0"] - first["z0"]) > 0.05  # the 20 cm Dirac
    assert abs(moved["hulls"][0][2] - first["hulls"][0][2]) > 0.05
    page.keyboard.press("ArrowRight")
    page.wait_for_function(f"window.dvpp.frame === {k + 1}")
    page.click("[data-cam=side]")
    page.wait_for_timeout(500)
    page.screenshot(path=str(artefacts / "replay_side.png"))
    docs_figure(page, "viewer_replay_side.png")
    page.click("[data-cam=front]")
    page.wait_for_timeout(500)
    docs_figure(page, "viewer_replay_front.png")
    assert log.errors == []
    page.close()


def test_force_arrows_and_load_colours(short_run, browser_context, artefacts):
    """The foil_starboard checkbox shows its force arrow: drawn from the foil, its vector the
    recorded Rb force turned into the display frame times the page's scale (the run's largest
    force 12 m long), within 1 mm; the load colouring paints that foil by |F| / max."""
    out, _ = short_run
    page, log, _ = _open(browser_context, build_view(out, out=artefacts / "replay_arrows.html"))
    ds, _ = read_result(out)
    e = [str(n) for n in ds["element"].values].index("foil_starboard")
    page.check("input[data-el=foil_starboard]")
    page.wait_for_timeout(300)
    arrow = page.evaluate("""() => { const gd = document.getElementById('view3d');
        const tr = gd.data.find(t => t.name === 'F foil_starboard');
        return {visible: tr.visible, x: tr.x, y: tr.y, z: tr.z}; }""")
    assert arrow["visible"] is True
    f = ds["element_force"].values[0, e]
    fmax = max(np.nanmax(np.linalg.norm(ds["element_force"].values[:, i], axis=1))
               for i in range(len(ds["element"])))
    p0 = page.evaluate("window.dvpp.pose()")
    m = rotation_matrix(p0["phi"], p0["theta"], p0["psi"] - p0["psi_ref"])
    want = m @ f * 12.0 / fmax
    got = [arrow[c][1] - arrow[c][0] for c in "xyz"]
    np.testing.assert_allclose(got, want, atol=1e-3)
    page.select_option("#colour", "load")
    page.wait_for_timeout(500)
    intensity = page.evaluate("window.dvpp.pose().appendage_intensity.foil_starboard")
    assert intensity == pytest.approx(2 * min(1.0, np.linalg.norm(f) / fmax) - 1, abs=1e-3)
    page.screenshot(path=str(artefacts / "replay_arrows.png"))
    assert log.errors == []
    page.close()


def test_replay_page_plays(short_run, browser_context, artefacts):
    """The play button advances the frames in time at the chosen speed."""
    out, _ = short_run
    page, log, _ = _open(browser_context, build_view(out, out=artefacts / "replay_play.html"))
    page.select_option("#speed", "10")
    page.click("#play")
    page.wait_for_function("window.dvpp.frame > 20", timeout=60_000)
    page.click("#play")
    assert log.errors == []
    page.close()


def test_wave_page_surface_at_the_cg_is_the_netcdf(wave_run, browser_context, artefacts):
    """In a regular wave the page's sea at the CG (and the drawn sea grid's centre node) equals
    the netCDF's wave_elevation_cg at several frames, within 1 mm."""
    out, _ = wave_run
    page, log, _ = _open(browser_context, build_view(out, out=artefacts / "replay_waves.html"))
    ds, _ = read_result(out)
    eta = ds["wave_elevation_cg"].values
    n = len(eta)
    for k in (0, n // 3, n // 2, n - 1):
        page.evaluate(f"window.dvpp.setFrame({k})")
        page.wait_for_function(f"window.dvpp.frame === {k}")
        page.wait_for_timeout(200)
        assert page.evaluate("window.dvpp.seaAt(0, 0)") == pytest.approx(eta[k], abs=1e-3)
        centre = page.evaluate("""() => { const gd = document.getElementById('view3d');
                                  const z = gd.data[0].z, n = Math.round(Math.sqrt(z.length));
                                  const c = (n - 1) / 2; return z[c * n + c]; }""")
        assert centre == pytest.approx(eta[k], abs=1e-3)
    page.screenshot(path=str(artefacts / "replay_waves.png"))
    docs_figure(page, "viewer_replay_waves.png")
    assert log.errors == []
    page.close()


def test_capsize_page_marks_the_event(capsize_run, browser_context, artefacts):
    """The capsize is marked on the time series, and the page loads without errors; the last
    frame draws the boat heeled past 45 deg."""
    page, log, _ = _open(browser_context, build_view(capsize_run,
                                                      out=artefacts / "replay_capsize.html"))
    texts = page.evaluate("""() => document.getElementById('series').layout.annotations
                             .map(a => a.text)""")
    assert any(t.startswith("capsize") for t in texts)
    n = page.evaluate("window.dvpp.n")
    page.evaluate(f"window.dvpp.setFrame({n - 1})")
    page.wait_for_function(f"window.dvpp.frame === {n - 1}")
    assert abs(page.evaluate("window.dvpp.pose().phi")) > math.radians(45)
    page.screenshot(path=str(artefacts / "replay_capsize.png"))
    assert log.errors == []
    page.close()
