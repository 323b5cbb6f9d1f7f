"""Windage of dvpp.core.sail (kind windage) and the wind gradient laws of dvpp.core.wind.

References
----------
[Hoerner]   S. F. Hoerner, *Fluid-Dynamic Drag* (1965), ch. 1: the drag of a bluff body is
            D = 1/2 rho V^2 C_D A along the relative flow; with the apparent wind W (air velocity
            relative to the body) the drag vector is 1/2 rho_a C_D A |W| W.
[DNV-C205]  DNV-RP-C205, *Environmental conditions and environmental loads*, §2.3.2 (wind
            profiles): power law U(z) = U(z_r) (z / z_r)^a and logarithmic law
            U(z) = U(z_r) ln(z / z_0) / ln(z_r / z_0).
[Models]    docs/models.md §6 (windage: F = 1/2 rho_air |W| W (Cd A) at the element's position,
            W the full 3-D apparent wind there, no heel projection, no flat/reef) and §7 (the
            gradient laws, with z clamped to >= 0.5 m for the power law and >= 2 z_0 for the
            log law, the wind horizontal in R0, W = R_0b^T w_0(z) - (v + omega ^ r)).

``sail_loads`` is called directly on one packed windage row; the rotation R_0b is built here
from the z-y-x Tait-Bryan angles of docs/conventions.md, the true wind at the element's earth
height from the laws above, and the expected force from [Hoerner]'s drag law. Tolerance 1e-12
relative: the same closed forms in a different order.
"""

import math

import numpy as np
import pytest

from dvpp.core.layout import (KIND_WINDAGE, LAW_LOG, LAW_NONE, LAW_POWER, N_SAIL_PAR, N_STATE,
                              N_WIND_PAR, P, R, SL_AREA, SL_CDA, SL_CFLAT, SL_CREEF, SL_KIND, SL_X,
                              SL_Z, U, W, W_EXP, W_LAW, W_Z0, W_ZREF, Z0)
from dvpp.core.model import SailData
from dvpp.core.sail import sail_loads
from dvpp.core.wind import gradient_factor

RHO_A = 1.225  # [kg/m^3]
CD, AREA = 0.9, 6.0  # [-], [m^2]
Z_REF = 10.0  # [m]


def wind_par(law, exponent=0.11, roughness=2e-4):
    par = np.zeros(N_WIND_PAR)
    par[W_LAW] = law
    par[W_EXP] = exponent
    par[W_Z0] = roughness
    par[W_ZREF] = Z_REF
    return par


def profile(law, z, exponent=0.11, roughness=2e-4):
    """[DNV-C205] speed ratio U(z) / U(z_ref) with [Models]' clamps."""
    if law == LAW_POWER:
        return (max(z, 0.5) / Z_REF) ** exponent
    if law == LAW_LOG:
        return math.log(max(z, 2 * roughness) / roughness) / math.log(Z_REF / roughness)
    return 1.0


@pytest.mark.parametrize("law", [LAW_POWER, LAW_LOG, LAW_NONE])
@pytest.mark.parametrize("z", [25.0, 10.0, 3.0, 0.7, 0.3, 1e-4])
def test_gradient_laws(law, z):
    """[DNV-C205] power (a = 0.11) and log (z_0 = 0.2 mm) profiles, 1 at the reference height,
    clamped below 0.5 m (power) and 2 z_0 (log) [Models] §7."""
    g = gradient_factor(z, wind_par(law))
    assert g == pytest.approx(profile(law, z), rel=1e-13)
    if z == Z_REF:
        assert g == pytest.approx(1.0, rel=1e-15)


def rotation_zyx(phi, theta, psi):
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    rz = np.array([[cp, -sp, 0.0], [sp, cp, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cf, -sf], [0.0, sf, cf]])
    return rz @ ry @ rx


POSITION = np.array([-2.0, 1.0, 4.0])  # windage point in Rb [m]


def windage_loads(x, r_0b, wind_ref, law):
    par = np.zeros((1, N_SAIL_PAR))
    par[0, SL_X:SL_Z + 1] = POSITION
    par[0, SL_AREA] = AREA
    par[0, SL_CDA] = CD * AREA
    par[0, SL_CFLAT] = par[0, SL_CREEF] = -1
    par[0, SL_KIND] = KIND_WINDAGE
    empty = np.zeros((1, 1))
    tau, elem, diag = np.zeros(6), np.zeros((1, 6)), np.zeros((1, 4))
    sail_loads(0, x, r_0b, SailData(par, empty, empty, empty), wind_par(law), np.zeros(1), RHO_A,
               wind_ref[0], wind_ref[1], True, tau, elem, diag, 0)
    np.testing.assert_array_equal(tau, elem[0])
    return elem[0], diag[0]


@pytest.mark.parametrize("law", [LAW_NONE, LAW_POWER, LAW_LOG])
@pytest.mark.parametrize("z0", [0.0, -3.9])
def test_windage_is_bluff_body_drag_along_the_3d_apparent_wind(law, z0):
    """[Hoerner] / [Models] §6: F = 1/2 rho_a Cd A |W| W at the element, W the 3-D apparent wind
    including heave velocity and rotation, with the true wind taken at the element's earth
    height (4.19 m; 0.29 m with the CG 3.9 m lower, inside the power law's 0.5 m clamp). Heeled 20 deg,
    trimmed 3 deg, heading 30 deg: the vertical component of W (from w, p, q and the heel
    projection) is kept, unlike for a sail. Moments r ^ F about the CG."""
    phi, theta, psi = math.radians(20.0), math.radians(3.0), math.radians(30.0)
    r_0b = rotation_zyx(phi, theta, psi)
    x = np.zeros(N_STATE)
    x[Z0] = z0
    x[U:W + 1] = (6.0, -0.5, 0.4)
    x[P:R + 1] = (0.08, -0.03, 0.02)
    tws, chi = 12.0, math.radians(200.0)
    wind_ref = (tws * math.cos(chi), tws * math.sin(chi))
    z = z0 + r_0b[2] @ POSITION
    ratio = profile(law, z)
    w0 = np.array([wind_ref[0] * ratio, wind_ref[1] * ratio, 0.0])
    apparent = r_0b.T @ w0 - (x[U:W + 1] + np.cross(x[P:R + 1], POSITION))
    force = 0.5 * RHO_A * CD * AREA * np.linalg.norm(apparent) * apparent
    f, diag = windage_loads(x, r_0b, wind_ref, law)
    np.testing.assert_allclose(f[:3], force, rtol=1e-12, atol=1e-12 * np.abs(force).max())
    moment = np.cross(POSITION, force)
    np.testing.assert_allclose(f[3:], moment, rtol=1e-12, atol=1e-12 * np.abs(moment).max())
    assert diag[1] == pytest.approx(np.linalg.norm(apparent), rel=1e-12)
    assert abs(apparent[2]) > 0.05 * np.linalg.norm(apparent)  # the 3-D part is tested
    if law != LAW_NONE:
        assert abs(ratio - 1.0) > 0.05  # the gradient is tested (0.91, 0.92 at 4.19 m)
    if law == LAW_POWER and z0 < 0.0:
        assert z < 0.5 and ratio == pytest.approx((0.5 / Z_REF) ** 0.11, rel=1e-15)
