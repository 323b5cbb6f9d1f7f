"""Cummins' equation for a floating box's heave free decay against the frequency-domain solution.

Set-up: a wall-sided box L 10 m x B 4 m at draft T 2 m, freely floating (M = rho L B T,
C33 = rho g L B), BEM by capytaine (dvpp.preprocess.bem, 420 panels with the lid, 50 frequencies
0.1-5 rad/s), released from a heave offset x0 = 0.2 m at rest.

Time domain: (M + A_inf) x'' + int K(t - tau) x'(tau) dtau + C x = 0 with the kernel's
state-space fit (dvpp.preprocess.retardation, 8 states) integrated by RK4 through the numba
kernels of dvpp.core.radiation.
Frequency domain: the same problem in Laplace form, X(i w) = x0 [i w (M + A(w)) + B(w)] /
[C - w^2 (M + A(w)) + i w B(w)], whose real part is x0 C B / |.|^2, and x(t) = 2/pi
int Re X cos(wt) dw for t > 0 (a causal signal from its real part: Papoulis, *The Fourier
Integral and its Applications*, 1962, §10-2). This uses A(w) from the BEM, while the time domain
uses only B(w) and A_inf: their agreement checks Cummins/Ogilvie's relation on the BEM data, the
fit and the integration together (Cummins, *The impulse response function and ship motions*,
Schiffstechnik 9, 1962; Ogilvie, *Recent progress toward the understanding and prediction of
ship motions*, 5th Symp. Naval Hydrodynamics, 1964).

Tolerances: the fit (with the default 1/w^2 tail above the grid) reproduces K within 0.5 % of
its peak and the Ogilvie A(w) from K is within 2.8 % of capytaine's (the panel resolution above
2.4 rad/s); the two decays agree within 0.26 % of x0 over 30 s. Asserted: the fit within 1 %, Ogilvie within 5 %, the
decays within 1 % of x0 -- while leaving the memory out (A_inf and no K) misses by more than
30 % of x0, so the comparison can fail.
"""

import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from dvpp.core.radiation import radiation_derivative, radiation_memory_force  # noqa: E402
from dvpp.preprocess.bem import hull_radiation  # noqa: E402
from dvpp.preprocess.hull_geometry import box_stations  # noqa: E402
from dvpp.preprocess.retardation import (added_mass_from_k, constant_coefficients,  # noqa: E402
                                         fit_retardation, fitted_transfer)

pytestmark = pytest.mark.slow  # one BEM solve (~30 s on one core)

L, B, D, T = 10.0, 4.0, 3.0, 2.0
RHO, G = 1025.0, 9.81
M, C33 = RHO * L * B * T, RHO * G * L * B
X0 = 0.2


@pytest.fixture(scope="module")
def box(tmp_path_factory):
    omegas = np.linspace(0.1, 5.0, 50)
    ds = hull_radiation(box_stations(L, B, D), (L / 2, 0.0, T), omegas, z_waterline=T,
                        n_girth=10, dx_max=0.5, rho=RHO, g=G,
                        cache_dir=tmp_path_factory.mktemp("bem"))
    fit = fit_retardation(ds, pairs=(("heave", "heave"),), order=8)
    return ds, fit


def time_domain(fit, t_end=30.0, dt=0.01, memory=True):
    pair_idx, a, b, c = fit.packed()
    m_tot = M + fit.a_inf[2, 2]
    nu = np.zeros(6)
    force = np.zeros(6)
    dz = np.zeros(fit.n_states)

    def rhs(s):
        x, v, z = s[0], s[1], s[2:]
        nu[2] = v
        force[:] = 0.0
        if memory:
            radiation_memory_force(z, pair_idx, c, force)
            radiation_derivative(z, nu, pair_idx, a, b, dz)
        else:
            dz[:] = 0.0
        return np.concatenate([[v, (force[2] - C33 * x) / m_tot], dz])

    s = np.zeros(2 + fit.n_states)
    s[0] = X0
    out = [X0]
    for _ in range(int(round(t_end / dt))):
        k1 = rhs(s)
        k2 = rhs(s + 0.5 * dt * k1)
        k3 = rhs(s + 0.5 * dt * k2)
        k4 = rhs(s + dt * k3)
        s = s + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(s[0])
    return np.arange(len(out)) * dt, np.array(out)


def frequency_domain(ds, times):
    om = ds.omega.values
    a33 = ds.added_mass.sel(dof_i="heave", dof_j="heave").values
    b33 = ds.radiation_damping.sel(dof_i="heave", dof_j="heave").values
    w = np.linspace(0.0, om[-1], 40001)
    bw = np.interp(w, np.r_[0.0, om], np.r_[0.0, b33])  # piecewise linear, as K's integral
    aw = np.interp(w, om, a33)
    re_x = X0 * C33 * bw / np.abs(C33 - w ** 2 * (M + aw) + 1j * w * bw) ** 2
    return np.array([2.0 / math.pi * np.trapezoid(re_x * np.cos(w * t), w) for t in times])


def test_fit_reproduces_the_kernel(box):
    ds, fit = box
    k, kf = fit.k_direct[0], fit.k_fit[0]
    assert abs(k - kf).max() <= 0.01 * abs(k).max()
    assert np.all(np.linalg.eigvals(fit.a[0]).real < 0.0)  # a stable memory
    # Ogilvie's relation on the BEM data
    om = ds.omega.values
    a33 = ds.added_mass.sel(dof_i="heave", dof_j="heave").values
    a_og = added_mass_from_k(k, fit.t, om, fit.a_inf[2, 2])
    assert abs(a_og - a33).max() <= 0.05 * a33.max()
    # the fit's transfer function: Re = B(w), Im / w = A(w) - A_inf
    h = fitted_transfer(fit.a[0], fit.b[0], fit.c[0], om)
    b33 = ds.radiation_damping.sel(dof_i="heave", dof_j="heave").values
    assert abs(h.real - b33).max() <= 0.05 * b33.max()


def test_heave_decay_time_vs_frequency_domain(box):
    ds, fit = box
    t, x_td = time_domain(fit)
    sel = slice(0, None, 25)
    x_fd = frequency_domain(ds, t[sel])
    assert x_fd[0] == pytest.approx(X0, rel=0.005)  # the inverse transform's own check
    assert abs(x_td[sel] - x_fd).max() <= 0.01 * X0
    # without the memory the decay is undamped: the comparison can fail
    _, x_nomem = time_domain(fit, memory=False)
    assert abs(x_nomem[sel] - x_fd).max() > 0.3 * X0


def test_constant_coefficients(box):
    ds, _ = box
    om = ds.omega.values
    a, b = constant_coefficients(ds, 0.5 * (om[3] + om[4]))
    assert a[2, 2] == pytest.approx(0.5 * (ds.added_mass.values[3, 2, 2] + ds.added_mass.values[4, 2, 2]))
    assert b[2, 2] == pytest.approx(0.5 * (ds.radiation_damping.values[3, 2, 2]
                                           + ds.radiation_damping.values[4, 2, 2]))
    a_hi, b_hi = constant_coefficients(ds, -100.0)  # |omega_e|, clamped at the grid's top
    assert np.array_equal(a_hi, ds.added_mass.values[-1])
