"""The AVL-table ultime32 against the lifting-line one over the equilibrium grid
(docs/surfaces.md §10, issue 21 item 6).

The grid is tests/validation/test_equilibrium_grid.py's: TWS 6-30 kn x TWA 40-165 deg, yaw
locked, each TWS row solved by dvpp.equilibrium.sweep with continuation along TWA (the
fastest stable state, depowered where needed), on two boats:

* ``LL``: boats/ultime32.yaml, every appendage on dvpp's lifting line;
* ``AVL``: boats/ultime32_tables.yaml, the same boat on the AVL tables of ``make
  avl-tables`` (built first if missing; from the cache if it has them).

For every grid point it prints one markdown row: boat speed [kn], heel [deg] (to leeward),
ride height [m] (docs/conventions.md), the largest real part of the fixed-control eigenvalues
[1/s] and the branch, on both boats, then the differences' statistics over the points solved
on both and on the same branch, and the points where the branch or the stability verdict
differs. ``--tws 18 24`` solves a subset of the rows; ``--json FILE`` also writes the raw
figures. Run: ``.venv/bin/python docs/tools/avl_grid_comparison.py`` (the full grid is
140 trims: about 6 min on a loaded two-core machine).

The T-rudders' AVL tables hold lattice artefacts at some immersions (AVL's own solutions on
those lattices: at 1.0 m a blade incidence of 25 deg gives a lift coefficient of 9.7;
docs/surfaces.md §10): :func:`artefact_ranges` finds them from the tables (a node off the
line through its neighbours by more than ``ARTEFACT`` of the output's range), and the
statistics are given apart for the states with a wet appendage in one.
"""

import argparse
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
BOATS = {"LL": ROOT / "boats" / "ultime32.yaml", "AVL": ROOT / "boats" / "ultime32_tables.yaml"}
KN = 1852.0 / 3600.0
# the grid of tests/validation/test_equilibrium_grid.py (imported there as TWS_KN, TWA_DEG)
TWS_KN = (6, 12, 18, 24, 30)
TWA_DEG = tuple(range(40, 161, 10)) + (165,)
#: a table node further than this fraction of its output's range from the line through its
#: neighbours in immersion is a lattice artefact (the L-foil's largest elsewhere: 0.13 at its
#: tip's first 5 cm, physical; the T-rudders' reach 1.6)
ARTEFACT = 0.2


def _ensure_tables():
    built = list((ROOT / "boats" / "tables" / "ultime32").glob("*.nc"))
    if len(built) < 6:  # ultime32's six appendages
        subprocess.run([sys.executable, "-m", "dvpp", "surfaces", "avl", str(BOATS["LL"]),
                        "--out", str(ROOT / "boats" / "tables" / "ultime32"), "--workers", "2"],
                       check=True)


def artefact_ranges(threshold=ARTEFACT):
    """{appendage: (lo, hi) [m]} of the immersions where an AVL table of boats/tables/ultime32
    has nodes off the straight line through their two neighbours (in immersion, at any aoa
    and sideslip) by more than ``threshold`` of that output's range over the table (the first
    wet node aside: the loads rise there from the dry table's zero): the interval from the
    node before the first such node to the node after the last. Empty on tables built since
    the T-rudders' junction fix (dvpp.surfaces.avl_geometry.snap_junctions)."""
    from dvpp.config.table_file import read_table

    out = {}
    for path in sorted((ROOT / "boats" / "tables" / "ultime32").glob("*.nc")):
        tab = read_table(path, "appendage")
        imm = dict(tab.axes)["immersion"]
        v = np.moveaxis(tab.values, tab.axis_names.index("immersion"), -2)
        scale = np.abs(v).max(axis=tuple(range(v.ndim - 1))) + 1e-300
        bad = []
        for i in range(2, imm.size - 1):  # node 1, the first wet one, is the wetting
            h0, h1 = imm[i] - imm[i - 1], imm[i + 1] - imm[i]
            line = (v[..., i - 1, :] * h1 + v[..., i + 1, :] * h0) / (h0 + h1)
            if (np.abs(v[..., i, :] - line) / scale).max() > threshold:
                bad.append(i)
        if bad:
            out[path.stem] = (float(imm[bad[0] - 1]), float(imm[bad[-1] + 1]))
    return out


def _point(p, built):
    """The figures of one SweepPoint (None where it was not solved)."""
    from dvpp.core.layout import DG_APP_IMMERSION

    eq = p.equilibrium
    if eq is None:
        return None
    s = eq.summary()
    ev = np.asarray(eq.eigenvalues) if eq.eigenvalues is not None else np.zeros(0)
    first = built.n_hull
    immersion = {a.name: float(eq.element_diag[first + i, DG_APP_IMMERSION])
                 for i, a in enumerate(built.boat.appendages)}
    return {"speed_kn": s["boat_speed_kn"], "heel_deg": s["heel_deg"],
            "ride_height_m": s["ride_height_m"],
            "max_re": float(ev.real.max()) if ev.size else float("nan"),
            "branch": eq.branch, "stable": bool(eq.stable), "immersion": immersion}


def in_artefacts(r, ranges):
    """Whether a wet appendage of the state ``r`` is inside an artefact range."""
    return any(lo <= r["immersion"].get(n, -1.0) <= hi for n, (lo, hi) in ranges.items())


def solve(name, tws_list):
    """{(tws_kn, twa_deg): figures or None} of boat ``name`` over the grid rows."""
    from dvpp.config import load_boat
    from dvpp.config.schema import ScenarioConfig
    from dvpp.equilibrium.sweep import sweep_true_wind
    from dvpp.simulation.model import build_model

    boat = load_boat(BOATS[name])
    sc = ScenarioConfig.model_validate({"name": "grid", "wind": {"tws": "10 kn",
                                                                 "twa": "90 deg"},
                                        "dofs": {"locked": ["yaw"]}})
    built = build_model(boat, sc)
    out = {}
    for tws in tws_list:
        t0 = time.perf_counter()
        pts = sweep_true_wind(built, [tws * KN], [math.radians(a) for a in TWA_DEG])
        for p in pts:
            out[(tws, round(math.degrees(p.twa)))] = _point(p, built)
        print(f"{name}: TWS {tws} kn solved in {time.perf_counter() - t0:.0f} s",
              file=sys.stderr, flush=True)
    return out


def _f(v, fmt):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def _stats(pairs, label):
    """Lines: the AVL - LL differences' mean, min and max over ``pairs`` [(LL, AVL)]."""
    lines = []
    for key, name in (("speed_kn", "speed [kn]"), ("heel_deg", "heel [°]"),
                      ("ride_height_m", "ride height [m]"), ("max_re", "max Re λ [1/s]")):
        d = np.array([b[key] - a[key] for a, b in pairs])
        d = d[np.isfinite(d)]
        if d.size:
            lines.append(f"- {label}, AVL - LL {name}: mean {d.mean():+.3f}, min "
                         f"{d.min():+.3f}, max {d.max():+.3f}")
    flips = sum(a["stable"] != b["stable"] for a, b in pairs)
    lines.append(f"- {label}: stability verdict (fixed controls) differs at {flips}")
    return lines


def report(res, tws_list, ranges):
    """Markdown: one row per grid point (``A`` marks a point where either boat's state has a
    wet appendage inside an artefact range of ``ranges``: the AVL boat is there, or would be
    on the lifting-line boat's branch), then the statistics of the differences over the points
    solved on both boats on the same branch, without and with those states."""
    lines = ["| TWS [kn] | TWA [°] | LL: speed [kn], heel [°], ride height [m], max Re λ "
             "[1/s], branch | AVL table | Δ speed [kn] | Δ heel [°] | in an artefact |",
             "|---|---|---|---|---|---|---|"]
    groups = {"same": [], "same_art": [], "other": [], "other_art": []}
    for tws in tws_list:
        for twa in TWA_DEG:
            a, b = res["LL"].get((tws, twa)), res["AVL"].get((tws, twa))

            def cell(r):
                if r is None:
                    return "not solved"
                return (f"{r['speed_kn']:.2f}, {r['heel_deg']:.2f}, {r['ride_height_m']:.2f}, "
                        f"{r['max_re']:+.3f}, {r['branch']}")
            ds = dh = None
            art = any(r is not None and in_artefacts(r, ranges) for r in (a, b))
            if a is not None and b is not None:
                ds, dh = b["speed_kn"] - a["speed_kn"], b["heel_deg"] - a["heel_deg"]
                key = ("same" if a["branch"] == b["branch"] else "other") + (
                    "_art" if art else "")
                groups[key].append((tws, twa, a, b))
            lines.append(f"| {tws} | {twa} | {cell(a)} | {cell(b)} | {_f(ds, '+.2f')} | "
                         f"{_f(dh, '+.2f')} | {'A' if art else ''} |")
    n_both = sum(len(g) for g in groups.values())
    lines += ["", "artefact ranges of the AVL tables (immersion [m]): " + ", ".join(
        f"{n} {lo:.2f}-{hi:.2f}" for n, (lo, hi) in ranges.items()),
        f"solved on both boats: {n_both} of {len(tws_list) * len(TWA_DEG)} points; same "
        f"branch at {len(groups['same']) + len(groups['same_art'])} ({len(groups['same_art'])}"
        f" of them in an artefact); different branches at "
        f"{len(groups['other']) + len(groups['other_art'])} ({len(groups['other_art'])} in "
        f"an artefact)"]
    for key, label in (("same", "clear of the artefacts"), ("same_art", "in an artefact")):
        for branch in sorted({a["branch"] for _, _, a, _ in groups[key]}):
            pairs = [(a, b) for _, _, a, b in groups[key] if a["branch"] == branch]
            lines += _stats(pairs, f"{branch}, {label} ({len(pairs)} points)")
    for key in ("other", "other_art"):
        for tws, twa, a, b in groups[key]:
            lines.append(f"- TWS {tws} kn TWA {twa}°: LL {a['branch']}, AVL {b['branch']} "
                         f"({a['speed_kn']:.2f} against {b['speed_kn']:.2f} kn"
                         f"{', in an artefact' if key == 'other_art' else ''})")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tws", type=int, nargs="*", default=list(TWS_KN),
                    help="the TWS rows [kn] to solve (default: the whole grid)")
    ap.add_argument("--json", type=Path, help="also write the raw figures here")
    ap.add_argument("--from-json", type=Path, help="report the figures of an earlier --json "
                                                   "instead of solving")
    args = ap.parse_args(argv)
    _ensure_tables()
    if args.from_json:
        raw = json.loads(args.from_json.read_text())
        res = {n: {tuple(int(v) for v in k.split(",")): p for k, p in r.items()}
               for n, r in raw.items()}
        args.tws = sorted({k[0] for k in res["LL"]})
    else:
        res = {name: solve(name, args.tws) for name in BOATS}
    if args.json:
        args.json.write_text(json.dumps({n: {f"{k[0]},{k[1]}": v for k, v in r.items()}
                                         for n, r in res.items()}, indent=1))
    print(report(res, args.tws, artefact_ranges()))


if __name__ == "__main__":
    main()
