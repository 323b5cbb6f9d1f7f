"""The circulation lag of dvpp.core.unsteady_lift against Theodorsen's and Wagner's exact results.

References
----------
[Theodorsen] T. Theodorsen, *General theory of aerodynamic instability and the mechanism of
             flutter*, NACA Report 496 (1935): C(k) = H1(2)(k) / (H1(2)(k) + i H0(2)(k)),
             evaluated here with scipy.special.hankel2 (the exact function, not a table).
[Wagner]     phi(s) = (2/pi) int_0^inf F(k)/k sin(ks) dk (Bisplinghoff, Ashley & Halfman,
             *Aeroelasticity*, 1955, §5-6), evaluated by scipy's Fourier quadrature (QAWF).
[Jones]      R. T. Jones, NACA Report 667 (1938): the two-lag fit used by the kernel.

Tolerances: Jones's fit has two poles for a function with a branch cut; its published accuracy is
"within about 2 %" of C(0) = 1 (Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed.,
§8.14.1, fig. 8.30 shows the fit and the exact F, G overlapping to plotting accuracy). The
measured maximum error over k = 0.05-2 is 0.0145 on G and 0.0125 on F, so |dF|, |dG| <= 0.02
is the fit's own accuracy, not slack. For Wagner's function the fit's error is below 0.007 for
s = 0.5-50; the tolerance is 0.01.
"""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.special import hankel2

from dvpp.core.unsteady_lift import (lag_deficit, lag_derivative, lag_output,
                                     theodorsen_jones, wagner_jones)

K_GRID = np.linspace(0.05, 2.0, 40)
SPEED, CHORD = 15.4, 0.6  # [m/s] (30 kn), [m] an L-foil tip chord


def theodorsen_exact(k):
    """Theodorsen's C(k) from the Hankel functions of the second kind."""
    h1, h0 = hankel2(1, k), hankel2(0, k)
    return h1 / (h1 + 1j * h0)


def wagner_exact(s):
    """Wagner's function from C(k) by the Fourier sine integral [Wagner]."""
    def integrand(k):  # ~ 0.5 / k near k = 0, integrable against sin(ks); 0 at the end point
        return (theodorsen_exact(k).real - 0.5) / k if k > 0.0 else 0.0

    return 0.5 + 2.0 / np.pi * quad(integrand, 0.0, np.inf, weight="sin", wvar=s)[0]


def state_space():
    """(A, B, C, D) of the kernel, read off lag_derivative / lag_output (both linear)."""
    a = np.zeros((2, 2))
    b = np.zeros(2)
    b[:] = lag_derivative(0.0, 0.0, 1.0, SPEED, CHORD)
    for j in range(2):
        x = np.zeros(2)
        x[j] = 1.0
        a[:, j] = lag_derivative(x[0], x[1], 0.0, SPEED, CHORD)
    c = np.array([lag_output(1.0, 0.0, 0.0), lag_output(0.0, 1.0, 0.0)])
    d = lag_output(0.0, 0.0, 1.0)
    return a, b, c, d


def transfer(omega):
    a, b, c, d = state_space()
    return d + c @ np.linalg.solve(1j * omega * np.eye(2) - a, b)


def test_state_space_transfer_function_is_theodorsen():
    for k in K_GRID:
        omega = 2.0 * SPEED * k / CHORD
        h = transfer(omega)
        exact = theodorsen_exact(k)
        assert abs(h.real - exact.real) <= 0.02, k
        assert abs(h.imag - exact.imag) <= 0.02, k
        f, g = theodorsen_jones(k)
        assert h.real == pytest.approx(f, abs=1e-12) and h.imag == pytest.approx(g, abs=1e-12)


def test_limits():
    # quasi-steady limit C(0) = 1, and the apparent-mass limit C(inf) = 1/2 of Theodorsen
    assert transfer(0.0).real == pytest.approx(1.0, abs=1e-12)
    assert transfer(1e9).real == pytest.approx(0.5, abs=1e-6)


@pytest.mark.parametrize("s", [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0])
def test_indicial_response_is_wagner(s):
    """A unit step in alpha_qs integrated in time (RK4 on the kernel) follows Wagner's function."""
    t_end = s * CHORD / (2.0 * SPEED)
    n = 400
    dt = t_end / n
    x1 = x2 = 0.0
    for _ in range(n):
        k1 = lag_derivative(x1, x2, 1.0, SPEED, CHORD)
        k2 = lag_derivative(x1 + 0.5 * dt * k1[0], x2 + 0.5 * dt * k1[1], 1.0, SPEED, CHORD)
        k3 = lag_derivative(x1 + 0.5 * dt * k2[0], x2 + 0.5 * dt * k2[1], 1.0, SPEED, CHORD)
        k4 = lag_derivative(x1 + dt * k3[0], x2 + dt * k3[1], 1.0, SPEED, CHORD)
        x1 += dt / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        x2 += dt / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    response = lag_output(x1, x2, 1.0)
    assert response == pytest.approx(wagner_jones(s), abs=1e-8)
    assert response == pytest.approx(wagner_exact(s), abs=0.01)


def test_steady_state_is_quasi_steady():
    # states equal to alpha_qs: no derivative and no lag (how an equilibrium is initialised)
    assert lag_derivative(0.07, 0.07, 0.07, SPEED, CHORD) == (0.0, 0.0)
    assert lag_output(0.07, 0.07, 0.07) == pytest.approx(0.07, abs=1e-15)


def test_deficit_is_output_minus_input():
    rng = np.random.default_rng(1)
    for x1, x2, a in rng.normal(0.0, 0.1, (20, 3)):
        assert lag_deficit(x1, x2, a) == pytest.approx(lag_output(x1, x2, a) - a, abs=1e-15)
