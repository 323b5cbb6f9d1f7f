"""Hull stations -> the added-volume Froude-Krylov table of dvpp.core.hull_waves.

Per offset station: its origin (offsets z = 0 on the hull's centreline) in Rb, the length of
the slice it stands for (half the distance to each neighbour: trapezoidal weights over the
stations' span) and its cumulative section area C(z) = int 2 b(z') dz' on a regular grid of
layout.N_HS_Z heights spanning all the hull's offsets. Between offset points the half-breadth
is linear in z; there is no section below a station's lowest point nor above its highest
(deck), where C is constant.
"""

import numpy as np

from dvpp.core.layout import (HS_C0, HS_DX, HS_X, HS_Y, HS_Z, HS_ZLO, HS_ZSTEP, N_HS, N_HS_Z)

N_FINE = 2001  # fine grid of the C(z) quadrature


def cumulative_section_area(z_pts, hb_pts, z_grid):
    """C(z) [m^2] at ``z_grid`` [m] of a section with half-breadths ``hb_pts`` at ``z_pts``."""
    z_pts = np.asarray(z_pts, float)
    hb_pts = np.asarray(hb_pts, float)
    fine = np.linspace(z_grid[0], z_grid[-1], N_FINE)
    # the exact nodes of the section, so that the piecewise-linear breadth is integrated exactly
    fine = np.union1d(fine, z_pts[(z_pts > z_grid[0]) & (z_pts < z_grid[-1])])
    b = np.interp(fine, z_pts, 2.0 * hb_pts, left=0.0, right=0.0)
    b[(fine < z_pts[0]) | (fine > z_pts[-1])] = 0.0
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (b[1:] + b[:-1]) * np.diff(fine))])
    return np.interp(z_grid, fine, cum)


def pack_hull_stations(hull, cg_design):
    """(n_station, N_HS) added-volume table of a validated hull (module doc), Rb about the
    design CG ``cg_design`` [m]."""
    stations = sorted(hull.stations, key=lambda s: s.x)
    xs = np.array([s.x for s in stations], float)
    z_lo = min(float(np.min(s.z)) for s in stations)
    z_hi = max(float(np.max(s.z)) for s in stations)
    z_grid = np.linspace(z_lo, z_hi, N_HS_Z)
    edges = np.concatenate([[xs[0]], 0.5 * (xs[1:] + xs[:-1]), [xs[-1]]])
    pos = np.asarray(hull.position, float) - np.asarray(cg_design, float)
    out = np.zeros((len(stations), N_HS))
    for j, s in enumerate(stations):
        out[j, HS_X] = pos[0] + xs[j]
        out[j, HS_Y] = pos[1]
        out[j, HS_Z] = pos[2]
        out[j, HS_DX] = edges[j + 1] - edges[j]
        out[j, HS_ZLO] = z_lo
        out[j, HS_ZSTEP] = (z_hi - z_lo) / (N_HS_Z - 1)
        out[j, HS_C0:HS_C0 + N_HS_Z] = cumulative_section_area(s.z, s.half_breadth, z_grid)
    return out
