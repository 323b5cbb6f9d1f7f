"""Froude-Krylov load of a hull in waves (numba): the added-volume method (thesis §II.5.3) or
the incident-wave pressure integrated over the hull's panels, selected per scenario
(``waves.froude_krylov``, hull_par[h, H_FKM]).

**Added volume** (:func:`hull_wave_loads`).

The hull is cut into its offset stations, each standing for a slice of length dx (trapezoidal
weights). Per slice, the cumulative section area C(z) = int 2 b(z') dz' over the station's
local height z (offsets frame, tabulated on a regular grid, dvpp.elements.hull_waves) gives
the volume between the calm surface and the local wave surface eta (at the station's
horizontal earth position, dvpp.core.waves):

    dV = dx [C(z_w) - C(z_c)],   z_c = (0 - z_s) / c,   z_w = (eta - z_s) / c,

with z_s the earth height of the station's origin and c = cos(phi) cos(theta) the vertical
component of z_b (the section is taken as seen along its own z axis). The added (or, in a
trough, removed) volume carries the hydrostatic force rho g dV, vertical in R0, at the station;
its moment about the CG uses the station's position, so heave, pitch and, through the floats'
lateral offsets, roll are loaded.

This is the thesis's method: the incident-wave pressure is represented by the hydrostatic head
of the displaced surface alone (no e^{kz} decay of the dynamic pressure with depth, i.e. the
long-wave / shallow-draught limit; the Smith effect is left out), no horizontal Froude-Krylov
force, and no diffraction (valid for waves short against the hull, Gerritsma 1991; growing
error for long waves). The calm-water hull loads (dvpp.core.hull) are unchanged.

**Pressure integration** (:func:`hull_pressure_loads`). The hull surface is cut into flat
panels from its offsets (dvpp.elements.hull_waves.hull_panels: both sides, the flat bottom, the
end caps; centre c and outward area vector a in Rb). Each panel whose centre is below the local
surface eta (at the centre's horizontal earth position) carries the undisturbed incident
pressure p = rho g (-z + p_D / (rho g)), p_D the Wheeler-stretched dynamic pressure of
dvpp.core.waves, and each panel below the calm surface the calm hydrostatic pressure
p_0 = -rho g z; the Froude-Krylov load is F = -sum (p - p_0) a, with its moment c x F about the
CG: 6 DOF, with the e^{kz} decay of the dynamic pressure (the Smith effect) that the
added-volume method leaves out, the horizontal forces and the yaw moment. The calm part is
subtracted panel by panel, so the panels' own discretisation of the buoyancy (a panel counts
whole or not at all) cancels and the calm-water buoyancy stays the hydrostatic table's. Left
out as in the added-volume method: diffraction (the hull's disturbance of the wave) and the
pressure's second-order terms. A panel above the highest crest (WP_AMAX) is skipped, so a
flying hull costs one height per panel.

In the added-volume method a hull whose stations the probes of its last evaluation prove dry
(dvpp.core.waves, "Probes") costs one bound per station and no evaluation of the sea; the
pressure integration evaluates every panel below the highest crest at every call.
"""

import math

from numba import njit

from .frames import cross, earth_xy
from .jit import hot_kernel
from .layout import (FK_AX, FK_AY, FK_AZ, FK_X, FK_Y, FK_Z, H_NFK, H_NST, HS_C0, HS_DX, HS_X,
                     HS_Y, HS_Z, HS_ZLO, HS_ZSTEP, N_HS_Z, Z0)
from .waves import (STEP_TOL, WP_AMAX, elevation, elevation_step, pressure_head, probe_store,
                    surface_upper_bound)


@njit(cache=True, error_model="numpy", inline="always")
def section_area_below(hull_st, h, j, z):
    """C(z) [m^2]: the section area of station ``j`` of hull ``h`` below its local height z."""
    u = (z - hull_st[h, j, HS_ZLO]) / hull_st[h, j, HS_ZSTEP]
    if u <= 0.0:
        return 0.0
    if u >= N_HS_Z - 1:
        return hull_st[h, j, HS_C0 + N_HS_Z - 1]
    i = int(u)
    f = u - i
    return (1.0 - f) * hull_st[h, j, HS_C0 + i] + f * hull_st[h, j, HS_C0 + i + 1]


@njit(cache=True, error_model="numpy", inline="always")
def stations_proved_dry(h, x, r_0b, hull_par, hull_st, t, wave_par, probe, row0):
    """True if every station of hull ``h`` has its keel above the calm surface and above any
    crest (the sum of the amplitudes) or the bound its ``probe`` row (``row0`` + station) gives now
    (dvpp.core.waves, "Probes"): every slice's added volume is then zero, and the hull needs no
    evaluation of the sea."""
    c = r_0b[2, 2]
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    amax = wave_par[WP_AMAX]
    for j in range(int(hull_par[h, H_NST])):
        rx, ry, rz = hull_st[h, j, HS_X], hull_st[h, j, HS_Y], hull_st[h, j, HS_Z]
        z_keel = x[Z0] + e0 * rx + e1 * ry + e2 * rz + hull_st[h, j, HS_ZLO] * c
        if z_keel >= amax:
            continue
        if z_keel < 0.0:
            return False
        x0, y0 = earth_xy(x, r_0b, rx, ry, rz)
        if z_keel <= surface_upper_bound(probe, row0 + j, wave_par, x0, y0, t) + STEP_TOL:
            return False
    return True


@hot_kernel
def hull_wave_loads(h, x, r_0b, hull_par, hull_st, rho, g, t, wave, wave_par, cs, probe, row0):
    """(fx, fy, fz, mx, my, mz): the added-volume Froude-Krylov load [N, N m] of hull ``h`` in
    Rb about the CG at time ``t`` [s] (module doc); ``probe`` rows ``row0`` + station the hull's
    probes: when they prove every station dry (:func:`stations_proved_dry`) the load is zero
    without evaluating the sea, else each station's elevation refreshes its row."""
    fx = fy = fz = mx = my = mz = 0.0
    c = r_0b[2, 2]
    if c < 0.1:
        return fx, fy, fz, mx, my, mz  # beyond 84 deg of heel or trim: not defined
    if stations_proved_dry(h, x, r_0b, hull_par, hull_st, t, wave_par, probe, row0):
        return fx, fy, fz, mx, my, mz
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    amax = wave_par[WP_AMAX]
    j_prev = -1  # last station whose phases are in cs (stations along x_b: dx only)
    # the step lengths whose phasors cs holds in its two slots: offsets rounded to the mm
    # space their stations unevenly (ultime32's central hull: 1.3333 and 1.3334 m), so that
    # a single slot would take a cos/sin pair per component at every other station
    step = (math.nan, math.nan)
    next_slot = 0
    for j in range(int(hull_par[h, H_NST])):
        rx, ry, rz = hull_st[h, j, HS_X], hull_st[h, j, HS_Y], hull_st[h, j, HS_Z]
        z_s = x[Z0] + e0 * rx + e1 * ry + e2 * rz
        if z_s + hull_st[h, j, HS_ZLO] * c >= amax:
            j_prev = -1
            continue  # the station's keel is above any crest
        x0, y0 = earth_xy(x, r_0b, rx, ry, rz)
        if j_prev < 0:
            eta = elevation(wave, wave_par, x0, y0, t, cs)
        else:
            dx = rx - hull_st[h, j_prev, HS_X]
            if abs(dx - step[0]) < STEP_TOL:
                slot, same = 0, True
            elif abs(dx - step[1]) < STEP_TOL:
                slot, same = 1, True
            else:
                slot, same = next_slot, False
                step = (dx, step[1]) if slot == 0 else (step[0], dx)
                next_slot = 1 - slot
            eta = elevation_step(wave, wave_par, r_0b[0, 0] * dx, r_0b[1, 0] * dx, t, cs, same,
                                 slot)
        probe_store(probe, row0 + j, wave_par, x0, y0, t, eta)
        j_prev = j
        dv = hull_st[h, j, HS_DX] * (section_area_below(hull_st, h, j, (eta - z_s) / c)
                                     - section_area_below(hull_st, h, j, -z_s / c))
        f = rho * g * dv
        sx, sy, sz = f * e0, f * e1, f * e2
        fx += sx
        fy += sy
        fz += sz
        mx += ry * sz - rz * sy
        my += rz * sx - rx * sz
        mz += rx * sy - ry * sx
    return fx, fy, fz, mx, my, mz


@hot_kernel
def hull_pressure_loads(h, x, r_0b, hull_par, hull_fk, rho, g, t, wave, wave_par, cs):
    """(fx, fy, fz, mx, my, mz): the Froude-Krylov load [N, N m] of hull ``h`` by pressure
    integration over its panels, in Rb about the CG at time ``t`` [s] (module doc)."""
    fx = fy = fz = mx = my = mz = 0.0
    amax = wave_par[WP_AMAX]
    rg = rho * g
    for j in range(int(hull_par[h, H_NFK])):
        cx, cy, cz = hull_fk[h, j, FK_X], hull_fk[h, j, FK_Y], hull_fk[h, j, FK_Z]
        z0 = x[Z0] + r_0b[2, 0] * cx + r_0b[2, 1] * cy + r_0b[2, 2] * cz
        if z0 >= amax and z0 >= 0.0:
            continue  # above any crest and above the calm surface
        x0, y0 = earth_xy(x, r_0b, cx, cy, cz)
        eta = elevation(wave, wave_par, x0, y0, t, cs)
        dp = 0.0  # (p - p_0) / (rho g) [m]
        if z0 < eta:
            dp = -z0 + pressure_head(wave, wave_par, z0, eta, t, cs)
        if z0 < 0.0:
            dp += z0
        if dp == 0.0:
            continue
        f = -rg * dp
        sx, sy, sz = f * hull_fk[h, j, FK_AX], f * hull_fk[h, j, FK_AY], f * hull_fk[h, j, FK_AZ]
        fx += sx
        fy += sy
        fz += sz
        dmx, dmy, dmz = cross(cx, cy, cz, sx, sy, sz)
        mx += dmx
        my += dmy
        mz += dmz
    return fx, fy, fz, mx, my, mz
