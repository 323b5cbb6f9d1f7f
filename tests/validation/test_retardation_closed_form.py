"""Retardation function and its state-space fit (dvpp.preprocess.retardation) on a closed form.

A kernel with a known transfer function, K(s) = k s / (s^2 + 2 zeta w0 s + w0^2) (relative
degree 1, K(0) = 0, as a radiation kernel: Perez & Fossen, *Time- vs. frequency-domain
identification of parametric radiation force models for marine structures at zero speed*,
Modeling, Identification and Control 29 (2008), §3), has
B(w) = Re K(iw) = 2 zeta w0 k w^2 / ((w0^2 - w^2)^2 + (2 zeta w0 w)^2) ~ 1/w^2 and the impulse
response K(t) = k e^(-zeta w0 t) (cos(wd t) - zeta w0 / wd sin(wd t)), wd = w0 sqrt(1 - zeta^2).

Checks: the cosine transform of the sampled B against K(t) (exact integral of the piecewise
linear B; truncated at 8 rad/s it misses 7 % of K(0), the 1/w^2 tail brings that to 0.29 %,
the tail's own error, independent of the grid's spacing); the 2-state fit of
the sampled K recovers the poles and K(iw).
"""

import math

import numpy as np

from dvpp.preprocess.retardation import era_fit, fitted_transfer, impulse_response, retardation_function

K0, W0, ZETA = 3.0e4, 1.5, 0.3
WD = W0 * math.sqrt(1 - ZETA ** 2)


def k_exact(t):
    return K0 * np.exp(-ZETA * W0 * t) * (np.cos(WD * t) - ZETA * W0 / WD * np.sin(WD * t))


def b_exact(w):
    return 2 * ZETA * W0 * K0 * w ** 2 / ((W0 ** 2 - w ** 2) ** 2 + (2 * ZETA * W0 * w) ** 2)


def test_cosine_transform_with_and_without_tail():
    omega = np.linspace(0.02, 8.0, 400)
    t = np.linspace(0.0, 20.0, 201)
    truncated = retardation_function(omega, b_exact(omega), t)
    tailed = retardation_function(omega, b_exact(omega), t, tail_power=2)
    err_trunc = abs(truncated - k_exact(t)).max() / K0
    err_tail = abs(tailed - k_exact(t)).max() / K0
    # the tail is B's leading term: B = B_tail (1 + O(w0^2 / w^2)) at w >= 8, 0.29 % of K0 at t = 0
    assert err_tail <= 5e-3
    assert err_trunc > 5 * err_tail  # the missing 1/w^2 tail above 8 rad/s (~6 % of K0)


def test_era_fit_recovers_the_system():
    dt = 0.05
    t = np.arange(0.0, 30.0, dt)
    a_r, b_r, c_r = era_fit(k_exact(t), dt, 2)
    poles = np.sort_complex(np.linalg.eigvals(a_r))
    expected = np.sort_complex(np.array([-ZETA * W0 - 1j * WD, -ZETA * W0 + 1j * WD]))
    assert np.allclose(poles, expected, rtol=1e-6)
    assert np.allclose(impulse_response(a_r, b_r, c_r, t), k_exact(t), atol=1e-6 * K0)
    w = np.linspace(0.1, 6.0, 30)
    h = fitted_transfer(a_r, b_r, c_r, w)
    assert np.allclose(h, K0 * 1j * w / (-w ** 2 + 2j * ZETA * W0 * w + W0 ** 2), rtol=1e-6)
