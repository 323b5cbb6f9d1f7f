"""Load kernel of a hull: hydrostatics from its geometry table, resistance, leeway side force.

Per hull, at the current pose (calm water):

* Immersed volume V, first moments, wetted area S and immersion depth T come from the
  hydrostatic table built offline from the station offsets (dvpp.preprocess.hull_geometry),
  interpolated at (z_h, theta, phi), z_h the earth height of the table origin (the hull's
  mid-length on its offsets' z = 0, see dvpp.elements.hull). A hull
  leaving the water sees V, S, T -> 0 continuously, and so do all its loads.
* Buoyancy rho g V, vertical in R0, at the centre of buoyancy.
* Resistance along the local relative flow at the centre of buoyancy:
  R = 1/2 rho U^2 S (1 + k) C_f(Re) + rho g V (R_r / W)(Fn), with the ITTC-1957 line
  C_f = 0.075 / (log10 Re - 2)^2, Re = U L / nu, Fn = U / sqrt(g L), L the reference length.
* Side force of a low-aspect-ratio lifting body (Jones slender-body theory with the free
  surface as a symmetry plane, span 2T): Y = (pi/2) rho T^2 |U_x| U_y, along yb, at the centre of
  buoyancy; plus the destabilising Munk yaw moment N = -rho V U_x U_y (k2 - k1 ~ 1 for a slender
  body).

In waves (a sea with components), the added-volume Froude-Krylov load of dvpp.core.hull_waves
is added (thesis §II.5.3), and the surface elevation at the table origin goes to diag[e, 4];
in calm water neither is evaluated, so the calm loads are unchanged bit for bit.

The 2D+t dynamic lift of a wet hull (planing, with its added mass) is not in this kernel:
dvpp.core.planing_hull, which total_loads adds for a hull with ``dynamic_lift: planing`` (the
default); the hull radiation is dvpp.core.radiation. Wave making by sinkage/trim changes other
than through the Froude number, and hull-hull interaction, are not modelled (docs/models.md).
"""

import math

from numba import njit

from .frames import earth_xy
from .hull_waves import hull_pressure_loads, hull_wave_loads
from .interp import interp_row, trilinear_row
from .layout import (DG_HULL_ETA, DG_HULL_FROUDE, DG_HULL_IMMERSION, DG_HULL_VOLUME,
                     DG_HULL_WETTED_AREA, FKM_PRESSURE, H_FKM, H_FORM, H_LWL, H_NRR, H_OX, H_OY,
                     H_OZ, H_PLAN, H_PLO, H_PSTEP, H_RAD, H_TLO, H_TSTEP, H_ZLO, H_ZSTEP,
                     H_TABLE, HT_DEPTH, HT_MX, HT_MY, HT_MZ, HT_VOL, HT_WET, PHI, THETA, U, V, W, P, Q,
                     R, Z0)
from .planing_hull import hull_planing
from .radiation import hull_radiation
from .waves import elevation

VOLUME_EPS = 1e-9  # [m^3] below this a hull is considered clear of the water


@njit(cache=True, error_model="numpy", inline="always")
def hull_loads(h, x, r_0b, hull, hwork, rho, g, nu, want_diag, tau, elem, diag, e, t, wave,
               sea):
    """Add the loads of hull ``h`` (Rb, about CG) to ``tau`` and write them to ``elem[e]``.

    Loads in [N, N m]. ``hull`` (dvpp.core.model.HullData) holds the packed hull rows and
    tables, ``hwork`` (HullWork) the scratch (``hyd``, ``lo``, ``step``). ``diag[e]`` (layout
    DG_HULL_*) receives volume [m^3], wetted area [m^2], immersion depth [m] and Froude number
    [-] (and in waves the elevation [m] at the table origin). In waves (``wave`` the sea's
    component table, None in calm water; ``sea`` dvpp.core.model.SeaData) the Froude-Krylov
    load of dvpp.core.hull_waves is added (``hull_par[h, H_FKM]`` selects the method; the
    added-volume stations' probes are hull ``h``'s rows from h * n_st of ``sea.fk_probe``).
    The per-element body of :func:`all_hull_loads`, inlined there.
    """
    hull_par, hull_tab, hyd = hull.hull_par, hull.hull_tab, hwork.hyd
    lo, step = hwork.lo, hwork.step
    ox, oy, oz = hull_par[h, H_OX], hull_par[h, H_OY], hull_par[h, H_OZ]  # table origin, Rb
    for k in range(6):
        elem[e, k] = 0.0
    z_h = x[Z0] + r_0b[2, 0] * ox + r_0b[2, 1] * oy + r_0b[2, 2] * oz
    lo[0], lo[1], lo[2] = hull_par[h, H_ZLO], hull_par[h, H_TLO], hull_par[h, H_PLO]
    step[0], step[1], step[2] = hull_par[h, H_ZSTEP], hull_par[h, H_TSTEP], hull_par[h, H_PSTEP]
    trilinear_row(hull_tab, h, lo, step, z_h, x[THETA], x[PHI], hyd)
    vol = hyd[HT_VOL]
    if want_diag:
        diag[e, DG_HULL_VOLUME] = vol if vol > 0.0 else 0.0
        diag[e, DG_HULL_WETTED_AREA] = hyd[HT_WET] if hyd[HT_WET] > 0.0 else 0.0
        diag[e, DG_HULL_IMMERSION] = hyd[HT_DEPTH] if hyd[HT_DEPTH] > 0.0 else 0.0
        diag[e, DG_HULL_FROUDE] = 0.0
    if wave is not None:
        if hull_par[h, H_FKM] == FKM_PRESSURE:
            fkx, fky, fkz, fkl, fkm, fkn = hull_pressure_loads(h, x, r_0b, hull_par, hull.hull_fk,
                                                               rho, g, t, wave, sea.wave_par,
                                                               sea.cs)
        else:
            fkx, fky, fkz, fkl, fkm, fkn = hull_wave_loads(h, x, r_0b, hull_par, hull.hull_st,
                                                           rho, g, t, wave, sea.wave_par,
                                                           sea.cs, sea.fk_probe,
                                                           h * hull.hull_st.shape[1])
        elem[e, 0], elem[e, 1], elem[e, 2] = fkx, fky, fkz
        elem[e, 3], elem[e, 4], elem[e, 5] = fkl, fkm, fkn
        if want_diag:
            x0, y0 = earth_xy(x, r_0b, ox, oy, oz)
            diag[e, DG_HULL_ETA] = elevation(wave, sea.wave_par, x0, y0, t, sea.cs)
        if vol < VOLUME_EPS:
            for k in range(6):
                tau[k] += elem[e, k]
            return
    elif vol < VOLUME_EPS:
        return
    # centre of buoyancy in Rb
    bx = ox + hyd[HT_MX] / vol
    by = oy + hyd[HT_MY] / vol
    bz = oz + hyd[HT_MZ] / vol
    # buoyancy: +z0 in R0 -> Rb components are the third row of r_0b
    fb = rho * g * vol
    fx = fb * r_0b[2, 0]
    fy = fb * r_0b[2, 1]
    fz = fb * r_0b[2, 2]
    # relative water velocity at B, in Rb: -(v + omega ^ r_B)
    p, q, r = x[P], x[Q], x[R]
    ux = -(x[U] + q * bz - r * by)
    uy = -(x[V] + r * bx - p * bz)
    uz = -(x[W] + p * by - q * bx)
    speed2 = ux * ux + uy * uy + uz * uz
    mz_munk = 0.0
    if speed2 > 1e-12:
        speed = math.sqrt(speed2)
        lwl = hull_par[h, H_LWL]
        reynolds = speed * lwl / nu
        if reynolds < 1e4:
            reynolds = 1e4
        lg = math.log10(reynolds) - 2.0
        cf = 0.075 / (lg * lg)
        wet = hyd[HT_WET] if hyd[HT_WET] > 0.0 else 0.0
        froude = speed / math.sqrt(g * lwl)
        rr = interp_row(hull.hull_rr_fn, hull.hull_rr, h, int(hull_par[h, H_NRR]), froude)
        if hull_par[h, H_TABLE] == 0.0:  # else a table gives them (dvpp.core.table)
            drag = (0.5 * rho * speed2 * wet * (1.0 + hull_par[h, H_FORM]) * cf
                    + rho * g * vol * rr)
            fx += drag * ux / speed
            fy += drag * uy / speed
            fz += drag * uz / speed
            depth = hyd[HT_DEPTH] if hyd[HT_DEPTH] > 0.0 else 0.0
            fy += 0.5 * math.pi * rho * depth * depth * abs(ux) * uy
            mz_munk = -rho * vol * ux * uy
        if want_diag:
            diag[e, DG_HULL_FROUDE] = froude
    mx = by * fz - bz * fy
    my = bz * fx - bx * fz
    mz = bx * fy - by * fx + mz_munk
    elem[e, 0] += fx
    elem[e, 1] += fy
    elem[e, 2] += fz
    elem[e, 3] += mx
    elem[e, 4] += my
    elem[e, 5] += mz
    for k in range(6):
        tau[k] += elem[e, k]


@njit(cache=True, error_model="numpy", inline="always")
def outside_table(theta, phi, hull_par, h, shape):
    """True if the attitude [rad] is outside the angular range of hull ``h``'s table."""
    t_lo, p_lo = hull_par[h, H_TLO], hull_par[h, H_PLO]
    t_hi = t_lo + (shape[2] - 1) * hull_par[h, H_TSTEP]
    p_hi = p_lo + (shape[3] - 1) * hull_par[h, H_PSTEP]
    return theta < t_lo or theta > t_hi or phi < p_lo or phi > p_hi


@njit(cache=True, error_model="numpy", inline="always")
def all_hull_loads(t, x, r_0b, hull, hwork, rho, g, nu, want_diag, tau, elem, diag, e0, wave,
                   sea):
    """The loads of every hull (element ``e0 + h`` for hull ``h``): hydrostatics, resistance
    and leeway side force (:func:`hull_loads`, inlined), then its BEM radiation
    (dvpp.core.radiation) and its 2D+t dynamic lift (dvpp.core.planing_hull), each added to
    the hull's element loads; the wet hulls' state-dependent added mass goes to
    ``hwork.hull_a`` (``hwork.hull_wet[0]`` set). ``wave`` None: calm water, the sea's code is
    not compiled into this kernel. Counts the evaluations outside each hull's table in
    ``hwork.oob``.
    """
    hull_par, hull_tab = hull.hull_par, hull.hull_tab
    hull_a = hwork.hull_a  # the wet hulls' state-dependent added mass, rebuilt per evaluation
    if hwork.hull_wet[0] != 0.0:
        hwork.hull_wet[0] = 0.0
        for i in range(6):
            for j in range(6):
                hull_a[i, j] = 0.0
    for h in range(hull_par.shape[0]):
        e = e0 + h
        hull_loads(h, x, r_0b, hull, hwork, rho, g, nu, want_diag, tau, elem, diag, e, t, wave,
                   sea)
        r = int(hull_par[h, H_RAD]) - 1  # BEM radiation (dvpp.core.radiation)
        if r >= 0:
            rl = hwork.rad_load
            if hull_radiation(r, x, r_0b, hwork.hyd[HT_VOL], hull.rad_hull, hull.rad_pair,
                              hull.rad_c, hull.rad_mass, hull.rad_damp, hwork.rad_in, hull_a,
                              rl):
                hwork.hull_wet[0] = 1.0
                for k in range(6):
                    tau[k] += rl[k]
                    elem[e, k] += rl[k]
        # 2D+t dynamic lift (dvpp.core.planing_hull); in calm water only if the table says wet
        if hull_par[h, H_PLAN] != 0.0 and (wave is not None or hwork.hyd[HT_VOL] >= VOLUME_EPS):
            pl = hwork.plan_load
            if hull_planing(h, x, r_0b, hull_par, hull.plan_sec, rho, t, wave, sea,
                            hwork.plan_z[0], hwork.plan_z[1], hwork.plan_work, hwork.plan_out,
                            pl, hull_a):
                hwork.hull_wet[0] = 1.0
                for k in range(6):
                    tau[k] += pl[k]
                    elem[e, k] += pl[k]
        if outside_table(x[THETA], x[PHI], hull_par, h, hull_tab.shape):
            hwork.oob[h] += 1.0
