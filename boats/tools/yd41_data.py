"""Data tables of boats/yd41.yaml (run once; the outputs are committed).

    python boats/tools/yd41_data.py [path/to/shared/reference]

* Sail coefficient tables (awa_deg, cl, cd) from python-vpp's ORC "high" curves for the main,
  jib and asymmetric kite (shared/reference/06_sail_coefficients/pythonvpp_{main,jib,kite}.dat:
  marinlauber/Python-VPP dat/*.dat, commit 38f947a5; rows: header, kpp constant, AWA, Cd, Cl)
  -> boats/data/yd41_{main,jib,kite}_pythonvpp.csv.
* The residuary resistance table of the canoe body, Rr/(rho g Vc) vs Fn, from the DSYHS
  regressions (dvpp.preprocess.dsyhs): Keuning & Sonnenberg 1998 upright bare hull plus the K&S
  1998 keel residuary converted to the canoe body's weight, on the particulars *measured* on the
  generated hull (boats/tools/yd41_offsets.py; dvpp's hydrostatics at the DWL). Printed as the
  YAML lines of boats/yd41.yaml's ``residuary``.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import yd41_offsets as hull  # noqa: E402

DATA = Path(__file__).resolve().parents[1] / "data"
SAILS = {"main": "pythonvpp_main.dat", "jib": "pythonvpp_jib.dat", "kite": "pythonvpp_kite.dat"}

# Keel of python-vpp's YD-41 (runVPP.py: Keel(Cu=1.00, Cl=0.78, Span=1.90)); 20 % thick
# (python-vpp's Keel default Tc_ratio 0.20); volume 0.666 c t span (python-vpp's estimate with
# t = 0.2 c); centre of buoyancy at 45 % of the span below the canoe body (trapezoid, tip
# chord 0.78 of the root).
KEEL_ROOT, KEEL_TIP, KEEL_SPAN, KEEL_TC = 1.00, 0.78, 1.90, 0.20
T_TOTAL = 2.30  # [m] python-vpp Tmax


def sail_table(path):
    rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
    awa, cd, cl = ([float(v) for v in row if v.strip()] for row in rows[1:4])
    if not (len(awa) == len(cd) == len(cl)):
        raise ValueError(f"{path}: AWA, Cd, Cl rows differ in length")
    return awa, cl, cd


def write_sails(ref):
    out = []
    for name, dat in SAILS.items():
        awa, cl, cd = sail_table(ref / "06_sail_coefficients" / dat)
        p = DATA / f"yd41_{name}_pythonvpp.csv"
        with open(p, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["awa_deg", "cl", "cd"])
            for a, l, d in zip(awa, cl, cd):
                w.writerow([f"{a:g}", f"{l:g}", f"{d:g}"])
        out.append(p)
    return out


def measured_particulars():
    """dsyhs.HullParticulars of the generated canoe body at the DWL (dvpp's hydrostatics)."""
    from dvpp.core import hydrostatics as hs
    from dvpp.preprocess.dsyhs import HullParticulars
    from dvpp.preprocess.hull_geometry import pack_stations

    st = hull.stations()
    o = np.empty(hs.N_OUT)
    hs.hull_properties(*pack_stations(st), 0.0, 0.0, 0.0, o)
    v, aw = o[hs.IDX_VOLUME], o[hs.IDX_WATERPLANE_AREA]
    amax = max(2.0 * np.trapezoid(hb[z <= 0.0], z[z <= 0.0]) for _, z, hb in st)
    lwl = o[hs.IDX_LWL]
    return HullParticulars(lwl=lwl, bwl=hull.BWL, tc=o[hs.IDX_DEPTH], vc=v, cp=v / (amax * lwl),
                           cm=amax / (hull.BWL * o[hs.IDX_DEPTH]),
                           lcb_fpp=lwl - o[hs.IDX_VX] / v, lcf_fpp=lwl - o[hs.IDX_AX] / aw,
                           aw=aw, sc=o[hs.IDX_WETTED_AREA])


def keel():
    from dvpp.preprocess.dsyhs import KeelParticulars

    c = 0.5 * (KEEL_ROOT + KEEL_TIP)
    vk = 0.666 * c * KEEL_TC * c * KEEL_SPAN
    return KeelParticulars(t_total=T_TOTAL, vk=vk, zcbk=hull.TC + 0.45 * KEEL_SPAN)


def residuary():
    from dvpp.preprocess.dsyhs import residuary_table

    h = measured_particulars()
    fn, rr = residuary_table(h, heel_deg=(0.0,), model="ks1998", keel=keel())
    return h, fn, rr[0]


def main():
    ref = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[3] / "shared/reference"
    for p in write_sails(ref):
        print(p)
    h, fn, rr = residuary()
    print(f"# particulars measured: {h}")
    print("froude: [" + ", ".join(f"{f:.3f}" for f in fn) + "]")
    print("rr_over_weight: [" + ", ".join(f"{r:.6f}" for r in rr) + "]")


if __name__ == "__main__":
    main()
