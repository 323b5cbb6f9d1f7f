"""Load kernel of a sail (lift/drag tables vs apparent wind angle) and of a windage element.

Sail (ORC VPP 2013 aero model as transcribed in shared/reference/06):

* Apparent wind at the centre of effort, in Rb, including the boat's rotation:
  W = R_0b^T w_0(z_CE, t) - (v + omega ^ r_CE)   (thesis eq. 1).
* Heel effect: only the component in the plane normal to the mast (xb, yb) drives the sail, so
  the effective AWA and AWS are those of (W_x, W_y).
* Coefficients: C_L = flat * cl(AWA), C_D = cd(AWA) + (flat * cl)^2 A / (pi h_eff^2)
  (ORC: parasitic + induced drag), h_eff the effective height, A = reef * area.
* Flat / twist: the CE height above the design waterline is scaled by
  1 - 0.203 (1 - flat) - 0.451 (1 - flat)(1 - fractionality) (ORC eq. 44) and by sqrt(reef).
* Lift normal to W_xy towards leeward-forward, drag along W_xy, both at the CE.

Windage: drag 1/2 rho_a |W| W Cd A along the full 3-D apparent wind at its position.
"""

import math

from numba import njit

from .interp import interp_row
from .jit import hot_kernel
from .layout import (DG_SAIL_AWA, DG_SAIL_AWS, DG_SAIL_CD, DG_SAIL_CL, KIND_WINDAGE, P, Q, R, SL_AREA, SL_CDA, SL_CFLAT, SL_CREEF, SL_FRAC,
                     SL_HEFF, SL_KIND, SL_NTAB, SL_X, SL_Y, SL_Z, SL_ZFOOT, U, V, W, Z0)
from .wind import gradient_factor


@njit(cache=True, error_model="numpy", inline="always")
def sail_loads(s, x, r_0b, sail, wind_par, ctrl, rho_a, wind_ref_x, wind_ref_y, want_diag, tau,
               elem, diag, e):
    """Add the loads of sail or windage ``s`` (Rb, about CG) to ``tau``; write them to ``elem[e]``.

    ``sail`` (dvpp.core.model.SailData) holds the packed rows (sails, then windage) and the
    coefficient tables, ``wind_par`` the wind's parameters (layout.W_*) and ``(wind_ref_x,
    wind_ref_y)`` [m/s] the true wind in R0 at the reference height at the current time; the
    gradient scales it to the CE height. ``diag[e]`` (layout DG_SAIL_*) receives the effective
    AWA [rad] (signed: > 0 wind from port), AWS [m/s], cl and cd [-].
    """
    sail_par, sail_awa, sail_cl, sail_cd = sail.sail_par, sail.sail_awa, sail.sail_cl, sail.sail_cd
    for k in range(6):
        elem[e, k] = 0.0
    cex, cey, cez = sail_par[s, SL_X], sail_par[s, SL_Y], sail_par[s, SL_Z]
    kind = int(sail_par[s, SL_KIND])
    flat = 1.0
    reef = 1.0
    if kind != KIND_WINDAGE:
        i_flat = int(sail_par[s, SL_CFLAT])
        i_reef = int(sail_par[s, SL_CREEF])
        flat = ctrl[i_flat] if i_flat >= 0 else 1.0
        reef = ctrl[i_reef] if i_reef >= 0 else 1.0
        z_foot = sail_par[s, SL_ZFOOT]
        twist = 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - sail_par[s, SL_FRAC])
        cez = z_foot + (cez - z_foot) * twist * math.sqrt(reef)
    z_ce = x[Z0] + r_0b[2, 0] * cex + r_0b[2, 1] * cey + r_0b[2, 2] * cez
    grad = gradient_factor(z_ce, wind_par)
    w0x, w0y = wind_ref_x * grad, wind_ref_y * grad
    p, q, r = x[P], x[Q], x[R]
    wx = r_0b[0, 0] * w0x + r_0b[1, 0] * w0y - (x[U] + q * cez - r * cey)
    wy = r_0b[0, 1] * w0x + r_0b[1, 1] * w0y - (x[V] + r * cex - p * cez)
    wz = r_0b[0, 2] * w0x + r_0b[1, 2] * w0y - (x[W] + p * cey - q * cex)
    if kind == KIND_WINDAGE:
        speed = math.sqrt(wx * wx + wy * wy + wz * wz)
        k = 0.5 * rho_a * sail_par[s, SL_CDA] * speed
        fx, fy, fz = k * wx, k * wy, k * wz
        if want_diag:
            diag[e, DG_SAIL_AWA] = math.atan2(-wy, -wx)
            diag[e, DG_SAIL_AWS] = speed
            diag[e, DG_SAIL_CL] = 0.0
            diag[e, DG_SAIL_CD] = sail_par[s, SL_CDA]
    else:
        aws2 = wx * wx + wy * wy
        if aws2 < 1e-12:
            if want_diag:
                for k in range(4):
                    diag[e, k] = 0.0
            return
        aws = math.sqrt(aws2)
        awa = math.atan2(-wy, -wx)  # direction the wind comes from, > 0 from port
        n = int(sail_par[s, SL_NTAB])
        awa_abs = abs(awa)
        cl = flat * interp_row(sail_awa, sail_cl, s, n, awa_abs)
        area = reef * sail_par[s, SL_AREA]
        heff = sail_par[s, SL_HEFF] * math.sqrt(reef)
        cd = interp_row(sail_awa, sail_cd, s, n, awa_abs) + cl * cl * area / (
            math.pi * heff * heff)
        qa = 0.5 * rho_a * aws2 * area
        # drag along W, lift W rotated by 90 deg towards the forward direction
        sgn = 1.0 if wy < 0.0 else -1.0
        dx, dy = wx / aws, wy / aws
        lx, ly = -sgn * dy, sgn * dx
        fx = qa * (cd * dx + cl * lx)
        fy = qa * (cd * dy + cl * ly)
        fz = 0.0
        if want_diag:
            diag[e, DG_SAIL_AWA] = awa
            diag[e, DG_SAIL_AWS] = aws
            diag[e, DG_SAIL_CL] = cl
            diag[e, DG_SAIL_CD] = cd
    elem[e, 0], elem[e, 1], elem[e, 2] = fx, fy, fz
    elem[e, 3] = cey * fz - cez * fy
    elem[e, 4] = cez * fx - cex * fz
    elem[e, 5] = cex * fy - cey * fx
    for k in range(6):
        tau[k] += elem[e, k]


@hot_kernel(python=False)
def all_sail_loads(x, r_0b, sail, wind_par, ctrl, rho_a, wind_ref_x, wind_ref_y, want_diag, tau,
                   elem, diag, e0):
    """The loads of every sail, then every windage element (element ``e0 + s`` for row ``s``):
    :func:`sail_loads` inlined in the loop, one call per loads evaluation."""
    for s in range(sail.sail_par.shape[0]):
        sail_loads(s, x, r_0b, sail, wind_par, ctrl, rho_a, wind_ref_x, wind_ref_y, want_diag,
                   tau, elem, diag, e0 + s)
