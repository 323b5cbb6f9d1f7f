"""Fixed-step RK4 time integration with Dirac perturbations, events and recording (numba).

The loop allocates its stage buffers once, then nothing per step. Every ``record_every`` steps
it evaluates the loads once more with diagnostics and stores the state, the total and
per-element loads, the diagnostics and the controls into preallocated arrays.

Events stop the run after the step that produced them, keep everything recorded before and
record the offending state: NaN or infinite state, |heel| over the capsize limit, |trim| over
the pitch-pole limit. A Dirac perturbation displaces one coordinate of eta instantaneously at
its time: heave adds to z0, roll/pitch/yaw to the Tait-Bryan angles, surge/sway move the CG
along / across the heading.
"""

import math

import numpy as np
from numba import njit

from .layout import (B_CAPSIZE, B_PITCHPOLE, PHI, PSI, ST_CAPSIZE, ST_NAN, ST_OK, ST_PITCHPOLE,
                     THETA, X0, Y0, Z0)
from .loads import evaluate_controls, is_finite, state_derivative, total_loads


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy")
def rk4_step(t, dt, x, model, scr, k1, k2, k3, k4, xt):
    """Advance ``x`` in place by one classical Runge-Kutta step of ``dt`` [s]."""
    n = x.shape[0]
    state_derivative(t, x, model, scr, k1)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k1[i]
    state_derivative(t + 0.5 * dt, xt, model, scr, k2)
    for i in range(n):
        xt[i] = x[i] + 0.5 * dt * k2[i]
    state_derivative(t + 0.5 * dt, xt, model, scr, k3)
    for i in range(n):
        xt[i] = x[i] + dt * k3[i]
    state_derivative(t + dt, xt, model, scr, k4)
    for i in range(n):
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])


@njit(cache=True, error_model="numpy")
def record(j, t, x, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl):
    """Store the state at time ``t`` and its loads and diagnostics in row ``j``."""
    total_loads(t, x, model, scr, True, scr.tau)
    rec_t[j] = t
    for i in range(x.shape[0]):
        rec_x[j, i] = x[i]
    for i in range(6):
        rec_tau[j, i] = scr.tau[i]
    for e in range(rec_elem.shape[1]):
        for i in range(6):
            rec_elem[j, e, i] = scr.elem[e, i]
        for i in range(rec_diag.shape[2]):
            rec_diag[j, e, i] = scr.diag[e, i]
    for c in range(rec_ctrl.shape[1]):
        rec_ctrl[j, c] = scr.ctrl[c]


@njit(cache=True, error_model="numpy")
def integrate(x_init, t0, n_steps, dt, record_every, model, scr,
              rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl):
    """Integrate ``n_steps`` RK4 steps of ``dt`` [s] from (t0, x_init).

    Row 0 of the records holds the initial state; then one row every ``record_every`` steps
    and one for the final state.
    Returns (number of rows written, status code (layout.ST_*), time reached [s]).
    """
    x = x_init.copy()
    n = x.shape[0]
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    xt = np.empty(n)
    diracs = model.dirac
    next_dirac = 0
    while next_dirac < diracs.shape[0] and diracs[next_dirac, 0] <= t0 - 0.5 * dt:
        next_dirac += 1  # applied by an earlier call (integration in chunks)
    capsize = model.body[B_CAPSIZE]
    pitchpole = model.body[B_PITCHPOLE]
    record(0, t0, x, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl)
    j = 1
    status = ST_OK
    t = t0
    for step in range(n_steps):
        t = t0 + step * dt
        while next_dirac < diracs.shape[0] and diracs[next_dirac, 0] <= t + 0.5 * dt:
            apply_dirac(x, int(diracs[next_dirac, 1]), diracs[next_dirac, 2])
            next_dirac += 1
        rk4_step(t, dt, x, model, scr, k1, k2, k3, k4, xt)
        t = t0 + (step + 1) * dt
        if not is_finite(x):
            status = ST_NAN
        elif abs(x[PHI]) > capsize:
            status = ST_CAPSIZE
        elif abs(x[THETA]) > pitchpole:
            status = ST_PITCHPOLE
        if status != ST_OK or (step + 1) % record_every == 0 or step == n_steps - 1:
            if j < rec_t.shape[0]:
                if status == ST_NAN:
                    rec_t[j] = t
                    for i in range(n):
                        rec_x[j, i] = x[i]
                    evaluate_controls(t, model.ctrl_t, model.ctrl_v, model.ctrl_n, scr.ctrl)
                else:
                    record(j, t, x, model, scr, rec_t, rec_x, rec_tau, rec_elem, rec_diag,
                           rec_ctrl)
                j += 1
        if status != ST_OK:
            break
    return j, status, t
