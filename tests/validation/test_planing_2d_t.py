"""2D+t planing kernel (dvpp.core.planing) against the closed forms of momentum theory.

References
----------
[Wagner]    H. Wagner, *Uber Stoss- und Gleitvorgange an der Oberflache von Flussigkeiten*,
            ZAMM 12 (1932): a wedge of deadrise beta entering at constant V has the wetted
            half-beam c = (pi/2) V t / tan(beta) and the force per unit length
            F = d(m_a V)/dt = rho pi^3 V^3 t / (4 tan^2 beta), m_a = rho pi c^2 / 2
            (as in Faltinsen, *Hydrodynamics of High-Speed Marine Vehicles*, 2005, §8.2).
[2D+t]      Faltinsen (2005) §9.2: in steady planing at speed U and trim tau the section
            xi behind the keel's entry point is a 2-D wedge entered at V = U tan(tau) for a
            time t = xi / U; the total lift is the momentum flux at the transom U V m_a(L).
The kernel's node values are compared pointwise (the forms are linear or quadratic in xi, so
the discretisation is exact up to round-off on nodes placed at the entry point: tolerance
1e-9 relative); the added mass integral by the trapezoidal rule, O(dx^2), within 1e-3.
"""

import math

import numpy as np
import pytest

from dvpp.core.planing import (N_PLANING_OUT, PL_A33, PL_FZ, PL_MA_TRANSOM, PL_MY,
                               PL_WET_LENGTH, WAGNER_PILE_UP, planing_loads,
                               section_added_mass)

RHO = 1025.0
U = 15.4333  # 30 kn [m/s]
TAU = math.radians(4.0)
BETA = math.radians(20.0)


def prismatic(n=241, length=12.0, x_entry=4.0, chine=4.0, n_z=400, w=0.0):
    """A prismatic wedge from x = +6 (bow) to -6 m (transom), keel entering at x_entry (a node)."""
    x = np.linspace(0.5 * length, -0.5 * length, n)
    zeta = (x_entry - x) * math.tan(TAU)
    z_top = chine * math.tan(BETA)
    dz = np.full(n, z_top / (n_z - 1))
    hb = np.tile(np.minimum(np.arange(n_z) * dz[0] / math.tan(BETA), chine), (n, 1))
    zeta_dot = np.full(n, -w)
    work = np.zeros((4, n))
    out = np.zeros(N_PLANING_OUT)
    planing_loads(x, zeta, zeta_dot, hb, dz, WAGNER_PILE_UP, RHO, U, work, out)
    return x, zeta, work, out


def test_issue_figure_skimming_hull():
    # a 2 m wide wetted beam: rho pi b^2 / 8 ~ 1.6 t per metre (issue 8)
    hb = np.array([0.0, 1.0])
    m, dm = section_added_mass(5.0, hb, 0.2, 1.0, RHO)
    assert m == pytest.approx(RHO * math.pi * 2.0 ** 2 / 8.0, rel=1e-14)
    assert m == pytest.approx(1610.0, rel=1e-3) and dm == 0.0  # chine wetted: no more growth


def test_sections_are_wagner_wedges():
    x, zeta, work, _ = prismatic()
    v = U * math.tan(TAU)
    wet = zeta > 0.0
    t = (4.0 - x[wet]) / U
    c = WAGNER_PILE_UP * zeta[wet] / math.tan(BETA)
    assert np.all(c < 4.0)  # chine dry everywhere
    wagner = RHO * math.pi ** 3 * v ** 3 * t / (4.0 * math.tan(BETA) ** 2)
    assert np.allclose(work[2][wet], wagner, rtol=1e-9)
    assert np.allclose(work[1][wet], v, rtol=1e-12)
    assert np.allclose(work[0][wet], 0.5 * RHO * math.pi * c ** 2, rtol=1e-9)


def test_steady_lift_is_the_transom_momentum_flux():
    x, zeta, work, out = prismatic()
    v = U * math.tan(TAU)
    assert out[PL_FZ] == pytest.approx(U * v * out[PL_MA_TRANSOM], rel=1e-9)
    assert out[PL_WET_LENGTH] == pytest.approx(10.0, rel=1e-12)
    # the centre of pressure 1/3 of the wetted length from the transom (f linear in xi)
    # (midpoint lever on each element: O(dx^2) = (0.05 / 10)^2 relative)
    assert -out[PL_MY] / out[PL_FZ] == pytest.approx(-6.0 + 10.0 / 3.0, rel=1e-4)
    lw = 10.0
    a33 = 0.5 * RHO * math.pi * (WAGNER_PILE_UP * math.tan(TAU) / math.tan(BETA)) ** 2 * lw ** 3 / 3
    assert out[PL_A33] == pytest.approx(a33, rel=1e-3)


def test_chine_wetted_lift_stops_growing():
    """Chines wet 2.65 m behind the entry: the lift is the chine-wetted section's momentum flux
    (dm/dzeta = 0 aft of it). dm/dzeta jumps to 0 inside one element, so the trapezoidal rule
    errs by at most half an element of the linear force: relative <= dx / xi_chine, first order."""
    m_chine = 0.5 * RHO * math.pi * 0.8 ** 2
    exact = U * U * math.tan(TAU) * m_chine
    xi_chine = 0.8 * math.tan(BETA) / (WAGNER_PILE_UP * math.tan(TAU))
    errors = []
    for n in (241, 481):
        _, _, _, out = prismatic(n=n, chine=0.8)
        assert out[PL_MA_TRANSOM] == pytest.approx(m_chine, rel=1e-12)
        errors.append(abs(out[PL_FZ] / exact - 1.0))
        assert errors[-1] <= (12.0 / (n - 1)) / xi_chine
    assert errors[1] < 0.6 * errors[0]  # converging


def test_heave_damping_of_the_steady_state():
    """dFz/dw = -2 U m_a(transom): the momentum flux -U m_a and the entry term -U m_a."""
    dw = 1e-4
    _, _, _, up = prismatic(w=dw)
    _, _, _, down = prismatic(w=-dw)
    _, _, _, mid = prismatic()
    b33 = -(up[PL_FZ] - down[PL_FZ]) / (2 * dw)
    assert b33 == pytest.approx(2.0 * U * mid[PL_MA_TRANSOM], rel=1e-6)


def test_exit_rule():
    # rising faster than the entry velocity: every section leaves the water, no entry force
    _, _, work, out = prismatic(w=2.0 * U * math.tan(TAU))
    assert np.all(work[1][work[0] > 0.0] < 0.0)
    assert out[PL_FZ] == pytest.approx(0.0, abs=1e-6)  # round-off of a 2e5 N lift
    assert out[PL_A33] > 0.0  # the added mass stays


def flattening_aft(n=241, x_entry=4.0, beta_bow=25.0, beta_transom=15.0, n_z=400, z_top=2.0):
    """A wedge hull whose deadrise falls from ``beta_bow`` at x = +6 m to ``beta_transom`` at the
    transom (x = -6 m), 1 / tan^2(beta) linear in x, keel line straight at the trim TAU: a
    non-prismatic hull whose sections widen at fixed immersion towards the stern."""
    x = np.linspace(6.0, -6.0, n)
    zeta = (x_entry - x) * math.tan(TAU)
    inv_bow, inv_tr = (1.0 / math.tan(math.radians(b)) ** 2 for b in (beta_bow, beta_transom))
    inv_t2 = inv_bow + (inv_tr - inv_bow) * (6.0 - x) / 12.0
    dz = np.full(n, z_top / (n_z - 1))
    hb = np.outer(np.sqrt(inv_t2), np.arange(n_z) * dz[0])  # hb = z / tan(beta) per section
    work = np.zeros((4, n))
    out = np.zeros(N_PLANING_OUT)
    planing_loads(x, zeta, np.zeros(n), hb, dz, WAGNER_PILE_UP, RHO, U, work, out)
    return x, zeta, inv_t2, (inv_tr - inv_bow) / -12.0, work, out


def test_non_prismatic_steady_lift_is_the_transom_momentum_flux():
    """[2D+t] for any section shape: in steady planing f = D(m_a V)/Dt = -U V dm_a/dx (V constant
    along a straight keel), with m_a(x) = rho pi (k_w zeta(x))^2 / (2 tan^2 beta(x)), so the
    lift is U V m_a(transom) whatever the sections, as long as m_a grows aft. The sections'
    f equal -U V dm_a/dx (both parts, the immersion's and the shape's, exact for the linear
    zeta and 1/tan^2 beta: tolerance 1e-9 relative, as the prismatic check); the total within
    1e-3 (trapezoidal rule on a quadratic f, O(dx^2) ~ 1e-4). Leaving out the shape term
    (the chain rule at a fixed section, V^2 dm_a/dzeta) gives a lift 20 % low on this hull:
    the check can fail."""
    x, zeta, inv_t2, d_inv_dx, work, out = flattening_aft()
    v = U * math.tan(TAU)
    wet = zeta > 0.0
    k2 = WAGNER_PILE_UP ** 2
    dm_dx = 0.5 * RHO * math.pi * k2 * (2.0 * zeta * -math.tan(TAU) * inv_t2
                                        + zeta ** 2 * d_inv_dx)
    assert np.allclose(work[2][wet], -U * v * dm_dx[wet], rtol=1e-9)
    m_transom = 0.5 * RHO * math.pi * k2 * zeta[-1] ** 2 * inv_t2[-1]
    assert out[PL_MA_TRANSOM] == pytest.approx(m_transom, rel=1e-9)
    assert out[PL_FZ] == pytest.approx(U * v * m_transom, rel=1e-3)
    chain_rule_only = np.trapezoid(v * v * work[3][wet], -x[wet])
    assert chain_rule_only < 0.9 * out[PL_FZ]


@pytest.mark.parametrize("lam", [2.0, 3.0])
def test_chine_wetted_lift_against_savitsky(lam):
    """Published comparison: Savitsky, *Hydrodynamic design of planing hulls*, Marine Technology
    1 (1964): C_L0 = tau^1.1 (0.0120 lam^0.5 + 0.0055 lam^2.5 / Cv^2), C_Lbeta = C_L0 - 0.0065
    beta C_L0^0.6 (tau, beta in degrees; C_L = L / (rho/2 U^2 b^2), lam the mean wetted
    length / beam). Its first (dynamic) term, with the deadrise reduction, is compared with the
    2D+t lift of a chine-wetted prismatic hull, whose dynamic lift is U V rho pi b^2 / 8, i.e.
    C_L = (pi/4) tan(tau). 2D+t drops the chine-wet lift gain and has no transom loss, so the
    two agree to +-15 % for lam = 2-3 at these trim and deadrise (Faltinsen 2005 §9.3 on the
    simplified theory's accuracy); asserted within 20 %."""
    b, tau_deg, beta_deg = 2.0, 4.0, 20.0
    tau, beta = math.radians(tau_deg), math.radians(beta_deg)
    # wetted keel length for the mean wetted length lam b: L_k - L_c = b tan(beta) / (pi tan(tau))
    lk = lam * b + 0.5 * b * math.tan(beta) / (math.pi * math.tan(tau))
    n = 401
    x = np.linspace(lk, 0.0, n)
    zeta = (lk - x) * math.tan(tau)
    n_z = 200
    z_top = 0.5 * b * math.tan(beta)
    dz = np.full(n, z_top / (n_z - 1))
    hb = np.tile(np.arange(n_z) * dz[0] / math.tan(beta), (n, 1))
    work = np.zeros((4, n))
    out = np.zeros(N_PLANING_OUT)
    planing_loads(x, zeta, np.zeros(n), hb, dz, WAGNER_PILE_UP, RHO, U, work, out)
    cl_2dt = out[PL_FZ] / (0.5 * RHO * U * U * b * b)
    cl0 = tau_deg ** 1.1 * 0.0120 * lam ** 0.5
    cl_sav = cl0 - 0.0065 * beta_deg * cl0 ** 0.6
    assert cl_2dt == pytest.approx(math.pi / 4.0 * math.tan(tau), rel=0.01)
    assert cl_2dt == pytest.approx(cl_sav, rel=0.20)


def test_immersion_from_the_rigid_body_state():
    """A keel line at z = -0.5 m (Rb) trimmed bow up by tau, with body velocities u, w, q:
    zeta is the prismatic case's linear distribution and zeta_dot = -e . (v + omega x r), i.e.
    -(w - q x) - u sin(tau) to first order (in steady planing the body's w cancels u sin(tau)
    and zeta_dot = 0: the entry velocity is then all -u dzeta/dx = u sin(tau))."""
    from dvpp.core.planing import section_immersion

    theta = -TAU  # dvpp's pitch is positive bow down
    e0, e1, e2 = -math.sin(theta), 0.0, math.cos(theta)  # earth-z row of R_0b at zero heel
    z0 = 0.5 * math.cos(theta) - 0.1  # keel 0.1 m deep under the CG
    nu = np.array([U, 0.0, -0.2, 0.0, 0.05, 0.0])
    for x in (-3.0, 0.0, 4.0):
        zeta, zeta_dot = section_immersion(x, 0.0, -0.5, e0, e1, e2, z0, nu, 0.0, 0.0)
        assert zeta == pytest.approx(0.1 - x * math.sin(TAU), abs=1e-12)
        vz = -0.2 - 0.05 * x  # w - q x in Rb
        vx = U + 0.05 * -0.5  # u + q z
        assert zeta_dot == pytest.approx(-(e0 * vx + e2 * vz), abs=1e-12)
        assert zeta_dot == pytest.approx(0.2 + 0.05 * x - U * math.sin(TAU), abs=0.01)
