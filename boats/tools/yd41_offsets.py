"""Canoe-body offsets of the YD-41 (Larsson & Eliasson) from its published particulars.

    python boats/tools/yd41_offsets.py        # writes boats/data/yd41_canoe_offsets.csv

Particulars (shared/reference/08_yd41, as python-vpp 1.0 models the boat): LWL 11.90 m, BWL
3.18 m, canoe draught Tc 0.40 m, canoe volume 6.05 m^3, maximum section area 1.051 m^2 (hence
Cm = Amax/(BWL Tc) = 0.826 and Cp = Vc/(Amax LWL) = 0.484), wetted area 28.2 m^2, LOA 12.5 m,
BOA 4.2 m, freeboard 1.5 m fore and aft (python-vpp runVPP.py).

Not published there, assumed: LCB 3.5 % LWL aft of midship (the YD-40 worked example's value,
shared/reference/05_dsyhs_regression), sections and deck as below.

Form (x forward from the aft end of the waterline, z up from the design waterline, xi = x/LWL):

* waterline half-breadth b(xi) = BWL/2 F(xi; ab, cb) and canoe depth t(xi) = Tc F(xi; at, ct),
  F(xi; a, c) = xi^a (1 - xi)^c normalised to a maximum of 1 at xi_m = a/(a + c) (the same for
  both, so the maximum section is where both peak). The section area is then proportional to
  F(xi; ab + at, cb + ct): its exponents a, c are solved for Cp and LCB; the share of them given
  to the beam (``BEAM_SHARE``) sets the waterplane's fullness and is tuned to the wetted area;
* sections below the waterline are superellipses |y/b|^p + |z/t|^p = 1 with p solved for Cm
  (area coefficient Gamma(1+1/p)^2 / Gamma(1+2/p));
* above the waterline the half-breadth grows linearly to the deck at the freeboard, where it is
  BOA/2 (sin(pi (0.1 + 0.9 xi)))^0.5 (a deck fuller than the waterline, with a transom), never
  narrower than the waterline.

The hull's hydrostatics are checked against the particulars, and its righting arm, with the
vertical centre of gravity ``ZG`` below, against python-vpp's GZ curve, in
tests/validation/test_yd41_hull.py. ZG is not published: it is the one height that best fits
python-vpp's GZ at 10, 20 and 30 deg (least squares on the relative error, at the 6500 kg
displacement and zero trim); with a single parameter for three points the curve's shape is still
the hull's. BEAM_SHARE 0.35 and FLARE_POWER 0.3 were chosen on a small grid (share 0.30-0.45,
power 0.2-0.5) for the wetted area (within 3 %) and the GZ shape (within 5 %).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

LWL, BWL, TC, VC = 11.90, 3.18, 0.40, 6.05  # [m], [m], [m], [m^3]
AMAX, WSA = 1.051, 28.2  # [m^2]
BOA, FREEBOARD = 4.2, 1.5  # [m]
MASS = 6500.0  # [kg] python-vpp's total mass
RHO = 1025.0  # [kg/m^3]
LCB_AFT_OF_MIDSHIP = 0.035  # [-] fraction of LWL (assumed, see above)
CM = AMAX / (BWL * TC)
CP = VC / (AMAX * LWL)
BEAM_SHARE = 0.35  # share of the section-area exponents given to the beam (tuned to WSA)
ZG = 0.0749  # [m] vertical CG above the DWL (fitted to python-vpp's GZ, see above)
N_STATIONS = 41
FLARE_POWER = 0.3  # above the waterline hb = b + (deck - b) (z/freeboard)^FLARE_POWER
N_BELOW, N_ABOVE = 13, 4
OUT = Path(__file__).resolve().parents[1] / "data" / "yd41_canoe_offsets.csv"


def _beta_norm(xi, a, c):
    xm = a / (a + c)
    return (np.power(xi, a) * np.power(1.0 - xi, c)) / (xm ** a * (1.0 - xm) ** c)


def _cp_lcb(a, c):
    """Prismatic coefficient and LCB (fraction of LWL from the aft end) of F(xi; a, c)."""
    xm = a / (a + c)
    b = math.exp(math.lgamma(a + 1) + math.lgamma(c + 1) - math.lgamma(a + c + 2))
    return b / (xm ** a * (1.0 - xm) ** c), (a + 1.0) / (a + c + 2.0)


def section_exponents():
    """(a, c) of the section-area curve for CP and the LCB."""
    xb = 0.5 - LCB_AFT_OF_MIDSHIP

    def total(s):  # a + c = s, a from the LCB
        a = xb * (s + 2.0) - 1.0
        return _cp_lcb(a, s - a)[0] - CP

    s = brentq(total, 1.0, 20.0, xtol=1e-12)
    a = xb * (s + 2.0) - 1.0
    return a, s - a


def superellipse_p():
    """Exponent p of the sections for the midship coefficient CM."""
    f = lambda p: math.exp(2 * math.lgamma(1 + 1 / p) - math.lgamma(1 + 2 / p)) - CM
    return brentq(f, 1.01, 10.0, xtol=1e-12)


def stations(beam_share=BEAM_SHARE, n_stations=N_STATIONS, flare_power=None):
    """Station list [(x, z[], half_breadth[])] [m], x forward from the waterline's aft end."""
    flare_power = FLARE_POWER if flare_power is None else flare_power
    a, c = section_exponents()
    p = superellipse_p()
    xi = np.linspace(0.0, 1.0, n_stations)
    b = 0.5 * BWL * _beta_norm(xi, beam_share * a, beam_share * c)
    t = TC * _beta_norm(xi, (1 - beam_share) * a, (1 - beam_share) * c)
    deck = 0.5 * BOA * np.sin(np.pi * (0.1 + 0.9 * xi)) ** 0.5
    out = []
    for i in range(n_stations):
        ti = max(t[i], 0.005)  # end stations: a 5 mm deep sliver keeps z increasing
        u = np.linspace(0.0, 1.0, N_BELOW)  # keel -> waterline
        zs = -ti * np.cos(0.5 * np.pi * u)  # dense near the keel, where the section turns
        hb = b[i] * np.power(np.clip(1.0 - np.power(np.abs(zs) / ti, p), 0.0, 1.0), 1.0 / p)
        hd = max(deck[i], b[i])
        za = np.linspace(0.0, FREEBOARD, N_ABOVE + 1)[1:]
        z = np.round(np.concatenate([zs, za]), 4)  # the CSV's 0.1 mm resolution
        h = np.round(np.concatenate([hb, b[i] + (hd - b[i]) * (za / FREEBOARD) ** flare_power]), 4)
        keep = np.concatenate([[True], np.diff(z) > 0.0])  # shallow end stations: no repeated z
        out.append((round(float(xi[i] * LWL), 4), z[keep], h[keep]))
    return out


def write_csv(path=OUT, st=None):
    st = stations() if st is None else st
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["x_m", "z_m", "half_breadth_m"])
        for x, zs, hb in st:
            for z, h in zip(zs, hb):
                w.writerow([f"{x:.4f}", f"{z:.4f}", f"{h:.4f}"])
    return path


if __name__ == "__main__":
    print(write_csv())
