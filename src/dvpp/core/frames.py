"""Frames, attitude and effective angles (thesis §I.3.5 and §II.4.2, eq. 53-57).

Frames (see docs/conventions.md):

* R0 — earth-fixed: x0 North, y0 West, z0 up, z0 = 0 the calm free surface.
* Rb — body-fixed: origin at the centre of gravity, xb forward, yb to port, zb up.
* Re — element axes (x_e along the chord, pointing aft, z_e the section normal).
* Rf — local flow axes, x_f along the local relative fluid velocity.

The attitude of Rb in R0 is given by intrinsic z-y-x Tait-Bryan angles (psi heading, theta trim,
phi heel): ``R_0b = Rz(psi) Ry(theta) Rx(phi)`` maps body components to earth components
(``v_0 = R_0b @ v_b``). With z up, theta > 0 is bow down and phi > 0 is starboard side down.

All angles in [rad]. Functions write into caller-provided arrays so that they allocate nothing;
the eq. 53-57 functions, called from the appendage kernel, are hot kernels (dvpp.core.jit).
"""

import math

import numpy as np
from numba import njit

from .jit import hot_kernel
from .layout import X0, Y0


@njit(cache=True, error_model="numpy", inline="always")
def rotation_zyx(phi, theta, psi, r_0b):
    """Fill ``r_0b`` (3x3) with Rz(psi) Ry(theta) Rx(phi), the body-to-earth rotation (eq. 57)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    r_0b[0, 0] = ct * cp
    r_0b[0, 1] = sf * st * cp - cf * sp
    r_0b[0, 2] = cf * st * cp + sf * sp
    r_0b[1, 0] = ct * sp
    r_0b[1, 1] = sf * st * sp + cf * cp
    r_0b[1, 2] = cf * st * sp - sf * cp
    r_0b[2, 0] = -st
    r_0b[2, 1] = sf * ct
    r_0b[2, 2] = cf * ct


@hot_kernel
def angles_from_rotation(r):
    """Tait-Bryan (phi, theta, psi) [rad] of a rotation matrix built as Rz(psi) Ry(theta) Rx(phi).

    theta is in [-pi/2, pi/2]; at gimbal lock (|theta| = pi/2) phi is set to 0 and psi carries
    the whole rotation about the vertical.
    """
    s = -r[2, 0]
    if s > 1.0:
        s = 1.0
    elif s < -1.0:
        s = -1.0
    theta = math.asin(s)
    if abs(s) > 1.0 - 1e-12:
        phi = 0.0
        psi = math.atan2(-r[0, 1], r[1, 1])
    else:
        phi = math.atan2(r[2, 1], r[2, 2])
        psi = math.atan2(r[1, 0], r[0, 0])
    return phi, theta, psi


@njit(cache=True, error_model="numpy", inline="always")
def euler_rates(phi, theta, p, q, r):
    """Tait-Bryan angle rates (dphi, dtheta, dpsi) [rad/s] from body rates (p, q, r) [rad/s].

    Singular at |theta| = pi/2 (gimbal lock), far outside any sailing attitude.
    """
    cf, sf = math.cos(phi), math.sin(phi)
    ct = math.cos(theta)
    tt = math.tan(theta)
    dphi = p + (q * sf + r * cf) * tt
    dtheta = q * cf - r * sf
    dpsi = (q * sf + r * cf) / ct
    return dphi, dtheta, dpsi


@njit(cache=True, error_model="numpy")
def body_rates(phi, theta, dphi, dtheta, dpsi):
    """Body rates (p, q, r) [rad/s] from Tait-Bryan angle rates; inverse of :func:`euler_rates`."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    p = dphi - dpsi * st
    q = dtheta * cf + dpsi * sf * ct
    r = -dtheta * sf + dpsi * cf * ct
    return p, q, r


@hot_kernel
def axis_angle_rotation(ux, uy, uz, alpha, r):
    """Fill ``r`` with the rotation of angle ``alpha`` [rad] about the unit axis u (eq. 56)."""
    c = math.cos(alpha)
    s = math.sin(alpha)
    t = 1.0 - c
    r[0, 0] = ux * ux * t + c
    r[0, 1] = ux * uy * t - uz * s
    r[0, 2] = ux * uz * t + uy * s
    r[1, 0] = ux * uy * t + uz * s
    r[1, 1] = uy * uy * t + c
    r[1, 2] = uy * uz * t - ux * s
    r[2, 0] = ux * uz * t - uy * s
    r[2, 1] = uy * uz * t + ux * s
    r[2, 2] = uz * uz * t + c


@hot_kernel
def effective_angles(vx, vy, vz, work):
    """Effective angles of attack of the flow on an element (thesis §II.4.2, eq. 53-57).

    ``(vx, vy, vz)`` is the local fluid velocity relative to the element in its axes Re [m/s].
    The rotation taking x_e onto the flow direction is built from its axis u = x_e ^ V/|V|
    (eq. 54) and angle alpha = arccos(x_e . V / kappa) (eq. 55), written as a matrix (eq. 56)
    and identified with the Tait-Bryan matrix (eq. 57).

    Returns ``(kappa, psi, theta, phi)``: kappa = |V| [m/s] (eq. 53) and the Tait-Bryan angles
    [rad] of the flow in Re. With x_e along the chord (aft) and z_e the section normal, the angle
    of attack is -theta and the sideslip is psi. ``work`` is a 3x3 scratch array.
    """
    kappa = math.sqrt(vx * vx + vy * vy + vz * vz)
    if kappa == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    # u = x_e ^ V/kappa with x_e = (1, 0, 0)
    ux = 0.0
    uy = -vz / kappa
    uz = vy / kappa
    norm_u = math.sqrt(uy * uy + uz * uz)
    if norm_u < 1e-15:
        if vx > 0.0:
            return kappa, 0.0, 0.0, 0.0
        # flow exactly opposite to x_e: any axis normal to x_e; take z_e (a yaw of pi)
        return kappa, math.pi, 0.0, 0.0
    # eq. 55, alpha = arccos(x_e . V / kappa), written as atan2 to keep its relative accuracy
    # at small angles (arccos loses it near 0 and pi)
    alpha = math.atan2(math.sqrt(vy * vy + vz * vz), vx)
    axis_angle_rotation(ux / norm_u, uy / norm_u, uz / norm_u, alpha, work)
    phi, theta, psi = angles_from_rotation(work)
    return kappa, psi, theta, phi


@njit(cache=True, error_model="numpy", inline="always")
def earth_xy(x, r_0b, rx, ry, rz):
    """(x0, y0) [m, R0]: the earth horizontal position of the body point r = (rx, ry, rz)
    [m, Rb from the CG], for the state ``x`` (CG position in x[X0], x[Y0]) and R_0b."""
    return (x[X0] + r_0b[0, 0] * rx + r_0b[0, 1] * ry + r_0b[0, 2] * rz,
            x[Y0] + r_0b[1, 0] * rx + r_0b[1, 1] * ry + r_0b[1, 2] * rz)


@njit(cache=True, error_model="numpy", inline="always")
def cross(ax, ay, az, bx, by, bz):
    """Cross product a ^ b of two vectors given by components."""
    return ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx


def rotation_matrix(phi, theta, psi):
    """Convenience (allocating) wrapper of :func:`rotation_zyx` for the user layer and tests."""
    r = np.empty((3, 3))
    rotation_zyx(phi, theta, psi, r)
    return r
