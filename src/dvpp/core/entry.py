"""The one compiled entry point that links ``total_loads`` (numba).

numba links a called function's machine code into each compiled caller and optimises the
whole linked module again there, so every compiled function that calls ``total_loads`` pays
for optimising the whole loads tree once more. The time integration, the equilibrium's
steady residual and the accelerations the linearisation and the equilibrium read from Python
are therefore one compiled function, :func:`entry`, selecting its work by ``op``; the
Python-facing functions (dvpp.core.integrate.integrate, dvpp.core.steady.steady_residual,
dvpp.core.loads.accelerations, dvpp.core.loads.loads) call it through the wrappers below. Their bodies
(``integrate_steps``, ``steady_state_residual``, ``constrained_accelerations``) are inlined
here. The loads themselves are one compiled function of their own,
dvpp.core.loads.loads_kernel, called from here (``total_loads`` is its inlined wrapper).
"""

import numpy as np

from .integrate import integrate_steps
from .jit import hot_kernel
from .loads import constrained_accelerations, total_loads
from .steady import steady_state_residual

OP_INTEGRATE, OP_STEADY, OP_ACCELERATIONS, OP_LOADS = 0, 1, 2, 3
#: steady_in entries (the steady residual's scalars)
SI_SPEED, SI_LEEWAY, SI_HEEL, SI_TRIM, SI_Z0, SI_HEADING, SI_TACK, SI_G, SI_LREF = range(9)

_EMPTY1 = np.zeros(1)
_EMPTY2 = np.zeros((1, 1))
_EMPTY3 = np.zeros((1, 1, 1))


@hot_kernel
def entry(op, t, x, ctrl, model, scr, n_steps, dt, record_every, want_diag, rec_t, rec_x,
          rec_tau, rec_elem, rec_diag, rec_ctrl, steady_in, points_b, x_out, out):
    """Run ``op`` (OP_*): integrate ``n_steps`` RK4 steps of ``dt`` [s] from (t, x) into the
    record arrays (dvpp.core.integrate.integrate_steps); the scaled steady residual of the
    scalars ``steady_in`` (SI_*) at controls ``ctrl`` into ``out``, its state into ``x_out``
    (dvpp.core.steady.steady_state_residual); or the loads and constrained accelerations at
    (t, x, ctrl) into ``scr.tau`` and ``scr.acc``; or (OP_LOADS) the total loads alone into
    ``out`` (6). Returns (rows written, status, time
    reached [s]) for OP_INTEGRATE, (0, 0, t) otherwise."""
    if op == OP_INTEGRATE:
        return integrate_steps(x, t, n_steps, dt, record_every, model, scr, rec_t, rec_x,
                               rec_tau, rec_elem, rec_diag, rec_ctrl)
    if op == OP_STEADY:
        steady_state_residual(t, steady_in[SI_SPEED], steady_in[SI_LEEWAY], steady_in[SI_HEEL],
                              steady_in[SI_TRIM], steady_in[SI_Z0], steady_in[SI_HEADING],
                              steady_in[SI_TACK], ctrl, model, scr, steady_in[SI_G],
                              steady_in[SI_LREF], points_b, x_out, out)
    elif op == OP_ACCELERATIONS:
        constrained_accelerations(t, x, ctrl, model, scr, want_diag)
    else:
        total_loads(t, x, ctrl, model, scr, want_diag, out)
    return 0, 0, t


def integrate_entry(x_init, t0, n_steps, dt, record_every, model, scr, rec_t, rec_x, rec_tau,
                    rec_elem, rec_diag, rec_ctrl):
    """OP_INTEGRATE (dvpp.core.integrate.integrate)."""
    return entry(OP_INTEGRATE, float(t0), x_init, scr.ctrl, model, scr, int(n_steps), float(dt),
                 int(record_every), False, rec_t, rec_x, rec_tau, rec_elem, rec_diag, rec_ctrl,
                 _EMPTY1, _EMPTY2, _EMPTY1, _EMPTY1)


def steady_entry(t, boat_speed, leeway, heel, trim, z0, heading, tack_sign, ctrl, model, scr, g,
                 l_ref, points_b, x, out):
    """OP_STEADY (dvpp.core.steady.steady_residual)."""
    steady_in = np.array([boat_speed, leeway, heel, trim, z0, heading, tack_sign, g, l_ref],
                         dtype=float)
    entry(OP_STEADY, float(t), x, ctrl, model, scr, 0, 0.0, 1, False, _EMPTY1, _EMPTY2, _EMPTY2,
          _EMPTY3, _EMPTY3, _EMPTY2, steady_in, points_b, x, out)


def accelerations_entry(t, x, ctrl, model, scr, want_diag):
    """OP_ACCELERATIONS (dvpp.core.loads.accelerations)."""
    entry(OP_ACCELERATIONS, float(t), x, ctrl, model, scr, 0, 0.0, 1, bool(want_diag), _EMPTY1,
          _EMPTY2, _EMPTY2, _EMPTY3, _EMPTY3, _EMPTY2, _EMPTY1, _EMPTY2, _EMPTY1, _EMPTY1)


def loads_entry(t, x, ctrl, model, scr, want_diag, tau):
    """OP_LOADS (dvpp.core.loads.loads): the total loads into ``tau``."""
    entry(OP_LOADS, float(t), x, ctrl, model, scr, 0, 0.0, 1, bool(want_diag), _EMPTY1, _EMPTY2,
          _EMPTY2, _EMPTY3, _EMPTY3, _EMPTY2, _EMPTY1, _EMPTY2, _EMPTY1, tau)
