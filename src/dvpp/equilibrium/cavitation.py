"""Cavitation margin of every wet lifting strip, at the last loads evaluation (issue 20 item 3,
as a sailing limit of the crew trim: docs/models.md §8a "Cavitation").

A strip cavitates when the local pressure at its suction peak falls to the vapour pressure,
i.e. when its cavitation number falls to minus its minimum pressure coefficient (inception,
e.g. Franc & Michel, *Fundamentals of Cavitation*, 2004, §1.2; Carlton, *Marine Propellers and
Propulsion*, ch. 9):

    sigma   = (p_atm + rho g h - p_v) / (1/2 rho V^2)       h the depth of the strip's wet centre
    sigma_i = -Cp_min = (1 + t/c + |c_l| / 4)^2 - 1

The suction peak's velocity is the thin-aerofoil superposition of the section's thickness and
its loading (Abbott & von Doenhoff, *Theory of Wing Sections*, 1959, §4.4): the thickness
adds t/c (the exact maximum velocity on an ellipse of that thickness ratio; a NACA 16-series
section, designed against cavitation, is close to it), a uniformly loaded (a = 1.0) mean line
adds c_l / 4 on the suction side. The margin is sigma - sigma_i: negative where the strip
cavitates. c_l is the strip's lift coefficient on its wet area at its in-plane speed, from the
force the loads evaluation left in the strip work rows (the force normal to the relative
water velocity: for a lifting-line appendage the lift exactly; for a strip-model appendage,
which does not store its strip forces, the quasi-steady c_l = slope x alpha).

Simplified, stated: the suction peak of the ideal section (no leading-edge peak of an
off-design angle, no roughness or bubble nuclei: inception only, not the cavity's effect on
lift, which issue 20's time-domain model is for); the pressure at the calm surface is the
atmosphere's (no wave); sea water at 15 deg C (the boat's default viscosity): vapour pressure
1.705 kPa (ITTC Recommended Procedures 7.5-02-01-03, 2011).
"""

import math

import numpy as np

from dvpp.core import layout as L

#: standard atmosphere at sea level [Pa]
P_ATMOSPHERE = 101325.0
#: vapour pressure of sea water at 15 deg C [Pa] (ITTC 7.5-02-01-03, 2011)
P_VAPOUR = 1705.0


def inception_number(thickness_ratio, lift_coefficient):
    """sigma_i = -Cp_min of a section of thickness ratio t/c at lift coefficient c_l (module
    docstring): the cavitation number below which it cavitates [-]."""
    peak = 1.0 + thickness_ratio + 0.25 * np.abs(lift_coefficient)
    return peak * peak - 1.0


def cavitation_number(depth, speed, rho, g):
    """sigma at depth ``depth`` [m] under the calm surface and relative speed ``speed`` [m/s]
    in water of density ``rho`` [kg/m^3] (gravity ``g`` [m/s^2]); inf where the speed is 0."""
    q = 0.5 * rho * np.square(speed)
    head = P_ATMOSPHERE + rho * g * np.maximum(depth, 0.0) - P_VAPOUR
    with np.errstate(divide="ignore"):
        return np.where(q > 0.0, head / np.where(q > 0.0, q, 1.0), math.inf)


def strip_margins(built, x, strip_work):
    """sigma - sigma_i of every strip (NaN where dry) at the state ``x`` after a loads
    evaluation that left ``strip_work`` (Scratch.strip_work, the work rows SW_*)."""
    model = built.model
    strips = model.strip
    sw = strip_work[:, :strips.shape[0]]
    area = sw[L.SW_AREA]
    wet = area > 0.0
    out = np.full(strips.shape[0], np.nan)
    if not np.any(wet):
        return out
    rho, g = model.body[L.B_RHO_W], model.body[L.B_G]
    # depth of the wet centre under the calm surface: the earth's z axis in Rb
    from dvpp.equilibrium.search import _earth_z_row

    e = _earth_z_row(x)
    depth = -(x[L.Z0] + sw[L.SW_RX] * e[0] + sw[L.SW_RY] * e[1] + sw[L.SW_RZ] * e[2])
    v = sw[[L.SW_VX, L.SW_VY, L.SW_VZ]]
    speed = np.sqrt(np.sum(v * v, axis=0))
    q_plane = sw[L.SW_SPEED]
    f = sw[[L.SW_FX, L.SW_FY, L.SW_FZ]]
    along = np.sum(f * v, axis=0) / np.where(speed > 0.0, speed, 1.0)
    normal = np.sqrt(np.maximum(np.sum(f * f, axis=0) - along * along, 0.0))
    dyn = 0.5 * rho * np.square(q_plane) * area
    with np.errstate(divide="ignore", invalid="ignore"):
        cl = np.where(dyn > 0.0, normal / np.where(dyn > 0.0, dyn, 1.0), 0.0)
    strip_model = np.zeros(strips.shape[0], dtype=bool)
    par = model.app_par
    for a in range(par.shape[0]):
        if par[a, L.A_MODEL] != L.MODEL_LIFTING_LINE:
            s0, n = int(par[a, L.A_STRIP0]), int(par[a, L.A_NSTRIP])
            strip_model[s0:s0 + n] = True
    cl = np.where(strip_model, strips[:, L.S_SLOPE] * sw[L.SW_ALPHA], cl)
    t_c = strips[:, L.S_THICK] / strips[:, L.S_CHORD]
    margin = cavitation_number(depth, speed, rho, g) - inception_number(t_c, cl)
    out[wet] = margin[wet]
    return out


#: the margin reported for an appendage with no wet strip (it cannot cavitate): a constant, so
#: that the list of margins keeps its length and smoothness for an optimiser
DRY_MARGIN = 10.0


def appendage_margins(built, x, strip_work):
    """[(appendage name, its smallest strip margin)] over every deployed appendage, in the boat
    file's order; :data:`DRY_MARGIN` (capped there) for one out of the water."""
    margins = strip_margins(built, x, strip_work)
    par = built.model.app_par
    out = []
    for a, app in enumerate(built.boat.appendages):
        if par[a, L.A_ACTIVE] == 0.0:
            continue
        s0, n = int(par[a, L.A_STRIP0]), int(par[a, L.A_NSTRIP])
        m = margins[s0:s0 + n]
        low = float(np.nanmin(m)) if np.any(np.isfinite(m)) else DRY_MARGIN
        out.append((app.name, min(low, DRY_MARGIN)))
    return out
