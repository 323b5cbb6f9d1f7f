"""``dvpp view``: one self-contained HTML page replaying a result directory in 3D.

The page embeds plotly.js (:func:`plotly_bundle`: no network needed), the boat's
geometry (dvpp.viz.scene, from the boat file the run recorded), the sea's components
(dvpp.environment.waves.build_sea, evaluated in the page as dvpp.core.waves does) and the
time series of timeseries.nc at most :data:`MAX_FPS` frames per second of simulated time,
packed as base64 little-endian float32 (float64 for the CG position, which reaches
kilometres). SI throughout; the page converts to degrees and knots in its labels only.

The boat and scenario files are found (:func:`find_sources`), in this order, from the
arguments, from the ``boat_file`` / ``scenario_file`` attributes of timeseries.nc (written by
dvpp.run since the viewer exists), or from the same keys of summary.json; dvpp.visual.view
loads them and calls :func:`write_page`.
"""

import base64
import json
import math
from pathlib import Path

import numpy as np

from dvpp.viz.scene import boat_scene, scene_json

MAX_FPS = 20.0  # [1/s of simulated time] frames kept in the page
STATIC = Path(__file__).with_name("static")
VENDOR = STATIC / "vendor"  # third-party files fetched by make install, not in git


class ViewError(ValueError):
    """A result directory the viewer cannot replay (one line, for the CLI)."""


def _b64(a, dtype="<f4"):
    return base64.b64encode(np.ascontiguousarray(a, dtype=dtype).tobytes()).decode("ascii")


def read_result(result_dir):
    """(xarray Dataset, summary dict) of a result directory; ViewError when incomplete."""
    import xarray as xr

    d = Path(result_dir)
    nc, sj = d / "timeseries.nc", d / "summary.json"
    if not nc.is_file():
        raise ViewError(f"{d}: no timeseries.nc (not a result directory of dvpp simulate)")
    summary = json.loads(sj.read_text()) if sj.is_file() else {}
    with xr.open_dataset(nc) as ds:
        ds = ds.load()
    return ds, summary


def find_sources(ds, summary, boat=None, scenario=None):
    """(boat path, scenario path or None) of a run: the arguments win, then the netCDF
    attributes, then summary.json. ViewError when no boat file is known or it is missing."""
    b = boat or ds.attrs.get("boat_file") or summary.get("boat_file") or None
    s = scenario or ds.attrs.get("scenario_file") or summary.get("scenario_file") or None
    if not b:
        raise ViewError("the result does not record its boat file (written before dvpp "
                        "recorded it): give it with --boat BOAT.yaml")
    if not Path(b).is_file():
        raise ViewError(f"boat file {b} (recorded by the run) not found: give it with --boat")
    if s and not Path(s).is_file():
        raise ViewError(f"scenario file {s} (recorded by the run) not found: give it with "
                        f"--scenario")
    return Path(b), (Path(s) if s else None)


def sea_components(scenario, gravity=9.81):
    """The run's sea (gravity [m/s^2] the boat's) as {'components': [[A, omega, k, cos a, sin a, eps], ...], 'ramp': s}
    (SI; dvpp.core.waves.WC_* order), empty in calm water."""
    from dvpp.core.waves import (WC_A, WC_CX, WC_CY, WC_EPS, WC_K, WC_OMEGA, WP_N, WP_RAMP)
    from dvpp.environment.waves import build_sea

    waves = getattr(scenario, "waves", None) if scenario is not None else None
    if waves is None:
        return {"components": [], "ramp": 0.0}
    wave, par = build_sea(waves, scenario.heading, gravity)
    n = int(par[WP_N])
    rows = [WC_A, WC_OMEGA, WC_K, WC_CX, WC_CY, WC_EPS]
    comps = [[float(wave[r, i]) for r in rows] for i in range(n)]
    return {"components": comps, "ramp": float(par[WP_RAMP])}


def derived_events(ds, min_gap=0.5):
    """Touch-down / take-off of each hull (immersed volume > 0 or not) and emergence /
    re-entry of each appendage (immersion depth > 0 or not), plus the run's stopping event.

    Changes closer than ``min_gap`` [s] to the previous one of the same element are merged
    (a foil tip skimming the surface); returns [{'time_s', 'type', 'element'}] by time.
    """
    t = ds["time"].values
    out = []
    pairs = []
    if "hull_volume" in ds:
        pairs += [(n, ds["hull_volume"].values[:, i] > 0.0, "touch-down", "take-off")
                  for i, n in enumerate(ds["hull"].values)]
    if "appendage_immersion" in ds:
        pairs += [(n, ds["appendage_immersion"].values[:, i] > 0.0, "re-entry", "emergence")
                  for i, n in enumerate(ds["appendage"].values)]
    for name, wet, on, off in pairs:
        wet = np.nan_to_num(wet.astype(float)) > 0.5
        changes = np.nonzero(wet[1:] != wet[:-1])[0] + 1
        last = -np.inf
        for k in changes:
            if t[k] - last < min_gap:
                continue
            out.append({"time_s": float(t[k]), "type": on if wet[k] else off,
                        "element": str(name)})
            last = t[k]
    status = ds.attrs.get("status", "completed")
    if status not in ("completed", "interrupted"):
        out.append({"time_s": float(t[-1]), "type": status, "element": ""})
    return sorted(out, key=lambda e: e["time_s"])


def _frames(t):
    """Indices of the rows kept: at most MAX_FPS per second of simulated time, last row kept."""
    if len(t) < 2:
        return np.arange(len(t))
    dt = float(np.median(np.diff(t)))
    stride = max(1, int(math.ceil(1.0 / (MAX_FPS * dt) - 1e-9))) if dt > 0 else 1
    idx = np.arange(0, len(t), stride)
    if idx[-1] != len(t) - 1:
        idx = np.append(idx, len(t) - 1)
    return idx


def page_data(ds, summary, boat, scenario, boat_path=None, scenario_path=None):
    """Everything the replay page needs, JSON-able (see the module docstring)."""
    idx = _frames(ds["time"].values)
    sel = ds.isel(time=idx)
    elements = [str(n) for n in ds["element"].values]
    kinds = [str(k) for k in ds["element_kind"].values]
    sails = [str(n) for n in ds["sail"].values] if "sail" in ds.coords else None
    scene = scene_json(boat_scene(boat, sails))
    pose = np.column_stack([sel[n].values for n in ("x0", "y0", "z0", "phi", "theta", "psi")])
    series = {}
    for name in ("boat_speed", "heel", "trim", "leeway", "ride_height", "awa", "aws",
                 "wave_elevation_cg", "u", "v", "w", "p", "q", "r"):
        if name in sel:
            series[name] = _b64(sel[name].values)
    force = sel["element_force"].values  # (n, e, 3) Rb [N]
    fmag = np.sqrt(np.nansum(force ** 2, axis=2))
    diag = {}
    for name in ("appendage_immersion", "hull_immersion", "hull_volume"):
        if name in sel:
            diag[name] = _b64(sel[name].values)
    tack = 1.0 if ds.attrs.get("tack", "port") == "port" else -1.0
    events = derived_events(ds)
    return {
        "title": ds.attrs.get("title", "dvpp run"),
        "status": summary.get("status", ds.attrs.get("status", "")),
        "boat_file": str(boat_path) if boat_path else "",
        "scenario_file": str(scenario_path) if scenario_path else "",
        "n": int(len(idx)), "tack_sign": tack,
        "t": _b64(sel["time"].values, "<f8"),
        "pose": _b64(pose, "<f8"),
        "series": series,
        "elements": elements, "element_kinds": kinds,
        "force": _b64(force),
        "force_max": {e: float(np.nanmax(fmag[:, i])) if np.isfinite(fmag[:, i]).any() else 0.0
                      for i, e in enumerate(elements)},
        "controls": [str(c) for c in ds["control"].values],
        # channels that never move are sent once (most of a run's controls): "control_moving"
        # lists the others, whose series are in "control_value" (frames x moving)
        **_controls(sel["control_value"].values),
        "hulls": [str(n) for n in ds["hull"].values] if "hull" in ds.coords else [],
        "appendages": [str(n) for n in ds["appendage"].values] if "appendage" in ds.coords else [],
        "diag": diag,
        "events": events,
        "scene": scene,
        "sea": sea_components(scenario, boat.environment.gravity),
    }


def _controls(values):
    """Controls of the page: each channel's first value, the moving channels' indices and
    their series (base64 float32, frames x moving)."""
    v = np.asarray(values, float)
    moving = [c for c in range(v.shape[1]) if not np.all(v[:, c] == v[0, c])]
    return {"control_first": [float(x) for x in v[0]], "control_moving": moving,
            "control_value": _b64(v[:, moving])}


def plotly_bundle():
    """(label, plotly.js source) of the bundle the pages inline: the gl3d partial bundle of
    the plotly package's plotly.js version when ``make install`` fetched it into
    :data:`VENDOR` (scatter, scatter3d and mesh3d, all the pages draw, are in it: 1.75 MB
    against 4.8 MB, docs/viewer.md), otherwise the plotly package's full bundle."""
    from plotly.offline import get_plotlyjs, get_plotlyjs_version

    version = get_plotlyjs_version()
    small = VENDOR / f"plotly-gl3d-{version}.min.js"
    if small.is_file():
        return f"plotly.js {version} gl3d bundle", small.read_text(encoding="utf-8")
    return (f"plotly.js {version} full bundle of the plotly package ({small.name} not found: "
            f"make install fetches it)"), get_plotlyjs()


def plotly_js():
    """The plotly.js source the pages inline (:func:`plotly_bundle`)."""
    return plotly_bundle()[1]


def render_page(data, title):
    """The HTML page: plotly.js (:func:`plotly_bundle`), the shared 3D view, the replay script
    and the data inline."""
    html = (STATIC / "replay.html").read_text()
    blob = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    html = html.replace("{{TITLE}}", _escape(title))
    parts = {"PLOTLY_JS": plotly_js(),
             "VIEWER_JS": (STATIC / "viewer3d.js").read_text(),
             "REPLAY_JS": (STATIC / "replay.js").read_text(), "DATA_JSON": blob}
    for key, value in parts.items():
        html = html.replace("{{" + key + "}}", value, 1)
    return html


def _escape(s):
    return (str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;"))


def _clean(obj):
    """NaN / infinities as None (the page's JSON must be strict)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_clean(v) for v in obj]
    return obj


def write_page(ds, summary, boat, scenario, out, boat_path=None, scenario_path=None):
    """Write the replay page of a run (Dataset, summary dict, validated boat and scenario
    configs, scenario None in calm water) to ``out``; its path. ViewError when the run was in
    waves and no scenario is given."""
    if scenario is None and float(np.nanmax(np.abs(ds["wave_elevation_cg"].values))) > 0:
        raise ViewError("the run was in waves but its scenario file is not recorded: give it "
                        "with --scenario")
    data = _clean(page_data(ds, summary, boat, scenario, boat_path, scenario_path))
    out = Path(out)
    out.write_text(render_page(data, data["title"]), encoding="utf-8")
    return out
