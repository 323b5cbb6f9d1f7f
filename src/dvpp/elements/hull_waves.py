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


# --------------------------------------------------------------------------- pressure integration

def hull_panels(hull, cg_design, n_x=80, n_z=120):
    """Quadrilateral panels of the hull surface from its offsets, in Rb about ``cg_design``.

    Returns (centres (n, 3) [m], area vectors (n, 3) [m^2], normals pointing out of the hull,
    |a| = the panel area). The surface is resampled to ``n_x`` sections between the end
    stations and ``n_z`` heights (half-breadths linear between offset points, 0 outside a
    station's z range); both sides, the flat bottom of a section whose lowest point has a
    breadth, and the end sections' flat caps (a square transom or bow).
    """
    stations = sorted(hull.stations, key=lambda s: s.x)
    xs = np.array([s.x for s in stations], float)
    z_lo = min(float(np.min(s.z)) for s in stations)
    z_hi = max(float(np.max(s.z)) for s in stations)
    xg = np.linspace(xs[0], xs[-1], n_x + 1)
    zg = np.linspace(z_lo, z_hi, n_z + 1)
    hb_st = np.zeros((len(stations), n_z + 1))
    for j, s in enumerate(stations):
        z = np.asarray(s.z, float)
        hb = np.interp(zg, z, np.asarray(s.half_breadth, float))
        hb[(zg < z[0] - 1e-12) | (zg > z[-1] + 1e-12)] = 0.0
        hb_st[j] = hb
    hb = np.array([np.interp(x, xs, hb_st[:, k]) for x in xg for k in range(n_z + 1)])
    hb = hb.reshape(n_x + 1, n_z + 1)
    pos = np.asarray(hull.position, float) - np.asarray(cg_design, float)
    centres, areas = [], []

    def quad(p, outward=-1.0):
        # p: (4, 3) corners in order; area vector by the diagonals' cross product, turned out
        # of the hull (the side and bottom corners below run the other way round)
        a = outward * 0.5 * np.cross(p[2] - p[0], p[3] - p[1])
        centres.append(p.mean(axis=0) + pos)
        areas.append(a)

    for i in range(n_x):
        for k in range(n_z):
            for side in (1.0, -1.0):
                p = np.array([[xg[i], side * hb[i, k], zg[k]], [xg[i + 1], side * hb[i + 1, k], zg[k]],
                              [xg[i + 1], side * hb[i + 1, k + 1], zg[k + 1]],
                              [xg[i], side * hb[i, k + 1], zg[k + 1]]])
                if side < 0.0:
                    p = p[::-1]
                quad(p)
        # flat bottom under a section whose lowest height has a breadth
        if hb[i, 0] > 0.0 or hb[i + 1, 0] > 0.0:
            quad(np.array([[xg[i], -hb[i, 0], zg[0]], [xg[i + 1], -hb[i + 1, 0], zg[0]],
                           [xg[i + 1], hb[i + 1, 0], zg[0]], [xg[i], hb[i, 0], zg[0]]]))
    for i, sign in ((0, -1.0), (n_x, 1.0)):  # end caps, outward normal along -x / +x
        for k in range(n_z):
            p = np.array([[xg[i], -hb[i, k], zg[k]], [xg[i], hb[i, k], zg[k]],
                          [xg[i], hb[i, k + 1], zg[k + 1]], [xg[i], -hb[i, k + 1], zg[k + 1]]])
            if sign < 0.0:
                p = p[::-1]
            quad(p, 1.0)
    c, a = np.array(centres), np.array(areas)
    keep = np.linalg.norm(a, axis=1) > 0.0
    return c[keep], a[keep]


#: panel resolution of the time loop's pressure integration (sections x heights per side):
#: tests/validation/test_waves_loads.py checks it against the 60 x 150 reference
LOOP_PANELS = (40, 30)


def pack_pressure_panels(hulls, cg_design, hull_rows, on):
    """(n_hull, n_panel, layout.N_FK) pressure panels of every hull (``hull_panels`` at
    LOOP_PANELS), their counts and the method flag written into ``hull_rows``; an empty table
    (n_hull, 0, N_FK) when ``on`` is False (the added-volume method)."""
    from dvpp.core import layout as L

    if not on:
        return np.zeros((len(hulls), 0, L.N_FK))
    sets = [hull_panels(h, cg_design, *LOOP_PANELS) for h in hulls]
    out = np.zeros((len(hulls), max(c.shape[0] for c, _ in sets), L.N_FK))
    for i, (c, a) in enumerate(sets):
        out[i, :c.shape[0], L.FK_X:L.FK_Z + 1] = c
        out[i, :c.shape[0], L.FK_AX:L.FK_AZ + 1] = a
        hull_rows[i][L.H_NFK] = c.shape[0]
        hull_rows[i][L.H_FKM] = L.FKM_PRESSURE
    return out


def pressure_loads(centres_b, areas_b, x, t, wave, wave_par, rho=1025.0, g=9.81):
    """(F, M) [N, N m] in Rb about the CG of the incident-wave pressure on the hull panels.

    The pressure of the undisturbed incident wave, p = rho g (-z0 + p_D/(rho g)) with the
    Wheeler-stretched dynamic pressure of dvpp.core.waves, integrated over the panels whose
    centre is below the local surface (F = -sum p a). In calm water this is the buoyancy of the
    immersed hull; the difference with the calm-water value is the Froude-Krylov load, in all
    6 DOF and with the decay of the dynamic pressure with depth, to compare with the
    added-volume method (dvpp.core.hull_waves). A validation tool, in Python on any panel set:
    the time loop's kernel is dvpp.core.hull_waves.hull_pressure_loads. ``wave`` None is calm
    water (dvpp.environment.waves.calm_sea).
    """
    from dvpp.core.frames import rotation_zyx
    from dvpp.core.layout import PHI, PSI, THETA, X0, Y0, Z0
    from dvpp.core.waves import phase_scratch, sea_at

    r = np.zeros((3, 3))
    rotation_zyx(x[PHI], x[THETA], x[PSI], r)
    p0 = centres_b @ r.T + np.array([x[X0], x[Y0], x[Z0]])
    cs = phase_scratch(wave)
    out = np.zeros(8)
    f = np.zeros(3)
    m = np.zeros(3)
    for c_b, a_b, (px, py, pz) in zip(centres_b, areas_b, p0):
        if wave is not None:  # None: calm water, no surface elevation or dynamic pressure
            sea_at(wave, wave_par, px, py, pz, t, cs, out)
        if pz >= out[0]:
            continue  # above the local surface
        p = rho * g * (-pz + out[7])
        df = -p * a_b
        f += df
        m += np.cross(c_b, df)
    return f, m
