"""Validation of the Newton-Euler rigid-body kernel (dvpp.core.rigid_body) with locked DOFs.

References
----------
[LL]       L.D. Landau, E.M. Lifshitz, *Mechanics*, 3rd ed., Pergamon 1976: §35-36 (Euler's
           equations, torque-free top: kinetic energy and angular momentum are conserved), §37
           (free rotation of an asymmetrical top; rotation about the axis of intermediate
           moment of inertia is unstable, about the largest and smallest stable).
[Goldstein] H. Goldstein, C. Poole, J. Safko, *Classical Mechanics*, 3rd ed., 2002: §5.6
           (torque-free motion of a rigid body, Poinsot construction; stability of rotation about
           the principal axes, small perturbations grow as exp(lambda t) about the intermediate
           axis with lambda^2 = omega^2 (I2 - I1)(I3 - I2) / (I1 I3)).
[Fossen]   T.I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, 2011, §3.3
           (rigid-body equations of motion about the CG, M_RB nu_dot + C_RB(nu) nu = tau).
[Udwadia]  F.E. Udwadia, R.E. Kalaba, "A new perspective on constrained motion", Proc. R. Soc.
           A 439 (1992): Gauss's principle; the constrained acceleration differs from the free one
           by M^-1 A^T lambda, and A nu_dot = b holds exactly.
[Baumgarte] J. Baumgarte, "Stabilization of constraints and integrals of motion in dynamical
           systems", Comput. Methods Appl. Mech. Eng. 1 (1972).

The integrator is a plain RK4 loop written here (numba), calling only
``dvpp.core.rigid_body.body_accelerations`` for nu_dot; the attitude is integrated both with
the Tait-Bryan rates of dvpp.core.frames (needed by the constraints) and, independently, with a
unit quaternion (q_dot = q (x) (0, omega) / 2) from which the inertial-frame vectors are formed.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from dvpp.core.frames import euler_rates, rotation_zyx
from dvpp.core.layout import PHI, PSI, THETA, U
from dvpp.core.rigid_body import body_accelerations, constraint_row


@njit(cache=False)
def _quat_matrix(q, out):
    w, x, y, z = q[0], q[1], q[2], q[3]
    out[0, 0] = 1 - 2 * (y * y + z * z)
    out[0, 1] = 2 * (x * y - w * z)
    out[0, 2] = 2 * (x * z + w * y)
    out[1, 0] = 2 * (x * y + w * z)
    out[1, 1] = 1 - 2 * (x * x + z * z)
    out[1, 2] = 2 * (y * z - w * x)
    out[2, 0] = 2 * (x * z - w * y)
    out[2, 1] = 2 * (y * z + w * x)
    out[2, 2] = 1 - 2 * (x * x + y * y)


@njit(cache=False)
def _deriv(y, tau, mass, inertia, minv, locked, lock_value, beta, kin, wa, ws, acc, r, dy):
    """y = (x (12), quaternion (4)); dy its derivative."""
    x = y[:12]
    body_accelerations(x, tau, mass, inertia, minv, locked, lock_value, beta, wa, ws, acc)
    for i in range(6):
        dy[6 + i] = acc[i]
    if kin:
        rotation_zyx(x[3], x[4], x[5], r)
        for i in range(3):
            dy[i] = r[i, 0] * x[6] + r[i, 1] * x[7] + r[i, 2] * x[8]
        d1, d2, d3 = euler_rates(x[3], x[4], x[9], x[10], x[11])
        dy[3], dy[4], dy[5] = d1, d2, d3
    else:
        for i in range(6):
            dy[i] = 0.0
    qw, qx, qy, qz = y[12], y[13], y[14], y[15]
    p, q, rr = x[9], x[10], x[11]
    dy[12] = 0.5 * (-qx * p - qy * q - qz * rr)
    dy[13] = 0.5 * (qw * p + qy * rr - qz * q)
    dy[14] = 0.5 * (qw * q + qz * p - qx * rr)
    dy[15] = 0.5 * (qw * rr + qx * q - qy * p)


@njit(cache=False)
def integrate(y0, tau, mass, inertia, minv, locked, lock_value, beta, kin, dt, n, every):
    """RK4 from y0 for n steps of dt; returns the states every ``every`` steps (and at 0)."""
    m = y0.shape[0]
    out = np.empty((n // every + 1, m))
    y = y0.copy()
    k1, k2, k3, k4, yt = (np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m))
    wa = np.zeros((6, 6))
    ws = np.zeros((6, 8))
    acc = np.zeros(6)
    r = np.zeros((3, 3))
    out[0] = y
    j = 1
    for step in range(n):
        _deriv(y, tau, mass, inertia, minv, locked, lock_value, beta, kin, wa, ws, acc, r, k1)
        for i in range(m):
            yt[i] = y[i] + 0.5 * dt * k1[i]
        _deriv(yt, tau, mass, inertia, minv, locked, lock_value, beta, kin, wa, ws, acc, r, k2)
        for i in range(m):
            yt[i] = y[i] + 0.5 * dt * k2[i]
        _deriv(yt, tau, mass, inertia, minv, locked, lock_value, beta, kin, wa, ws, acc, r, k3)
        for i in range(m):
            yt[i] = y[i] + dt * k3[i]
        _deriv(yt, tau, mass, inertia, minv, locked, lock_value, beta, kin, wa, ws, acc, r, k4)
        for i in range(m):
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if (step + 1) % every == 0:
            out[j] = y
            j += 1
    return out


def quat_matrices(q):
    out = np.empty((q.shape[0], 3, 3))
    for i in range(q.shape[0]):
        qn = q[i] / np.linalg.norm(q[i])
        _quat_matrix(qn, out[i])
    return out


def rotation(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


#: A boat-like body: principal moments 4e3, 1.8e4, 2.0e4 kg m^2 turned by an arbitrary rotation
#: (so the tensor has all three products of inertia).
MASS = 2000.0
Q_PRINCIPAL = rotation([0.3, -0.5, 0.8], 0.7)
I_PRINCIPAL = np.array([4.0e3, 1.8e4, 2.0e4])
INERTIA = Q_PRINCIPAL @ np.diag(I_PRINCIPAL) @ Q_PRINCIPAL.T


def generalised_mass(inertia, mass=MASS, added=None):
    m = np.zeros((6, 6))
    m[:3, :3] = mass * np.eye(3)
    m[3:, 3:] = inertia
    return m if added is None else m + added


def start(nu, phi=0.0, theta=0.0, psi=0.0):
    y = np.zeros(16)
    y[PHI], y[THETA], y[PSI] = phi, theta, psi
    y[U:U + 6] = nu
    # quaternion of Rz(psi) Ry(theta) Rx(phi)
    r = np.empty((3, 3))
    rotation_zyx(phi, theta, psi, r)
    w = math.sqrt(max(1.0 + np.trace(r), 0.0)) / 2.0
    y[12:] = (w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w),
              (r[1, 0] - r[0, 1]) / (4 * w))
    return y


NO_LOCK = np.zeros(6)


# ----------------------------------------------------------------------------- torque-free body

def test_torque_free_body_conserves_energy_and_momenta():
    """Torque-free rigid body with a full inertia tensor and a translating CG ([LL] §36,
    [Goldstein] §5.6, [Fossen] §3.3): kinetic energy 1/2 omega.I omega, |I omega|, the
    inertial angular momentum R I omega and the inertial linear momentum m R v are all constant.
    The body-frame Coriolis terms m omega ^ v and omega ^ I omega are what keeps the inertial
    vectors fixed while their body components turn, so a sign error there breaks the test.

    dt = 2e-3 s with |omega| ~ 1 rad/s over 200 s (about 30 precession periods, 1e5 steps):
    the RK4 global error is bounded by O(T (|omega| dt)^4) ~ 200 * 1.6e-11 ~ 3e-9 relative
    (observed: ~1e-13, rounding); tolerance 1e-8 relative. A sign error in a Coriolis term
    makes the inertial vectors drift by O(1).
    """
    nu0 = np.array([2.0, -1.0, 0.5, 0.4, -0.6, 0.7])
    minv = np.linalg.inv(generalised_mass(INERTIA))
    dt, n = 2e-3, 100_000
    out = integrate(start(nu0), np.zeros(6), MASS, INERTIA, minv, NO_LOCK, np.zeros(6), 5.0,
                    False, dt, n, 100)
    omega = out[:, 9:12]
    vel = out[:, 6:9]
    h_b = omega @ INERTIA.T
    ke = 0.5 * np.einsum("ti,ti->t", omega, h_b)
    assert np.max(np.abs(ke / ke[0] - 1.0)) < 1e-8
    hmag = np.linalg.norm(h_b, axis=1)
    assert np.max(np.abs(hmag / hmag[0] - 1.0)) < 1e-8
    r = quat_matrices(out[:, 12:])
    h_0 = np.einsum("tij,tj->ti", r, h_b)
    p_0 = MASS * np.einsum("tij,tj->ti", r, vel)
    assert np.max(np.linalg.norm(h_0 - h_0[0], axis=1)) < 1e-8 * hmag[0]
    assert np.max(np.linalg.norm(p_0 - p_0[0], axis=1)) < 1e-8 * np.linalg.norm(p_0[0])
    # the motion is not trivial: the body components of omega and v turn by O(1)
    assert np.ptp(omega[:, 0]) > 0.1 and np.ptp(vel[:, 0]) > 0.5


def test_torque_free_with_added_mass_conserves_total_energy():
    """With a constant symmetric added-mass matrix A (here with heave-pitch and roll-yaw
    couplings) the kernel solves (M_rb + A) nu_dot = -C_rb(nu) nu. The rigid Coriolis force
    does no work (v . (m omega ^ v) = 0, omega . (omega ^ I omega) = 0, [Fossen] §3.3, C_rb
    skew-symmetric in the sense nu^T C_rb nu = 0), so the total kinetic energy
    1/2 nu^T (M_rb + A) nu is constant -- as in Kirchhoff's equations with the Munk terms,
    which are workless too ([Fossen] §6.3). Using the rigid inertia alone in minv, or applying
    minv transposed / to the wrong block, breaks this invariant by O(|A| / |M|) ~ 10 %.
    Same integration error budget as above: tolerance 1e-8 relative."""
    added = np.zeros((6, 6))
    added[2, 2], added[4, 4], added[2, 4] = 500.0, 3.0e3, 200.0
    added[3, 3], added[5, 5], added[3, 5] = 1.0e3, 2.5e3, -300.0
    added = added + np.triu(added, 1).T
    m_tot = generalised_mass(INERTIA, added=added)
    nu0 = np.array([2.0, -1.0, 0.5, 0.4, -0.6, 0.7])
    minv = np.linalg.inv(m_tot)
    out = integrate(start(nu0), np.zeros(6), MASS, INERTIA, minv, NO_LOCK, np.zeros(6), 5.0,
                    False, 2e-3, 50_000, 100)
    nu = out[:, 6:12]
    energy = 0.5 * np.einsum("ti,ij,tj->t", nu, m_tot, nu)
    assert np.max(np.abs(energy / energy[0] - 1.0)) < 1e-8
    rigid = 0.5 * np.einsum("ti,ij,tj->t", nu, generalised_mass(INERTIA), nu)
    assert np.ptp(rigid) / rigid[0] > 1e-3  # the rigid part alone is not invariant here


# ----------------------------------------------------------------------------- tennis racket

def _spin(axis_index, eps, t_end, dt=2e-3):
    """Spin at 1 rad/s about principal axis ``axis_index`` of a (1, 2, 3) kg m^2 body turned by
    Q_PRINCIPAL, perturbed by ``eps`` rad/s along both other principal axes."""
    i_p = np.array([1.0, 2.0, 3.0])
    inertia = Q_PRINCIPAL @ np.diag(i_p) @ Q_PRINCIPAL.T
    w_p = np.full(3, eps)
    w_p[axis_index] = 1.0
    nu0 = np.concatenate([np.zeros(3), Q_PRINCIPAL @ w_p])
    minv = np.linalg.inv(generalised_mass(inertia, mass=1.0))
    n = int(round(t_end / dt))
    every = 10
    out = integrate(start(nu0), np.zeros(6), 1.0, inertia, minv, NO_LOCK, np.zeros(6), 5.0,
                    False, dt, n, every)
    w_principal = out[:, 9:12] @ Q_PRINCIPAL  # components on the principal axes
    t = np.arange(out.shape[0]) * dt * every
    perp = np.delete(w_principal, axis_index, axis=1)
    return t, np.linalg.norm(perp, axis=1), i_p


def test_intermediate_axis_instability():
    """Dzhanibekov / tennis-racket effect ([LL] §37, [Goldstein] §5.6): a spin about the
    intermediate principal axis (I2 = 2 between 1 and 3) is unstable, the perturbation growing
    as exp(lambda t), lambda = omega sqrt((I2 - I1)(I3 - I2) / (I1 I3)) = 1/sqrt(3) rad/s,
    until the body flips (perpendicular rate of order omega); spins about the smallest and
    largest axes stay within a few times the initial 1e-8 rad/s perturbation.

    Growth rate fitted on log|delta omega| while 1e-6 < |delta omega| < 1e-3 (after the decaying
    eigen-mode has died out, and with nonlinear corrections O(|delta omega|^2) < 1e-6): the
    linearised theory is then exact to ~1e-4 (observed: 2e-6); tolerance 0.1 %.
    The bounded cases must stay below 10 x 1e-8 (the linear ellipses have axis ratios
    sqrt(I_j (I_j - I_i) / (I_k (I_k - I_i))) <= 2 for these moments)."""
    eps = 1e-8
    t, perp, i_p = _spin(1, eps, 60.0)
    assert perp.max() > 0.5  # flipped: grew by more than 7 orders of magnitude
    lam = math.sqrt((i_p[1] - i_p[0]) * (i_p[2] - i_p[1]) / (i_p[0] * i_p[2]))
    window = (perp > 1e-6) & (perp < 1e-3) & (t < t[np.argmax(perp > 0.1)])
    assert window.sum() > 50
    slope = np.polyfit(t[window], np.log(perp[window]), 1)[0]
    assert slope == pytest.approx(lam, rel=1e-3)
    for axis in (0, 2):
        _, perp_s, _ = _spin(axis, eps, 60.0)
        assert perp_s.max() < 10 * eps * math.sqrt(2)


# ----------------------------------------------------------------------------- locked DOFs

def _heading_velocity(phi, theta, v_b):
    r = np.empty((3, 3))
    rotation_zyx(phi, theta, 0.0, r)
    return r @ v_b


def locked_rates(y):
    """(surge, sway, heave) velocities in the heading-aligned frame and (dphi, dtheta, dpsi),
    computed independently of constraint_row."""
    phi, theta = y[PHI], y[THETA]
    vh = _heading_velocity(phi, theta, y[U:U + 3])
    return np.concatenate([vh, euler_rates(phi, theta, y[U + 3], y[U + 4], y[U + 5])])


#: an arbitrary constant generalised force: every component nonzero [N, N m]; the moments are
#: small enough that the body turns by tenths of a radian in 4 s, far from gimbal lock
TAU = np.array([3.0e3, -2.0e3, 1.5e3, 200.0, -600.0, 500.0])


@pytest.mark.parametrize("locks", [
    ("yaw",), ("surge", "sway", "heave"), ("roll", "pitch"), ("surge", "sway", "roll", "pitch",
                                                                 "yaw"),
    ("sway", "yaw"),
])
@pytest.mark.parametrize("with_added_mass", [False, True])
def test_locked_dofs_stay_locked_under_constant_load(locks, with_added_mass):
    """Locked DOFs are velocity constraints a_k(eta) . nu = c_k enforced through Lagrange
    multipliers (Gauss's principle, [Udwadia]) with Baumgarte drift correction ([Baumgarte]).
    Under an arbitrary constant tau (all six components nonzero, which alone would turn and
    accelerate the body in every DOF) the locked rates stay at their initial values c_k (e.g.
    yaw locked: psi_dot = (q sin phi + r cos phi) / cos theta = 0, psi constant) while the free
    DOFs move. The locked rates are recomputed here from the state without constraint_row.

    dt = 1e-3 s over 4 s: RK4 error of the smooth constrained flow ~1e-12, damped by the
    Baumgarte term (beta = 5 /s); tolerance 1e-8 on rates [m/s, rad/s] and 1e-8 rad on the
    locked angles. A constraint row with a wrong sign or a missing a_dot term drifts by
    O(|tau| t^2 / m) ~ 1e-2 or more."""
    names = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    locked = np.array([1.0 if n in locks else 0.0 for n in names])
    added = None
    if with_added_mass:
        added = np.zeros((6, 6))
        added[2, 2], added[4, 4], added[3, 3] = 500.0, 3.0e3, 1.0e3
        added[2, 4] = added[4, 2] = 200.0
    minv = np.linalg.inv(generalised_mass(INERTIA, added=added))
    phi0, theta0, psi0 = 0.15, -0.05, 0.4
    # initial rates: arbitrary, then projected onto the constraints with values c_k
    nu = np.array([5.0, 0.3, -0.2, 0.05, 0.04, -0.03])
    target = np.array([5.0, 0.0, 0.0, 0.0, 0.0, 0.0])  # constant speed ahead, no other rate
    rows = []
    for k in range(6):
        if locked[k]:
            row, drow = np.zeros((1, 6)), np.zeros((1, 6))
            constraint_row(k, phi0, theta0, 0.0, 0.0, row, drow, 0)
            rows.append(row[0])
    a = np.array(rows)
    c = target[locked == 1.0]
    nu = nu - a.T @ np.linalg.solve(a @ a.T, a @ nu - c)
    lock_value = np.where(locked == 1.0, target, 0.0)
    y0 = start(nu, phi0, theta0, psi0)
    assert np.allclose(locked_rates(y0)[locked == 1.0], c, atol=1e-12)
    out = integrate(y0, TAU, MASS, INERTIA, minv, locked, lock_value, 5.0, True, 1e-3, 4000, 10)
    assert np.max(np.abs(out[:, THETA])) < 1.0  # the constraint rows are regular
    rates = np.array([locked_rates(y) for y in out])
    assert np.max(np.abs(rates[:, locked == 1.0] - c)) < 1e-8
    angles = out[:, PHI:PSI + 1]
    free_angle_moved = False
    for j, name in enumerate(("roll", "pitch", "yaw")):
        if name in locks:
            assert np.max(np.abs(angles[:, j] - angles[0, j])) < 1e-8
        else:
            free_angle_moved |= np.ptp(angles[:, j]) > 0.05
    free_rates = rates[:, locked == 0.0]
    assert free_angle_moved or np.max(np.abs(free_rates - free_rates[0])) > 0.1


finite = st.floats(-1.0, 1.0, allow_nan=False)


@settings(deadline=None, max_examples=60)
@given(st.lists(st.booleans(), min_size=6, max_size=6), st.floats(-0.6, 0.6), st.floats(-0.4, 0.4),
       st.lists(finite, min_size=6, max_size=6), st.lists(finite, min_size=6, max_size=6),
       st.lists(finite, min_size=6, max_size=6))
def test_constrained_acceleration_is_gauss_projection(lock_flags, phi, theta, nu, tau, c):
    """For any state, load and set of locks, the accelerations satisfy ([Udwadia]):
    (i) the differentiated constraints with Baumgarte term, a_k . nu_dot = -a_dot_k . nu
    - beta (a_k . nu - c_k); (ii) nu_dot - nu_dot_free = M^-1 A^T lambda for some lambda
    (the constraint forces are normal to every admissible virtual velocity), i.e.
    M (nu_dot - nu_dot_free) lies in the row space of A. a_k and a_dot_k are built here from
    the heading-frame rotation and euler_rates by finite differences, not by constraint_row.
    Tolerances: linear algebra on O(1) data with condition number <= ~1e3 (1e-9), and the
    central differences for a_dot (h = 1e-6: error ~1e-12 + 1e-10)."""
    locked = np.array([1.0 if f else 0.0 for f in lock_flags])
    nu, tau, c = np.array(nu), 1e3 * np.array(tau), np.array(c)
    m = generalised_mass(INERTIA)
    minv = np.linalg.inv(m)
    x = np.zeros(12)
    x[PHI], x[THETA], x[U:] = phi, theta, nu
    beta = 5.0
    acc = np.zeros(6)
    body_accelerations(x, tau, MASS, INERTIA, minv, locked, c, beta, np.zeros((6, 6)),
                       np.zeros((6, 8)), acc)
    free = np.zeros(6)
    body_accelerations(x, tau, MASS, INERTIA, minv, NO_LOCK, c, beta, np.zeros((6, 6)),
                       np.zeros((6, 8)), free)
    idx = np.nonzero(locked)[0]
    if idx.size == 0:
        assert np.array_equal(acc, free)
        return

    def rows(ph, th):
        """a_k(eta) as the gradient of the locked rate w.r.t. nu (linear in nu)."""
        out = np.zeros((6, 6))
        for j in range(6):
            e = np.zeros(12)
            e[PHI], e[THETA] = ph, th
            e[U + j] = 1.0
            out[:, j] = locked_rates(e)
        return out

    dphi, dtheta, _ = euler_rates(phi, theta, *nu[3:])
    h = 1e-6
    a_all = rows(phi, theta)
    da_all = (rows(phi + h * dphi, theta + h * dtheta)
              - rows(phi - h * dphi, theta - h * dtheta)) / (2 * h)
    a, da = a_all[idx], da_all[idx]
    rhs = -da @ nu - beta * (a @ nu - c[idx])
    assert np.allclose(a @ acc, rhs, rtol=0, atol=1e-8 * (1 + np.abs(rhs).max()))
    g = m @ (acc - free)
    lam, *_ = np.linalg.lstsq(a.T, g, rcond=None)
    assert np.allclose(a.T @ lam, g, rtol=0, atol=1e-9 * (1 + np.abs(g).max()))
