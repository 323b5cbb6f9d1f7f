"""YD-41 side by side with python-vpp 1.0.0 (issue 19 item 7): one grid, both programmes.

    bench/peers/.venv/bin/python bench/peers/run_peers.py python-vpp --out bench/peers/python_vpp.json
    .venv/bin/python bench/peers/run_peers.py dvpp --out bench/peers/dvpp.json [--points N]
    python3 bench/peers/run_peers.py merge bench/peers/python_vpp.json [bench/peers/dvpp.json] \
        --out bench/peers_results.json

``make bench-peers`` runs the three steps. The python-vpp side runs in bench/peers/.venv (its own
virtual environment, never dvpp's); the dvpp side in dvpp's. Each side is a function
``run_<side>(grid) -> dict`` returning the wall time and per point (TWS x TWA) boat speed [kn],
heel [deg], VMG [kn] (V cos TWA) and sail set, ``null`` where the programme found no state; a
faster dvpp driver plugs in as another ``run_dvpp``: ``--rule polar`` runs dvpp.polar.compute
(:func:`run_dvpp_polar`, whose TWA are already course angles).

Grid (issue 19): TWS 6-20 kn step 2 x TWA 30-180 deg in 31 steps; sails main + jib + kite.
The YD-41 input is python-vpp's own runVPP.py (shared/reference/08_yd41) with its A2 kite only.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
KNOT = 1852.0 / 3600.0  # [m/s]


def grid():
    return {"tws_kn": [float(t) for t in np.arange(6.0, 20.0 + 1e-9, 2.0)],
            "twa_deg": [float(a) for a in np.linspace(30.0, 180.0, 31)],
            "sails": ["main", "jib", "kite"]}


def _point_table(g, speed, heel, sail):
    """speed, heel [n_tws, n_twa] (NaN: no state), sail names -> JSON-able per point lists."""
    twa = np.radians(np.asarray(g["twa_deg"]))
    vmg = speed * np.cos(twa)[None, :]
    nul = lambda a: [[None if not np.isfinite(x) else round(float(x), 4) for x in row] for row in a]
    return {"boat_speed_kn": nul(speed), "heel_deg": nul(heel), "vmg_kn": nul(vmg), "sail_set": sail}


def run_python_vpp(g):
    """python-vpp 1.0.0 (PyPI) on the YD-41 of its runVPP.py: sequential run, wall time of the
    whole grid (model set-up included). Best of its sail sets per point (max boat speed)."""
    import python_vpp
    from python_vpp import VPP, Jib, Keel, Kite, Main, Rudder, Yacht

    t0 = time.perf_counter()
    yd41 = Yacht(Name="YD41", Lwl=11.90, Vol=6.05, Bwl=3.18, Tc=0.4, WSA=28.20, Tmax=2.30,
                 Amax=1.051, Mass=6500, Ff=1.5, Fa=1.5, Boa=4.2, Loa=12.5,
                 App=[Keel(Cu=1.00, Cl=0.78, Span=1.90), Rudder(Cu=0.48, Cl=0.22, Span=1.15)],
                 Sails=[Main("MN1", P=16.60, E=5.60, Roach=0.1, BAD=1.0),
                        Jib("J1", I=16.20, J=5.10, LPG=5.40, HBI=1.8),
                        Kite("A2", area=150.0, vce=9.55)])
    vpp = VPP(Yacht=yd41)
    vpp.set_analysis(tws_range=np.array(g["tws_kn"]), twa_range=np.array(g["twa_deg"]))
    vpp.run(method="sequential")
    wall = time.perf_counter() - t0
    store = np.asarray(vpp.store)  # [tws, twa, sail set, (vb kn, phi deg, leeway, flat, red)]
    vb = np.where(store[..., 0] > 0.0, store[..., 0], np.nan)
    best = np.nanargmax(np.where(np.isnan(vb), -1.0, vb), axis=2)
    speed = np.take_along_axis(vb, best[..., None], axis=2)[..., 0]
    heel = np.take_along_axis(store[..., 1], best[..., None], axis=2)[..., 0]
    heel = np.where(np.isfinite(speed), heel, np.nan)
    names = vpp.sail_name
    sail = [[names[best[i, j]] if np.isfinite(speed[i, j]) else None
             for j in range(speed.shape[1])] for i in range(speed.shape[0])]
    n = speed.size
    return {"programme": f"python-vpp {python_vpp.__version__}", "wall_s": wall,
            "points": n, "s_per_point": wall / n, "sail_sets": names,
            **_point_table(g, speed, heel, sail)}


#: python-vpp's heel limits (VPPMod phi_max 35 deg; SailMod Kite max_heel 21.5 deg) and its
#: lowest flat (VPPMod FLAT_MIN 0.53), for the dvpp rule ``heel_limited``.
MAX_HEEL_DEG = {"upwind": 35.0, "downwind": 21.5}
DEPOWER_SETTINGS = [(1.0, 1.0), (0.9, 1.0), (0.8, 1.0), (0.7, 1.0), (0.6, 1.0), (0.6, 0.85),
                    (0.6, 0.7)]


def _heel_limited(built, sail_set, find_equilibria, base_at):
    """Fastest converged state with |heel| within python-vpp's limit, depowering as python-vpp
    does (flat down to 0.6, then reef): the first (flat, reef) setting, in DEPOWER_SETTINGS
    order, that has an admissible state gives it (depowering only slows the boat)."""
    for flat, reef in DEPOWER_SETTINGS:
        base = base_at(built, None if flat >= 1.0 else flat, None if reef >= 1.0 else reef)
        states, _, _ = find_equilibria(built, base, allow_windward=True, stability=False)
        ok = [st for st in states if abs(st.summary()["heel_deg"]) <= MAX_HEEL_DEG[sail_set]]
        if ok:
            return ok[0]
    raise RuntimeError(f"no converged state within {MAX_HEEL_DEG[sail_set]} deg of heel")


def run_dvpp(g, boat=ROOT / "boats" / "yd41.yaml", points=None, rule="heel_limited"):
    """dvpp on boats/yd41.yaml, one process, sail set per point the faster of upwind / downwind.

    rule ``heel_limited`` (default): python-vpp's constraints on dvpp's states, the fastest
    converged state with heel within python-vpp's limits (35 deg; 21.5 deg with the kite),
    depowering the flat and then the reef as needed (:func:`_heel_limited`; the trim optimiser
    of issue 19 item 1 will do this in dvpp itself).

    rule ``fastest``: the fastest converged full-sail state of dvpp's branch search
    (dvpp.equilibrium.search.find_equilibria from its standard starts, windward heel kept), whatever its
    fixed-control stability (issue 19: stability is reported, not used to discard a faster state;
    the YD-41's full-sail states have a lightly unstable heave-pitch mode, docs/polars.md).
    rule ``dvpp_default``: dvpp.run.equilibrium_case as ``dvpp equilibrium`` runs it (the fastest
    *stable* state over the flat and reef settings). ``points`` limits the run to the first N grid
    points in TWS-major order (the rest null) to measure the per-point time; the first point
    (numba compilation or cache load, hull tables) is reported apart."""
    from dvpp import __version__
    from dvpp.config import check_scenario_against_boat, load_boat
    from dvpp.equilibrium.search import _base_at, find_equilibria
    from dvpp.run import equilibrium_case, scenario_from_dict
    from dvpp.simulation.model import build_model

    cfg = load_boat(boat) if rule != "dvpp_default" else None
    nt, na = len(g["tws_kn"]), len(g["twa_deg"])
    speed, heel = np.full((nt, na), np.nan), np.full((nt, na), np.nan)
    leeway = np.full((nt, na), np.nan)
    sail = [[None] * na for _ in range(nt)]
    errors = {}
    times = []
    k = 0
    for i, tws in enumerate(g["tws_kn"]):
        for j, twa in enumerate(g["twa_deg"]):
            if points is not None and k >= points:
                break
            k += 1
            t0 = time.perf_counter()
            for sail_set in ("upwind", "downwind"):
                try:
                    if rule != "dvpp_default":
                        sc = scenario_from_dict({"name": "peers", "sail_set": sail_set,
                                                 "wind": {"tws": f"{tws} kn", "twa": f"{twa} deg",
                                                          "tack": "port"}})
                        lines = check_scenario_against_boat(cfg, sc)
                        if lines:
                            raise ValueError("; ".join(lines))
                        # windward heel kept: the crew point mass of boats/yd41.yaml (python-vpp's
                        # crew moment) heels the boat up to ~1.2 deg to windward deep downwind,
                        # where python-vpp ramps its crew moment out (below 7.5 deg of heel)
                        built = build_model(cfg, sc)
                        if rule == "heel_limited":
                            eq = _heel_limited(built, sail_set, find_equilibria, _base_at)
                        else:
                            states, _, _ = find_equilibria(built, allow_windward=True,
                                                           stability=False)
                            if not states:
                                raise RuntimeError("no converged state")
                            eq = states[0]  # fastest first
                    else:
                        _, eq = equilibrium_case(boat, f"{tws} kn", f"{twa} deg", sail_set=sail_set)
                except Exception as exc:  # a failed point is recorded, the grid goes on
                    errors[f"{tws}/{twa}/{sail_set}"] = f"{type(exc).__name__}: {exc}"[:200]
                    continue
                d = eq.summary()
                v, h = float(d["boat_speed_kn"]), abs(float(d["heel_deg"]))
                if not (v <= speed[i, j]):
                    speed[i, j], heel[i, j], sail[i][j] = v, h, sail_set
                    leeway[i, j] = float(d["leeway_deg"])
            times.append(time.perf_counter() - t0)
    done = len(times)
    rest = times[1:] if done > 1 else times
    return {"programme": f"dvpp {__version__} (rule {rule})", "rule": rule,
            "wall_s": float(sum(times)), "points": done,
            "first_point_s": times[0] if times else None,
            "s_per_point": float(np.mean(rest)) if rest else None,
            "errors": errors, "leeway_deg": _nulls(leeway),
            "note": "twa_deg is dvpp's, measured from the heading: the course through the water "
                    "is twa + leeway off the wind (docs/conventions.md)",
            **_point_table(g, speed, heel, sail)}


def run_dvpp_polar(g, boat=ROOT / "boats" / "yd41.yaml", workers=1):
    """dvpp.polar.compute on boats/yd41.yaml (rule ``polar``): the grid's TWA are course angles
    (the polar's convention, as python-vpp's), so no re-gridding is needed; rule fastest, both
    sail sets, ``workers`` processes. The models are built and the kernels loaded before the
    clock starts (reported as ``first_point_s``: the set-up)."""
    from dvpp import __version__
    from dvpp.polar.driver import _built, compute, make_spec

    t0 = time.perf_counter()
    spec = make_spec(boat, g["tws_kn"], g["twa_deg"])
    for s in spec.sail_sets:
        _built(spec, s)
    setup = time.perf_counter() - t0
    t0 = time.perf_counter()
    ds = compute(spec, None, None, workers=workers)
    wall = time.perf_counter() - t0
    valid = ds["valid"].values
    speed = np.where(valid, ds["boat_speed_kn"].values, np.nan)
    heel = np.abs(np.where(valid, ds["heel_deg"].values, np.nan))
    sail = [[s or None for s in row] for row in ds["sail_set"].values.tolist()]
    n = speed.size
    return {"programme": f"dvpp {__version__} (dvpp.polar.compute, rule fastest)",
            "rule": "polar", "wall_s": wall, "points": n, "first_point_s": setup,
            "s_per_point": wall / n, "course_angles": True,
            "errors": {f"{ds.tws_kn.values[i]:g}/{ds.twa_deg.values[j]:g}": str(ds.reason.values[i, j])
                       for i, j in zip(*np.nonzero(~valid))},
            **_point_table(g, speed, heel, sail)}


def _nulls(a):
    return [[None if not np.isfinite(x) else round(float(x), 4) for x in row] for row in a]


def on_course_angles(g, side):
    """dvpp's speed and heel re-gridded on the TWA of the course through the water.

    dvpp's TWA is measured from the heading (docs/conventions.md), python-vpp's (and a routing
    polar's) from the course: dvpp's boat at grid TWA a sails a + leeway off the wind. Per TWS
    the dvpp points (course angle a + leeway, speed, heel) are interpolated linearly at the grid
    angles, inside the range of course angles found only (no extrapolation, NaN elsewhere)."""
    twa = np.asarray(g["twa_deg"], dtype=float)
    v = np.array(side["boat_speed_kn"], dtype=float)
    h = np.array(side["heel_deg"], dtype=float)
    lw = np.array(side["leeway_deg"], dtype=float)
    vs, hs = np.full_like(v, np.nan), np.full_like(v, np.nan)
    for i in range(v.shape[0]):
        ok = np.isfinite(v[i]) & np.isfinite(lw[i])
        course = twa[ok] + lw[i][ok]
        if course.size < 2 or np.any(np.diff(course) <= 0.0):
            continue
        inside = (twa >= course[0]) & (twa <= course[-1])
        vs[i, inside] = np.interp(twa[inside], course, v[i][ok])
        hs[i, inside] = np.interp(twa[inside], course, h[i][ok])
    return vs, hs


def merge(peer, dvpp=None):
    """Both sides and, where both have a point, their differences (dvpp - python-vpp)."""
    out = {"grid": grid(), "machine": platform.platform(), "python_vpp": peer}
    if dvpp is not None:
        out["dvpp"] = dvpp
        a = np.array(peer["boat_speed_kn"], dtype=float)
        b = np.array(dvpp["boat_speed_kn"], dtype=float)
        diff = {}
        for key in ("boat_speed_kn", "heel_deg", "vmg_kn"):
            pa = np.array(peer[key], dtype=float)
            pb = np.array(dvpp[key], dtype=float)
            d = pb - pa
            diff[key] = [[None if not math.isfinite(x) else round(float(x), 4) for x in row] for row in d]
        rel = (b - a) / a
        ok = np.isfinite(rel)
        diff["boat_speed_rel_max_abs"] = float(np.max(np.abs(rel[ok]))) if ok.any() else None
        diff["points_compared"] = int(ok.sum())
        out["difference_dvpp_minus_python_vpp"] = diff
        if "leeway_deg" in dvpp:
            vs, hs = on_course_angles(out["grid"], dvpp)
            twa = np.radians(out["grid"]["twa_deg"])
            rel_c = (vs - a) / a
            okc = np.isfinite(rel_c)
            out["dvpp_on_course_angles"] = {
                "boat_speed_kn": _nulls(vs), "heel_deg": _nulls(hs),
                "vmg_kn": _nulls(vs * np.cos(twa)[None, :]),
                "boat_speed_diff_kn": _nulls(vs - a),
                "boat_speed_rel_max_abs": float(np.max(np.abs(rel_c[okc]))) if okc.any() else None,
                "points_compared": int(okc.sum()),
                "points_within_3_percent": int(np.sum(np.abs(rel_c[okc]) < 0.03))}
            diff["points_within_3_percent"] = int(np.sum(np.abs(rel[ok]) < 0.03))
        if dvpp.get("s_per_point") and peer.get("s_per_point"):
            out["speed_ratio_per_point"] = peer["s_per_point"] / dvpp["s_per_point"]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("side", choices=["python-vpp", "dvpp", "merge"])
    ap.add_argument("inputs", nargs="*", help="merge: python-vpp JSON [dvpp JSON]")
    ap.add_argument("--out", required=True)
    ap.add_argument("--points", type=int, default=None, help="dvpp: only the first N points")
    ap.add_argument("--rule", choices=["heel_limited", "fastest", "dvpp_default", "polar"],
                    default="heel_limited",
                    help="dvpp: python-vpp's heel limits with depowering, the fastest converged "
                         "full-sail state, dvpp equilibrium's own rule, or dvpp.polar.compute "
                         "(course angles, rule fastest)")
    a = ap.parse_args(argv)
    g = grid()
    if a.side == "python-vpp":
        res = {"grid": g, **run_python_vpp(g)}
    elif a.side == "dvpp":
        res = {"grid": g, **(run_dvpp_polar(g) if a.rule == "polar" else
                             run_dvpp(g, points=a.points, rule=a.rule))}
    else:
        peer = json.loads(Path(a.inputs[0]).read_text())
        dv = json.loads(Path(a.inputs[1]).read_text()) if len(a.inputs) > 1 else None
        res = merge(peer, dv)
    Path(a.out).write_text(json.dumps(res, indent=1))
    print(f"wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
