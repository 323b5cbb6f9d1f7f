"""Validation of the wave model: dispersion, Airy kinematics, spectra (thesis §II.2, DNV-RP-C205).

Sources: the finite-depth dispersion numbers of pyoceans/python-oceans (doctest) and rows
solved from omega^2 = g k tanh kh (tests/data/linear_waves/SOURCE.md); DNV-RP-C205 §3.5.5 for
the JONSWAP / Pierson-Moskowitz spectra and their moments; the kinematics against the closed
forms of Airy theory (thesis eq. 28-34; Newman, Marine Hydrodynamics §6.2).
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.core.waves import N_WAVE_COL, WC_OMEGA, elevation_series, phase_scratch, sea_at
from dvpp.environment.waves import (discretise, group_velocity, jonswap_spectrum,
                                    pack_components, pm_spectrum, spectral_moment,
                                    spreading_directions, wave_number, wave_parameters)

DATA = json.loads((Path(__file__).parents[1] / "data" / "linear_waves"
                   / "linear_wave_references.json").read_text())
G = 9.81


@pytest.mark.parametrize("row", DATA["dispersion_exact_table_computed_here"])
def test_finite_depth_dispersion(row):
    """k, c and c_g to the 6-7 digits printed in the reference table."""
    k = wave_number(row["omega"], row["h_m"], G)
    assert k == pytest.approx(row["k"], rel=2e-6)
    assert 2 * math.pi / k == pytest.approx(row["L_m"], rel=2e-6)
    assert group_velocity(row["omega"], row["h_m"], G) == pytest.approx(row["Cg"], rel=2e-6)


def test_python_oceans_doctest():
    """Case 1 of the python-oceans doctest (h = 10 m, T = 5 s), every printed digit."""
    c1 = DATA["dispersion_doctest_python_oceans"]["case1"]
    k = wave_number(c1["omega"], c1["h"], G)
    assert k == pytest.approx(c1["k"], rel=1e-10)
    assert group_velocity(c1["omega"], c1["h"], G) == pytest.approx(c1["Cg"], rel=1e-10)


def test_deep_water_limit():
    """Eq. 30: k = omega^2 / g in deep water, and finite depth tends to it for kh >> 1."""
    w = 0.628319
    assert wave_number(w) == w * w / G
    assert wave_number(w, 2000.0) == pytest.approx(w * w / G, rel=1e-12)
    assert group_velocity(w) == pytest.approx(0.5 * G / w, rel=1e-12)


def _one(amp, omega, alpha, eps, depth=math.inf):
    wave = pack_components([amp], [omega], [alpha], [eps], depth, G)
    return wave, wave_parameters(wave, 1, depth, 0.0)


@pytest.mark.parametrize("depth", [math.inf, 20.0, 5.0])
def test_kinematics_below_surface_closed_form(depth):
    """Velocity, acceleration and dynamic pressure at z < 0 under a trough-free point (eta = 0
    there, so Wheeler stretching is the identity) equal Airy's closed forms (eq. 28-34)."""
    amp, omega, alpha = 0.5, 0.9, math.radians(30.0)
    k = wave_number(omega, depth, G)
    # choose x so that theta = pi/2 (eta = 0), t = 0
    x_along = (0.5 * math.pi) / k
    x0, y0 = x_along * math.cos(alpha), x_along * math.sin(alpha)
    wave, par = _one(amp, omega, alpha, 0.0, depth)
    cs = phase_scratch(wave)
    out = np.zeros(8)
    for z in (-0.5, -2.0, -4.0):
        sea_at(wave, par, x0, y0, z, 0.0, cs, out)
        assert abs(out[0]) < 1e-12
        if math.isinf(depth):
            fc = fs = fp = math.exp(k * z)
        else:
            fc = math.cosh(k * (z + depth)) / math.sinh(k * depth)
            fs = math.sinh(k * (z + depth)) / math.sinh(k * depth)
            fp = math.cosh(k * (z + depth)) / math.cosh(k * depth)
        # theta = pi/2: cos = 0, sin = 1 -> u_h = 0, w = A omega F_s, du_h/dt = A omega^2 F_c
        assert out[1] == pytest.approx(0.0, abs=1e-12)
        assert out[3] == pytest.approx(amp * omega * fs, rel=1e-12)
        assert out[4] == pytest.approx(amp * omega ** 2 * fc * math.cos(alpha), rel=1e-12)
        assert out[5] == pytest.approx(amp * omega ** 2 * fc * math.sin(alpha), rel=1e-12)
        assert out[6] == pytest.approx(0.0, abs=1e-12)
        assert out[7] == pytest.approx(0.0, abs=1e-12)
        assert fp > 0.0


def test_kinematics_at_the_surface_and_wheeler():
    """Under a crest, Wheeler stretching gives at z = eta the linear z = 0 values: u = A omega,
    p_D / (rho g) = A (so that the total pressure -rho g z + p_D vanishes at the surface)."""
    amp, omega = 1.0, 0.628319
    wave, par = _one(amp, omega, 0.0, 0.0)
    cs = phase_scratch(wave)
    out = np.zeros(8)
    sea_at(wave, par, 0.0, 0.0, amp, 0.0, cs, out)  # crest at x = 0, t = 0
    assert out[0] == pytest.approx(amp)
    assert out[1] == pytest.approx(amp * omega, rel=1e-12)
    assert out[7] - amp == pytest.approx(0.0, abs=1e-12)  # p_total/(rho g) = -z + p_D
    # one metre below the crest: the z' = -1 m values
    sea_at(wave, par, 0.0, 0.0, 0.0, 0.0, cs, out)
    k = omega ** 2 / G
    assert out[1] == pytest.approx(amp * omega * math.exp(-k), rel=1e-12)


def test_velocity_is_gradient_of_elevation_in_time():
    """Kinematic consistency: d eta / dt = w at the (stretched) surface, by finite difference."""
    wave, par = _one(0.3, 1.2, 0.7, 0.4, 12.0)
    cs = phase_scratch(wave)
    out = np.zeros(8)
    x0, y0, t, h = 3.0, -2.0, 1.7, 1e-5
    etas = np.zeros(2)
    elevation_series(wave, par, x0, y0, np.array([t - h, t + h]), cs, etas)
    sea_at(wave, par, x0, y0, 0.0, t, cs, out)
    sea_at(wave, par, x0, y0, out[0], t, cs, out)
    assert out[3] == pytest.approx((etas[1] - etas[0]) / (2 * h), rel=1e-6)


@pytest.mark.parametrize("row", DATA["JONSWAP_checks_Hs2_Tp8"])
def test_jonswap_moments_dnv(row):
    """m0 and Tm01/Tp, Tm02/Tp of the DNV-RP-C205 JONSWAP against the reference quadrature
    (0.05 wp .. 30 wp) to 0.2 %, and the published DNV fits to 0.5 % (they are fits)."""
    hs, tp, gamma = row["Hs"], row["Tp"], row["gamma"]
    wp = 2 * math.pi / tp

    def s(w):
        return jonswap_spectrum(w, hs, tp, gamma)
    m0, m1, m2 = (spectral_moment(s, n, 0.05 * wp, 30 * wp, 200001) for n in (0, 1, 2))
    assert m0 == pytest.approx(row["numerical_m0"], rel=2e-3)
    tm01, tm02 = 2 * math.pi * m0 / m1, 2 * math.pi * math.sqrt(m0 / m2)
    assert tm01 / tp == pytest.approx(row["numerical_Tm01_over_Tp"], rel=2e-3)
    assert tm02 / tp == pytest.approx(row["numerical_Tm02_over_Tp"], rel=2e-3)
    assert tm01 / tp == pytest.approx(row["DNV_T1_over_Tp"], rel=5e-3)
    assert tm02 / tp == pytest.approx(row["DNV_Tz_over_Tp"], rel=5e-3)


def test_pm_moments():
    """Pierson-Moskowitz (DNV-RP-C205 eq. 3.5.5.1): m0 = Hs^2/16 exactly (closed form) and
    Tz = Tp / 1.408 (DNV-RP-C205 §3.5.5.2 with gamma = 1: Tz/Tp = 0.7104); quadrature to 0.2 %."""
    hs, tp = 3.0, 9.0
    wp = 2 * math.pi / tp

    def s(w):
        return pm_spectrum(w, hs, tp)
    m0 = spectral_moment(s, 0, 0.05 * wp, 40 * wp, 200001)
    m2 = spectral_moment(s, 2, 0.05 * wp, 40 * wp, 200001)
    assert m0 == pytest.approx(hs * hs / 16.0, rel=2e-3)
    assert 2 * math.pi * math.sqrt(m0 / m2) / tp == pytest.approx(0.7104, rel=3e-3)
    # JONSWAP with gamma = 1 is PM
    w = np.linspace(0.3, 3.0, 50)
    assert np.allclose(jonswap_spectrum(w, hs, tp, 1.0), s(w), rtol=1e-14)


def test_realised_hs_and_seed():
    """A 100-component realisation of JONSWAP Hs 2 m, Tp 8 s, sampled for 3 h at 2 Hz: 4 std(eta)
    within 3 % of Hs (DNV-RP-C205: Hs = 4 sqrt(m0); a 3 h record of ~1700 waves has a
    sampling scatter of sqrt(m0) of about 1 %; the discretisation keeps m0 exactly). Same seed -> the same sea bit for bit, another seed differs."""
    hs, tp = 2.0, 8.0
    wp = 2 * math.pi / tp

    def s(w):
        return jonswap_spectrum(w, hs, tp, 3.3)

    def sea(seed):
        rng = np.random.default_rng(seed)
        omega, amp = discretise(s, 100, rng, 0.2 * wp, 8 * wp)
        alpha = spreading_directions(10.0, 100, rng)
        eps = rng.random(100) * 2 * math.pi
        wave = pack_components(amp, omega, alpha, eps)
        return wave, wave_parameters(wave, 100)

    wave, par = sea(7)
    assert wave.shape == (N_WAVE_COL, 100)
    times = np.arange(0.0, 3 * 3600.0, 0.5)
    eta = np.zeros_like(times)
    elevation_series(wave, par, 10.0, 5.0, times, phase_scratch(wave), eta)
    assert 4.0 * eta.std() == pytest.approx(hs, rel=0.03)
    # frequencies irregular: no two spacings equal (no repetition period)
    d = np.diff(np.sort(wave[WC_OMEGA]))
    assert np.unique(np.round(d, 12)).size == d.size
    wave2, _ = sea(7)
    assert np.array_equal(wave, wave2)
    wave3, _ = sea(8)
    assert not np.array_equal(wave, wave3)


def test_cos2s_spreading_moments():
    """Mean square spread of cos-2s: <theta^2> -> 2 / (s + 1) ... checked against the
    numerical second moment of D itself (the sampler's inverse CDF), to 3 % with 20000 draws."""
    s = 8.0
    th = spreading_directions(s, 20000, np.random.default_rng(3))
    grid = np.linspace(-math.pi, math.pi, 20001)
    d = np.cos(0.5 * grid) ** (2 * s)
    var = np.trapezoid(grid ** 2 * d, grid) / np.trapezoid(d, grid)
    assert abs(th.mean()) < 0.01
    assert th.var() == pytest.approx(var, rel=0.03)
    # circular spread sigma^2 = 2 (1 - r1), r1 = s / (s + 1) for cos-2s (Kuik et al. 1988)
    r1 = np.mean(np.cos(th))
    assert r1 == pytest.approx(s / (s + 1), rel=0.01)


def test_elevation_step_matches_direct_evaluation():
    """The phasor stepping along equally and unequally spaced points (used for strips and
    hull stations) gives the directly evaluated elevation to round-off (1e-12 m)."""
    from dvpp.core.waves import elevation, elevation_step

    rng = np.random.default_rng(5)
    n = 60
    omega = rng.uniform(0.4, 2.5, n)
    wave = pack_components(rng.uniform(0.01, 0.1, n), omega, rng.uniform(-3, 3, n),
                           rng.uniform(0, 6.3, n), 30.0)
    par = wave_parameters(wave, n, 30.0, 0.0)
    cs = phase_scratch(wave)
    ref = phase_scratch(wave)
    t = 12.3
    pts = [(1.0, 2.0), (1.6, 2.4), (2.2, 2.8), (2.8, 3.2), (3.0, 5.0), (3.2, 7.0), (3.4, 9.0)]
    elevation(wave, par, *pts[0], t, cs)
    step = None
    for (xa, ya), (xb, yb) in zip(pts, pts[1:]):
        d = (round(xb - xa, 12), round(yb - ya, 12))
        eta = elevation_step(wave, par, xb - xa, yb - ya, t, cs, d == step)
        step = d
        assert eta == pytest.approx(elevation(wave, par, xb, yb, t, ref), abs=1e-12)
        np.testing.assert_allclose(cs[:2], ref[:2], atol=1e-12)


def test_sin_cos_against_libm():
    """The kernel's polynomial sin/cos within 3e-16 of libm for phases up to 1e6 rad (a
    300 s run at 40 kn in 1 s waves reaches about 3e4 rad)."""
    from numba import njit

    from dvpp.core.waves import sin_cos

    @njit
    def worst(xs):
        e = 0.0
        for x in xs:
            s, c = sin_cos(x)
            e = max(e, abs(s - math.sin(x)), abs(c - math.cos(x)))
        return e

    rng = np.random.default_rng(2)
    for lim in (4.0, 1e3, 1e6):
        assert worst(rng.uniform(-lim, lim, 200000)) < 3e-16
    # the quadrant boundaries
    edges = np.array([j * math.pi / 4 for j in range(-40, 41)])
    assert worst(np.concatenate([edges, np.nextafter(edges, 10), np.nextafter(edges, -10)])) < 3e-16


def test_exp_nonpositive_against_libm():
    """The kernel's polynomial e^x (the depth factors e^{k z}) within one ulp of libm's exp on
    [-700, 0], and held at e^-708 below (a factor of 3e-308 weighs nothing in a sum)."""
    from numba import njit

    from dvpp.core.waves import EXP_FLOOR, exp_nonpositive

    @njit
    def worst_ulps(xs):
        e = 0.0
        for x in xs:
            ref = math.exp(x)
            e = max(e, abs(exp_nonpositive(x) - ref) / (np.spacing(ref)))
        return e

    rng = np.random.default_rng(4)
    for lim in (1.0, 40.0, 700.0):
        assert worst_ulps(-rng.uniform(0.0, lim, 200000)) <= 1.0
    # the reduction's boundaries (x = -(n + 1/2) ln 2) and 0
    edges = -np.arange(0, 60) * math.log(2.0) - 0.5 * math.log(2.0)
    assert worst_ulps(np.concatenate([[0.0, -0.0], edges, np.nextafter(edges, 0.0)])) <= 1.0
    assert abs(exp_nonpositive(-1000.0) - math.exp(EXP_FLOOR)) <= np.spacing(math.exp(EXP_FLOOR))


@pytest.mark.parametrize("depth", [math.inf, 25.0])
def test_simd_and_inlined_component_loops_agree(depth):
    """A sea of 7 components runs the inlined loops, the same 7 plus one of zero amplitude the
    SIMD kernels (dvpp.core.waves, SIMD_MIN_COMPONENTS = 8): the elevation, kinematics and
    pressure agree to round-off. The phases here reach 1e4 rad, and the SIMD kernels form them
    with fused multiply-adds: they differ by about an ulp of the phase (2e-12 rad), hence
    1e-11 of the sums of magnitudes."""
    from dvpp.core.waves import SIMD_MIN_COMPONENTS

    rng = np.random.default_rng(9)
    n = SIMD_MIN_COMPONENTS - 1
    amp, omega = rng.uniform(0.1, 0.6, n), rng.uniform(0.4, 2.0, n)
    alpha, eps = rng.uniform(-3.0, 3.0, n), rng.uniform(0.0, 6.3, n)
    small = pack_components(amp, omega, alpha, eps, depth, G)
    large = pack_components(np.append(amp, 0.0), np.append(omega, 1.0), np.append(alpha, 0.0),
                            np.append(eps, 0.0), depth, G)
    par_s, par_l = wave_parameters(small, n, depth), wave_parameters(large, n + 1, depth)
    out_s, out_l = np.zeros(8), np.zeros(8)
    scale = np.array([1.0] + [2.0 * 9.81] * 6 + [1.0]) * amp.sum()  # |eta|, |u|, |a| bounds
    for _ in range(200):
        x0, y0 = rng.uniform(-3000.0, 3000.0, 2)
        z0, t = rng.uniform(-6.0, 0.5), rng.uniform(0.0, 3000.0)
        sea_at(small, par_s, x0, y0, z0, t, phase_scratch(small), out_s)
        sea_at(large, par_l, x0, y0, z0, t, phase_scratch(large), out_l)
        assert np.all(np.abs(out_s - out_l) <= 1e-11 * scale), (out_s, out_l)
