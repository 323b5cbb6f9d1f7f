"""Fixed-step RK4 time integration with Dirac perturbations, events and recording (numba).

The loop allocates nothing: the state it advances and the RK4 stage buffers are in Scratch.
The step and the state derivative are inlined into the loop. Every ``record_every`` steps
it evaluates the loads once more with diagnostics and stores the state, the total and
per-element loads, the diagnostics and the controls into preallocated arrays.

Events stop the run after the step that produced them, keep everything recorded before and
record the offending state: NaN or infinite state, |heel| over the capsize limit, |trim| over
the pitch-pole limit. A Dirac perturbation displaces one coordinate of eta instantaneously at
its time: heave adds to z0, roll/pitch/yaw to the Tait-Bryan angles, surge/sway move the CG
along / across the heading.
"""

import math

from .jit import hot_kernel, runtime_value
from .layout import (B_CAPSIZE, B_PITCHPOLE, PHI, PSI, ST_CAPSIZE, ST_NAN, ST_OK, ST_PITCHPOLE,
                     THETA, X0, Y0, Z0)
from .controllers import controls
from .loads import is_finite, state_derivative, total_loads


@hot_kernel(inline=True)
def apply_dirac(x, dof, amount):
    """Displace the state ``x`` in place by ``amount`` [m or rad] along DOF ``dof`` (0..5)."""
    if dof == 0:
        x[X0] += amount * math.cos(x[PSI])
        x[Y0] += amount * math.sin(x[PSI])
    elif dof == 1:
        x[X0] -= amount * math.sin(x[PSI])
        x[Y0] += amount * math.cos(x[PSI])
    elif dof == 2:
        x[Z0] += amount
    else:
        x[dof] += amount


@hot_kernel(inline=True)
def rk4_step(t, dt, x, model, scr, k, k_sum, xt):
    """Advance ``x`` in place by one classical Runge-Kutta step of ``dt`` [s].

    The controls are the controller element's (dvpp.core.controllers.controls) at each stage's
    time and state, into ``scr.ctrl``.

    The four stages share one call site of the (inlined) state derivative: ``k`` holds the
    current stage's slope, ``k_sum`` the weighted sum k1 + 2 k2 + 2 k3 + k4 and ``xt`` the stage
    state (work arrays of the state's length).
    """
    n = x.shape[0]
    for i in range(n):
        xt[i] = x[i]
        k_sum[i] = 0.0
    for stage in range(4):
        c = 0.0 if stage == 0 else (1.0 if stage == 3 else 0.5)  # stage time fraction
        controls(t + c * dt, xt, model, scr.ctrl, scr.ctrl_dz)
        state_derivative(t + c * dt, xt, scr.ctrl, model, scr, k)
        weight = 1.0 if stage == 0 or stage == 3 else 2.0
        c_next = 1.0 if stage == 2 else 0.5
        for i in range(n):
            k_sum[i] += weight * k[i]
        if stage < 3:
            for i in range(n):
                xt[i] = x[i] + c_next * dt * k[i]
    for i in range(n):
        x[i] += dt / 6.0 * k_sum[i]


@hot_kernel(inline=True)
def record(j, t, x, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl):
    """Store the state at time ``t`` and its loads, diagnostics and controls in row ``j``
    (inlined into :func:`integrate`, so that ``total_loads`` is linked into one compiled
    caller less). The fields are read before the loads (dvpp.core.loads, "Tuple glue")."""
    ctrl, tau, elem, diag = scr.ctrl, scr.tau, scr.elem, scr.diag
    controls(t, x, model, ctrl, scr.ctrl_dz)
    total_loads(t, x, ctrl, model, scr, runtime_value(True), tau)
    rec_t[j] = t
    for i in range(x.shape[0]):
        rec_x[j, i] = x[i]
    for i in range(6):
        rec_tau[j, i] = tau[i]
    for e in range(rec_elem.shape[1]):
        for i in range(6):
            rec_elem[j, e, i] = elem[e, i]
        for i in range(rec_diag.shape[2]):
            rec_diag[j, e, i] = diag[e, i]
    for c in range(rec_ctrl.shape[1]):
        rec_ctrl[j, c] = ctrl[c]


@hot_kernel(inline=True)
def integrate_steps(x_init, t0, n_steps, dt, record_every, model, scr,
                    rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl):
    """Integrate ``n_steps`` RK4 steps of ``dt`` [s] from (t0, x_init).

    Row 0 of the records holds the initial state; then one row every ``record_every`` steps
    and one for the final state. ``x_init`` (N_STATE floats, not a Scratch field) is copied
    into ``scr.x_run``, which is the state advanced.
    Returns (number of rows written, status code (layout.ST_*), time reached [s]).
    """
    x = scr.x_run
    n = x.shape[0]
    for i in range(n):
        x[i] = x_init[i]
    k, k_sum, xt = scr.k, scr.k_sum, scr.x_stage
    diracs = model.dirac
    next_dirac = 0
    while next_dirac < diracs.shape[0] and diracs[next_dirac, 0] <= t0 - 0.5 * dt:
        next_dirac += 1  # applied by an earlier call (integration in chunks)
    capsize = model.body[B_CAPSIZE]
    pitchpole = model.body[B_PITCHPOLE]
    j = runtime_value(0)  # rows written (a run-time value: no literal specialisation)
    status = ST_OK
    t = t0
    # step -1 records the initial state: one call site of the (inlined) record
    for step in range(-1, n_steps):
        if step >= 0:
            t = t0 + step * dt
            while next_dirac < diracs.shape[0] and diracs[next_dirac, 0] <= t + 0.5 * dt:
                apply_dirac(x, int(diracs[next_dirac, 1]), diracs[next_dirac, 2])
                next_dirac += 1
            rk4_step(t, dt, x, model, scr, k, k_sum, xt)
            t = t0 + (step + 1) * dt
            if not is_finite(x):
                status = ST_NAN
            elif abs(x[PHI]) > capsize:
                status = ST_CAPSIZE
            elif abs(x[THETA]) > pitchpole:
                status = ST_PITCHPOLE
        if step < 0 or status != ST_OK or (step + 1) % record_every == 0 or step == n_steps - 1:
            if j < rec_t.shape[0]:
                if status == ST_NAN:
                    rec_t[j] = t
                    for i in range(n):
                        rec_x[j, i] = x[i]
                    controls(t, x, model, scr.ctrl, scr.ctrl_dz)
                else:
                    record(j, t, x, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag,
                           rec_ctrl)
                j += 1
        if status != ST_OK:
            break
    return j, status, t


def integrate(x_init, t0, n_steps, dt, record_every, model, scr, rec_t, rec_x, rec_tau, rec_elem,
              rec_diag, rec_ctrl):
    """:func:`integrate_steps` called from Python, through the one compiled entry point
    (dvpp.core.entry); returns (rows written, status code, time reached [s])."""
    from .entry import integrate_entry

    return integrate_entry(x_init, t0, n_steps, dt, record_every, model, scr, rec_t, rec_x,
                           rec_tau, rec_elem, rec_diag, rec_ctrl)
