"""The YD-41's canoe body on a response surface from towing-tank data (issue 21 item 4):
boats/yd41_delft.yaml flies its hull on boats/data/yd41_canoe_delft.csv. Rebuilt by

    python boats/tools/yd41_delft.py        (or: make tables)

1. **Runs** (boats/data/yd41_delft_runs.csv): the measured residuary resistance per unit weight
   of the Delft Systematic Yacht Hull Series model nearest the YD-41's canoe body in the
   series' five form parameters (Gerritsma, Onnink & Versluis 1981; UCI "Yacht
   Hydrodynamics", tests/data/dsyhs/yacht_hydrodynamics.csv: 14 Fn, 0.125-0.45), each
   parameter scaled by its range over the series, applied to the YD-41's canoe weight
   (rho g Vc, Vc measured on the generated hull, boats/tools/yd41_data.py), plus the ITTC-57
   friction on its wetted area with the boat file's form factor (1 + k = 1.08), as a drag
   along the flow; and the exact zero at rest. Upright, zero leeway: the data have no heel,
   leeway or sinkage, so the table gives no side force, no moments (``not_provided``) and
   its keel and rudder carry all the side force.
2. **Table**: ``dvpp surfaces fit`` of those runs over ``speed`` (auto method: a cubic
   polynomial), written as a CSV on its grid (small; committed with this script).
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
DATA = ROOT / "boats" / "data"
UCI = ROOT / "tests" / "data" / "dsyhs" / "yacht_hydrodynamics.csv"
RHO, G, NU = 1025.0, 9.81, 1.19e-6  # boats/yd41.yaml environment (dvpp defaults)
FORM_FACTOR = 0.08  # boats/yd41.yaml hulls[0].form_factor
CG = "5.553 m, 0 m, 0.0353 m"  # not used by a flow-frame drag through the CB; the design CG


def nearest_delft_hull(h):
    """(index, its 5 parameters, its (Fn, 1000 Rr/(rho g Vc)) rows) of the series model nearest
    the particulars ``h`` (dvpp.preprocess.dsyhs.HullParticulars)."""
    with open(UCI) as f:
        rows = np.array([[float(v) for v in r.values()] for r in csv.DictReader(f)])
    rows = np.vstack([rows[:4 * 14], rows[5 * 14:]])  # hull #5 is a copy of #4 (SOURCE.md)
    params = rows[::14, :5]
    lcb_pct = 100.0 * (0.5 * h.lwl - h.lcb_fpp) / h.lwl  # % LWL from midship, + forward
    mine = np.array([lcb_pct, h.cp, h.lwl / h.vc ** (1 / 3), h.bwl / h.tc, h.lwl / h.bwl])
    span = params.max(axis=0) - params.min(axis=0)
    i = int(np.argmin(np.sum(((params - mine) / span) ** 2, axis=1)))
    return i, params[i], rows[14 * i:14 * i + 14, 5:7], mine


def runs(path):
    sys.path.insert(0, str(HERE))
    from yd41_data import measured_particulars

    h = measured_particulars()
    i, p, fn_rr, mine = nearest_delft_hull(h)
    lines = [f"# Delft series model {i + 1} of tests/data/dsyhs/yacht_hydrodynamics.csv "
             f"(LCB {p[0]}, Cp {p[1]}, L/Vc^(1/3) {p[2]}, B/T {p[3]}, L/B {p[4]}), nearest the "
             f"YD-41 canoe (LCB {mine[0]:.2f}, Cp {mine[1]:.3f}, L/Vc^(1/3) {mine[2]:.2f}, "
             f"B/T {mine[3]:.2f}, L/B {mine[4]:.2f}); boats/tools/yd41_delft.py",
             f"# Rr scaled to the YD-41 canoe weight rho g Vc = {RHO * G * h.vc:.1f} N, plus "
             f"ITTC-57 friction on Sc = {h.sc:.2f} m^2 with 1 + k = {1 + FORM_FACTOR}",
             "# frame: flow", f"# reference_point: {CG}",
             "speed [m/s],fx [N],rr_measured [N],rf_ittc [N]", "0.0,0.0,0.0,0.0"]
    for fn, rr in fn_rr:
        v = fn * math.sqrt(G * h.lwl)
        rr_n = rr / 1000.0 * RHO * G * h.vc
        cf = 0.075 / (math.log10(v * h.lwl / NU) - 2.0) ** 2
        rf = 0.5 * RHO * v * v * h.sc * (1.0 + FORM_FACTOR) * cf
        lines.append(f"{v:.6f},{rr_n + rf:.3f},{rr_n:.3f},{rf:.3f}")
    path.write_text("\n".join(lines) + "\n")
    return path


def main():
    from dvpp.surfaces.fit import fit_table

    data = runs(DATA / "yd41_delft_runs.csv")
    out = DATA / "yd41_canoe_delft.csv"
    report = fit_table(data, "hull", ["speed"], ["fx"], out, method="rbf", nodes=25,
                       source="DSYHS tank data (Gerritsma et al. 1981) via "
                              "boats/tools/yd41_delft.py")
    for suffix in (".fit.json", ".fit.png"):  # the report stays out of the repository
        out.with_suffix(suffix).unlink()
    print(data, out, report["outputs"]["fx"])


if __name__ == "__main__":
    main()
