"""The steady-state residual of the equilibrium solver in one kernel call (numba).

dvpp.equilibrium.problem.SteadyProblem maps its unknowns (boat speed, leeway, CG height, heel,
trim, flat, rudder) to a state and controls; this kernel does the rest of a residual
evaluation: the state of steady straight-line motion (as
dvpp.simulation.state.state_from_attitude), the constrained rates of the locked DOFs (as
``lock_values``), the constrained body accelerations of the one loads function, scaled by g
(and by the reference length for the angular ones), and the main hull's ride height (as
``lowest_point_height``). The solver calls it several thousand times per trim; in Python the
same steps cost about 20 times the loads themselves. One call evaluates a batch of rows (the
columns of a finite-difference Jacobian), so that the arguments are unboxed once per batch.
"""

import math

from .frames import rotation_zyx
from .jit import hot_kernel
from .layout import N_STATE, PHI, PSI, THETA, U, Z0
from .loads import constrained_accelerations
from .rigid_body import constraint_row


@hot_kernel(inline=True)
def steady_state_residual(t, boat_speed, leeway, heel, trim, z0, heading, tack_sign, ctrl,
                          model, scr, g, l_ref, points_b, x, out):
    """Scaled residual of a steady state at time ``t`` [s] into ``out[:6]`` and its ride
    height [m] into ``out[6]``; the state (N_STATE) is written into ``x``.

    Speeds [m/s], angles [rad] (heel and leeway positive to leeward, ``tack_sign`` +1 wind
    over port), z0 [m]; ``points_b`` (n, 3) the main hull's offsets points in Rb [m]. Tuple
    glue (dvpp.core.loads, "Tuple glue"): the state is :func:`steady_state`, a called kernel,
    so that the whole tuples are used before the first inlined call only.
    """
    locked, r_0b, ka, ks, lock_value, acc = (model.locked, scr.r_0b, scr.ka, scr.ks,
                                             scr.lock_value, scr.acc)
    steady_state(boat_speed, leeway, heel, trim, z0, heading, tack_sign, locked, r_0b, ka, ks,
                 lock_value, x)
    constrained_accelerations(t, x, ctrl, model, scr, False)
    for i in range(3):
        out[i] = acc[i] / g
        out[3 + i] = acc[3 + i] * l_ref / g
    phi = tack_sign * heel
    sf, cf = math.sin(phi), math.cos(phi)
    st, ct = math.sin(trim), math.cos(trim)
    low = math.inf
    for j in range(points_b.shape[0]):
        zj = z0 - st * points_b[j, 0] + ct * sf * points_b[j, 1] + ct * cf * points_b[j, 2]
        if zj < low:
            low = zj
    out[6] = low


@hot_kernel
def steady_state(boat_speed, leeway, heel, trim, z0, heading, tack_sign, locked, r_0b, ka, ks,
                 lock_value, x):
    """The state ``x`` (N_STATE) of steady straight-line motion, its rotation into ``r_0b`` and
    the constrained rates of the ``locked`` DOFs into ``lock_value`` (``ka``, ``ks``: work of
    dvpp.core.rigid_body.constraint_row); arguments as :func:`steady_state_residual`."""
    phi = tack_sign * heel
    rotation_zyx(phi, trim, heading, r_0b)
    course = heading - tack_sign * leeway
    v0x = boat_speed * math.cos(course)
    v0y = boat_speed * math.sin(course)
    for i in range(N_STATE):
        x[i] = 0.0
    x[Z0] = z0
    x[PHI] = phi
    x[THETA] = trim
    x[PSI] = heading
    for i in range(3):  # R_0b^T v_0
        x[U + i] = r_0b[0, i] * v0x + r_0b[1, i] * v0y
    for k in range(6):
        lock_value[k] = 0.0
        if locked[k] != 0.0:
            constraint_row(k, phi, trim, 0.0, 0.0, ka, ks, 0)
            s = 0.0
            for i in range(6):
                s += ka[0, i] * x[U + i]
            lock_value[k] = s


def steady_residuals(t, steady_in, ctrl, model, scr, points_b, x, out, limit_spec=None,
                     limits_out=None):
    """:func:`steady_state_residual` of every row ``k`` called from Python, through the one
    compiled entry point (dvpp.core.entry, OP_STEADY): ``steady_in[k]`` the scalars (SI_* of
    dvpp.core.entry: speed, leeway, heel, trim, z0, heading, tack sign, g, reference length),
    ``ctrl[k]`` the controls; the residual and ride height into ``out[k]`` (7), the state into
    ``x[k]``; with ``limit_spec`` the strip limits of each state into ``limits_out[k]``
    (dvpp.core.strip_limits.appendage_limits). Every array C-contiguous float64 (2-D)."""
    from .entry import NO_LIMIT_SPEC, NO_LIMITS_OUT, steady_entry

    if limit_spec is None:
        limit_spec, limits_out = NO_LIMIT_SPEC, NO_LIMITS_OUT
    steady_entry(t, steady_in, ctrl, model, scr, points_b, x, out, limit_spec, limits_out)
