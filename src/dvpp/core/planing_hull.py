"""A hull's 2D+t dynamic lift in the loads loop, and the state-dependent generalised mass (numba).

Wiring of dvpp.core.planing (Faltinsen 2005 ch. 9, Zarnick 1978) into ``total_loads``: for
every hull with ``hull_par[h, H_PLAN] == 1``, each 2D+t section's keel point (model.plan_sec,
Rb from the CG, bow to transom) gets its immersion zeta below the local surface and its rate
zeta_dot (:func:`dvpp.core.planing.section_immersion`; in waves eta and d eta/dt at the keel
point's horizontal position, else 0), and :func:`dvpp.core.planing.planing_loads` gives the
normal force Fz along zb and its moment, plus the added mass A33, A35, A55.

Split with the other hull loads (dvpp.core.hull), so that nothing is counted twice:

* buoyancy: the hydrostatic table only (2D+t has no hydrostatic term);
* dynamic lift: 2D+t only, a force along zb through the sections (no longitudinal part: the
  pressure drag of the lift, -f tan(tau), is left out, as the residuary resistance of the hull's
  table is a towing-tank total that already holds its mean);
* resistance: friction + residuary (dvpp.core.hull), along the flow.

The force acts at the sections' keel points, so its moment about the CG is
(ry Fz, My, 0) with ry the hull's lateral offset (all its sections share it) and My = -sum x f.
The added mass acts along g = (0, 0, 1, ry, -x, 0) per section, so that

    A[2, 2] = A33, A[2, 3] = ry A33, A[3, 3] = ry^2 A33,
    A[2, 4] = A35, A[3, 4] = ry A35, A[4, 4] = A55        (symmetric)

is added to ``scr.hull_a`` and ``scr.hull_wet[0]`` is set. ``accelerations`` then solves
(M_rb + A_const + A_planing(x)) nu_dot = F by :func:`invert6` instead of using the constant
``model.minv``. A hull whose keel points are all above the surface (above the sum of the
amplitudes in waves, above z = 0 in calm water) is skipped after one pass over its keel heights;
in calm water the pass is not even made when the hydrostatic table says the hull is dry, so the
flying path costs what it did. In waves a hull within reach of the sum of the amplitudes is
then screened (:func:`screen_windows`: the elevation and its gradient at one point per four
sections, and bounds on the surface's slope and curvature); a hull with no window that may be
wet is skipped, and in the exact pass the sections proved dry and more than HALO sections from
a window that may be wet only advance the wave phases (the loads are those of the full pass,
bit for bit). Before all that, the probes the last screening left (one per window) may prove
the whole hull dry without evaluating the sea (:func:`proved_dry`, dvpp.core.waves "Probes"):
a flying hull is screened once per tens of evaluations.

In waves the surface is evaluated at the sections' points on the keel's chord line (the
straight line through the bow and transom keel points, in Rb), which are equally spaced, so that
each section costs one complex multiplication per component instead of a cos/sin pair
(dvpp.core.waves.surface_step), and eta, d eta/dt are moved from there to the keel point's
horizontal position, off * zb_h (off the keel's height above its chord line, zb_h the
horizontal part of zb), by their gradients: exact to first order in the offset, the remainder
at most 1/2 sum(A k^2) |off zb_h|^2 in eta and 1/2 sum(A omega k^2) |off zb_h|^2 in d eta/dt
(a few 1e-4 m for ultime32's 0.6 m of rocker at 5 deg of trim in the JONSWAP sea of
scenarios/jonswap.yaml; tested).

Simplifications are those of dvpp.core.planing (docs/models.md "Planing"); in addition the
sections' zeta is taken vertically (the keel normal to first order in heel and trim), the ramp's
time derivative is not in d eta/dt, and a hull going astern (u < 0) gets u = 0 (no 2D+t).
"""

import math

from numba import njit

from .frames import earth_xy
from .jit import hot_kernel
from .layout import H_KW, H_NPS, PS_DZ, PS_HB0, PS_X, PS_Y, PS_Z, U, Z0
from .planing import PL_A33, PL_A35, PL_A55, PL_FZ, PL_MY, planing_loads, section_immersion
from .waves import (STEP_TOL, WP_AMAX, WP_CURV, WP_N, WP_SLOPE, advance_phases, elevation,
                    elevation_slope_step, probe_store, ramp_factor, surface_step,
                    surface_upper_bound)


#: sections per window of the dry-hull screening (:func:`screen_windows`)
SCREEN_WINDOW = 4


#: sections either side of a window that may be wet that still get the exact pass: a wet
#: section's force reads the immersion two sections away (planing_loads' d/dx of V)
HALO = 2
#: the immersion [m] given to the sections the screening proved dry and far from any wet
#: section: any value <= 0 gives the same loads (it enters no wet section's force)
SCREENED_ZETA = -1.0


@njit(cache=True, inline="always")
def n_windows(n_sections):
    """Number of screening windows (and probes, :func:`proved_dry`) of a hull's sections."""
    return -(-n_sections // SCREEN_WINDOW)


@hot_kernel(inline=True)
def proved_dry(h, x, r_0b, plan_sec, n, t, wave_par, probe, row0):
    """True if the probes of hull ``h``'s screening windows (``probe`` rows ``row0`` + window,
    as :func:`screen_windows` last left them) prove every section dry now, so that the hull
    needs no evaluation of the sea at all (dvpp.core.waves, "Probes").

    Per window: the bound B at the window's point now (dvpp.core.waves.surface_upper_bound),
    plus S(t) sum(A k) rho (rho the largest distance from that point to a section of the window,
    a rigid distance taken in Rb), plus 1/2 sum(A k^2) |o|^2, the most by which the chord-line
    surface the exact pass uses can exceed the true one (module doc); each section's keel must
    be above that."""
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
    chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
    zb_h2 = r_0b[0, 2] * r_0b[0, 2] + r_0b[1, 2] * r_0b[1, 2]
    ramped_slope = ramp_factor(t, wave_par) * wave_par[WP_SLOPE]
    half_curv = 0.5 * wave_par[WP_CURV]
    ry = plan_sec[h, 0, PS_Y]
    for w in range(n_windows(n)):
        k0 = w * SCREEN_WINDOW
        k1 = min(k0 + SCREEN_WINDOW, n)
        rxm = plan_sec[h, (k0 + k1 - 1) // 2, PS_X]
        px, py = earth_xy(x, r_0b, rxm, ry, rz0)
        z_low = math.inf
        rho2 = 0.0
        off2 = 0.0
        for k in range(k0, k1):
            rx, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Z]
            z_low = min(z_low, x[Z0] + e0 * rx + e1 * ry + e2 * rz)
            rho2 = max(rho2, (rx - rxm) * (rx - rxm) + (rz - rz0) * (rz - rz0))
            off = rz - rz0 - chord_slope * (rx - rx0)
            off2 = max(off2, off * off)
        top = (surface_upper_bound(probe, row0 + w, wave_par, px, py, t)
               + ramped_slope * math.sqrt(rho2) + half_curv * off2 * zb_h2)
        if z_low <= top + STEP_TOL:
            return False
    return True


@hot_kernel(inline=True)
def screen_windows(h, x, r_0b, plan_sec, n, t, wave, wave_par, cs, exact, probe, row0):
    """The number of windows of hull ``h``'s ``n`` sections that may be wet, and ``exact[k]``
    (n,) nonzero for each section that needs the exact pass (2 in such a window, 1 within
    HALO sections of one), 0 for the others.

    The bound: the sections in windows of SCREEN_WINDOW, the elevation eta_m and its gradient
    g at one point per window (the window's middle section moved to the first section's keel
    height, so that the points are equally spaced and each costs a complex multiplication per
    component, dvpp.core.waves.elevation_slope_step), and a section at horizontal offset d
    from that point is dry if its keel is above

        eta_m + min(S |d|, g . d + C |d|^2 / 2),   S = sum A k (WP_SLOPE), C = sum A k^2 (WP_CURV),

    both bounds on the surface (S >= |grad eta| and C >= the curvature of eta in any
    direction, anywhere, any time; the second is the tighter one within 2 (S - |g|) / C of
    the point), plus 1/2 C |o|^2, the most by which the chord-line surface the exact pass uses
    exceeds the true one at a keel point (o: its offset from the chord line, module doc). A
    window is "maybe wet" if one of its sections is not proved dry. The
    screening never changes a load (tested bit for bit), it only skips what is clear of the
    sea: a foiler's hulls in an irregular sea, whose keel points are below the sum of the
    amplitudes but above any actual crest, and the dry part of a hull touching down.

    Each window's point and elevation go to its ``probe`` row, ``row0`` + window
    (:func:`proved_dry`)."""
    slope = wave_par[WP_SLOPE]
    half_curv = 0.5 * wave_par[WP_CURV]
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
    chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
    zb_h2 = r_0b[0, 2] * r_0b[0, 2] + r_0b[1, 2] * r_0b[1, 2]
    ry = plan_sec[h, 0, PS_Y]
    px_prev = py_prev = 0.0
    step_x = step_y = math.nan
    eta_m = eta_x = eta_y = 0.0
    n_maybe = 0
    for k0 in range(0, n, SCREEN_WINDOW):
        k1 = min(k0 + SCREEN_WINDOW, n)
        km = (k0 + k1 - 1) // 2
        rxm = plan_sec[h, km, PS_X]
        px, py = earth_xy(x, r_0b, rxm, ry, rz0)
        if k0 == 0:
            elevation(wave, wave_par, px, py, t, cs)
            eta_m, eta_x, eta_y = elevation_slope_step(wave, wave_par, math.nan, 0.0, t, cs,
                                                      False)
        else:
            dx, dy = px - px_prev, py - py_prev
            same = abs(dx - step_x) < STEP_TOL and abs(dy - step_y) < STEP_TOL
            eta_m, eta_x, eta_y = elevation_slope_step(wave, wave_par, dx, dy, t, cs, same)
            step_x, step_y = dx, dy
        px_prev, py_prev = px, py
        probe_store(probe, row0 + k0 // SCREEN_WINDOW, wave_par, px, py, t, eta_m)
        maybe = False
        for k in range(k0, k1):
            rx, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Z]
            dsx, dsy = earth_xy(x, r_0b, rx, ry, rz)
            dsx, dsy = dsx - px, dsy - py
            zk = x[Z0] + e0 * rx + e1 * ry + e2 * rz
            d2 = dsx * dsx + dsy * dsy
            rise = min(slope * math.sqrt(d2), eta_x * dsx + eta_y * dsy + half_curv * d2)
            off = rz - rz0 - chord_slope * (rx - rx0)
            if zk <= eta_m + rise + half_curv * off * off * zb_h2 + STEP_TOL:
                maybe = True
                break
        for k in range(k0, k1):
            exact[k] = 2.0 if maybe else 0.0
        if maybe:
            n_maybe += 1
    for k in range(n):  # the halo
        if exact[k] == 0.0:
            for j in range(max(k - HALO, 0), min(k + HALO + 1, n)):
                if exact[j] == 2.0:
                    exact[k] = 1.0
                    break
    return n_maybe


@hot_kernel
def hull_planing(h, x, r_0b, hull_par, plan_sec, rho, t, wave, wave_par, cs, pz, pzd, work, out,
                 load, a_pl, probe):
    """2D+t dynamic lift of hull ``h``: True if a section is wet, then ``load`` (6) [N, N m]
    (Rb about the CG) and the added mass added into ``a_pl`` (6, 6) [kg, kg m, kg m^2].

    ``pz``, ``pzd`` (n_sec,) (zeta, zeta_dot per section), ``work`` (4, n_sec) and ``out``
    (N_PLANING_OUT,) are scratch; ``cs`` the waves' phase scratch, ``probe`` the hulls' probes
    (dvpp.core.waves.N_PROBE_COL columns; hull ``h``'s windows from row h * :func:`n_windows`
    of the longest hull, :func:`proved_dry`).
    """
    n = int(hull_par[h, H_NPS])
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    waves = wave_par[WP_N] > 0.0
    z_wet = wave_par[WP_AMAX] if waves else 0.0
    lowest = 1e300
    for k in range(n):
        zk = x[Z0] + e0 * plan_sec[h, k, PS_X] + e1 * plan_sec[h, k, PS_Y] + e2 * plan_sec[h, k, PS_Z]
        if zk < lowest:
            lowest = zk
    if lowest >= z_wet:
        return False
    row0 = h * n_windows(plan_sec.shape[1])
    if waves and proved_dry(h, x, r_0b, plan_sec, n, t, wave_par, probe, row0):
        return False
    exact = work[3]  # the screening's flags per section, until planing_loads overwrites it
    if waves and screen_windows(h, x, r_0b, plan_sec, n, t, wave, wave_par, cs, exact,
                                probe, row0) == 0:
        return False
    nu = x[U:U + 6]
    any_wet = False
    # in waves the surface is evaluated along the keel's chord line (bow to transom keel point,
    # equally spaced: one complex multiplication per component and section) and moved to each
    # keel point's horizontal position by its gradient (module doc)
    rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
    chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
    zb_x, zb_y = r_0b[0, 2], r_0b[1, 2]  # earth-horizontal part of zb per metre along it
    px = py = step_x = step_y = math.nan  # the point whose phases cs holds, the last step
    for k in range(n):
        rx, ry, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Y], plan_sec[h, k, PS_Z]
        eta = 0.0
        eta_dot = 0.0
        if waves:
            rz_line = rz0 + chord_slope * (rx - rx0)
            lx, ly = earth_xy(x, r_0b, rx, ry, rz_line)
            if k == 0:
                elevation(wave, wave_par, lx, ly, t, cs)
                dx, dy = math.nan, 0.0  # the phases are there: no step
                same = False
                px, py = lx, ly
            else:
                dx, dy = lx - px, ly - py
                same = abs(dx - step_x) < STEP_TOL and abs(dy - step_y) < STEP_TOL
                if same:
                    dx, dy = step_x, step_y
                px, py = px + dx, py + dy
                step_x, step_y = dx, dy
            if exact[k] == 0.0:
                # proved dry and far from any wet section: the phases only walk on, by the
                # same multiplications, so the exact sections get the same values
                advance_phases(wave, wave_par, dx, dy, cs, same)
                pz[k] = SCREENED_ZETA
                pzd[k] = 0.0
                continue
            eta, eta_t, eta_x, eta_y, eta_tx, eta_ty = surface_step(wave, wave_par, dx, dy, t,
                                                                    cs, same)
            off = rz - rz_line  # the keel point is off * (zb_x, zb_y) from the line point
            eta += (eta_x * zb_x + eta_y * zb_y) * off
            eta_dot = eta_t + (eta_tx * zb_x + eta_ty * zb_y) * off
        zeta, zeta_dot = section_immersion(rx, ry, rz, e0, e1, e2, x[Z0], nu, eta, eta_dot)
        pz[k] = zeta
        pzd[k] = zeta_dot
        if zeta > 0.0:
            any_wet = True
    if not any_wet:
        return False
    u = x[U] if x[U] > 0.0 else 0.0
    planing_loads(plan_sec[h, :n, PS_X], pz[:n], pzd[:n], plan_sec[h, :n, PS_HB0:],
                  plan_sec[h, :n, PS_DZ], hull_par[h, H_KW], rho, u, work[:, :n], out)
    ry = plan_sec[h, 0, PS_Y]
    fz = out[PL_FZ]
    load[0] = 0.0
    load[1] = 0.0
    load[2] = fz
    load[3] = ry * fz
    load[4] = out[PL_MY]
    load[5] = 0.0
    a33, a35, a55 = out[PL_A33], out[PL_A35], out[PL_A55]
    a_pl[2, 2] += a33
    a_pl[2, 3] += ry * a33
    a_pl[3, 2] += ry * a33
    a_pl[3, 3] += ry * ry * a33
    a_pl[2, 4] += a35
    a_pl[4, 2] += a35
    a_pl[3, 4] += ry * a35
    a_pl[4, 3] += ry * a35
    a_pl[4, 4] += a55
    return True


@hot_kernel
def invert6(m, a, gj, out):
    """``out`` = (m + a)^-1 of two 6x6 matrices by Gauss-Jordan with partial pivoting.

    ``gj`` (6, 12) scratch. The generalised mass is symmetric positive definite, so the pivots
    never vanish.
    """
    for i in range(6):
        for j in range(6):
            gj[i, j] = m[i, j] + a[i, j]
            gj[i, 6 + j] = 1.0 if i == j else 0.0
    for c in range(6):
        piv = c
        best = abs(gj[c, c])
        for r in range(c + 1, 6):
            if abs(gj[r, c]) > best:
                best = abs(gj[r, c])
                piv = r
        if piv != c:
            for j in range(12):
                tmp = gj[c, j]
                gj[c, j] = gj[piv, j]
                gj[piv, j] = tmp
        inv_p = 1.0 / gj[c, c]
        for j in range(12):
            gj[c, j] *= inv_p
        for r in range(6):
            if r != c:
                f = gj[r, c]
                if f != 0.0:
                    for j in range(12):
                        gj[r, j] -= f * gj[c, j]
    for i in range(6):
        for j in range(6):
            out[i, j] = gj[i, 6 + j]
