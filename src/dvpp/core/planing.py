"""High-speed dynamic lift of a planing or skimming hull: 2D+t momentum theory (numba).

Theory (Faltinsen, *Hydrodynamics of High-Speed Marine Vehicles*, 2005, ch. 9 "2D+t theory";
Zarnick, *A nonlinear mathematical model of motions of a planing boat in regular waves*, DTNSRDC
78/032, 1978; von Karman 1929 and Wagner 1932 for the water entry): an earth-fixed cross plane
sees the hull's sections pass through it, so that a section at body abscissa x behaves like a
2-D body entering the water. Its added mass per unit length, with c the wetted half-beam
(b = 2c the wetted beam), is the one-sided flat-plate value

    m_a(x) = rho pi c^2 / 2 = rho pi b^2 / 8                                   [kg/m]

and the normal force on the hull per unit length is the rate of change of the fluid momentum
following the cross plane, D/Dt = d/dt - U d/dx (U the forward speed, x forward):

    f(x) = D(m_a V)/Dt = m_a DV/Dt + V Dm_a/Dt,
    Dm_a/Dt = (dm_a/dzeta) V - U (dm_a/dx)_zeta   (the second term zero for a prismatic hull),

with zeta(x, t) the keel's immersion below the local free surface and V = Dzeta/Dt =
zeta_dot - U dzeta/dx its normal entry velocity (U tan(tau) for a steady trim tau). The wetted
half-beam is c = k_w hb(zeta), hb the offsets' half-breadth at the immersion (the undisturbed
surface's intersection), k_w = pi/2 (Wagner's pile-up, exact for a wedge; default) or 1 (von
Karman), capped at the chine (the table's last half-breadth), beyond which dm_a/dzeta = 0.

Split for the time loop: m_a DV/Dt = m_a (dV/dt - U dV/dx) and dV/dt = zeta_ddot - U
d(zeta_dot)/dx; zeta_ddot = -(w_dot - x q_dot) (rigid body) is the implicit part -- the added
mass A33 = int m_a dx, A35 = -int m_a x dx, A55 = int m_a x^2 dx returned for the generalised
mass -- and the rest is explicit. (dm_a/dx)_zeta, the change of the sections' shape along the
hull at a fixed immersion, is the neighbouring sections' m_a at the same zeta by the same finite
differences as dzeta/dx; without it a hull whose sections widen or flatten aft would get a
transom momentum flux that is not its own.
Zarnick's exit rule: a section leaving the water (V < 0) or whose added mass decreases
(Dm_a/Dt < 0: an immersed section narrowing towards the stern) gets no V Dm_a/Dt term (the
fluid's momentum is not returned to the hull).

Closed forms (tests): steady planing of a prismatic wedge (deadrise beta, trim tau): f(xi) =
rho pi^3 U^2 tan^3(tau) xi / (4 tan^2 beta) at xi behind the keel's entry point, Wagner's 2-D
wedge-entry force rho pi^3 V^3 t / (4 tan^2 beta) at t = xi / U, V = U tan(tau); the total lift
is the momentum flux at the transom, U V m_a(transom); the heave damping of that steady state is
dF/dw = -2 U m_a(transom).

Left out (docs/models.md, "Planing"): the transom's pressure drop to atmospheric (2D+t
overpredicts the lift near the transom; Garme's 2005 reduction is not applied), the chine-wet
flow separation, cross-flow drag, spray, the buoyancy (dvpp's hydrostatic tables carry it), the
longitudinal force (-f tan(tau)), and forces along y (no sway or roll terms).
"""

from .jit import hot_kernel

#: Wagner's pile-up factor on the wetted half-beam of a wedge [-]
WAGNER_PILE_UP = 1.5707963267948966
#: output slots of planing_loads
PL_FZ, PL_MY, PL_A33, PL_A35, PL_A55, PL_WET_LENGTH, PL_MA_TRANSOM = 0, 1, 2, 3, 4, 5, 6
N_PLANING_OUT = 7


@hot_kernel(inline=True)
def section_added_mass(zeta, hb_row, dz, k_w, rho):
    """(m_a [kg/m], dm_a/dzeta [kg/m^2]) of a section at keel immersion ``zeta`` [m].

    ``hb_row[j]``: half-breadth [m] at immersion j * ``dz`` [m] above the keel.
    """
    if zeta <= 0.0:
        return 0.0, 0.0
    m = hb_row.shape[0]
    s = zeta / dz
    j = int(s)
    if j >= m - 1:
        hb, slope = hb_row[m - 1], 0.0
    else:
        f = s - j
        hb = hb_row[j] + f * (hb_row[j + 1] - hb_row[j])
        slope = (hb_row[j + 1] - hb_row[j]) / dz
    c = k_w * hb
    chine = hb_row[m - 1]
    if c >= chine:
        c, slope = chine, 0.0
    pi_rho = 3.141592653589793 * rho
    return 0.5 * pi_rho * c * c, pi_rho * c * k_w * slope


@hot_kernel(inline=True)
def _ddx(a, x, k, n):
    """d a / dx at node k (central inside, one-sided at the ends)."""
    if k == 0:
        return (a[1] - a[0]) / (x[1] - x[0])
    if k == n - 1:
        return (a[n - 1] - a[n - 2]) / (x[n - 1] - x[n - 2])
    return (a[k + 1] - a[k - 1]) / (x[k + 1] - x[k - 1])


@hot_kernel(inline=True)
def _shape_gradient(zeta, hb_tab, dz, x, k, n, k_w, rho):
    """dm_a/dx [kg/m^2] at node k at the fixed immersion ``zeta``: the neighbouring sections'
    added mass at the same immersion (central inside, one-sided at the ends)."""
    lo = k - 1 if k > 0 else k
    hi = k + 1 if k < n - 1 else k
    m_hi, _ = section_added_mass(zeta, hb_tab[hi], dz[hi], k_w, rho)
    m_lo, _ = section_added_mass(zeta, hb_tab[lo], dz[lo], k_w, rho)
    return (m_hi - m_lo) / (x[hi] - x[lo])


@hot_kernel(inline=True)
def section_immersion(rx, ry, rz, e0, e1, e2, z0, nu, eta, eta_dot):
    """(zeta [m], zeta_dot [m/s]) of a keel point at (rx, ry, rz) [m, Rb from the CG].

    (e0, e1, e2): the earth-z row of R_0b; ``z0`` [m]: the CG's earth height; ``nu``: the body
    velocity (u, v, w, p, q, r) [m/s, rad/s, Rb]; ``eta``, ``eta_dot`` [m, m/s]: the free
    surface's elevation and vertical velocity there (0, 0 in calm water). zeta is the depth of
    the point below the surface (vertical, which is the keel normal to first order in trim and
    heel); zeta_dot its rate at the fixed body point: eta_dot - e . (v + omega x r).
    """
    z_point = z0 + e0 * rx + e1 * ry + e2 * rz
    vx = nu[0] + nu[4] * rz - nu[5] * ry
    vy = nu[1] + nu[5] * rx - nu[3] * rz
    vz = nu[2] + nu[3] * ry - nu[4] * rx
    return eta - z_point, eta_dot - (e0 * vx + e1 * vy + e2 * vz)


@hot_kernel
def planing_loads(x, zeta, zeta_dot, hb_tab, dz, k_w, rho, u, work, out):
    """2D+t normal force and added mass of one hull, summed over its sections.

    ``x[n]`` [m, Rb]: section abscissae from the bow to the transom (decreasing), the last one
    the transom; ``zeta[n]`` [m]: keel immersion below the local surface (<= 0 dry);
    ``zeta_dot[n]`` [m/s]: its rate at fixed body x (:func:`section_immersion`: the surface's
    vertical velocity minus the keel point's earth-vertical velocity; 0 in steady planing); ``hb_tab[n, m]``, ``dz[n]``: each section's half-breadth table (see
    :func:`section_added_mass`); ``k_w``: pile-up factor; ``rho`` [kg/m^3]; ``u`` [m/s] forward
    speed; ``work`` (4, n) scratch, holding m_a [kg/m], V [m/s], f [N/m] and dm_a/dzeta
    [kg/m^2] per section after the call. ``out[N_PLANING_OUT]``: Fz [N] (along zb, up), My [N m]
    (about the Rb origin, -x Fz), A33 [kg], A35 [kg m], A55 [kg m^2], wetted length [m],
    m_a at the transom [kg/m].
    """
    n = x.shape[0]
    m_a = work[0]
    vel = work[1]
    f = work[2]
    dm = work[3]
    for k in range(n):
        m_a[k], dm[k] = section_added_mass(zeta[k], hb_tab[k], dz[k], k_w, rho)
    for k in range(n):
        vel[k] = zeta_dot[k] - u * _ddx(zeta, x, k, n)
    for k in range(n):
        dv_dt_explicit = -u * _ddx(zeta_dot, x, k, n)  # d/dt of -U dzeta/dx
        dv = dv_dt_explicit - u * _ddx(vel, x, k, n)
        # Dm_a/Dt = dm_a/dzeta V - U (dm_a/dx at fixed immersion): the second term is the
        # change of the sections' shape along the hull (zero for a prismatic hull)
        dma_dt = dm[k] * vel[k]
        if m_a[k] > 0.0:
            dma_dt -= u * _shape_gradient(zeta[k], hb_tab, dz, x, k, n, k_w, rho)
        entry = vel[k] * dma_dt if dma_dt > 0.0 and vel[k] > 0.0 else 0.0
        f[k] = m_a[k] * dv + entry if m_a[k] > 0.0 or entry > 0.0 else 0.0
    fz = 0.0
    my = 0.0
    a33 = 0.0
    a35 = 0.0
    a55 = 0.0
    wet = 0.0
    for k in range(n - 1):
        dx = x[k] - x[k + 1]
        xm = 0.5 * (x[k] + x[k + 1])
        fe = 0.5 * (f[k] + f[k + 1]) * dx
        me = 0.5 * (m_a[k] + m_a[k + 1]) * dx
        fz += fe
        my -= xm * fe
        a33 += me
        a35 -= xm * me
        a55 += xm * xm * me
        if zeta[k] > 0.0 and zeta[k + 1] > 0.0:
            wet += dx
        elif zeta[k] > 0.0 or zeta[k + 1] > 0.0:
            wet += dx * max(zeta[k], zeta[k + 1]) / (abs(zeta[k]) + abs(zeta[k + 1]))
    out[PL_FZ] = fz
    out[PL_MY] = my
    out[PL_A33] = a33
    out[PL_A35] = a35
    out[PL_A55] = a55
    out[PL_WET_LENGTH] = wet
    out[PL_MA_TRANSOM] = m_a[n - 1]
