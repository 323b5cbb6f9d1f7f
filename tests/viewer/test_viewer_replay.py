"""``dvpp view``: the replay page of a run, of a run with events, of a run in waves and of a
study case (the page's content checked in Python; tests/viewer/test_viewer_browser.py loads
the pages in Chromium)."""

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.visual.view import build_view, simulate_study_case, study_case_configs
from dvpp.viz.replay import derived_events, page_data, plotly_js, read_result, sea_components

REPO = Path(__file__).resolve().parents[2]
TINY_STUDY = REPO / "tests" / "studies" / "data" / "tiny.yaml"


def _page_json(html):
    m = re.search(r'<script id="dvpp-data" type="application/json">(.*?)</script>', html, re.S)
    return json.loads(m.group(1))


def test_result_records_its_boat_and_scenario(short_run):
    """dvpp.run writes the absolute boat and scenario paths into summary.json and the netCDF
    attributes, so that the viewer finds the geometry without being told."""
    out, scenario = short_run
    summary = json.loads((out / "summary.json").read_text())
    assert summary["boat_file"] == str((REPO / "boats" / "ultime32.yaml").resolve())
    assert summary["scenario_file"] == str(scenario.resolve())
    with xr.open_dataset(out / "timeseries.nc") as ds:
        assert ds.attrs["boat_file"] == summary["boat_file"]
        assert ds.attrs["scenario_file"] == summary["scenario_file"]


def test_view_writes_one_offline_page(short_run, tmp_path):
    """One HTML file, plotly.js inline (no script loaded from anywhere), every recorded frame
    of a 20 Hz record kept, the pose at 0 and at the end as in the netCDF."""
    out, _ = short_run
    page = build_view(out, out=tmp_path / "page.html")
    html = page.read_text()
    bundle = plotly_js()
    assert bundle in html  # the plotly.js bundle is inline
    ours = html.replace(bundle, "")
    assert "<script src" not in ours and "http" not in ours.split("<script id=")[0]
    data = _page_json(html)
    ds, _ = read_result(out)
    assert data["n"] == len(ds["time"])
    import base64
    pose = np.frombuffer(base64.b64decode(data["pose"]), "<f8").reshape(-1, 6)
    for k in (0, -1):
        want = [float(ds[v].values[k]) for v in ("x0", "y0", "z0", "phi", "theta", "psi")]
        np.testing.assert_allclose(pose[k], want, rtol=0, atol=1e-12)


def test_the_pinned_gl3d_bundle_is_the_plotly_packages_version():
    """make install fetches plotly.js-gl3d-dist-min at the plotly package's plotly.js version
    (PLOTLY_JS_VERSION in the Makefile): a plotly upgrade must move the pin with it, else the
    pages fall back to the full bundle."""
    from plotly.offline import get_plotlyjs_version

    pin = re.search(r"^PLOTLY_JS_VERSION := (\S+)$", (REPO / "Makefile").read_text(), re.M)
    assert pin and pin.group(1) == get_plotlyjs_version()


def test_the_page_falls_back_to_the_full_bundle(short_run, tmp_path, monkeypatch):
    """Without the fetched gl3d bundle the page inlines the plotly package's full plotly.js,
    and says so; with it, the gl3d bundle of the same version (its header) is inline."""
    import dvpp.viz.replay as replay
    from plotly.offline import get_plotlyjs, get_plotlyjs_version

    out, _ = short_run
    version = get_plotlyjs_version()
    fetched = replay.VENDOR / f"plotly-gl3d-{version}.min.js"
    if fetched.is_file():
        label, js = replay.plotly_bundle()
        assert label == f"plotly.js {version} gl3d bundle"
        assert f"plotly.js (gl3d - minified) v{version}" in js[:300]
        assert js in build_view(out, out=tmp_path / "gl3d.html").read_text()
    monkeypatch.setattr(replay, "VENDOR", tmp_path / "no-vendor")
    label, js = replay.plotly_bundle()
    assert label.startswith(f"plotly.js {version} full bundle") and "make install" in label
    assert js == get_plotlyjs()
    assert get_plotlyjs() in build_view(out, out=tmp_path / "full.html").read_text()


def test_default_page_path_is_beside_the_result(short_run):
    """Without --out the page is RESULT_DIR.html beside the directory, which keeps only the
    files dvpp simulate writes (a rerun into it stays possible)."""
    out, _ = short_run
    page = build_view(out)
    assert page == out.resolve().with_name(out.name + ".html") and page.is_file()
    page.unlink()


def test_replay_of_a_run_stopped_by_a_capsize(capsize_run, tmp_path):
    """The capsize that stopped the run is an event of the page at its time, and the last
    frame is the capsized state."""
    page = build_view(capsize_run, out=tmp_path / "capsize.html")
    data = _page_json(page.read_text())
    ds, summary = read_result(capsize_run)
    assert summary["status"] == "stopped_by_event"
    caps = [e for e in data["events"] if e["type"] == "capsize"]
    assert len(caps) == 1 and caps[0]["time_s"] == pytest.approx(float(ds["time"][-1]))
    assert abs(float(ds["heel"][-1])) > math.radians(45.0)


def test_derived_events_find_a_foil_emergence():
    """A foil whose immersion drops to 0 emerges there and re-enters when it is wet again;
    the flicker within 0.5 s is merged; a hull whose volume becomes positive touches down."""
    t = np.arange(0.0, 10.0, 0.05)
    imm = np.where((t > 3.0) & (t < 6.0), 0.0, 0.3)
    imm[(t > 3.1) & (t < 3.2)] = 0.01  # flicker
    vol = np.where(t > 8.0, 0.5, 0.0)
    ds = xr.Dataset({"appendage_immersion": (("time", "appendage"), imm[:, None]),
                     "hull_volume": (("time", "hull"), vol[:, None])},
                    coords={"time": t, "appendage": ["foil"], "hull": ["central"]})
    ev = derived_events(ds)
    kinds = [(e["type"], e["element"], round(e["time_s"], 2)) for e in ev]
    assert kinds == [("emergence", "foil", 3.05), ("re-entry", "foil", 6.0),
                     ("touch-down", "central", 8.05)]


def _eta(sea, x, y, t):
    """The page's sea (viewer3d.js dvppSea): S(t) sum A cos(k (x cx + y cy) - w t + eps)."""
    s = 1.0
    if sea["ramp"] > 0:
        u = min(max(t / sea["ramp"], 0.0), 1.0)
        s = u * u * (3 - 2 * u)
    return s * sum(a * math.cos(k * (x * cx + y * cy) - w * t + e)
                   for a, w, k, cx, cy, e in sea["components"])


def test_wave_run_surface_at_the_cg_matches_the_netcdf(wave_run, tmp_path):
    """The sea exported to the page, evaluated as the page does at the recorded CG, gives the
    netCDF's wave_elevation_cg (dvpp.core.waves.sea_at) within 1 mm at every frame."""
    out, scenario = wave_run
    page = build_view(out, out=tmp_path / "waves.html")
    data = _page_json(page.read_text())
    assert len(data["sea"]["components"]) == 1
    ds, _ = read_result(out)
    eta_nc = ds["wave_elevation_cg"].values
    assert np.max(np.abs(eta_nc)) > 0.3  # the wave is there
    got = [_eta(data["sea"], x, y, t) for x, y, t in
           zip(ds["x0"].values, ds["y0"].values, ds["time"].values)]
    np.testing.assert_allclose(got, eta_nc, atol=1e-3)


def test_study_case_replay_uses_the_case_geometry(tmp_path):
    """Case 0003 of tests/studies/data/tiny.yaml (cant 27.5 deg in) is run into a result
    directory that records the study and case; its page draws the foils at 27.5 deg, not at
    the boat file's 25 deg."""
    out = tmp_path / "case0003"
    simulate_study_case(TINY_STUDY, "0003", out)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["case_id"] == "0003" and summary["study_file"] == str(TINY_STUDY.resolve())
    assert summary["simulated_time_s"] == pytest.approx(20.0)
    page = build_view(out, out=tmp_path / "case.html")
    data = _page_json(page.read_text())
    foil = next(a for a in data["scene"]["appendages"] if a["name"] == "foil_starboard")
    elbow = np.asarray(foil["qc_ends"][0])
    cant = math.atan2(elbow[1], -elbow[2])  # starboard foil: inboard = +y
    assert math.degrees(cant) == pytest.approx(27.5, abs=0.01)
    boat, _ = study_case_configs(TINY_STUDY, "0003")
    assert boat.appendage("foil_starboard").cant == pytest.approx(math.radians(27.5))


def test_cli_view_needs_the_boat_when_the_run_does_not_record_it(short_run, tmp_path):
    """A result without boat_file (written before the viewer) is refused with one line that
    names --boat, exit code 2; with --boat the page is written."""
    out, scenario = short_run
    old = tmp_path / "old"
    old.mkdir()
    with xr.open_dataset(out / "timeseries.nc") as ds:
        ds = ds.load()
    for k in ("boat_file", "scenario_file"):
        ds.attrs.pop(k)
    ds.to_netcdf(old / "timeseries.nc")
    (old / "summary.json").write_text(json.dumps({"status": "completed"}))
    runner = CliRunner()
    res = runner.invoke(app, ["view", str(old)])
    assert res.exit_code == 2
    assert "--boat" in res.output and len(res.output.strip().splitlines()) == 1
    res = runner.invoke(app, ["view", str(old), "--boat", str(REPO / "boats" / "ultime32.yaml"),
                              "--scenario", str(scenario), "--out", str(tmp_path / "o.html")])
    assert res.exit_code == 0, res.output
    assert (tmp_path / "o.html").is_file()


def test_page_data_in_calm_water_has_no_sea(short_run):
    """A calm-water run exports no wave component (the page draws a flat surface)."""
    ds, summary = read_result(short_run[0])
    assert sea_components(None) == {"components": [], "ramp": 0.0}
    from dvpp.config import load_boat, load_scenario
    data = page_data(ds, summary, load_boat(REPO / "boats" / "ultime32.yaml"),
                     load_scenario(short_run[1]))
    assert data["sea"]["components"] == []
