"""Generate the data tables of the example boats (run once; the outputs are committed).

    python boats/tools/make_data.py [path/to/orc_ims_sail_coefficients_ydeos.csv]

* Hull offsets (x_m, z_m, half_breadth_m) of parametric slender hulls: waterline half-breadth
  b(xi) = B/2 sin(pi (0.15 + 0.85 xi))^0.6 (xi = x / L from the transom: a 62 % transom and a
  fine entry, maximum beam at 41 % L), canoe-body depth T(xi) = T sin(pi (0.1 + 0.9 xi))^0.5,
  elliptical sections below the design waterline y = b sqrt(1 - (z/T)^2) and a 10 % flare up to
  the deck. z is up from the design waterline, x forward from the transom.
* Sail coefficient tables (awa_deg, cl, cd) copied from the ORC VPP 2013 tables transcribed in
  shared/reference/06_sail_coefficients (main "high", jib "high", asymmetric spinnaker on the
  centreline, used here for the gennaker; code zero, used for the J0 of the foilers).
"""

import csv
import math
import sys
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parents[1] / "data"

HULLS = {
    # name: (length, waterline beam, canoe depth, freeboard to deck)
    "ultime32_central": (32.0, 2.3, 0.65, 2.2),
    "ultime32_float": (30.0, 1.7, 0.70, 2.3),
    "ultime30_central": (30.0, 2.2, 0.62, 2.1),
    "ultime30_float": (28.0, 1.6, 0.66, 2.2),
}
N_STATIONS = 25
N_BELOW, N_ABOVE = 9, 4

SAILS = {
    "orc2013_main_high.csv": "ORC2013_main_high",
    "orc2013_jib_high.csv": "ORC2013_jib_high",
    "orc2013_asym_spinnaker_centreline.csv": "ORC2013_asym_spinnaker_centreline",
    "orc2013_code_zero.csv": "ORC2013_code_zero",
}


def hull_offsets(length, beam, depth, freeboard):
    rows = []
    for xi in np.linspace(0.0, 1.0, N_STATIONS):
        b = 0.5 * beam * math.sin(math.pi * (0.15 + 0.85 * xi)) ** 0.6
        t = max(depth * math.sin(math.pi * (0.1 + 0.9 * min(xi, 0.999))) ** 0.5, 0.05 * depth)
        if xi == 1.0:
            b = 0.0
        angles = np.linspace(0.0, 0.5 * math.pi, N_BELOW)
        for a in angles:  # keel (z = -t) to waterline (z = 0)
            rows.append((xi * length, -t * math.cos(a), b * math.sin(a)))
        for z in np.linspace(0.0, freeboard, N_ABOVE + 1)[1:]:
            rows.append((xi * length, z, b * (1.0 + 0.1 * z / freeboard)))
    return rows


def main():
    DATA.mkdir(exist_ok=True)
    for name, dims in HULLS.items():
        with open(DATA / f"{name}_offsets.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["x_m", "z_m", "half_breadth_m"])
            for x, z, hb in hull_offsets(*dims):
                w.writerow([f"{x:.4f}", f"{z:.4f}", f"{hb:.4f}"])
    ref = Path(sys.argv[1]) if len(sys.argv) > 1 else (
        Path(__file__).resolve().parents[3] / "shared/reference/06_sail_coefficients"
        / "orc_ims_sail_coefficients_ydeos.csv")
    table = {}
    with open(ref) as f:
        for row in csv.DictReader(f):
            table.setdefault(row["sail"], {}).setdefault(row["quantity"], []).append(
                (float(row["AWA_deg"]), float(row["value"])))
    for out, sail in SAILS.items():
        cl = dict(table[sail]["Cl_max"])
        cd = dict(table[sail]["Cd_p"])
        with open(DATA / out, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["awa_deg", "cl", "cd"])
            for awa in sorted(cl):
                w.writerow([awa, cl[awa], cd[awa]])


if __name__ == "__main__":
    main()
