"""The wetted part of one appendage strip and its local flow (numba, shared by both load models).

A strip of the first panel still partly inside the hull (retraction) keeps its outer part; the
immersed fraction of a strip is found from the earth heights of its two ends relative to the
local surface eta (z0 = eta, the calm surface eta = 0 without waves; thesis eq. 60-61) and its
load point moves to the centre of the immersed part (thesis §II.4.1, partly emerged
appendage). The relative water velocity at the load point includes the rotation of the boat
and the orbital velocity of the waves, V = u_w - (v + omega ^ r) (Rb, [m/s], eq. 62).

In waves the surface is taken as the plane z0 = eta(strip centre) across one strip (a strip is
a few tens of centimetres long, the shortest waves metres), and the orbital velocity and the
water acceleration are those of the Wheeler-stretched field at the centre of the wet part
(dvpp.core.waves).
"""

import math

from numba import njit

from .frames import earth_xy
from .jit import hot_kernel
from .layout import (G_CX, G_CY, G_CZ, G_NX, G_NY, G_NZ, G_RX, G_RY, G_RZ, G_SX, G_SY, G_SZ, P,
                     Q, R, S_ALONG, S_CHORD, S_DS, S_THICK, U, V, W, Z0)
from .waves import (STEP_TOL, WP_AMAX, elevation, elevation_step, kinematics, probe_store,
                    surface_upper_bound)


@njit(cache=True, error_model="numpy", inline="always")
def strips_proved_dry(s0, n, x, r_0b, geo, strips, t, wave_par, probe):
    """True if each of the ``n`` strips from ``s0`` (one appendage, placed in ``geo``) has its
    lowest end above any crest (the sum of the amplitudes) or above the bound its ``probe`` row
    gives now (dvpp.core.waves, "Probes"): :func:`wetted_part` would find every strip dry, so
    the appendage needs no evaluation of the sea."""
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    amax = wave_par[WP_AMAX]
    for i in range(s0, s0 + n):
        rx, ry, rz = geo[i, G_RX], geo[i, G_RY], geo[i, G_RZ]
        half = abs(0.5 * strips[i, S_DS] * (e0 * geo[i, G_SX] + e1 * geo[i, G_SY] + e2 * geo[i, G_SZ]))
        z_low = x[Z0] + e0 * rx + e1 * ry + e2 * rz - half
        if z_low >= amax:
            continue
        x0, y0 = earth_xy(x, r_0b, rx, ry, rz)
        if z_low <= surface_upper_bound(probe, i, wave_par, x0, y0, t) + STEP_TOL:
            return False
    return True


@hot_kernel
def chained_elevation(i, x, r_0b, geo, strips, t, wave, wave_par, cs, chain, probe):
    """(eta, chain'): the surface elevation eta [m] above the centre of strip ``i`` (earth
    horizontal position), along the strips of one appendage, reusing the phases of the
    previous strip (dvpp.core.waves.elevation_step) when the strips are equally spaced.

    0 when the strip cannot reach the water, whatever the waves (its lowest end above the
    sum of the amplitudes): the strip is then dry in :func:`wetted_part` without evaluating
    the sea. ``chain`` = (i_prev, eta_prev, sx, sy, sz): the last strip evaluated (-1:
    none, the phases in ``cs`` are not usable), its elevation and the last step [m, Rb]. Each
    elevation evaluated goes to the strip's ``probe`` row (:func:`strips_proved_dry`).

    Called, not inlined (as :func:`water_motion_b`): the appendage kernels call it from three
    places, and inlined it was compiled in each (docs/performance.md, "Waves: probes prove the
    dry elements dry", compile time)."""
    i_prev, eta_prev, sx, sy, sz = chain
    rx, ry, rz = geo[i, G_RX], geo[i, G_RY], geo[i, G_RZ]
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    z_mid = x[Z0] + e0 * rx + e1 * ry + e2 * rz
    half = abs(0.5 * strips[i, S_DS] * (e0 * geo[i, G_SX] + e1 * geo[i, G_SY] + e2 * geo[i, G_SZ]))
    if z_mid - half >= wave_par[WP_AMAX]:
        return 0.0, (-1, 0.0, 0.0, 0.0, 0.0)  # out of reach: the phases are not advanced
    if i_prev == i:
        return eta_prev, chain
    x0, y0 = earth_xy(x, r_0b, rx, ry, rz)
    if i_prev < 0:
        eta = elevation(wave, wave_par, x0, y0, t, cs)
        probe_store(probe, i, wave_par, x0, y0, t, eta)
        return eta, (i, eta, math.nan, 0.0, 0.0)
    dx, dy, dz = rx - geo[i_prev, 0], ry - geo[i_prev, 1], rz - geo[i_prev, 2]
    same = abs(dx - sx) < STEP_TOL and abs(dy - sy) < STEP_TOL and abs(dz - sz) < STEP_TOL
    dx0 = r_0b[0, 0] * dx + r_0b[0, 1] * dy + r_0b[0, 2] * dz
    dy0 = r_0b[1, 0] * dx + r_0b[1, 1] * dy + r_0b[1, 2] * dz
    eta = elevation_step(wave, wave_par, dx0, dy0, t, cs, same)
    probe_store(probe, i, wave_par, x0, y0, t, eta)
    if same:
        return eta, (i, eta, sx, sy, sz)
    return eta, (i, eta, dx, dy, dz)


@hot_kernel
def water_motion_b(x, r_0b, rx, ry, rz, eta, t, wave, wave_par, cs):
    """(u, v, w, ax, ay, az) [m/s, m/s^2] of the water in Rb at the point r [m, Rb] below the
    local surface eta [m]; ``cs`` as left by :func:`chained_elevation` for that strip."""
    z0 = x[Z0] + r_0b[2, 0] * rx + r_0b[2, 1] * ry + r_0b[2, 2] * rz
    u, v, w, ax, ay, az, _ = kinematics(wave, wave_par, z0, eta, t, cs)
    # R0 -> Rb: the transpose of r_0b
    ub = r_0b[0, 0] * u + r_0b[1, 0] * v + r_0b[2, 0] * w
    vb = r_0b[0, 1] * u + r_0b[1, 1] * v + r_0b[2, 1] * w
    wb = r_0b[0, 2] * u + r_0b[1, 2] * v + r_0b[2, 2] * w
    axb = r_0b[0, 0] * ax + r_0b[1, 0] * ay + r_0b[2, 0] * az
    ayb = r_0b[0, 1] * ax + r_0b[1, 1] * ay + r_0b[2, 1] * az
    azb = r_0b[0, 2] * ax + r_0b[1, 2] * ay + r_0b[2, 2] * az
    return ub, vb, wb, axb, ayb, azb


SECTION_AREA_FACTOR = 0.685  # cross-section area / (t c) of a NACA 4-digit section [-]


@njit(cache=True, error_model="numpy", inline="always")
def wave_inertia_force(i, geo, strips, rho, area, axb, ayb, azb):
    """Force [N, Rb] of the accelerating wave flow on the wet ``area`` [m^2] of strip ``i``.

    Morison's inertia term on a section fixed in accelerating water (Faltinsen 1990, ch. 7):
    Froude-Krylov rho V a (V = 0.685 t c ds_wet, the section area of a NACA 4-digit foil of
    thickness t) plus the added mass of the section normal to its chord plane,
    m_a = rho pi c^2 / 4 ds_wet (thesis eq. 58 per strip) times the normal water acceleration.
    The body's own acceleration term is in the generalised mass (dvpp.elements.added_mass).
    """
    chord = strips[i, S_CHORD]
    ds_wet = area / chord
    m_fk = rho * SECTION_AREA_FACTOR * strips[i, S_THICK] * chord * ds_wet
    m_a = rho * 0.25 * math.pi * chord * chord * ds_wet
    nx, ny, nz = geo[i, G_NX], geo[i, G_NY], geo[i, G_NZ]
    a_n = m_a * (axb * nx + ayb * ny + azb * nz)
    return m_fk * axb + a_n * nx, m_fk * ayb + a_n * ny, m_fk * azb + a_n * nz


@njit(cache=True, error_model="numpy", inline="always")
def section_coefficients(alpha, slope, cd0, cd2, stall_lo, inv_width):
    """(C_L, C_D) [-] of a section at angle of attack ``alpha`` [rad] (both appendage models).

    C_L = slope alpha and C_D = cd0 + cd2 alpha^2 below stall; above ``stall_lo`` [rad] (the
    stall angle less its half-width) a C1 smoothstep sigma (1 at stall_lo + 1 / (2
    ``inv_width``)) blends them to the flat plate's: C_L = slope alpha (1 - sigma) +
    sigma sin(2 alpha), C_D = cd0 + cd2 alpha^2 (1 - sigma) + sigma 2 sin^2 alpha. ``slope``
    [1/rad] is the strip model's finite-span slope or the lifting line's 2-D a0; no induced
    drag here (each model adds its own)."""
    cl = slope * alpha
    cd = cd0 + cd2 * alpha * alpha
    abs_alpha = abs(alpha)
    if abs_alpha > stall_lo:
        ramp = (abs_alpha - stall_lo) * inv_width
        sigma = 1.0 if ramp >= 1.0 else ramp * ramp * (3.0 - 2.0 * ramp)
        sin_a = math.sin(alpha)
        cl = cl * (1.0 - sigma) + sigma * 2.0 * sin_a * math.cos(alpha)
        cd = cd0 + cd2 * alpha * alpha * (1.0 - sigma) + sigma * 2.0 * sin_a * sin_a
    return cl, cd


@njit(cache=True, error_model="numpy", inline="always")
def wetted_part(i, x, geo, strips, e0, e1, e2, retracted, l_first, eta):
    """(wet, rx, ry, rz, outside, frac, piercing, z_mid) of strip ``i`` under the local surface
    at height ``eta`` [m] (0: calm water).

    ``geo[i]`` is its controlled geometry in Rb (dvpp.core.appendage.place_strips), (e0, e1, e2)
    the earth-z row of R_0b, ``retracted`` [m] the length of the first panel (``l_first`` [m])
    inside the hull. ``wet`` False: inside the hull or dry. (rx, ry, rz) [m, Rb] the centre of
    the immersed part, ``outside`` [-] the fraction of the strip outside the hull, ``frac``
    [-] the immersed fraction of that, ``piercing`` True when its upper end reaches the
    surface (it carries the spray drag), ``z_mid`` [m] the height of the strip's (outer
    part's) centre above the local surface.
    """
    ds = strips[i, S_DS]
    along = strips[i, S_ALONG]
    if along + 0.5 * ds <= retracted:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, False, 0.0  # inside the hull
    rx, ry, rz = geo[i, G_RX], geo[i, G_RY], geo[i, G_RZ]
    sx, sy, sz = geo[i, G_SX], geo[i, G_SY], geo[i, G_SZ]
    outside = 1.0
    if along < l_first and along - 0.5 * ds < retracted:
        # a first-panel strip leaving the hull part-way keeps its outer part only
        ds_out = along + 0.5 * ds - retracted
        step_out = 0.5 * (ds - ds_out)
        rx += step_out * sx
        ry += step_out * sy
        rz += step_out * sz
        outside = ds_out / ds
        ds = ds_out
    z_mid = x[Z0] + e0 * rx + e1 * ry + e2 * rz - eta
    dz_half = 0.5 * ds * (e0 * sx + e1 * sy + e2 * sz)  # earth-z change from centre to tip end
    half = abs(dz_half)
    if z_mid - half >= 0.0:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0, False, 0.0  # dry
    # the strip whose upper end reaches the surface carries the spray drag: with the upper
    # end exactly at the surface it is fully wet and still pierces, so the spray passes
    # continuously from one strip to the next as the waterline moves along the span
    piercing = z_mid + half >= 0.0
    frac = 1.0
    if z_mid + half > 0.0:
        frac = (half - z_mid) / (2.0 * half)
        # centre of the wet part, as a signed distance along s from the strip centre
        shift = 0.5 * ds * (1.0 - frac) * (-1.0 if dz_half > 0.0 else 1.0)
        rx += shift * sx
        ry += shift * sy
        rz += shift * sz
    return True, rx, ry, rz, outside, frac, piercing, z_mid


@njit(cache=True, error_model="numpy", inline="always")
def section_flow(i, x, geo, rx, ry, rz, waves, wu, wv, ww):
    """(vx, vy, vz, vc, vn): the relative water velocity [m/s, Rb] at the point r of strip
    ``i`` and its components along the chord x_e and the section normal z_e; with ``waves``
    the orbital velocity (wu, wv, ww) [m/s, Rb] is added (not touched in calm water, so that
    the calm loads stay bit for bit)."""
    vx = -(x[U] + x[Q] * rz - x[R] * ry)
    vy = -(x[V] + x[R] * rx - x[P] * rz)
    vz = -(x[W] + x[P] * ry - x[Q] * rx)
    if waves:
        vx += wu
        vy += wv
        vz += ww
    vc = vx * geo[i, G_CX] + vy * geo[i, G_CY] + vz * geo[i, G_CZ]
    vn = vx * geo[i, G_NX] + vy * geo[i, G_NY] + vz * geo[i, G_NZ]
    return vx, vy, vz, vc, vn
