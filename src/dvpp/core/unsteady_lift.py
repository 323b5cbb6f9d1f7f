"""Circulation lag of a lifting surface (Theodorsen / Wagner, thesis §II.4.3 eq. 59), numba.

Theory
------
A 2-D foil whose quasi-steady angle of attack alpha_qs(t) [rad] changes (the angle seen at its
three-quarter chord point, which already contains heave velocity and pitch rate through the local
flow) does not develop its circulatory lift at once: the wake shed behind it induces a downwash
that decays as the starting vortices are left behind. For a step in alpha the circulatory lift
grows as Wagner's function phi(s) (Wagner 1925), s = 2 U t / c the distance travelled in
semichords; for harmonic motion alpha ~ exp(i omega t) it is scaled by Theodorsen's function
C(k) = F + i G (Theodorsen 1935, NACA Report 496), k = omega c / (2 U) the reduced frequency,

    C(k) = H1^(2)(k) / (H1^(2)(k) + i H0^(2)(k))       (Hankel functions of the second kind).

R. T. Jones's indicial approximation (R. T. Jones, *Operational treatment of the nonuniform-lift
theory in airplane dynamics*, NACA Report 667, 1938; also Bisplinghoff, Ashley & Halfman,
*Aeroelasticity*, 1955, eq. 5-323; Leishman, *Principles of Helicopter Aerodynamics*, 2006,
§8.14.1) is

    phi(s) = 1 - A1 exp(-b1 s) - A2 exp(-b2 s),   A1 = 0.165, b1 = 0.0455, A2 = 0.335, b2 = 0.300,

whose Laplace transform gives C(k) ~ 1 - A1 ik/(ik + b1) - A2 ik/(ik + b2). As a state-space
system (two lag states per lifting surface, both in [rad], both equal to alpha_qs in a steady
state, so that an equilibrium is initialised with x_i = alpha_qs):

    dx_i/dt = (2 U / c) b_i (alpha_qs - x_i),                     i = 1, 2
    alpha_eff = (1 - A1 - A2) alpha_qs + A1 x1 + A2 x2

The step response of alpha_eff is exactly Jones's phi(s); its transfer function is Jones's C(k).
alpha_eff replaces alpha_qs in the circulatory lift (C_L = a0 alpha_eff, or the lifting-line
circulation scaled by alpha_eff / alpha_qs); the non-circulatory (added-mass) part of eq. 59 is
not lagged. Any quantity linear in the quasi-steady angle (the quasi-steady circulation, or the
lift coefficient) can be the input instead of the angle: the system is linear.

Simplifications (docs/models.md §"Unsteady foil lift"): 2-D thin-aerofoil theory per surface
(no finite-span wake, no free-surface wake image); the time scale 2U/c uses the instantaneous
speed (a slowly varying U, as in Leishman's treatment); small amplitudes (linear); no dynamic
stall.
"""

import math

from numba import njit

from .jit import hot_kernel

#: R. T. Jones (1938) coefficients of Wagner's function (amplitudes [-], rates [1/semichord]).
JONES_A1 = 0.165
JONES_B1 = 0.0455
JONES_A2 = 0.335
JONES_B2 = 0.300
#: number of lag states per lifting surface
N_LAG_STATES = 2


@hot_kernel(inline=True)
def lag_rate(speed, chord):
    """The lag's time scale 2 U / c [1/s] of a surface of ``chord`` [m] at ``speed`` [m/s]."""
    return 2.0 * abs(speed) / chord


@hot_kernel(inline=True)
def lag_derivative(x1, x2, alpha_qs, speed, chord):
    """(dx1/dt, dx2/dt) [rad/s] of the two lag states [rad] driven by ``alpha_qs`` [rad]."""
    w = lag_rate(speed, chord)
    return w * JONES_B1 * (alpha_qs - x1), w * JONES_B2 * (alpha_qs - x2)


@hot_kernel(inline=True)
def lag_deficit(x1, x2, alpha_qs):
    """alpha_eff - alpha_qs [rad]: the lag's correction, added to every strip's angle of the
    surface (well defined when alpha_qs ~ 0, unlike a ratio alpha_eff / alpha_qs)."""
    return JONES_A1 * (x1 - alpha_qs) + JONES_A2 * (x2 - alpha_qs)


@hot_kernel(inline=True)
def lag_output(x1, x2, alpha_qs):
    """Effective (lagged) angle alpha_eff [rad] from the lag states and ``alpha_qs`` [rad]."""
    return (1.0 - JONES_A1 - JONES_A2) * alpha_qs + JONES_A1 * x1 + JONES_A2 * x2


@njit(cache=True, error_model="numpy")
def wagner_jones(s):
    """Jones's approximation of Wagner's function phi(s) [-], s [semichords] >= 0."""
    return 1.0 - JONES_A1 * math.exp(-JONES_B1 * s) - JONES_A2 * math.exp(-JONES_B2 * s)


@njit(cache=True, error_model="numpy")
def theodorsen_jones(k):
    """(F, G): real and imaginary parts of Jones's C(k) at reduced frequency ``k`` [-] >= 0."""
    f = 1.0
    g = 0.0
    for a, b in ((JONES_A1, JONES_B1), (JONES_A2, JONES_B2)):
        # a ik / (ik + b) = a k (k + i b) / (k^2 + b^2)
        den = k * k + b * b
        f -= a * k * k / den
        g -= a * k * b / den
    return f, g
