"""Newton-Euler rigid-body dynamics in the body frame, with locked degrees of freedom (§II.1).

Equations of motion about the centre of gravity, in Rb (thesis eq. 4-10, 15-17)::

    (M_rb + A) nu_dot = tau - [ m omega ^ v ; omega ^ (I omega) ]

with nu = (v, omega) = (u, v, w, p, q, r), M_rb = diag(m, m, m, I) (I the full inertia tensor with
its products, eq. 7) and A a constant added-mass matrix (eq. 15-17). The Coriolis terms of the
added mass (Munk moments of the constant A) are not included: A only adds inertia.

Locked DOFs. Each locked DOF k is a linear velocity constraint a_k(eta) . nu = c_k on a rate
expressed in the heading-aligned horizontal frame (surge, sway, heave velocities) or on a
Tait-Bryan rate (roll, pitch, yaw). Differentiating gives a_k . nu_dot = -a_dot_k . nu, enforced
with Lagrange multipliers (Gauss's principle of least constraint)::

    nu_dot = nu_dot_free + M^-1 A_c^T lambda,   (A_c M^-1 A_c^T) lambda = b - A_c nu_dot_free

b_k = -a_dot_k . nu - beta (a_k . nu - c_k) with a Baumgarte drift correction at rate beta.
"""

import math

from numba import njit

from .frames import euler_rates
from .jit import hot_kernel
from .layout import PHI, THETA, U, V, W, P, Q, R


@njit(cache=True, error_model="numpy", inline="always")
def constraint_row(k, phi, theta, dphi, dtheta, rows, drows, m):
    """Row a_k (on nu) of the locked-DOF constraint k and its time derivative a_dot_k.

    k: 0 surge, 1 sway, 2 heave (velocities in the heading-aligned frame Ry(theta) Rx(phi) v_b),
    3 roll, 4 pitch, 5 yaw (Tait-Bryan rates). They are written to row ``m`` of ``rows`` and
    ``drows`` (2-D arrays with at least 6 columns, indexed by row rather than sliced into
    views, as everywhere in the hot path: docs/performance.md).
    """
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    for i in range(6):
        rows[m, i] = 0.0
        drows[m, i] = 0.0
    if k == 0:
        rows[m, 0], rows[m, 1], rows[m, 2] = ct, st * sf, st * cf
        drows[m, 0] = -st * dtheta
        drows[m, 1] = ct * sf * dtheta + st * cf * dphi
        drows[m, 2] = ct * cf * dtheta - st * sf * dphi
    elif k == 1:
        rows[m, 1], rows[m, 2] = cf, -sf
        drows[m, 1] = -sf * dphi
        drows[m, 2] = -cf * dphi
    elif k == 2:
        rows[m, 0], rows[m, 1], rows[m, 2] = -st, ct * sf, ct * cf
        drows[m, 0] = -ct * dtheta
        drows[m, 1] = -st * sf * dtheta + ct * cf * dphi
        drows[m, 2] = -st * cf * dtheta - ct * sf * dphi
    elif k == 3:
        tt = st / ct
        sec2 = 1.0 / (ct * ct)
        rows[m, 3], rows[m, 4], rows[m, 5] = 1.0, sf * tt, cf * tt
        drows[m, 4] = cf * tt * dphi + sf * sec2 * dtheta
        drows[m, 5] = -sf * tt * dphi + cf * sec2 * dtheta
    elif k == 4:
        rows[m, 4], rows[m, 5] = cf, -sf
        drows[m, 4] = -sf * dphi
        drows[m, 5] = -cf * dphi
    else:
        rows[m, 4], rows[m, 5] = sf / ct, cf / ct
        drows[m, 4] = (cf * dphi * ct + sf * st * dtheta) / (ct * ct)
        drows[m, 5] = (-sf * dphi * ct + cf * st * dtheta) / (ct * ct)


@hot_kernel
def body_accelerations(x, tau, mass, inertia, minv, locked, lock_value, beta, work_a, work_s, acc):
    """Accelerations nu_dot [m/s^2, rad/s^2] in Rb for the generalised force ``tau`` (Rb, about CG).

    ``x`` state (12), ``tau`` float64[6] (force [N], moment [N m]), ``inertia`` 3x3 rigid inertia
    about CG in Rb [kg m^2], ``minv`` 6x6 inverse generalised mass (rigid + added), ``locked``
    float64[6] flags, ``lock_value`` float64[6] constrained rates c_k, ``beta`` [1/s].
    ``work_a`` (6, 6) and ``work_s`` (6, 8) are scratch arrays; the result is written to ``acc``.
    """
    u, v, w = x[U], x[V], x[W]
    p, q, r = x[P], x[Q], x[R]
    wx = inertia[0, 0] * p + inertia[0, 1] * q + inertia[0, 2] * r
    wy = inertia[1, 0] * p + inertia[1, 1] * q + inertia[1, 2] * r
    wz = inertia[2, 0] * p + inertia[2, 1] * q + inertia[2, 2] * r
    f0 = tau[0] - mass * (q * w - r * v)
    f1 = tau[1] - mass * (r * u - p * w)
    f2 = tau[2] - mass * (p * v - q * u)
    f3 = tau[3] - (q * wz - r * wy)
    f4 = tau[4] - (r * wx - p * wz)
    f5 = tau[5] - (p * wy - q * wx)
    for i in range(6):
        acc[i] = (minv[i, 0] * f0 + minv[i, 1] * f1 + minv[i, 2] * f2
                  + minv[i, 3] * f3 + minv[i, 4] * f4 + minv[i, 5] * f5)
    n_locked = 0
    for k in range(6):
        if locked[k] != 0.0:
            n_locked += 1
    if n_locked == 0:
        return
    phi, theta = x[PHI], x[THETA]
    dphi, dtheta, _ = euler_rates(phi, theta, p, q, r)
    # work_a rows: constraint rows a_k; work_s[:, :k] = S = A M^-1 A^T, work_s[:, 6] = rhs
    m = 0
    for k in range(6):
        if locked[k] == 0.0:
            continue
        constraint_row(k, phi, theta, dphi, dtheta, work_a, work_s, m)
        m += 1
    # rows a_k are in work_a, their derivatives in work_s[:, :6]; right-hand sides to work_s[:, 6]
    m = 0
    for k in range(6):
        if locked[k] == 0.0:
            continue
        a_nu = 0.0
        da_nu = 0.0
        a_acc = 0.0
        for i in range(6):
            a_nu += work_a[m, i] * x[U + i]
            da_nu += work_s[m, i] * x[U + i]
            a_acc += work_a[m, i] * acc[i]
        work_s[m, 6] = -da_nu - beta * (a_nu - lock_value[k]) - a_acc
        m += 1
    # S = A M^-1 A^T (symmetric positive definite) overwrites the consumed derivative rows
    for i in range(m):
        for j in range(m):
            s = 0.0
            for a in range(6):
                ma = 0.0
                for b in range(6):
                    ma += minv[a, b] * work_a[j, b]
                s += work_a[i, a] * ma
            work_s[i, j] = s
    # Gaussian elimination with partial pivoting on the m x m system S lambda = rhs
    for c in range(m):
        piv = c
        big = abs(work_s[c, c])
        for i in range(c + 1, m):
            if abs(work_s[i, c]) > big:
                big = abs(work_s[i, c])
                piv = i
        if piv != c:
            for j in range(m):
                tmp = work_s[c, j]
                work_s[c, j] = work_s[piv, j]
                work_s[piv, j] = tmp
            tmp = work_s[c, 6]
            work_s[c, 6] = work_s[piv, 6]
            work_s[piv, 6] = tmp
        d = work_s[c, c]
        for i in range(c + 1, m):
            f = work_s[i, c] / d
            for j in range(c, m):
                work_s[i, j] -= f * work_s[c, j]
            work_s[i, 6] -= f * work_s[c, 6]
    for c in range(m - 1, -1, -1):
        s = work_s[c, 6]
        for j in range(c + 1, m):
            s -= work_s[c, j] * work_s[j, 7]
        work_s[c, 7] = s / work_s[c, c]
    # nu_dot += M^-1 A^T lambda
    for i in range(6):
        s = 0.0
        for j in range(m):
            at_l = 0.0
            for b in range(6):
                at_l += minv[i, b] * work_a[j, b]
            s += at_l * work_s[j, 7]
        acc[i] += s
