"""Properties of dvpp.core.frames: attitude matrices, angle rates and the eq. 53-57 angles.

References
----------
[Thesis] the dvpp source thesis, §I.3.5 (Tait-Bryan z-y-x attitude, eq. 57) and §II.4.2
         (effective angles of the flow on an element, eq. 53-57).
[Fossen] T.I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley 2011,
         §2.2.1 (zyx Euler angles, R = Rz Ry Rx, T(Theta) angle-rate transformation, eq. 2.18-2.29).

Every function is checked against an independent construction written here with numpy
(products of elementary rotations, Rodrigues' formula), never against itself.
"""

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from dvpp.core.frames import (angles_from_rotation, axis_angle_rotation, body_rates,
                              effective_angles, euler_rates, rotation_zyx)

PI = math.pi
angle = st.floats(-PI, PI, allow_nan=False)
theta_ok = st.floats(-PI / 2 + 1e-4, PI / 2 - 1e-4, allow_nan=False)  # away from gimbal lock
rate = st.floats(-5.0, 5.0, allow_nan=False)
comp = st.floats(-30.0, 30.0, allow_nan=False)


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot(phi, theta, psi):
    r = np.empty((3, 3))
    rotation_zyx(phi, theta, psi, r)
    return r


def rodrigues(axis, alpha):
    """Independent Rodrigues formula R = I + sin(a) K + (1 - cos(a)) K^2."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(alpha) * k + (1.0 - math.cos(alpha)) * (k @ k)


def wrap(a):
    return (a + PI) % (2.0 * PI) - PI


def acos_tol(sin_alpha):
    """Absolute error [rad] of alpha = arccos(c) with c = V_x/|V| rounded to ~2 ulp: the
    derivative of arccos is -1/sin(alpha), so d(alpha) ~ 4.4e-16 / sin(alpha), saturating at
    sqrt(2 * 4.4e-16) ~ 3e-8 near alpha = 0 or pi (see test_small_angle_relative_accuracy)."""
    return min(3e-8, 1e-15 / max(abs(sin_alpha), 1e-300))


# the first call of a numba function compiles or loads its cache: no per-example deadline
SETTINGS = settings(deadline=None, max_examples=200)


# ----------------------------------------------------------------------------- rotation_zyx

@SETTINGS
@given(angle, angle, angle)
def test_rotation_zyx_is_proper_orthonormal_and_equals_rz_ry_rx(phi, theta, psi):
    """R^T R = 1, det R = +1 (a rotation, not a reflection) and R = Rz(psi) Ry(theta) Rx(phi)
    ([Fossen] eq. 2.18). Rounding of a 3x3 product of unit-norm factors: 1e-14."""
    r = rot(phi, theta, psi)
    assert np.allclose(r.T @ r, np.eye(3), rtol=0, atol=1e-14)
    assert abs(np.linalg.det(r) - 1.0) < 1e-14
    assert np.allclose(r, rz(psi) @ ry(theta) @ rx(phi), rtol=0, atol=1e-14)


# ----------------------------------------------------------------------------- angles_from_rotation

@SETTINGS
@given(angle, theta_ok, angle)
def test_angles_round_trip_away_from_gimbal_lock(phi, theta, psi):
    """angles_from_rotation inverts rotation_zyx for |theta| < pi/2 - 1e-4. phi and psi come
    from atan2 of entries of size cos(theta) >= 1e-4, so their rounding error is at most
    ~1e-16 / 1e-4 = 1e-12 rad: tolerance 1e-10 (angles compared modulo 2 pi)."""
    p2, t2, s2 = angles_from_rotation(rot(phi, theta, psi))
    assert abs(t2 - theta) < 1e-10
    assert abs(wrap(p2 - phi)) < 1e-10
    assert abs(wrap(s2 - psi)) < 1e-10


@SETTINGS
@given(angle, st.floats(1e-6, 1e-4), st.sampled_from([-1.0, 1.0]), angle)
def test_angles_near_gimbal_lock_rebuild_the_matrix(phi, delta, sign, psi):
    """Near gimbal lock (|theta| = pi/2 - delta, delta down to 1e-6) phi and psi are no longer
    separately determined, so compare the rebuilt matrix. Outside the gimbal branch
    (1 - |sin theta| > 1e-12) the recovery is exact to ~1e-16/delta <= 1e-10; inside it phi is
    set to 0 and the entries proportional to cos(theta) = delta are off by at most 2 delta:
    tolerance 1e-9 + 3 delta."""
    theta = sign * (PI / 2 - delta)
    r = rot(phi, theta, psi)
    p2, t2, s2 = angles_from_rotation(r)
    assert abs(t2) <= PI / 2
    assert np.allclose(rot(p2, t2, s2), r, rtol=0, atol=1e-9 + 3.0 * delta)


def test_angles_at_exact_gimbal_lock():
    """At theta = +-pi/2 exactly, phi = 0 and psi carries the whole rotation about the vertical
    (documented convention); the rebuilt matrix matches to rounding."""
    for sign in (-1.0, 1.0):
        r = rot(0.3, sign * PI / 2, -1.1)
        p2, t2, s2 = angles_from_rotation(r)
        assert p2 == 0.0
        assert abs(abs(t2) - PI / 2) < 1e-7
        assert np.allclose(rot(p2, t2, s2), r, rtol=0, atol=1e-12)


# ----------------------------------------------------------------------------- angle rates

@SETTINGS
@given(angle, theta_ok, rate, rate, rate)
def test_euler_rates_and_body_rates_are_inverse(phi, theta, p, q, r):
    """body_rates(euler_rates(omega)) = omega and vice versa. The transformation T(theta)
    has entries up to 1/cos(theta) <= 1e4 ([Fossen] eq. 2.29), so round-off in the round trip
    is ~1e4 * 1e-16 * |omega| (|omega| <= 5): tolerance 1e-10."""
    d = euler_rates(phi, theta, p, q, r)
    back = body_rates(phi, theta, *d)
    assert np.allclose(back, (p, q, r), rtol=0, atol=1e-10)
    b = body_rates(phi, theta, p, q, r)  # here (p, q, r) read as angle rates
    assert np.allclose(euler_rates(phi, theta, *b), (p, q, r), rtol=0, atol=1e-10)


@SETTINGS
@given(angle, theta_ok, angle, rate, rate, rate)
def test_euler_rates_match_the_derivative_of_the_rotation(phi, theta, psi, p, q, r):
    """Kinematics ([Fossen] §2.2.1): dR/dt = R [omega]_x with omega = (p, q, r) the body rates,
    when the angles move at the rates given by euler_rates. Central difference of
    rotation_zyx with step h = 1e-7 where cos(theta) > 0.05 (angle rates <= 10 / 0.05 = 200
    rad/s): truncation h^2 |rate|^3 / 6 <= 1.3e-8, rounding 1e-16 / h = 1e-9, so tolerance 1e-6.
    A wrong sign or a swapped row of T(theta) gives errors of order |omega| ~ 1."""
    assume(math.cos(theta) > 0.05)
    dphi, dth, dpsi = euler_rates(phi, theta, p, q, r)
    h = 1e-7
    rp = rot(phi + h * dphi, theta + h * dth, psi + h * dpsi)
    rm = rot(phi - h * dphi, theta - h * dth, psi - h * dpsi)
    w = rot(phi, theta, psi).T @ ((rp - rm) / (2 * h))  # = [omega]_x
    assert np.allclose(w, -w.T, rtol=0, atol=1e-6)
    got = np.array([w[2, 1], w[0, 2], w[1, 0]])
    assert np.allclose(got, (p, q, r), rtol=0, atol=1e-6)


# ----------------------------------------------------------------------------- axis-angle

@SETTINGS
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1), st.floats(-2 * PI, 2 * PI))
def test_axis_angle_rotation_is_orthonormal_and_rodrigues(ux, uy, uz, alpha):
    """eq. 56 is a proper rotation that leaves the axis fixed and equals Rodrigues' formula
    (rounding tolerance 1e-14)."""
    n = math.sqrt(ux * ux + uy * uy + uz * uz)
    assume(n > 1e-3)
    u = np.array([ux, uy, uz]) / n
    r = np.empty((3, 3))
    axis_angle_rotation(u[0], u[1], u[2], alpha, r)
    assert np.allclose(r.T @ r, np.eye(3), rtol=0, atol=1e-14)
    assert abs(np.linalg.det(r) - 1.0) < 1e-14
    assert np.allclose(r @ u, u, rtol=0, atol=1e-14)
    assert np.allclose(r, rodrigues(u, alpha), rtol=0, atol=1e-14)


# ----------------------------------------------------------------------------- eq. 53-57

@SETTINGS
@given(comp, comp, comp)
def test_effective_angles_eq53_57(vx, vy, vz):
    """[Thesis] eq. 53-57: kappa = |V| (eq. 53); the Tait-Bryan matrix of the returned
    (psi, theta, phi) (eq. 57) maps x_e onto V/|V| and equals the axis-angle matrix of eq. 56
    with axis x_e ^ V/|V| normalised (eq. 54) and angle arccos(V_x/|V|) (eq. 55).
    Tolerance: rounding 1e-12, plus the conditioning of arccos (eq. 55, see acos_tol: up to
    3e-8 rad for flows nearly along +-x_e) and of arcsin (theta = asin(-r_20) in
    angles_from_rotation, same form near +-pi/2), plus 3 |cos theta| within ~1.4e-6 rad of gimbal
    lock (V along +-z_e: angles_from_rotation sets phi = 0 and the cos(theta) entries are off
    by <= 2 cos(theta), see the round-trip test)."""
    kappa_v = math.sqrt(vx * vx + vy * vy + vz * vz)
    assume(kappa_v > 1e-6)
    work = np.empty((3, 3))
    kappa, psi, theta, phi = effective_angles(vx, vy, vz, work)
    assert math.isclose(kappa, kappa_v, rel_tol=1e-15, abs_tol=0.0)
    vhat = np.array([vx, vy, vz]) / kappa_v
    r = rot(phi, theta, psi)
    u = np.cross([1.0, 0.0, 0.0], vhat)
    sin_alpha = float(np.linalg.norm(u))
    cos_theta = math.hypot(vhat[0], vhat[1])  # |cos theta| of the exact flow direction
    tol = 1e-12 + 2.0 * acos_tol(sin_alpha) + 2.0 * acos_tol(cos_theta)
    if cos_theta < 2e-6:
        tol += 3.0 * cos_theta
    assert np.allclose(r[:, 0], vhat, rtol=0, atol=tol)
    if sin_alpha > 1e-9:
        alpha = math.atan2(sin_alpha, vhat[0])  # well conditioned everywhere
        assert np.allclose(r, rodrigues(u / sin_alpha, alpha), rtol=0, atol=tol)


@SETTINGS
@given(st.floats(1e-3, 30.0), st.floats(-30.0, 30.0))
def test_effective_angles_flow_in_xz_plane(vx, vz):
    """A flow in the (x_e, z_e) plane meeting the section from ahead (V_x > 0, |AoA| < 90 deg)
    has zero sideslip and angle of attack -theta = atan2(V_z, V_x) ([Thesis] §II.4.2: the
    angle of attack is -theta, the sideslip psi). The rotation is about y_e only, so phi = 0 too.
    Tolerance: rounding 1e-12 rad plus the conditioning of arccos (eq. 55) near 0 and of
    arcsin (theta in angles_from_rotation) near +-pi/2, see acos_tol."""
    kappa, psi, theta, phi = effective_angles(vx, 0.0, vz, np.empty((3, 3)))
    assert abs(psi) < 1e-12
    assert abs(phi) < 1e-12
    aoa = math.atan2(vz, vx)
    # arccos in eq. 55, then arcsin in angles_from_rotation (same conditioning near +-pi/2)
    assert abs(-theta - aoa) < 1e-12 + acos_tol(math.sin(aoa)) + acos_tol(math.cos(aoa))


@SETTINGS
@given(st.floats(1e-3, 30.0), st.floats(-30.0, 30.0))
def test_effective_angles_flow_in_xy_plane(vx, vy):
    """A flow in the (x_e, y_e) plane is a pure sideslip: theta = phi = 0 and
    psi = atan2(V_y, V_x) (rotation about z_e only). Tolerance: rounding 1e-12 rad plus the
    arccos conditioning (acos_tol)."""
    kappa, psi, theta, phi = effective_angles(vx, vy, 0.0, np.empty((3, 3)))
    assert abs(theta) < 1e-12
    assert abs(phi) < 1e-12
    beta = math.atan2(vy, vx)
    assert abs(psi - beta) < 1e-12 + acos_tol(math.sin(beta))


def test_small_angle_relative_accuracy():
    """A 1e-7 rad angle of attack comes back with a relative error of rounding size (1e-9
    allowed): eq. 55 is evaluated as atan2(|V_yz|, V_x), not arccos, which would be ~10 % off."""
    aoa = 1e-7
    _, psi, theta, phi = effective_angles(math.cos(aoa), 0.0, math.sin(aoa), np.empty((3, 3)))
    assert abs(-theta - aoa) < 1e-9 * aoa


def test_effective_angles_degenerate_flows():
    """Zero flow gives zeros; flow along +x_e gives zero angles; flow along -x_e is a yaw of pi
    (documented choice of the rotation axis)."""
    w = np.empty((3, 3))
    assert effective_angles(0.0, 0.0, 0.0, w) == (0.0, 0.0, 0.0, 0.0)
    assert effective_angles(2.0, 0.0, 0.0, w) == (2.0, 0.0, 0.0, 0.0)
    k, psi, theta, phi = effective_angles(-2.0, 0.0, 0.0, w)
    assert k == 2.0
    assert np.allclose(rot(phi, theta, psi)[:, 0], (-1.0, 0.0, 0.0), atol=1e-15)
