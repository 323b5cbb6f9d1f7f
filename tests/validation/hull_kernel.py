"""Small packed one-hull models for calling dvpp.core.hull.hull_loads directly.

The hydrostatic table is a single 2 x 2 x 2 cell holding the same V, S, T and moments at every
node, so trilinear interpolation returns them exactly at any pose: the hull's load formulas
are then seen alone (test_hull_ittc1957_residuary.py, test_hull_jones_munk.py).
"""

import numpy as np

from dvpp.core.hull import hull_loads
from dvpp.core.layout import N_DIAG, N_HS
from dvpp.core.model import HullData, HullWork, SeaData
from dvpp.environment.waves import calm_sea
from dvpp.core.waves import N_PROBE_COL
from dvpp.core.layout import (H_FORM, H_LWL, H_NRR, H_OX, H_OZ, H_PLO, H_PSTEP, H_TLO,
                              H_TSTEP, H_ZLO, H_ZSTEP, HT_DEPTH, HT_MX, HT_MY, HT_MZ, HT_VOL,
                              HT_WET, N_FK, N_HT, N_HULL_PAR, N_STATE, R, U, V, W, Z0)

RHO, G = 1025.0, 9.81  # [kg/m^3], [m/s^2]
NU = 1.0e-6  # [m^2/s]: a round viscosity makes Re = 1e7, 1e8, 1e9 exact decimal speeds
LWL = 10.0  # [m]
VOL, WET = 8.0, 30.0  # [m^3], [m^2] held by the one-cell table
FROUDE = [0.0, 0.2, 0.4, 0.6]  # residuary table of the test hull
RR_W = [0.0, 0.004, 0.012, 0.008]


def one_cell_hull(form=0.1, depth=0.0, origin=(0.0, 0.0, 0.0), rr=RR_W, moments=(0.0, 0.0, 0.0)):
    """Packed arrays of one hull whose table returns V, S, T and V r_B - V r_O everywhere."""
    par = np.zeros((1, N_HULL_PAR))
    par[0, H_OX:H_OZ + 1] = origin
    par[0, H_LWL] = LWL
    par[0, H_FORM] = form
    par[0, H_NRR] = len(FROUDE)
    par[0, H_ZLO], par[0, H_ZSTEP] = -5.0, 10.0
    par[0, H_TLO], par[0, H_TSTEP] = -1.0, 2.0
    par[0, H_PLO], par[0, H_PSTEP] = -1.0, 2.0
    tab = np.zeros((1, 2, 2, 2, N_HT))
    tab[..., HT_VOL] = VOL
    tab[..., HT_MX], tab[..., HT_MY], tab[..., HT_MZ] = moments
    tab[..., HT_WET] = WET
    tab[..., HT_DEPTH] = depth
    return par, tab, np.array([FROUDE], float), np.array([rr], float)


def run_hull(par, tab, fn, rr, x, nu=NU):
    """Loads (6) in Rb about the CG and diagnostics (5) of the hull, level attitude."""
    tau, elem, diag = np.zeros(6), np.zeros((1, 6)), np.zeros((1, N_DIAG))
    wave, wave_par = calm_sea()  # calm water (wave None): no Froude-Krylov
    hull = HullData(par, tab, fn, rr, np.zeros((1, 1, N_HS)), np.zeros((1, 0, N_FK)),
                    np.zeros((1, 2, 4)), np.zeros((0, 2)), np.zeros((0, 6)), np.zeros(1),
                    np.zeros((1, 6, 6)), np.zeros((1, 6, 6)))
    hwork = HullWork(np.zeros(N_HT), np.zeros(3), np.zeros(3), np.zeros((2, 2)),
                     np.zeros((1, 2)), np.zeros(1), np.zeros(6), np.zeros((6, 6)), np.zeros(1),
                     np.zeros((1, 6)), np.zeros(6), np.zeros(1))
    sea = SeaData(wave_par, np.zeros((6, 1)), np.zeros((1, N_PROBE_COL)),
                  np.zeros((1, N_PROBE_COL)), np.zeros((1, N_PROBE_COL)))
    hull_loads(0, x, np.eye(3), hull, hwork, RHO, G, nu, True, tau, elem, diag, 0, 0.0, wave,
               sea)
    np.testing.assert_array_equal(tau, elem[0])
    return elem[0], diag[0]


def state(u=0.0, v=0.0, w=0.0, r=0.0):
    x = np.zeros(N_STATE)
    x[Z0] = -0.3
    x[U], x[V], x[W], x[R] = u, v, w, r
    return x
