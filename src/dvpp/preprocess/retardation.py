"""Cummins' equation: retardation functions from the BEM damping and their state-space fit.

Cummins (1962), Ogilvie (1964): a linear body's radiation force in the time domain is

    F_rad,i(t) = -A_inf,ij nu_dot_j(t) - int_0^t K_ij(t - tau) nu_j(tau) dtau,
    K_ij(t) = 2/pi int_0^inf B_ij(omega) cos(omega t) domega,
    A_ij(omega) = A_inf,ij - 1/omega int_0^inf K_ij(t) sin(omega t) dt        (Ogilvie's relation)

with A(omega), B(omega), A_inf from dvpp.preprocess.bem. A_inf joins the generalised mass; the
convolution, a memory of the past velocities, is replaced by a linear system per DOF pair
(i, j), the *state-space fit*:

    dz/dt = A_r z + B_r nu_j,   mu_ij = C_r z      (mu_ij ~ int K_ij(t - tau) nu_j dtau)

Fit (:func:`era_fit`): Kung's SVD realisation (the eigensystem realisation algorithm; Kung
1978; applied to radiation kernels by Kristiansen, Hjulstad & Egeland, Modeling, Identification
and Control 26 (2005), and compared with the frequency-domain fits by Taghipour, Perez & Moan,
Marine Structures 21 (2008)): K sampled every dt is the impulse response (Markov parameters
C Ad^k B) of a discrete system; the Hankel matrix of the samples is factored by SVD and
truncated to ``order`` states; Ad, B, C follow from the shift structure and A_r = log(Ad) / dt.
The truncation is where the fit is made: the dropped singular values bound the error in K.
Unstable discrete poles (|lambda| >= 1, possible when K is truncated too early) are reflected
inside the unit circle.

Numerical choices (docs/models.md, "Radiation"): K is integrated exactly for a piecewise linear
B(omega) through the BEM points and B(0) = 0, truncated at the grid's last frequency (its
relative tail B(omega_max) / max B is reported) or continued by an algebraic tail
B(omega_max) (omega_max / omega)^p; dt = pi / (2 omega_max) (twice the Nyquist rate of the
grid); t_max where K has decayed.

The constant-coefficient option (:func:`constant_coefficients`) returns A(omega_e), B(omega_e)
interpolated at one encounter frequency, for a harmonic response in regular waves.
Limits: zero-speed BEM (no forward-speed correction of K), linear, one body.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import quad
from scipy.linalg import logm

from dvpp.preprocess.bem import DOFS


def _tail_integral(w_max, power, t):
    """int_{w_max}^inf (w_max / w)^power cos(w t) dw [rad/s] (QUADPACK's Fourier integral)."""
    if t == 0.0:
        return w_max / (power - 1.0)
    return quad(lambda w: (w_max / w) ** power, w_max, np.inf, weight="cos", wvar=t)[0]


def retardation_function(omega, b, t, tail_power=None):
    """K(t) [N/m, N, N m per unit velocity per s] = 2/pi int B cos(omega t) domega, exact for a
    piecewise linear B through (0, 0) and the points (``omega`` [rad/s], ``b``).

    Beyond the grid, B is zero (``tail_power`` None: truncation) or
    B(omega_max) (omega_max / omega)^tail_power (an algebraic tail, ``tail_power`` > 1; e.g. 2
    for a kernel of relative degree 1 whose B decays as 1/omega^2).
    """
    w = np.concatenate([[0.0], np.asarray(omega, float)])
    bb = np.concatenate([[0.0], np.asarray(b, float)])
    t = np.atleast_1d(np.asarray(t, float))
    out = np.empty_like(t)
    slope = np.diff(bb) / np.diff(w)
    for n, tn in enumerate(t):
        if tn == 0.0:
            out[n] = np.sum(0.5 * (bb[1:] + bb[:-1]) * np.diff(w))
        else:
            # antiderivative of (b0 + s (w - w0)) cos(w t): b sin(wt)/t + s cos(wt)/t^2
            prim_hi = bb[1:] * np.sin(w[1:] * tn) / tn + slope * np.cos(w[1:] * tn) / tn ** 2
            prim_lo = bb[:-1] * np.sin(w[:-1] * tn) / tn + slope * np.cos(w[:-1] * tn) / tn ** 2
            out[n] = np.sum(prim_hi - prim_lo)
        if tail_power is not None:
            out[n] += bb[-1] * _tail_integral(w[-1], float(tail_power), tn)
    return 2.0 / math.pi * out


def era_fit(k_samples, dt, order):
    """(A_r, B_r, C_r): a continuous state-space realisation of order ``order`` whose impulse
    response C_r exp(A_r t) B_r matches ``k_samples`` (K at t = 0, dt, 2 dt, ...)."""
    k = np.asarray(k_samples, float)
    m = (len(k) - 1) // 2
    hankel = np.array([[k[i + j] for j in range(m)] for i in range(m + 1)])
    u, s, vt = np.linalg.svd(hankel[:m], full_matrices=False)
    u, s, vt = u[:, :order], s[:order], vt[:order]
    sq = np.sqrt(s)
    obs = u * sq  # observability (m x n)
    ctrl = sq[:, None] * vt  # controllability (n x m)
    # shifted Hankel: H1 = O Ad C  =>  Ad = O^+ H1 C^+
    ad = np.diag(1.0 / sq) @ u.T @ hankel[1:m + 1] @ vt.T @ np.diag(1.0 / sq)
    lam, vec = np.linalg.eig(ad)
    if np.any(abs(lam) >= 1.0):  # reflect unstable poles into the unit circle
        lam = np.where(abs(lam) >= 1.0, 0.999 * lam / abs(lam) ** 2, lam)
        ad = np.real(vec @ np.diag(lam) @ np.linalg.inv(vec))
    a_r = np.real(logm(ad)) / dt
    return a_r, ctrl[:, 0].copy(), obs[0].copy()


def impulse_response(a_r, b_r, c_r, t):
    """C exp(A t) B at the times ``t`` [s] (the fitted K)."""
    lam, vec = np.linalg.eig(a_r)
    left = c_r @ vec
    right = np.linalg.solve(vec, b_r)
    return np.real(np.exp(np.outer(np.atleast_1d(t), lam)) @ (left * right))


def fitted_transfer(a_r, b_r, c_r, omega):
    """K(i omega) = C (i omega I - A)^-1 B of the fit: B(omega) + i omega (A(omega) - A_inf)."""
    eye = np.eye(a_r.shape[0])
    return np.array([c_r @ np.linalg.solve(1j * w * eye - a_r, b_r) for w in np.atleast_1d(omega)])


def added_mass_from_k(k_t, t, omega, a_inf):
    """Ogilvie: A(omega) = A_inf - 1/omega int K(t) sin(omega t) dt (trapezoid on ``t``)."""
    omega = np.atleast_1d(np.asarray(omega, float))
    return np.array([a_inf - np.trapezoid(k_t * np.sin(w * t), t) / w for w in omega])


@dataclass
class RetardationFit:
    """State-space fits of the retardation functions of selected DOF pairs (i, j).

    ``pairs[n] = (i, j)`` (indices in DOFS: force i from velocity j) with ``a[n]``, ``b[n]``,
    ``c[n]``; ``a_inf`` (6x6) joins the generalised mass; ``t``, ``k_direct[n]``, ``k_fit[n]`` the
    sampled kernels for checks; ``tail[n]`` = |B(omega_max)| / max |B| of the pair.
    """

    pairs: list
    a: list
    b: list
    c: list
    a_inf: np.ndarray
    t: np.ndarray
    k_direct: list = field(default_factory=list)
    k_fit: list = field(default_factory=list)
    tail: list = field(default_factory=list)

    @property
    def n_states(self):
        return int(sum(a.shape[0] for a in self.a))

    def packed(self, first_state=0, first_row=0, hull_row=0):
        """Arrays for dvpp.core.radiation: (rad_pair (n_pairs, layout.N_RAD_PAIR), a
        (n_states, max order), b (n_states,), c (n_states,)); the pairs' memory states are
        numbered from ``first_state``, their rows in a, b, c from ``first_row``, and they
        belong to radiating hull ``hull_row``."""
        from dvpp.core import layout as L

        n_max = max(a.shape[0] for a in self.a)
        pairs = np.zeros((len(self.pairs), L.N_RAD_PAIR))
        a_rows = np.zeros((self.n_states, n_max))
        b_all = np.zeros(self.n_states)
        c_all = np.zeros(self.n_states)
        start = 0
        for n, ((i, j), a, b, c) in enumerate(zip(self.pairs, self.a, self.b, self.c)):
            order = a.shape[0]
            pairs[n, [L.RP_HULL, L.RP_I, L.RP_J, L.RP_STATE, L.RP_ROW, L.RP_ORDER]] = (
                hull_row, i, j, first_state + start, first_row + start, order)
            a_rows[start:start + order, :order] = a
            b_all[start:start + order] = b
            c_all[start:start + order] = c
            start += order
        return pairs, a_rows, b_all, c_all


def fit_retardation(ds, pairs=(("heave", "heave"), ("heave", "pitch"), ("pitch", "heave"),
                               ("pitch", "pitch")), order=6, t_max=None, dt=None, tail_power=2.0):
    """:class:`RetardationFit` of the pairs (DOF names) of a radiation Dataset (dvpp.preprocess.bem).

    ``dt`` [s] defaults to pi / (2 omega_max) (pi / (4 omega_max) with a tail, whose content
    above the grid would otherwise alias); ``t_max`` [s] to 400 samples, long enough for the
    kernel of a ship-like body to have decayed; ``tail_power``: see :func:`retardation_function`
    (default 2: B ~ 1/omega^2, the decay of a kernel of relative degree 1, which a state-space
    fit has; None truncates at the grid's top). On the ultime32 central hull, whose B is still
    65 % of its peak at the grid's top (3.9 rad/s), the tail brings Ogilvie's A(omega) from
    19-28 % to 1.4-2.1 % of capytaine's.
    """
    omega = ds.omega.values
    w_max = float(omega[-1])
    if dt is None:
        dt = math.pi / ((2.0 if tail_power is None else 4.0) * w_max)
    if t_max is None:
        t_max = 400 * dt
    t = np.arange(0.0, t_max + 0.5 * dt, dt)
    fit = RetardationFit([], [], [], [], ds.added_mass_inf.values.copy(), t)
    for name_i, name_j in pairs:
        b = ds.radiation_damping.sel(dof_i=name_i, dof_j=name_j).values
        k = retardation_function(omega, b, t, tail_power)
        a_r, b_r, c_r = era_fit(k, dt, order)
        fit.pairs.append((DOFS.index(name_i), DOFS.index(name_j)))
        fit.a.append(a_r)
        fit.b.append(b_r)
        fit.c.append(c_r)
        fit.k_direct.append(k)
        fit.k_fit.append(impulse_response(a_r, b_r, c_r, t))
        fit.tail.append(float(abs(b[-1]) / max(abs(b).max(), 1e-300)))
    return fit


def constant_coefficients(ds, omega_e):
    """(A(omega_e), B(omega_e)) (6x6 each, SI) interpolated linearly at the encounter frequency
    ``omega_e`` [rad/s] (|omega_e|; clamped to the grid, with A_inf beyond its top and B -> 0)."""
    w = abs(float(omega_e))
    omega = ds.omega.values
    a = ds.added_mass.values
    b = ds.radiation_damping.values
    if w >= omega[-1]:
        return a[-1].copy(), b[-1].copy()
    if w <= omega[0]:
        return a[0].copy(), b[0].copy()
    k = int(np.searchsorted(omega, w)) - 1
    f = (w - omega[k]) / (omega[k + 1] - omega[k])
    return (1 - f) * a[k] + f * a[k + 1], (1 - f) * b[k] + f * b[k + 1]
