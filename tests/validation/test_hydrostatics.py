"""Validation of dvpp.core.hydrostatics against closed-form hydrostatics.

References
----------
[Biran]  A. Biran, R. López-Pulido, *Ship Hydrostatics and Stability*, 2nd ed.,
         Butterworth-Heinemann 2014: ch. 2 (box / prism volumes, centroids,
         waterplane area and its moments, BM = I_T / V), ch. 6 (wall-sided
         formula), ch. 2-3 (d(volume)/d(draft) = A_wp, metacentre).
[R&T]    K.J. Rawson, E.C. Tupper, *Basic Ship Theory*, 5th ed., vol. 1, ch. 4
         (metacentric height GM = KB + BM - KG, wall-sided formula).
[CRC]    D. Zwillinger (ed.), *CRC Standard Mathematical Tables and Formulae*,
         31st ed., sec. 4.5 (circular segment: area R^2 (a - sin a)/2, centroid
         at 4 R sin^3(a/2) / (3 (a - sin a)) from the centre).
[Wigley] W.C.S. Wigley, "A comparison of experiment and calculated wave
         profiles and wave resistances for a form having parabolic waterlines",
         Proc. R. Soc. A 144 (1934); the standard analytic Wigley hull,
         C_B = 4/9, C_WP = 2/3 (e.g. ITTC cooperative tests, Kajitani et al. 1983).

Conventions (see the module docstring of dvpp.core.hydrostatics): z0 = z_h
- sin(th) x + cos(th) sin(ph) y + cos(th) cos(ph) z; immersed where z0 < 0.
Test hulls (dvpp.preprocess.hull_geometry): keel at z = 0, x from 0 (aft) to L.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from dvpp.core import hydrostatics as hs
from dvpp.core.hydrostatics import N_OUT, hull_properties, hull_properties_table
from dvpp.core.interp import trilinear
from dvpp.preprocess.hull_geometry import (
    box_stations,
    build_hydrostatic_table,
    circular_stations,
    pack_stations,
    wigley_stations,
)

RND = 1e-12  # relative tolerance for results that are exact up to rounding


def props(hull, z_h, th=0.0, ph=0.0):
    out = np.empty(N_OUT)
    hull_properties(*hull, float(z_h), float(th), float(ph), out)
    return out


def z_for_volume(hull, v0, th, ph, lo=-50.0, hi=50.0):
    """Hull-origin height giving volume v0 at (th, ph); V is monotone in z_h."""
    return brentq(lambda z: props(hull, z, th, ph)[hs.IDX_VOLUME] - v0, lo, hi,
                  xtol=1e-15, rtol=1e-15, maxiter=400)


def earth_y(p, ph, th=0.0):
    """Earth transverse coordinate of a hull point (row 2 of Ry(th) Rx(ph))."""
    return math.cos(ph) * p[1] - math.sin(ph) * p[2]


def earth_x(p, th, ph=0.0):
    """Earth longitudinal coordinate of a hull point (row 1 of Ry(th) Rx(ph))."""
    return math.cos(th) * p[0] + math.sin(th) * (math.sin(ph) * p[1] + math.cos(ph) * p[2])


def centre_of_buoyancy(o):
    v = o[hs.IDX_VOLUME]
    return np.array([o[hs.IDX_VX], o[hs.IDX_VY], o[hs.IDX_VZ]]) / v


# ----------------------------------------------------------------------------- box
L_BOX, B_BOX, D_BOX = 10.0, 2.0, 2.0


@pytest.fixture(scope="module")
def box():
    return pack_stations(box_stations(L_BOX, B_BOX, D_BOX, n_stations=6, n_points=5))


@pytest.mark.parametrize("T", [0.05, 0.3, 0.8, 1.5, 1.99])
def test_box_upright(box, T):
    """Upright box L x B x D at draft T [Biran ch. 2; R&T ch. 4]:
    V = L B T, B at (L/2, 0, T/2), A_wp = L B, I_T = L B^3/12 (BM = B^2/(12 T)),
    I_L = B L^3/12, S = L (B + 2T), F at (L/2, 0, T), L_wl = L, depth T.
    The polygon is the exact rectangle and every integration rule is exact for
    a prism, so only rounding remains: rtol 1e-12."""
    o = props(box, -T)
    L, B = L_BOX, B_BOX
    V = L * B * T
    A = L * B
    expected = {
        hs.IDX_VOLUME: V,
        hs.IDX_VX: V * L / 2,
        hs.IDX_VZ: V * T / 2,
        hs.IDX_WETTED_AREA: L * (B + 2 * T),
        hs.IDX_WATERPLANE_AREA: A,
        hs.IDX_I_T: L * B**3 / 12,
        hs.IDX_LWL: L,
        hs.IDX_DEPTH: T,
        hs.IDX_AX: A * L / 2,
        hs.IDX_AZ: A * T,
        hs.IDX_I_L: B * L**3 / 12,
    }
    for k, v in expected.items():
        assert o[k] == pytest.approx(v, rel=RND), hs.OUTPUT_NAMES[k]
    assert abs(o[hs.IDX_VY]) < RND * V * B
    assert abs(o[hs.IDX_AY]) < RND * A * B
    assert o[hs.IDX_I_T] / o[hs.IDX_VOLUME] == pytest.approx(B**2 / (12 * T), rel=RND)


@pytest.mark.parametrize("T", [0.7, 1.0, 1.3])
@pytest.mark.parametrize("phi_deg", [-30.0, 2.0, 5.0, 10.0, 20.0, 30.0])
def test_box_wall_sided_gz(box, T, phi_deg):
    """Wall-sided formula GZ = sin(phi) (GM + BM tan^2(phi) / 2) [Biran ch. 6;
    R&T ch. 4], exact for a wall-sided body while neither the deck edge nor
    the bilge (here the bottom corner) crosses the water:
    tan|phi| < min(2T, 2(D - T)) / B.  GZ is computed from the centre of
    buoyancy at constant displacement (z_h solved with brentq to 1e-15 m) as
    GZ = Y_G - Y_B (earth transverse coordinates).  The box section is exact,
    so the only error is the root-finding/rounding: atol 1e-10 m."""
    phi = math.radians(phi_deg)
    L, B, D = L_BOX, B_BOX, D_BOX
    assert math.tan(abs(phi)) < min(2 * T, 2 * (D - T)) / B
    KG = 0.9
    V0 = L * B * T
    zh = z_for_volume(box, V0, 0.0, phi)
    assert zh == pytest.approx(-T * math.cos(phi), abs=1e-12)  # wall-sided draft
    o = props(box, zh, 0.0, phi)
    xb = centre_of_buoyancy(o)
    gz = earth_y((0.0, 0.0, KG), phi) - earth_y(xb, phi)
    BM = B**2 / (12 * T)
    GM = T / 2 + BM - KG
    assert gz == pytest.approx(math.sin(phi) * (GM + 0.5 * BM * math.tan(phi) ** 2), abs=1e-10)
    assert xb[0] == pytest.approx(L / 2, rel=RND)


@pytest.mark.parametrize("theta_deg", [-5.0, -2.0, 1.0, 4.0])
def test_box_trimmed(box, theta_deg):
    """Trimmed box (no end emerging, deck dry): the immersed solid is a right
    prism of trapezoidal profile.  With z_w(x) = (sin th x - z_h)/cos th the
    waterline height on the hull [elementary geometry; Biran ch. 2]:
      V = B/cos th (sin th L^2/2 - z_h L),  V x_B = B/cos th (sin th L^3/3 - z_h L^2/2),
      true waterplane: A_wp = L B / cos th, F at x = L/2, I_L = B (L/cos th)^3 / 12,
      and dV/dz_h = -A_wp [Biran ch. 2-3].
    Section areas are linear in x, for which the trapezoidal rule (V) and the
    linear-exact x-moment rule (V x_B, A x_F, I_L) are exact: rtol 1e-12
    (the central difference of the linear V(z_h) is exact up to rounding:
    rtol 1e-8 for h = 1e-4 m)."""
    th = math.radians(theta_deg)
    L, B, D = L_BOX, B_BOX, D_BOX
    zh = -1.0
    zw = [(math.sin(th) * x - zh) / math.cos(th) for x in (0.0, L)]
    assert all(0.0 < z < D for z in zw)
    o = props(box, zh, th, 0.0)
    c = math.cos(th)
    s = math.sin(th)
    V = B / c * (s * L**2 / 2 - zh * L)
    assert o[hs.IDX_VOLUME] == pytest.approx(V, rel=RND)
    assert o[hs.IDX_VX] == pytest.approx(B / c * (s * L**3 / 3 - zh * L**2 / 2), rel=RND)
    assert o[hs.IDX_WATERPLANE_AREA] == pytest.approx(L * B / c, rel=RND)
    assert o[hs.IDX_AX] / o[hs.IDX_WATERPLANE_AREA] == pytest.approx(L / 2, rel=RND)
    assert o[hs.IDX_I_L] == pytest.approx(B * (L / c) ** 3 / 12, rel=1e-10)
    assert o[hs.IDX_I_T] == pytest.approx(L / c * B**3 / 12, rel=RND)
    assert o[hs.IDX_DEPTH] == pytest.approx(max(zw) * c, rel=RND)
    h = 1e-4
    dv = (props(box, zh + h, th)[0] - props(box, zh - h, th)[0]) / (2 * h)
    assert dv == pytest.approx(-o[hs.IDX_WATERPLANE_AREA], rel=1e-8)


def test_box_metacentric_height_finite_difference(box):
    """GM from the righting moment [R&T ch. 4; Biran ch. 2, 6]: at constant
    displacement, GM = dGZ/dphi at phi = 0 must equal KB + BM - KG with
    KB = T/2, BM = B^2/(12 T) (and BM = I_T/V from the computed waterplane).
    Central difference with d = 1e-3 rad; from the exact wall-sided GZ the
    truncation error is d^2 |3 BM - GM| / 6 (~1e-7 m); root-finding noise
    ~1e-15/d.  Tolerance: twice the truncation error + 1e-10."""
    L, B = L_BOX, B_BOX
    T, KG = 0.8, 0.6
    V0 = L * B * T
    d = 1e-3

    def gz(phi):
        o = props(box, z_for_volume(box, V0, 0.0, phi), 0.0, phi)
        return earth_y((0.0, 0.0, KG), phi) - earth_y(centre_of_buoyancy(o), phi)

    gm_fd = (gz(d) - gz(-d)) / (2 * d)
    o = props(box, -T)
    BM = o[hs.IDX_I_T] / o[hs.IDX_VOLUME]
    assert BM == pytest.approx(B**2 / (12 * T), rel=RND)
    GM = T / 2 + BM - KG
    tol = 2 * d**2 * abs(3 * BM - GM) / 6 + 1e-10
    assert abs(gm_fd - GM) < tol


# ------------------------------------------------------------------------ cylinder
R_CYL, L_CYL = 1.0, 4.0
NP_CYL = 181  # points per half section -> inscribed regular polygon, N = 360 sides
N_SIDES = 2 * (NP_CYL - 1)


@pytest.fixture(scope="module")
def cylinder():
    return pack_stations(circular_stations(L_CYL, R_CYL, n_stations=3, n_points=NP_CYL))


def seg_area(r, d):
    """Area of the part of a disc of radius r below a line at height d from the centre [CRC]."""
    if d <= -r:
        return 0.0
    if d >= r:
        return math.pi * r * r
    a = 2 * math.acos(-d / r)
    return r * r * (a - math.sin(a)) / 2


@pytest.mark.parametrize("d_over_r", [-0.7, -0.3, 0.0, 0.35, 0.8])
@pytest.mark.parametrize("phi_deg", [0.0, 7.0, 25.0, 40.0, 63.0, 90.0, 150.0, -110.0])
def test_cylinder_any_heel(cylinder, d_over_r, phi_deg):
    """Circular cylinder, axis along x, waterline at height d above the axis
    [CRC sec. 4.5; Biran ch. 2 (BM = I_T/V)]: immersed segment of angle
    a = 2 acos(-d/R), V = L R^2 (a - sin a)/2, B on the vertical through the
    axis at b = 4 R sin^3(a/2) / (3 (a - sin a)) below it, waterline chord
    c = 2 R sin(a/2), girth R a, and BM = I_T/V = c^3/(12 A) = b: the metacentre
    is the axis, for ANY heel.

    Tolerances (rigorous, from the discretisation): the section is the regular
    N-gon inscribed in the circle, which contains the disc of radius
    r = R cos(pi/N) (d_r = R - r = 3.8e-5 R for N = 360).  Hence
    A_seg(r) <= A <= A_seg(R), c_r <= c <= c_R and, by monotonicity of the
    perimeter of convex sets, per_r - c_R <= girth <= per_R - c_r; the centroid
    differs from the circle's by at most 2R dA/(A - dA), dA = A_seg(R) - A_seg(r).
    The prism has constant sections: the x-integration is exact."""
    R, L = R_CYL, L_CYL
    d = d_over_r * R
    phi = math.radians(phi_deg)
    zh = -d - math.cos(phi) * R  # earth height of the axis (0, 0, R) is -d
    o = props(cylinder, zh, 0.0, phi)
    r = R * math.cos(math.pi / N_SIDES)
    a_R = 2 * math.acos(-d / R)
    a_r = 2 * math.acos(-d / r)
    A_R, A_r = seg_area(R, d), seg_area(r, d)
    c_R, c_r = 2 * math.sqrt(R * R - d * d), 2 * math.sqrt(r * r - d * d)
    eps = 1e-12

    A = o[hs.IDX_VOLUME] / L
    assert A_r * (1 - eps) <= A <= A_R * (1 + eps)
    assert A == pytest.approx(L * A_R / L, rel=(A_R - A_r) / A_r + eps)
    chord = o[hs.IDX_WATERPLANE_AREA] / L
    assert c_r * (1 - eps) <= chord <= c_R * (1 + eps)
    girth = o[hs.IDX_WETTED_AREA] / L
    assert R * a_R - c_r <= girth * (1 - eps) + 1e-12 and r * a_r - c_R <= girth * (1 + eps)
    assert girth <= R * a_R + c_R - c_r + 1e-12  # per_R - c_r = R a_R + c_R - c_r

    # centre of buoyancy on the vertical through the axis
    tol_c = 2 * R * (A_R - A_r) / (A_r - (A_R - A_r))
    b_circ = 4 * R * math.sin(a_R / 2) ** 3 / (3 * (a_R - math.sin(a_R)))
    up = np.array([0.0, math.sin(phi), math.cos(phi)])  # earth vertical in Rh (th = 0)
    side = np.array([0.0, math.cos(phi), -math.sin(phi)])  # earth horizontal, transverse
    rel = centre_of_buoyancy(o) - np.array([L / 2, 0.0, R])
    assert abs(rel[0]) < 1e-12
    assert abs(rel @ side) < tol_c
    b = -(rel @ up)
    assert b == pytest.approx(b_circ, abs=tol_c)

    # metacentre at the axis: I_T / V = b; I_T/L = chord^3/12 exactly (one segment)
    assert o[hs.IDX_I_T] / L == pytest.approx(chord**3 / 12, rel=1e-9)
    bm_lo = c_r**3 / 12 / A_R
    bm_hi = c_R**3 / 12 / A_r
    bm = o[hs.IDX_I_T] / o[hs.IDX_VOLUME]
    assert bm_lo * (1 - eps) <= bm <= bm_hi * (1 + eps)
    assert bm == pytest.approx(b, abs=(bm_hi - bm_lo) + tol_c)
    assert bm == pytest.approx(b_circ, abs=(bm_hi - bm_lo))
    # waterplane centroid (chord midpoint) on the vertical through the axis too
    f = np.array([o[hs.IDX_AX], o[hs.IDX_AY], o[hs.IDX_AZ]]) / o[hs.IDX_WATERPLANE_AREA]
    relf = f - np.array([L / 2, 0.0, R])
    assert abs(relf @ side) < (c_R - c_r) / 2 + 1e-12
    assert relf @ up == pytest.approx(d, abs=1e-12)
    # deepest point: R + d below the water (axis at depth d), within the polygon sagitta
    assert R + d - (R - r) - 1e-12 <= o[hs.IDX_DEPTH] <= R + d + 1e-12


# -------------------------------------------------------------------------- Wigley
L_W, B_W, T_W, D_W = 30.0, 3.0, 1.875, 3.0


@pytest.fixture(scope="module")
def wigley():
    return pack_stations(wigley_stations(L_W, B_W, T_W, D_W, n_stations=25, n_points=15))


def test_wigley_design_draft(wigley):
    """Wigley hull at its design draft [Wigley 1934]: V = (4/9) L B T,
    A_wp = (2/3) L B, KB = 5T/8, LCB = LCF = L/2.  Both discretisations are
    trapezoidal rules on quadratics (hb is quadratic in x and in z), whose
    error is known exactly: V_h = V (1 - hx^2/4)(1 - hz^2/4), A_h = A (1 - hx^2/4)
    (hx, hz the steps in xi = 2x/L - 1 and zeta = z/T - 1): rtol 1e-12 on
    these; KB is checked to the O(hz^2) bound 5T/8 * hz^2 (its rule is not a
    plain trapezoid); I_T = (B^3/12)(L/2)(32/35) to the trapezoid bound
    2 hx^2 max|f''|/12 / int f, f = (1 - xi^2)^3, max|f''| = 6."""
    ns, npz = 25, 14
    hx = 2.0 / (ns - 1)
    hz = 1.0 / (npz - 1)
    o = props(wigley, -T_W)
    V = 4 / 9 * L_W * B_W * T_W
    assert o[hs.IDX_VOLUME] == pytest.approx(V * (1 - hx**2 / 4) * (1 - hz**2 / 4), rel=RND)
    assert o[hs.IDX_WATERPLANE_AREA] == pytest.approx(2 / 3 * L_W * B_W * (1 - hx**2 / 4), rel=RND)
    xb = centre_of_buoyancy(o)
    assert xb[0] == pytest.approx(L_W / 2, rel=RND)
    assert abs(xb[1]) < 1e-12
    assert xb[2] == pytest.approx(5 * T_W / 8, abs=5 * T_W / 8 * hz**2)
    assert o[hs.IDX_AX] / o[hs.IDX_WATERPLANE_AREA] == pytest.approx(L_W / 2, rel=RND)
    it = B_W**3 / 12 * (L_W / 2) * 32 / 35
    assert o[hs.IDX_I_T] == pytest.approx(it, rel=2 * hx**2 * 6 / 12 / (32 / 35))
    assert o[hs.IDX_LWL] == pytest.approx(L_W, rel=RND)
    assert o[hs.IDX_DEPTH] == pytest.approx(T_W, rel=RND)


def trapz(f, x):
    """Trapezoidal rule (the x-integration rule of the code for V, A_wp, ...)."""
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x)))


def q1(f, x):
    """int interp(f) x dx, exact for f piecewise linear (the code's rule for
    V x_B and A x_F)."""
    x0, x1, f0, f1 = x[:-1], x[1:], f[:-1], f[1:]
    return float(np.sum((x1 - x0) / 6 * (f0 * (2 * x0 + x1) + f1 * (x0 + 2 * x1))))


@pytest.mark.parametrize("axis", ["transverse", "longitudinal"])
def test_wigley_metacentric_height_finite_difference(wigley, axis):
    """GM = KB + BM - KG [R&T ch. 4; Biran ch. 2] versus the slope at zero
    angle of the righting arm of the computed buoyancy at constant
    displacement: GZ_T = Y_G - Y_B (heel), GZ_L = X_B - X_G (trim, G above B).

    Heel: BM = I_T/V holds section by section for polygons and the y/z moments
    use the same trapezoidal rule, so the identity is exact in the discrete
    model; only the finite difference errs.
    Trim: V uses the trapezoidal rule but V x_B the rule exact for linearly
    varying sections (q1), so the discrete identity is GM_L = KB + I*/V - KG with
    I* = q1[c x] - x*_F q1[c], x*_F = trapz(c x)/trapz(c) (c_i the station
    chords, here 2 hb_i(T) from the offsets); checked at FD accuracy, and the
    reported I_L = int c x^2 - (int c x)^2/int c (q-rules) is checked against I*
    to O(h^2): |I_L - I*| < 2 h_xi^2 I* (both second-order rules of one integral).
    FD tolerance: Richardson estimate |GM_fd(d/2) - GM| <= 2 |GM_fd(d) - GM_fd(d/2)|
    (valid for any error order >= 1 in d; polygons make GZ piecewise smooth)."""
    T = 0.9 * T_W  # waterline between offset points
    KG = 1.0
    o0 = props(wigley, -T)
    V0 = o0[hs.IDX_VOLUME]
    xb0 = centre_of_buoyancy(o0)
    g = np.array([xb0[0], 0.0, KG])
    st_x, st_n, st_z, st_hb = wigley
    if axis == "transverse":
        bm = o0[hs.IDX_I_T] / V0

        def gz(a):
            o = props(wigley, z_for_volume(wigley, V0, 0.0, a), 0.0, a)
            return earth_y(g, a) - earth_y(centre_of_buoyancy(o), a)
    else:
        c = np.array([2 * np.interp(T, st_z[i, :st_n[i]], st_hb[i, :st_n[i]])
                      for i in range(st_x.size)])
        x = st_x
        assert o0[hs.IDX_WATERPLANE_AREA] == pytest.approx(trapz(c, x), rel=RND)
        xf_star = trapz(c * x, x) / trapz(c, x)
        i_star = q1(c * x, x) - xf_star * q1(c, x)
        hxi = 2.0 / (st_x.size - 1)
        assert abs(o0[hs.IDX_I_L] - i_star) < 2 * hxi**2 * i_star
        bm = i_star / V0

        def gz(a):
            o = props(wigley, z_for_volume(wigley, V0, a, 0.0), a, 0.0)
            return earth_x(centre_of_buoyancy(o), a) - earth_x(g, a)

    gm = xb0[2] + bm - KG

    def fd(d):
        return (gz(d) - gz(-d)) / (2 * d)

    d = 2e-3
    g1, g2 = fd(d), fd(d / 2)
    assert abs(g2 - gm) <= 2 * abs(g1 - g2) + 1e-9 * max(1.0, bm)
    assert abs(g2 - gm) < 1e-3 * bm  # and the estimate itself is small


# ------------------------------------------------------- identities on a hull with a bulb
def bulb_stations(L=10.0, ns=11):
    """Fin-and-bulb keel + canoe body with tumblehome: non-convex sections
    whose cut by a heeled waterline can consist of several wet lobes."""
    z = np.array([0.0, 0.2, 0.4, 0.5, 1.5, 1.6, 2.0, 2.5, 3.0])
    hb = np.array([0.1, 0.3, 0.3, 0.05, 0.05, 0.8, 1.5, 1.6, 1.4])
    out = []
    for x in np.linspace(0.0, L, ns):
        f = 0.3 + 0.7 * math.sin(math.pi * x / L)
        out.append((float(x), z * (0.8 + 0.2 * f), hb * f))
    return out


@pytest.fixture(scope="module")
def bulb():
    return pack_stations(bulb_stations())


def test_multilobe_cut_exists(bulb):
    """Sanity: at 75 deg heel with the waterline through the fin, a section's
    immersed part has two lobes (bulb and canoe body) — the chord measured by
    the code must then be the sum of two disjoint intervals (< full breadth)."""
    st_x, st_n, st_z, st_hb = bulb
    one = (st_x[5:6], st_n[5:6], st_z[5:6], st_hb[5:6])
    phi = math.radians(75)
    # waterline height w_c (normal to the line) through mid-fin on the low side
    w_fin = math.sin(phi) * (-st_hb[5, 3]) + math.cos(phi) * 0.5 * (st_z[5, 3] + st_z[5, 4])
    # one station -> zero volume, but the hull_properties of a 2-station prism:
    prism = (np.array([0.0, 1.0]), np.repeat(st_n[5:6], 2), np.repeat(st_z[5:6], 2, axis=0),
             np.repeat(st_hb[5:6], 2, axis=0))
    o = props(prism, -w_fin, 0.0, phi)
    # brute-force chord: sample the cut line and test inside-polygon
    n = st_n[5]
    poly = np.array(list(zip(st_hb[5, :n], st_z[5, :n])) + list(zip(-st_hb[5, :n][::-1], st_z[5, :n][::-1])))
    from matplotlib.path import Path

    path = Path(poly)
    s = np.linspace(-5, 5, 400001)
    ys = math.cos(phi) * s + math.sin(phi) * w_fin
    zs = -math.sin(phi) * s + math.cos(phi) * w_fin
    inside = path.contains_points(np.c_[ys, zs])
    runs = np.count_nonzero(np.diff(inside.astype(int)) == 1)
    assert runs >= 2
    chord_bf = inside.sum() * (s[1] - s[0])
    assert o[hs.IDX_WATERPLANE_AREA] == pytest.approx(chord_bf, abs=4 * (s[1] - s[0]))
    assert one[0].size == 1 and props(one, -w_fin, 0.0, phi)[hs.IDX_VOLUME] == 0.0


POSES = [
    (-1.0, 0.0, 0.0),
    (-0.4, 0.03, 0.2),
    (-1.5, -0.1, 0.5),
    (-0.9, 0.05, -0.9),
    (-1.2, 0.2, 1.3),  # 75 deg heel: multi-lobe sections
    (-0.3, -0.25, 1.1),
    (-2.6, 0.1, -0.4),  # deck partly immersed
]


def station_cut(hull, i, zh, th, ph):
    """Chord c_i of station i at the pose, from a unit-length prism of that
    section put at the same waterline (theta = 0, z_h' = -w_c,i)."""
    st_x, st_n, st_z, st_hb = hull
    prism = (np.array([0.0, 1.0]), np.repeat(st_n[i:i + 1], 2),
             np.repeat(st_z[i:i + 1], 2, axis=0), np.repeat(st_hb[i:i + 1], 2, axis=0))
    w_c = (math.sin(th) * st_x[i] - zh) / math.cos(th)
    return props(prism, -w_c, 0.0, ph)[hs.IDX_WATERPLANE_AREA]


@pytest.mark.parametrize("pose", POSES)
def test_derivative_identities(bulb, pose):
    """Identities of hydrostatics [Biran ch. 2-3] checking the waterline cut
    (chord, its centroid) against the immersed volume for ANY section shape
    (lowering the pose by dz adds the slab A_wp dz; rotating adds the wedge
    int (dz0/dangle) dA over the waterplane):
      dV/dz_h = -A_wp,  d(V r_B)/dz_h = -A_wp r_F,
      dV/dph = -cos th A_wp (cos ph y_F - sin ph z_F),
      dV/dth = A_wp X_F  (X_F earth-longitudinal coordinate of F).
    All but the last hold exactly in the discrete model (each section obeys
    them, the x-rules are linear and shared).  For d/dth the discrete
    derivative of the trapezoidal volume is (trapz(c x) - sin th z_h trapz(c))/cos^2 th
    (checked exactly, chords c_i from single-station prisms) while A_wp X_F uses
    the linear-exact moment rule; they differ by trapz(c x) - q1(c) =
    sum (c_{i+1} - c_i) h_i^2 / 6, the quadrature ambiguity (tolerance).
    Central differences, h = 1e-6: the volume is piecewise quadratic in the
    pose between vertex crossings, so the FD error is rounding ~eps V/h ~ 1e-10 V:
    tolerance 1e-6 relative to the scale L B D (x L or B for the moments)."""
    zh, th, ph = pose
    o = props(bulb, zh, th, ph)
    A = o[hs.IDX_WATERPLANE_AREA]
    assert A > 0
    h = 1e-6
    scale_v = 10.0 * 3.2 * 3.0  # L * B * D
    dz = (props(bulb, zh + h, th, ph) - props(bulb, zh - h, th, ph)) / (2 * h)
    tol = 1e-6 * scale_v
    assert dz[hs.IDX_VOLUME] == pytest.approx(-A, abs=tol)
    for iv, ia, lscale in ((hs.IDX_VX, hs.IDX_AX, 10.0), (hs.IDX_VY, hs.IDX_AY, 3.0),
                           (hs.IDX_VZ, hs.IDX_AZ, 3.0)):
        assert dz[iv] == pytest.approx(-o[ia], abs=tol * lscale)
    f = np.array([o[hs.IDX_AX], o[hs.IDX_AY], o[hs.IDX_AZ]]) / A
    dph = (props(bulb, zh, th, ph + h)[0] - props(bulb, zh, th, ph - h)[0]) / (2 * h)
    s_f = math.cos(ph) * f[1] - math.sin(ph) * f[2]
    assert dph == pytest.approx(-math.cos(th) * A * s_f, abs=tol * 3)

    st_x = bulb[0]
    c = np.array([station_cut(bulb, i, zh, th, ph) for i in range(st_x.size)])
    assert A == pytest.approx(trapz(c, st_x) / math.cos(th), rel=1e-12)
    dth = (props(bulb, zh, th + h, ph)[0] - props(bulb, zh, th - h, ph)[0]) / (2 * h)
    exact = (trapz(c * st_x, st_x) - math.sin(th) * zh * trapz(c, st_x)) / math.cos(th) ** 2
    assert dth == pytest.approx(exact, abs=tol * 10)
    ambiguity = abs(float(np.sum(np.diff(c) * np.diff(st_x) ** 2 / 6)))
    assert dth == pytest.approx(A * earth_x(f, th, ph), abs=tol * 10 + ambiguity)


# ----------------------------------------------------------------------- smoothness
def vertex_heights(hull, th, ph):
    """g(p) = z0(p) - z_h over every polygon vertex."""
    st_x, st_n, st_z, st_hb = hull
    g = []
    for i in range(st_x.size):
        n = st_n[i]
        for sg in (1.0, -1.0):
            y = sg * st_hb[i, :n]
            g.append(-math.sin(th) * st_x[i]
                     + math.cos(th) * (math.sin(ph) * y + math.cos(ph) * st_z[i, :n]))
    return np.concatenate(g)


def zoom_jump(f, a, b, n=40):
    """Bisect [a, b] n times, keeping the half with the larger |f(b) - f(a)|;
    returns the final |jump|.  -> 0 for a continuous f, stays >= J at a jump J."""
    fa, fb = f(a), f(b)
    for _ in range(n):
        m = 0.5 * (a + b)
        fm = f(m)
        if abs(fm - fa) >= abs(fb - fm):
            b, fb = m, fm
        else:
            a, fa = m, fm
    return abs(fb - fa)


@pytest.mark.parametrize("hull_name", ["wigley", "bulb", "cylinder"])
@pytest.mark.parametrize("angles", [(0.0, 0.0), (0.05, 0.3), (-0.2, -0.6), (0.1, 1.2)])
def test_emergence_sweep_continuous(hull_name, angles, request):
    """Sweep z_h from deep immersion to clear of the water: V is non-increasing
    with secant slopes bounded by A_wp (dV/dz_h = -A_wp, mean value theorem),
    all outputs are exactly 0 once every vertex is above the water, and every
    output is continuous: at the 6 largest jumps of a 401-point sweep, 40
    bisections (interval / 1e12) must bring the jump below 1e-6 of the output's
    scale (a continuous, here piecewise-Lipschitz, output gives ~1e-12; a
    discontinuity keeps its jump).
    Physical exceptions: a horizontal flat element (flat bottom or deck at
    zero heel and trim) makes the waterplane quantities and the wetted area
    genuinely jump when it reaches the water, and a horizontal keel line
    (theta = 0 for the Wigley/bulb at zero heel and for the cylinder at any
    heel) makes the waterline length jump from 0 to the full length.  In those
    poses only V, V r_B and the depth (always continuous) are checked."""
    hull = request.getfixturevalue(hull_name)
    th, ph = angles
    g = vertex_heights(hull, th, ph)
    z_clear, z_deep = -g.min(), -g.max()
    zs = np.linspace(z_deep - 0.1, z_clear + 0.2, 401)
    outs = np.array([props(hull, z, th, ph) for z in zs])
    V = outs[:, hs.IDX_VOLUME]
    assert V[0] > 0 and np.all(V >= 0.0)
    assert np.all(np.diff(V) <= 1e-12 * V.max())
    dv = np.abs(np.diff(V)) / np.diff(zs)
    awp = outs[:, hs.IDX_WATERPLANE_AREA]
    assert dv.max() <= awp.max() + np.abs(np.diff(awp)).max() + 1e-9 * awp.max()
    assert np.all(outs[zs > z_clear] == 0.0)
    level = th == 0.0 and (ph == 0.0 or hull_name == "cylinder")
    always = (hs.IDX_VOLUME, hs.IDX_VX, hs.IDX_VY, hs.IDX_VZ, hs.IDX_DEPTH)
    for k in (always if level else range(N_OUT)):
        scale = np.abs(outs[:, k]).max()
        if scale < 1e-9:  # identically zero up to rounding (e.g. V y_B upright)
            continue
        jumps = np.abs(np.diff(outs[:, k]))
        for i in np.argsort(jumps)[-6:]:
            j = zoom_jump(lambda z: props(hull, z, th, ph)[k], zs[i], zs[i + 1])
            assert j <= 1e-6 * scale, (hs.OUTPUT_NAMES[k], zs[i], jumps[i], j)


def test_volume_vanishes_continuously(wigley):
    """At the last instant of immersion: with z_v the height beyond which V = 0,
    V(z_v - e) <= e A_wp(z_v - e) (V is the integral of the non-increasing A_wp
    over [z_v - e, z_v]) and A_wp(z_v - e) -> 0, so V vanishes continuously
    (here faster than e).  Beyond the highest vertex every output is exactly 0.
    (Between z_v and that vertex only zero-area end stations - the stem - can
    be wet: V = 0 but the girth, depth and L_wl of the wet stem are > 0.)"""
    th, ph = 0.03, 0.2
    lo, hi = -1.0, 2.0
    assert props(wigley, lo, th, ph)[0] > 0 and props(wigley, hi, th, ph)[0] == 0
    for _ in range(200):
        m = 0.5 * (lo + hi)
        if props(wigley, m, th, ph)[0] > 0:
            lo = m
        else:
            hi = m
    z_v = hi
    prev_a = math.inf
    for e in (1e-1, 1e-2, 1e-3, 1e-4, 1e-5):
        o = props(wigley, z_v - e, th, ph)
        a = o[hs.IDX_WATERPLANE_AREA]
        assert 0 < o[hs.IDX_VOLUME] <= e * a * (1 + 1e-9)
        assert a < prev_a
        prev_a = a
    assert prev_a < 1e-3 * L_W * B_W
    z_top = -vertex_heights(wigley, th, ph).min()
    assert np.all(props(wigley, z_top + 1e-9, th, ph) == 0.0)
    assert np.all(props(wigley, 100.0, 0.0, 0.0) == 0.0)


# ----------------------------------------------------------------------------- table
@pytest.fixture(scope="module")
def wigley_table():
    return build_hydrostatic_table(wigley_stations(L_W, B_W, T_W, D_W, n_stations=25, n_points=15),
                                   x_ref="mid")


def test_table_nodes_match_direct(wigley, wigley_table):
    """The table builder (pre-rotated sections, whole-hull shortcuts) must
    reproduce hull_properties at the nodes, and trilinear at a node returns the
    node: rounding only (rtol 1e-10 of each output's table-wide scale)."""
    tb = wigley_table
    rng = np.random.default_rng(3)
    scale = np.abs(tb.table).reshape(-1, N_OUT).max(axis=0)
    out = np.empty(N_OUT)
    nz, nth, nph = tb.shape
    for _ in range(400):
        i, j, k = rng.integers(nz), rng.integers(nth), rng.integers(nph)
        q = tb.lo + tb.step * np.array([i, j, k])
        direct = props(wigley, tb.z_h(*q), q[1], q[2])
        np.testing.assert_allclose(tb.table[i, j, k], direct, rtol=0, atol=1e-10 * scale.max())
        np.testing.assert_array_less(np.abs(tb.table[i, j, k] - direct), 1e-10 * scale + 1e-300)
        assert trilinear(tb.table, tb.lo, tb.step, *q, out) == 0
        np.testing.assert_allclose(out, tb.table[i, j, k], rtol=1e-12, atol=1e-12 * scale.max())


def test_table_range_covers_immersed_to_clear(wigley, wigley_table):
    """Default z range: every pose of the grid is fully immersed at the lowest
    z node (volume = the full hull volume, constant) and clear at the highest."""
    tb = wigley_table
    full = tb.table[0, :, :, hs.IDX_VOLUME]
    assert np.allclose(full, full.max(), rtol=1e-12)
    assert np.all(tb.table[-1] == 0.0)
    assert tb.step[0] <= 0.05 and tb.step[0] >= 0.02
    assert tb.step[1] == pytest.approx(math.radians(1.0))
    assert tb.step[2] == pytest.approx(math.radians(1.0))
    assert tb.names[hs.IDX_VOLUME] == "volume"
    assert tb.x_ref == pytest.approx(L_W / 2) and tb.z_ref == 0.0


def test_table_default_axis_is_z_h(box):
    """Default reference point (0, 0): the first axis is z_h itself."""
    tb = build_hydrostatic_table(box, n=(30, 3, 5))
    assert tb.x_ref == 0.0 and tb.z_ref == 0.0
    for i, j, k in ((3, 0, 0), (12, 1, 2), (20, 2, 4)):
        q = tb.lo + tb.step * np.array([i, j, k])
        assert tb.z_h(*q) == q[0]
        np.testing.assert_allclose(tb.table[i, j, k], props(box, *q), rtol=1e-10, atol=1e-10)
        vals, flag = tb(*q)
        assert flag == 0
        np.testing.assert_allclose(vals, tb.table[i, j, k], rtol=1e-12, atol=1e-12)


def _second_differences(t):
    """|second difference| of the table along each axis, at every node (the
    boundary nodes take their neighbour's value)."""
    d2 = []
    for ax in range(3):
        a = np.abs(np.diff(t, n=2, axis=ax))
        pad = [(0, 0)] * 4
        pad[ax] = (1, 1)
        d2.append(np.pad(a, pad, mode="edge"))
    return d2


def test_table_interpolation_error_bound(wigley, wigley_table):
    """Trilinear interpolation vs direct evaluation at random poses over the
    whole table domain.  Tensor-product interpolation errs by at most the sum
    of the 1-D errors along each axis (each 1-D interpolant is a convex
    combination).  A 1-D linear interpolant errs by <= h^2 max|f''|/8 for
    smooth f, <= J h/4 across a slope kink J, <= J across a jump J; the table's
    own second differences D2 (~h^2 f'' smooth, >= J h/2 at a kink, ~J at a
    jump) bound all three as  err <= sum_k max|D2_k|  (global max per output,
    plus 1e-9 of the output's scale for rounding)."""
    tb = wigley_table
    t = tb.table
    bound = np.zeros(N_OUT)
    for ax in range(3):
        bound += np.abs(np.diff(t, n=2, axis=ax)).reshape(-1, N_OUT).max(axis=0)
    scale = np.abs(t).reshape(-1, N_OUT).max(axis=0)
    rng = np.random.default_rng(4)
    out = np.empty(N_OUT)
    worst = np.zeros(N_OUT)
    for _ in range(2000):
        q = tb.lo + rng.random(3) * (tb.hi - tb.lo)
        zh = tb.z_h(*q)
        assert hs.hydrostatics_lookup(t, tb.lo, tb.step, tb.x_ref, tb.z_ref, zh, q[1], q[2], out) == 0
        worst = np.maximum(worst, np.abs(out - props(wigley, zh, q[1], q[2])))
    assert np.all(worst <= bound + 1e-9 * scale), (worst, bound)


def test_table_accuracy_operating_range(wigley, wigley_table):
    """Local error bounds in the operating range (5-95 % of the full volume,
    deck dry), from the second differences D2_k at the 8 nodes of the cell
    holding the query point:
      V, V r_B (C^1 in the pose, f'' piecewise continuous):
          err <= 1.25 * (1/8) sum_k max_cell |D2_k|
        (1/8 h^2 max|f''|, with 25 % margin since D2 averages f'' over two cells);
      waterplane quantities, S, depth (continuous with slope kinks where the
      waterline crosses offset points): err <= (1/2) sum_k max_cell |D2_k|
        (kink bound J h/4 with D2 >= J h/2),
    each plus 1e-9 of the output's scale.  L_wl is left to the global bound:
    its ends depend rationally on the station depths (h d_i/(d_i - d_j)),
    which is steep when both are small.
    Usefulness of the default grid (about 5 cm, 1 deg, 1 deg) on this 30 m hull:
    volume error < 0.5 % of V where V > 20 % of the full volume and < 0.2 % of
    the full volume everywhere in the range (measured 0.24 % and 0.09 %).  It
    is dominated by the trim axis (V_thth ~ int c'(x) (x - x_ref)^2 dx, flare
    along the length), so halving the trim step divides it by about 4."""
    tb = wigley_table
    t = tb.table
    st_x, st_n, st_z, st_hb = wigley
    d2 = _second_differences(t)
    scale = np.abs(t).reshape(-1, N_OUT).max(axis=0)
    v_full = t[0, 0, 0, hs.IDX_VOLUME]
    smooth = [hs.IDX_VOLUME, hs.IDX_VX, hs.IDX_VY, hs.IDX_VZ]
    kinked = [k for k in range(N_OUT) if k not in smooth and k != hs.IDX_LWL]
    rng = np.random.default_rng(6)
    out = np.empty(N_OUT)
    n_checked = 0
    worst_rel_v = 0.0
    worst_abs_v = 0.0
    for _ in range(20000):
        q = tb.lo + rng.random(3) * (tb.hi - tb.lo)
        zh, th, ph = tb.z_h(*q), q[1], q[2]
        o = props(wigley, zh, th, ph)
        if not (0.05 * v_full < o[hs.IDX_VOLUME] < 0.95 * v_full):
            continue
        g_deck = [zh - math.sin(th) * st_x[i]
                  + math.cos(th) * (math.sin(ph) * sg * st_hb[i, st_n[i] - 1]
                                    + math.cos(ph) * st_z[i, st_n[i] - 1])
                  for i in range(st_x.size) for sg in (1.0, -1.0)]
        if min(g_deck) <= 0.0:
            continue
        n_checked += 1
        hs.hydrostatics_lookup(t, tb.lo, tb.step, tb.x_ref, tb.z_ref, zh, th, ph, out)
        err = np.abs(out - o)
        idx = np.minimum(((q - tb.lo) / tb.step).astype(int), np.array(tb.shape) - 2)
        cell = tuple(slice(idx[k], idx[k] + 2) for k in range(3))
        local = sum(d2[ax][cell].reshape(-1, N_OUT).max(axis=0) for ax in range(3))
        floor = 1e-9 * scale
        assert np.all(err[smooth] <= 1.25 * local[smooth] / 8 + floor[smooth]), (q, err, local)
        assert np.all(err[kinked] <= 0.5 * local[kinked] + floor[kinked]), (q, err, local)
        if o[hs.IDX_VOLUME] > 0.2 * v_full:
            worst_rel_v = max(worst_rel_v, err[hs.IDX_VOLUME] / o[hs.IDX_VOLUME])
        worst_abs_v = max(worst_abs_v, err[hs.IDX_VOLUME] / v_full)
    assert n_checked > 1000
    assert worst_rel_v < 5e-3  # measured 0.24 %
    assert worst_abs_v < 2e-3  # measured 0.09 % of the full-hull volume


def test_hull_properties_table_shape_and_axes(box):
    """Axis order (z_h, theta, phi) and node placement of hull_properties_table."""
    t = hull_properties_table(*box, -1.0, 0.25, 3, -0.1, 0.1, 2, 0.0, 0.2, 4)
    assert t.shape == (3, 2, 4, N_OUT)
    for i, j, k in ((0, 0, 0), (2, 1, 3), (1, 0, 2)):
        np.testing.assert_allclose(t[i, j, k], props(box, -1.0 + 0.25 * i, -0.1 + 0.1 * j, 0.2 * k),
                                   rtol=1e-12, atol=1e-12)
    # with a reference point the first axis is its earth height q0
    xr, zr = 5.0, 0.7
    t = hull_properties_table(*box, -1.0, 0.25, 3, -0.1, 0.1, 2, 0.0, 0.2, 4, xr, zr)
    for i, j, k in ((0, 0, 0), (2, 1, 3), (1, 0, 2)):
        q0, th, ph = -1.0 + 0.25 * i, -0.1 + 0.1 * j, 0.2 * k
        zh = q0 + math.sin(th) * xr - math.cos(th) * math.cos(ph) * zr
        assert hs.reference_height(zh, th, ph, xr, zr) == pytest.approx(q0, abs=1e-14)
        np.testing.assert_allclose(t[i, j, k], props(box, zh, th, ph), rtol=1e-12, atol=1e-12)


# ------------------------------------------------------------- properties, packing
@settings(max_examples=300, deadline=None)
@given(
    st.floats(-4.0, 4.0),
    st.floats(-0.4, 0.4),
    st.floats(-math.pi, math.pi),
)
def test_invariants_random_pose(zh, th, ph):
    """Invariants at any pose (bulb hull): 0 <= V <= V_full (V_full = V at a
    deeply submerged pose, the same for any attitude), B inside the hull's
    bounding box, S, A_wp, I_T, I_L, L_wl, T >= 0, L_wl <= station range, and
    port/starboard mirror symmetry (phi -> -phi flips V y_B and A y_F only).
    Rounding-level tolerances (1e-9 of the scales)."""
    hull = pack_stations(bulb_stations())
    st_x, st_n, st_z, st_hb = hull
    v_full = props(hull, -100.0)[hs.IDX_VOLUME]
    o = props(hull, zh, th, ph)
    assert np.all(np.isfinite(o))
    v = o[hs.IDX_VOLUME]
    assert -1e-12 <= v <= v_full * (1 + 1e-9)
    for k in (hs.IDX_WETTED_AREA, hs.IDX_WATERPLANE_AREA, hs.IDX_I_T, hs.IDX_I_L, hs.IDX_LWL,
              hs.IDX_DEPTH):
        assert o[k] >= 0.0
    assert o[hs.IDX_LWL] <= (st_x[-1] - st_x[0]) * (1 + 1e-12)
    if v > 1e-9 * v_full:
        b = centre_of_buoyancy(o)
        ymax = st_hb.max()
        assert st_x[0] - 1e-9 <= b[0] <= st_x[-1] + 1e-9
        assert -ymax - 1e-9 <= b[1] <= ymax + 1e-9
        assert st_z.min() - 1e-9 <= b[2] <= st_z.max() + 1e-9
    m = props(hull, zh, th, -ph)
    sign = np.ones(N_OUT)
    sign[[hs.IDX_VY, hs.IDX_AY]] = -1.0
    scale = np.abs(o).max() + 1.0
    np.testing.assert_allclose(m, sign * o, rtol=0, atol=1e-9 * scale)


def test_pack_stations_padding_sorting_and_errors():
    """pack_stations sorts by x, pads with the last point (so the padded tail
    is never read: st_n gives the counts) and rejects bad offsets."""
    sts = [(2.0, [0.0, 1.0, 2.0], [0.0, 0.5, 0.6]), (0.0, [0.0, 1.0], [0.2, 0.4])]
    st_x, st_n, st_z, st_hb = pack_stations(sts)
    np.testing.assert_array_equal(st_x, [0.0, 2.0])
    np.testing.assert_array_equal(st_n, [2, 3])
    assert st_n.dtype == np.int64 and st_z.shape == (2, 3) and st_hb.shape == (2, 3)
    np.testing.assert_array_equal(st_z[0], [0.0, 1.0, 1.0])
    np.testing.assert_array_equal(st_hb[0], [0.2, 0.4, 0.4])
    for bad in (
        [(0.0, [0.0, 0.0], [1.0, 1.0])],  # z not strictly increasing
        [(0.0, [0.0, 1.0], [1.0, -1.0])],  # negative half-breadth
        [(0.0, [0.0, 1.0], [1.0])],  # length mismatch
        [(0.0, [0.0, 1.0], [1.0, 1.0]), (0.0, [0.0, 1.0], [1.0, 1.0])],  # duplicate x
        [],
    ):
        with pytest.raises(ValueError):
            pack_stations(bad)


def test_helpers_geometry():
    """box_stations / circular_stations / wigley_stations conventions: x from
    0 to L, keel at z = 0; the circle's axis at z = R with vertices on it."""
    b = box_stations(4.0, 2.0, 1.0, n_stations=3, n_points=4)
    assert [s[0] for s in b] == [0.0, 2.0, 4.0]
    assert b[0][1][0] == 0.0 and b[0][1][-1] == 1.0 and np.all(b[0][2] == 1.0)
    c = circular_stations(4.0, 0.5, n_stations=2, n_points=9)
    z, hb = c[0][1], c[0][2]
    assert z[0] == 0.0 and z[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(hb**2 + (z - 0.5) ** 2, 0.25, rtol=1e-12)
    w = wigley_stations(10.0, 1.0, 0.6, 1.0, n_stations=5, n_points=7)
    assert np.all(w[0][2] == 0.0) and np.all(w[-1][2] == 0.0)
    assert w[2][2][-2] == pytest.approx(0.5) and w[2][1][-1] == 1.0
