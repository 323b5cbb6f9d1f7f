"""The one loads function, shared by simulation, equilibrium and stability (numba).

``total_loads`` sums, in Rb about the CG, gravity, every hull, appendage, sail and windage
element (hulls and appendages in the sea of ``model.wave``, dvpp.core.waves), the linear damping matrix and the scheduled external impulses. ``state_derivative``
adds the rigid-body dynamics with locked DOFs, the kinematics of eta and the derivatives of the
internal element states that follow the 12 body states (dvpp.core.internal: the circulation
lag of the lifting surfaces; dvpp.core.radiation: the hulls' radiation memory) when ``x``
carries them.

The controls are an explicit input ``u`` (one value per control channel: rudder angles, rakes,
extensions, flats, reefs, in the order of ``BuiltModel.control_names``), as in a right-hand side
f(t, x, u): the integrator evaluates the scheduled controls at each stage time and passes them
in (``evaluate_controls``); the equilibrium solver and the linearisation pass their own. Nothing
is written into the model arrays. The constrained rates of locked DOFs are ``scr.lock_value``.

The loads are a function of (t, x, u) alone. The one state the scratch carries from call to
call, the probes of the sea (dvpp.core.waves, "Probes"), only lets an element proved dry skip
its evaluation; it never changes a load (tested bit for bit against fresh scratch).

All entry points are hot kernels (dvpp.core.jit: no reference counting). ``total_loads`` is one
compiled function; ``accelerations`` and ``state_derivative`` are inlined into their callers,
so that the time loop makes one call per derivative (docs/performance.md).
"""

import math

from numba import njit

from .appendage import all_appendage_loads
from .frames import euler_rates, rotation_zyx
from .hull import hull_loads
from .internal import internal_derivative, reset_lag_inputs
from .interp import interp_row
from .hull import VOLUME_EPS
from .jit import hot_kernel, runtime_value
from .layout import (B_BAUMGARTE, B_G, B_MASS, B_NU_W, B_RHO_A, B_RHO_W, H_PLAN, H_PLO, H_PSTEP,
                     H_RAD, H_TLO, H_TSTEP, HT_VOL, N_STATE, PHI, PSI, THETA, U, W_ZREF)
from .planing_hull import hull_planing, invert6
from .radiation import hull_radiation, radiation_derivative
from .rigid_body import body_accelerations
from .sail import sail_loads
from .waves import WP_N
from .wind import time_factors, true_wind_velocity


@njit(cache=True, error_model="numpy", inline="always")
def evaluate_controls(t, ctrl_t, ctrl_v, ctrl_n, ctrl):
    """Write the value of every control channel at time ``t`` [s] into ``ctrl``."""
    for c in range(ctrl_t.shape[0]):
        ctrl[c] = interp_row(ctrl_t, ctrl_v, c, int(ctrl_n[c]), t)


@njit(cache=True, error_model="numpy", inline="always")
def outside_table(theta, phi, hull_par, h, shape):
    """True if the attitude [rad] is outside the angular range of hull ``h``'s table."""
    t_lo, p_lo = hull_par[h, H_TLO], hull_par[h, H_PLO]
    t_hi = t_lo + (shape[2] - 1) * hull_par[h, H_TSTEP]
    p_hi = p_lo + (shape[3] - 1) * hull_par[h, H_PSTEP]
    return theta < t_lo or theta > t_hi or phi < p_lo or phi > p_hi


@hot_kernel
def total_loads(t, x, ctrl, model, scr, want_diag, tau):
    """Total generalised force ``tau`` (6) [N, N m] in Rb about the CG.

    At time ``t`` [s], state ``x`` (12) and control values ``ctrl`` (one per channel [rad or
    -]). Per-element loads go to ``scr.elem`` and, when ``want_diag``, diagnostics to
    ``scr.diag``.
    """
    body = model.body
    r_0b = scr.r_0b
    rotation_zyx(x[PHI], x[THETA], x[PSI], r_0b)
    wind_par = model.wind_par
    wind_f, wind_d = time_factors(t, wind_par, model.wind_t, model.wind_f, model.wind_d)
    wind_ref_x, wind_ref_y = true_wind_velocity(wind_par[W_ZREF], wind_f, wind_d, wind_par)
    mg = body[B_MASS] * body[B_G]
    tau[0] = -mg * r_0b[2, 0]
    tau[1] = -mg * r_0b[2, 1]
    tau[2] = -mg * r_0b[2, 2]
    tau[3] = 0.0
    tau[4] = 0.0
    tau[5] = 0.0
    rho_w, g, nu = body[B_RHO_W], body[B_G], body[B_NU_W]
    elem, diag = scr.elem, scr.diag
    hull_par, hull_tab = model.hull_par, model.hull_tab
    n_hull = hull_par.shape[0]
    wave, wave_par, wave_cs = model.wave, model.wave_par, scr.wave_cs
    hull_a = scr.hull_a  # the wet hulls' state-dependent added mass, rebuilt per evaluation
    if scr.hull_wet[0] != 0.0:
        scr.hull_wet[0] = 0.0
        for i in range(6):
            for j in range(6):
                hull_a[i, j] = 0.0
    for h in range(n_hull):
        hull_loads(h, x, r_0b, hull_par, hull_tab, model.hull_rr_fn, model.hull_rr, rho_w, g, nu,
                   scr.hyd, scr.lo, scr.step, want_diag, tau, elem, diag, h, model.hull_st,
                   model.hull_fk, t, wave, wave_par, wave_cs, scr.fk_probe)
        r = int(hull_par[h, H_RAD]) - 1  # BEM radiation (dvpp.core.radiation)
        if r >= 0:
            rl = scr.rad_load
            if hull_radiation(r, x, r_0b, scr.hyd[HT_VOL], model.rad_hull, model.rad_pair,
                              model.rad_c, model.rad_mass, model.rad_damp, scr.rad_in, hull_a,
                              rl):
                scr.hull_wet[0] = 1.0
                for k in range(6):
                    tau[k] += rl[k]
                    elem[h, k] += rl[k]
        # 2D+t dynamic lift (dvpp.core.planing_hull); in calm water only if the table says wet
        if hull_par[h, H_PLAN] != 0.0 and (wave_par[WP_N] > 0.0 or scr.hyd[HT_VOL] >= VOLUME_EPS):
            pl = scr.plan_load
            if hull_planing(h, x, r_0b, hull_par, model.plan_sec, rho_w, t, wave, wave_par,
                            wave_cs, scr.plan_z[0], scr.plan_z[1], scr.plan_work, scr.plan_out,
                            pl, hull_a, scr.plan_probe):
                scr.hull_wet[0] = 1.0
                for k in range(6):
                    tau[k] += pl[k]
                    elem[h, k] += pl[k]
        if outside_table(x[THETA], x[PHI], hull_par, h, hull_tab.shape):
            scr.oob[h] += 1.0
    app_par, strips = model.app_par, model.strip
    n_app = app_par.shape[0]
    lag_par = model.lag_par
    if lag_par.shape[0] > 0:
        reset_lag_inputs(x, lag_par, scr.lag_qs)
    all_appendage_loads(x, r_0b, app_par, strips, model.ll_s, model.ll_k, ctrl, rho_w, g,
                        scr.rot, scr.work, scr.strip_geo, scr.strip_ctrl, scr.strip_work,
                        scr.strip_load, want_diag, tau, elem, diag, n_hull, t, wave, wave_par,
                        wave_cs, lag_par, scr.strip_lag, scr.lag_qs, scr.strip_probe)
    rho_a = body[B_RHO_A]
    sail_par = model.sail_par
    for s in range(sail_par.shape[0]):
        sail_loads(s, x, r_0b, sail_par, model.sail_awa, model.sail_cl, model.sail_cd, wind_par,
                   ctrl, rho_a, wind_ref_x, wind_ref_y, want_diag, tau, elem, diag,
                   n_hull + n_app + s)
    damp = model.damping
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += damp[i, j] * x[U + j]
        tau[i] -= s
    imp = model.impulse
    for k in range(imp.shape[0]):
        if imp[k, 0] <= t < imp[k, 1]:
            for i in range(6):
                tau[i] += imp[k, 2 + i]


@hot_kernel(inline=True)
def accelerations(t, x, ctrl, model, scr, want_diag):
    """Loads into ``scr.tau`` and the constrained body accelerations nu_dot into ``scr.acc``."""
    total_loads(t, x, ctrl, model, scr, runtime_value(want_diag), scr.tau)
    body = model.body
    minv = model.minv
    if scr.hull_wet[0] != 0.0:  # a wet 2D+t or radiating hull: (M + A_hull(x))^-1
        invert6(model.gmass, scr.hull_a, scr.hull_gj, scr.hull_minv)
        minv = scr.hull_minv
    body_accelerations(x, scr.tau, body[B_MASS], model.inertia, minv, model.locked,
                       scr.lock_value, body[B_BAUMGARTE], scr.ka, scr.ks, scr.acc)


@hot_kernel(inline=True)
def state_derivative(t, x, ctrl, model, scr, dx):
    """Time derivative ``dx`` (len(x)) of the state ``x`` at controls ``ctrl``: eta_dot (R0),
    nu_dot (Rb), then the internal element states' (dvpp.core.internal) when x has them."""
    accelerations(t, x, ctrl, model, scr, False)
    r_0b = scr.r_0b
    u, v, w = x[U], x[U + 1], x[U + 2]
    for i in range(3):
        dx[i] = r_0b[i, 0] * u + r_0b[i, 1] * v + r_0b[i, 2] * w
    dphi, dtheta, dpsi = euler_rates(x[PHI], x[THETA], x[U + 3], x[U + 4], x[U + 5])
    dx[3] = dphi
    dx[4] = dtheta
    dx[5] = dpsi
    for i in range(6):
        dx[6 + i] = scr.acc[i]
    if x.shape[0] > N_STATE:
        internal_derivative(x, model.lag_par, scr.lag_qs, dx)
        radiation_derivative(x, scr.rad_in, model.rad_pair, model.rad_a, model.rad_b, dx)


@hot_kernel
def is_finite(x):
    """True if every entry of ``x`` is finite."""
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    return True
