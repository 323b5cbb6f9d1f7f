"""The one loads function, shared by simulation, equilibrium and stability (numba).

``total_loads`` sums, in Rb about the CG, gravity, every hull, appendage, sail and windage
element (hulls and appendages in the sea of ``model.wave``, dvpp.core.waves; None in calm
water, and then the sea's code is not compiled), the linear damping matrix and the scheduled
external impulses. It is an inlined wrapper of the compiled :func:`loads_kernel`, which takes
the sea and the strip model as arguments (so that numba prunes their code when they are None)
and runs the hulls' loop inlined (dvpp.core.hull.all_hull_loads), then the called kernels of
the appendages (dvpp.core.appendage.all_appendage_loads) and the sails
(dvpp.core.sail.all_sail_loads); the element kernels take named groups
(dvpp.core.model.HullData ...) built there. ``state_derivative``
adds the rigid-body dynamics with locked DOFs, the kinematics of eta and the derivatives of the
internal element states that follow the 12 body states (dvpp.core.internal: the circulation
lag of the lifting surfaces; dvpp.core.radiation: the hulls' radiation memory) when ``x``
carries them.

The controls are an explicit input ``u`` (one value per control channel: rudder angles, rakes,
extensions, flats, reefs, in the order of ``BuiltModel.control_names``), as in a right-hand side
f(t, x, u): the integrator takes them from the controller element at each stage
(dvpp.core.controllers.controls: the schedule, plus the feedback laws on the stage's state);
the equilibrium solver and the linearisation pass their own. Nothing
is written into the model arrays. The constrained rates of locked DOFs are ``scr.lock_value``.

The loads are a function of (t, x, u) alone. The one state the scratch carries from call to
call, the probes of the sea (dvpp.core.waves, "Probes"), only lets an element proved dry skip
its evaluation; it never changes a load (tested bit for bit against fresh scratch).

All entry points are hot kernels (dvpp.core.jit: no reference counting). ``loads_kernel`` is one
compiled function; ``total_loads``, ``constrained_accelerations`` and ``state_derivative``
are inlined into their callers, so that the time loop makes one call of the loads per
derivative. From Python, :func:`loads` and :func:`accelerations` go through the one compiled
entry point (dvpp.core.entry).

Tuple glue: an inlined function that takes the whole ``model`` or ``scr`` tuple reads the
fields it needs *before* its first inlined call and passes the whole tuples only there. numba
keeps a variable that is defined and used in one block as a plain value, but gives one used in
a later block (after an inlined call, a branch or a loop starts one) a stack slot of the tuple's
size (about 700 words for Model); LLVM's SROA then splits every such slot field by field, which
was most of the compile time of the entry point (17 slots of Model and Scratch; 6 now, those of
the loops of integrate_steps and rk4_step, measured in docs/performance.md).
"""

import math

from numba import njit

from .appendage import all_appendage_loads
from .controllers import controller_derivative
from .frames import euler_rates, rotation_zyx
from .hull import all_hull_loads
from .internal import internal_derivative, reset_lag_inputs
from .interp import interp_row
from .jit import hot_kernel, runtime_value
from .layout import (B_BAUMGARTE, B_G, B_MASS, B_NU_W, B_RHO_A, B_RHO_W, ES_FIRST, K_APPENDAGE,
                     K_HULL, K_SAIL, N_STATE, PHI, PSI, THETA, U, W_ZREF)
from .model import (AppendageData, AppendageWork, HullData, HullWork, SailData, SeaData,
                    TableData, TableWork)
from .planing_hull import invert6
from .radiation import radiation_derivative
from .rigid_body import body_accelerations
from .sail import all_sail_loads
from .table import all_table_loads
from .wind import time_factors, true_wind_velocity


@njit(cache=True, error_model="numpy", inline="always")
def evaluate_controls(t, ctrl_t, ctrl_v, ctrl_n, ctrl):
    """Write the scheduled value of every control channel at time ``t`` [s] into ``ctrl`` (the
    schedule alone; the integrator takes dvpp.core.controllers.controls, which adds the laws)."""
    for c in range(ctrl_t.shape[0]):
        ctrl[c] = interp_row(ctrl_t, ctrl_v, c, int(ctrl_n[c]), t)


@hot_kernel(inline=True)
def total_loads(t, x, ctrl, model, scr, want_diag, tau):
    """Total generalised force ``tau`` (6) [N, N m] in Rb about the CG.

    At time ``t`` [s], state ``x`` (12) and control values ``ctrl`` (one per channel [rad or
    -]). Per-element loads go to ``scr.elem`` and, when ``want_diag``, diagnostics to
    ``scr.diag`` (elements in the order hulls, appendages, sails then windage:
    dvpp.core.model.n_elements). Tuple glue: the work is :func:`loads_kernel`, which takes the
    sea and the strip model as arguments so that numba compiles their code out when they are
    None (calm water; no appendage on the strip model).
    """
    loads_kernel(t, x, ctrl, model, scr, want_diag, tau, model.wave, model.strip_model,
                 model.table_model)


@hot_kernel(python=False)
def loads_kernel(t, x, ctrl, model, scr, want_diag, tau, wave, strip_model, table_model):
    """:func:`total_loads` with the sea's component table ``wave`` and the strip model's flag
    ``strip_model`` and the tables' flag ``table_model`` as arguments (each None when the build
    does not use it). One compile unit:
    every element kind's per-element body is inlined in its loop here (a call per element,
    its arrays passed flattened, was measured to cost as much as the lifting line itself)."""
    # every field is read here, before the first inlined call ("Tuple glue" above)
    body, wind_par, span, lag_par = model.body, model.wind_par, model.elem_span, model.lag_par
    wind_t, wind_f_tab, wind_d_tab = model.wind_t, model.wind_f, model.wind_d
    damp, imp = model.damping, model.impulse
    r_0b, elem, diag, lag_qs = scr.r_0b, scr.elem, scr.diag, scr.lag_qs
    sea = SeaData(model.wave_par, scr.wave_cs, scr.strip_probe, scr.fk_probe, scr.plan_probe)
    hull = HullData(model.hull_par, model.hull_tab, model.hull_rr_fn, model.hull_rr,
                    model.hull_st, model.hull_fk, model.plan_sec, model.rad_hull, model.rad_pair,
                    model.rad_c, model.rad_mass, model.rad_damp)
    hwork = HullWork(scr.hyd, scr.lo, scr.step, scr.plan_z, scr.plan_work, scr.plan_out,
                     scr.plan_load, scr.hull_a, scr.hull_wet, scr.rad_in, scr.rad_load, scr.oob)
    app = AppendageData(model.app_par, model.strip, model.ll_s, model.ll_k, lag_par)
    work = AppendageWork(scr.rot, scr.work, scr.strip_geo, scr.strip_ctrl, scr.strip_work,
                         scr.strip_load, scr.strip_lag, lag_qs)
    sail = SailData(model.sail_par, model.sail_awa, model.sail_cl, model.sail_cd)
    tables = TableData(model.tab_par, model.tab_ax, model.tab_grid, model.tab_val, model.tab_pts)
    twork = TableWork(scr.tab_q, scr.tab_out, scr.tab_buf, scr.tab_axw, scr.tab_oob,
                      scr.tab_rot, scr.tab_qlog)
    hull_par, hull_tab = model.hull_par, model.hull_tab

    rotation_zyx(x[PHI], x[THETA], x[PSI], r_0b)
    wind_f, wind_d = time_factors(t, wind_par, wind_t, wind_f_tab, wind_d_tab)
    wind_ref_x, wind_ref_y = true_wind_velocity(wind_par[W_ZREF], wind_f, wind_d, wind_par)
    mg = body[B_MASS] * body[B_G]
    tau[0] = -mg * r_0b[2, 0]
    tau[1] = -mg * r_0b[2, 1]
    tau[2] = -mg * r_0b[2, 2]
    tau[3] = 0.0
    tau[4] = 0.0
    tau[5] = 0.0
    rho_w, g, nu = body[B_RHO_W], body[B_G], body[B_NU_W]
    # each kind's first element (dvpp.elements.registry)
    all_hull_loads(t, x, r_0b, hull, hwork, rho_w, g, nu, want_diag, tau, elem, diag,
                   int(span[K_HULL, ES_FIRST]), wave, sea)
    if lag_par.shape[0] > 0:
        reset_lag_inputs(x, lag_par, lag_qs)
    all_appendage_loads(x, r_0b, app, work, ctrl, rho_w, g, want_diag, tau, elem, diag,
                        int(span[K_APPENDAGE, ES_FIRST]), t, wave, sea, strip_model)
    e_sail = int(span[K_SAIL, ES_FIRST])  # sails, then windage, share the sail kernel
    rho_a = body[B_RHO_A]
    all_sail_loads(x, r_0b, sail, wind_par, ctrl, rho_a, wind_ref_x, wind_ref_y, want_diag, tau,
                   elem, diag, e_sail)
    if table_model is not None:  # response-surface elements (dvpp.core.table)
        all_table_loads(x, r_0b, ctrl, tables, hull_par, hull_tab, wind_par, wind_ref_x,
                        wind_ref_y, rho_w, rho_a, want_diag, tau, elem, diag, twork, hwork)
    for i in range(6):
        s = 0.0
        for j in range(6):
            s += damp[i, j] * x[U + j]
        tau[i] -= s
    for k in range(imp.shape[0]):
        if imp[k, 0] <= t < imp[k, 1]:
            for i in range(6):
                tau[i] += imp[k, 2 + i]


@hot_kernel(inline=True)
def constrained_accelerations(t, x, ctrl, model, scr, want_diag):
    """Loads into ``scr.tau`` and the constrained body accelerations nu_dot into ``scr.acc``
    (inlined into its compiled callers; from Python call :func:`accelerations`).

    The fields are read before the loads (see "Tuple glue" in the module doc)."""
    body, minv, gmass, inertia, locked = (model.body, model.minv, model.gmass, model.inertia,
                                          model.locked)
    tau, hull_wet, hull_a, hull_gj, hull_minv = (scr.tau, scr.hull_wet, scr.hull_a, scr.hull_gj,
                                                 scr.hull_minv)
    lock_value, ka, ks, acc = scr.lock_value, scr.ka, scr.ks, scr.acc
    total_loads(t, x, ctrl, model, scr, runtime_value(want_diag), tau)
    if hull_wet[0] != 0.0:  # a wet 2D+t or radiating hull: (M + A_hull(x))^-1
        invert6(gmass, hull_a, hull_gj, hull_minv)
        minv = hull_minv
    body_accelerations(x, tau, body[B_MASS], inertia, minv, locked, lock_value,
                       body[B_BAUMGARTE], ka, ks, acc)


@hot_kernel(inline=True)
def state_derivative(t, x, ctrl, model, scr, dx):
    """Time derivative ``dx`` (len(x)) of the state ``x`` at controls ``ctrl``: eta_dot (R0),
    nu_dot (Rb), then the internal states' when x has them: the elements' (dvpp.core.internal,
    dvpp.core.radiation) and the controllers' (dvpp.core.controllers)."""
    r_0b, acc, lag_qs, rad_in, ctrl_dz = scr.r_0b, scr.acc, scr.lag_qs, scr.rad_in, scr.ctrl_dz
    lag_par, rad_pair, rad_a, rad_b, ctrl_law = (model.lag_par, model.rad_pair, model.rad_a,
                                                 model.rad_b, model.ctrl_law)
    constrained_accelerations(t, x, ctrl, model, scr, False)
    u, v, w = x[U], x[U + 1], x[U + 2]
    for i in range(3):
        dx[i] = r_0b[i, 0] * u + r_0b[i, 1] * v + r_0b[i, 2] * w
    dphi, dtheta, dpsi = euler_rates(x[PHI], x[THETA], x[U + 3], x[U + 4], x[U + 5])
    dx[3] = dphi
    dx[4] = dtheta
    dx[5] = dpsi
    for i in range(6):
        dx[6 + i] = acc[i]
    if x.shape[0] > N_STATE:
        internal_derivative(x, lag_par, lag_qs, dx)
        radiation_derivative(x, rad_in, rad_pair, rad_a, rad_b, dx)
        controller_derivative(x, ctrl_law, ctrl_dz, dx)


@hot_kernel
def is_finite(x):
    """True if every entry of ``x`` is finite."""
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    return True


def accelerations(t, x, ctrl, model, scr, want_diag):
    """:func:`constrained_accelerations` called from Python (through the one compiled entry
    point, dvpp.core.entry, so that ``total_loads`` is not linked into another caller)."""
    from .entry import accelerations_entry

    accelerations_entry(t, x, ctrl, model, scr, want_diag)


def loads(t, x, ctrl, model, scr, want_diag, tau):
    """:func:`total_loads` called from Python, through the one compiled entry point
    (dvpp.core.entry): ``tau`` (6) [N, N m], ``scr.elem`` and, with ``want_diag``,
    ``scr.diag``."""
    from .entry import loads_entry

    loads_entry(t, x, ctrl, model, scr, want_diag, tau)
