"""2D+t dynamic lift of a hull in the loads loop (dvpp.core.planing_hull).

The wiring (keel points, rotation, signs, units, the split into load and added mass) is checked
exactly against the standalone kernel dvpp.core.planing on immersions computed here from the
geometry; the kernel's own validation is tests/validation/test_planing_2d_t.py.

The ultime32 touch-down (30 kn, deepest keel point 0.1 m in, 3 deg bow up, steady) is compared
with the closed forms of steady planing (Faltinsen 2005 §9.2): the lift is the momentum flux at
the transom U V m_a(T), the heave damping dF/dw = -2 U m_a(T). These hold for any hull whose
sections all enter (V > 0) along a straight keel, with the entry term V Dm_a/Dt of the total
rate Dm_a/Dt = -U dm_a/dx, which the kernel has (dm_a/dzeta V plus the sections' shape change
at fixed immersion). Measured: lift 1.90 kN against 1.79 kN (+6 %), B33 3.25e4 against
2.93e4 N s/m (+11 %); ultime32's keel has rocker, so V is not constant along it and the
m_a DV/Dt term, zero in the closed form, is not. Tolerances 10 % and 15 %. (Before the shape
term the kernel gave +48 % and +25 %.) The figures issue 8 quotes for this case (9.7 kN, A33
30 t, B33 7.6e4 N s/m, 16.5 m wetted) could not be reproduced with any reading of "3 deg bow
up" (this module gives 1.9 kN, 3.7 t, 5.5 m; 1 deg bow up wets 16.3 m).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.core.layout import (B_BAUMGARTE, B_MASS, H_NPS, N_STATE, PS_DZ, PS_HB0, PS_X, PS_Y, PS_Z,
                              THETA, U, W, X0, Z0)
from dvpp.core.loads import accelerations, total_loads
from dvpp.core.model import SeaData, make_scratch
from dvpp.core.planing import (N_PLANING_OUT, PL_A33, PL_A35, PL_A55, PL_FZ, PL_MA_TRANSOM,
                               PL_MY, PL_WET_LENGTH, WAGNER_PILE_UP, planing_loads)
from dvpp.core.planing_hull import hull_planing, invert6
from dvpp.core.rigid_body import body_accelerations
from dvpp.core.frames import rotation_zyx
from dvpp.simulation.model import build_model

KN = 1852.0 / 3600.0
FLUX_TOL = 1.10  # module doc: measured +6 % (the keel's rocker)
B33_TOL = 0.15  # measured +11 %


def scenario():
    return ScenarioConfig.model_validate({"name": "s", "wind": {"tws": "0 kn", "twa": "90 deg",
                                                                "tack": "port"}})


@pytest.fixture(scope="module")
def built(ultime32):
    return build_model(ultime32, scenario())


@pytest.fixture(scope="module")
def built_none(ultime32):
    hulls = [h.model_copy(update={"dynamic_lift": "none"}) for h in ultime32.hulls]
    for new, old in zip(hulls, ultime32.hulls):
        new._stations = old._stations
    return build_model(ultime32.model_copy(update={"hulls": hulls}), scenario())


def touchdown_state(model, immersion=0.1, trim_deg=-3.0, speed=30.0 * KN):
    """Steady planing: upright, ``trim_deg`` (negative: bow up), the central hull's deepest keel
    point ``immersion`` [m] below the calm surface, sailing horizontally at ``speed`` [m/s]
    (body velocity (U cos, 0, U sin) of the trim, so that the earth-vertical speed is 0)."""
    x = np.zeros(N_STATE)
    x[THETA] = math.radians(trim_deg)
    x[U] = speed * math.cos(x[THETA])
    x[W] = speed * math.sin(x[THETA])
    r = np.zeros((3, 3))
    rotation_zyx(0.0, x[THETA], 0.0, r)
    x[Z0] = -immersion - keel_heights(model, r, 0.0).min()
    return x, r


def sea_of(scr, wave_par):
    """The kernels' sea group (dvpp.core.model.SeaData) of the scratch ``scr``."""
    return SeaData(wave_par, scr.wave_cs, scr.strip_probe, scr.fk_probe, scr.plan_probe)


def keel_heights(model, r, z0):
    """Earth heights [m] of the central hull's keel points for the rotation ``r``."""
    n = int(model.hull_par[0, H_NPS])
    sec = model.plan_sec[0, :n]
    return z0 + r[2, 0] * sec[:, PS_X] + r[2, 1] * sec[:, PS_Y] + r[2, 2] * sec[:, PS_Z]


def central(model, scr, x, r):
    load = np.zeros(6)
    a = np.zeros((6, 6))
    wet = hull_planing(0, x, r, model.hull_par, model.plan_sec, 1025.0, 0.0, model.wave,
                       sea_of(scr, model.wave_par), scr.plan_z[0], scr.plan_z[1],
                       scr.plan_work, scr.plan_out, load, a)
    return wet, load, a


def test_wiring_matches_the_kernel(built):
    """The loads-loop wiring gives the standalone kernel's result on the keel immersions computed
    here from the geometry; in steady planing zeta_dot = 0; the force acts along zb at the
    sections, so My = -sum x f and Fx = Fy = Mx = Mz = 0 on the centreline."""
    model = built.model
    scr = make_scratch(model)
    x, r = touchdown_state(model)
    wet, load, a = central(model, scr, x, r)
    assert wet
    n = int(model.hull_par[0, H_NPS])
    sec = model.plan_sec[0, :n]
    zeta = -keel_heights(model, r, x[Z0])
    assert np.allclose(scr.plan_z[0, :n], zeta, rtol=0.0, atol=1e-12)
    assert np.abs(scr.plan_z[1, :n]).max() < 1e-12
    out = np.zeros(N_PLANING_OUT)
    planing_loads(np.ascontiguousarray(sec[:, PS_X]), zeta, np.zeros(n),
                  np.ascontiguousarray(sec[:, PS_HB0:]), np.ascontiguousarray(sec[:, PS_DZ]),
                  WAGNER_PILE_UP, 1025.0, x[U], np.zeros((4, n)), out)
    assert load[2] == pytest.approx(out[PL_FZ], rel=1e-12)
    assert load[4] == pytest.approx(out[PL_MY], rel=1e-12)
    assert a[2, 2] == out[PL_A33] and a[2, 4] == out[PL_A35] and a[4, 4] == out[PL_A55]
    assert load[0] == load[1] == load[5] == 0.0 and abs(load[3]) < 1e-9
    assert a[3, 3] == pytest.approx(0.0, abs=1e-9)


def test_central_hull_touching_down_at_30_kn(built):
    """Touch-down at 30 kn, 0.1 m, 3 deg bow up (module doc for the tolerances)."""
    model = built.model
    scr = make_scratch(model)
    x, r = touchdown_state(model)
    _, load, a = central(model, scr, x, r)
    ma_t = scr.plan_out[PL_MA_TRANSOM]
    v_t = scr.plan_work[1, int(model.hull_par[0, H_NPS]) - 1]
    flux = x[U] * v_t * ma_t  # steady-planing lift: the momentum flux at the transom
    lift = load[2]
    assert flux < lift < FLUX_TOL * flux
    # wetted length: the keel, straight-ish aft, from the transom to where it leaves the
    # water, 0.1 m / tan(3 deg) = 1.9 m for a straight keel; the rocker makes it longer
    assert 1.9 < scr.plan_out[PL_WET_LENGTH] < 8.0
    # the lift acts aft of the CG (the transom is in): a bow-down moment, My > 0 (x fwd, z up)
    assert load[4] > 0.0
    # added mass: A33 = int m_a dx, bounded by m_a(transom) times the wetted length (m_a grows
    # aft), A55 ~ A33 x^2 of the wetted part, A35 = -int m_a x dx > 0 (wet part aft of the CG)
    assert 0.3 * ma_t * scr.plan_out[PL_WET_LENGTH] < a[2, 2] < ma_t * scr.plan_out[PL_WET_LENGTH]
    assert a[2, 4] > 0.0 and a[4, 4] > 0.0
    assert a[2, 4] ** 2 <= a[2, 2] * a[4, 4]  # positive semi-definite
    # heave damping B33 = -dFz/dw by central difference on the body's heave velocity
    dw = 0.01
    xp, xm = x.copy(), x.copy()
    xp[W] += dw
    xm[W] -= dw
    b33 = -(central(model, scr, xp, r)[1][2] - central(model, scr, xm, r)[1][2]) / (2.0 * dw)
    assert b33 == pytest.approx(2.0 * x[U] * ma_t, rel=B33_TOL)


def test_in_the_loads_and_the_accelerations(built, built_none):
    """Wet: the loads differ from the hull without dynamic lift by exactly the 2D+t load, and
    the accelerations solve (M + A_planing) nu_dot = F."""
    m1, m0 = built.model, built_none.model
    s1, s0 = make_scratch(m1), make_scratch(m0)
    x, r = touchdown_state(m1)
    ctrl = built.control_base.copy()
    tau1, tau0 = np.zeros(6), np.zeros(6)
    total_loads(0.0, x, ctrl, m1, s1, False, tau1)
    total_loads(0.0, x, ctrl, m0, s0, False, tau0)
    _, load, a = central(m1, make_scratch(m1), x, r)
    assert s1.hull_wet[0] == 1.0 and s0.hull_wet[0] == 0.0
    assert np.allclose(tau1 - tau0, load, rtol=0.0, atol=1e-6 * np.abs(load).max())
    assert np.allclose(s1.hull_a, a)  # the floats are dry at zero heel
    accelerations(0.0, x, ctrl, m1, s1, False)
    accelerations(0.0, x, ctrl, m0, s0, False)
    # the rigid-body solve with the state's inverse (M + A_planing)^-1 (and the scenario's locks)
    acc = np.zeros(6)
    body_accelerations(x, s1.tau, m1.body[B_MASS], m1.inertia, np.linalg.inv(m1.gmass + a),
                       m1.locked, s1.lock_value, m1.body[B_BAUMGARTE], np.zeros((6, 6)),
                       np.zeros((6, 8)), acc)
    assert np.allclose(s1.acc, acc, rtol=1e-12, atol=1e-12)
    assert np.allclose(np.linalg.inv(m0.gmass), m0.minv, rtol=1e-12, atol=1e-16)
    assert s1.acc[2] != s0.acc[2]


def test_dry_hull_is_bit_identical(built, built_none):
    """Flying (every keel point above the surface): loads and accelerations bit for bit the
    same as without dynamic lift, and the constant inverse is used."""
    m1, m0 = built.model, built_none.model
    s1, s0 = make_scratch(m1), make_scratch(m0)
    x, _ = touchdown_state(m1, immersion=-0.3)
    ctrl = built.control_base.copy()
    for sc, m in ((s1, m1), (s0, m0)):
        accelerations(0.0, x, ctrl, m, sc, True)
    assert s1.hull_wet[0] == 0.0
    assert np.array_equal(s1.tau, s0.tau) and np.array_equal(s1.acc, s0.acc)
    assert np.array_equal(s1.elem, s0.elem)
    # after a wet evaluation the next dry one is clean again
    xw, _ = touchdown_state(m1)
    accelerations(0.0, xw, ctrl, m1, s1, False)
    assert s1.hull_wet[0] == 1.0
    accelerations(0.0, x, ctrl, m1, s1, True)
    assert s1.hull_wet[0] == 0.0 and not s1.hull_a.any()
    assert np.array_equal(s1.acc, s0.acc)


def test_invert6_against_numpy():
    rng = np.random.default_rng(3)
    b = rng.normal(size=(6, 6))
    m = b @ b.T + 6.0 * np.eye(6)
    a = np.zeros((6, 6))
    a[2, 2], a[2, 4], a[4, 2], a[4, 4] = 3.0, -1.0, -1.0, 5.0
    out = np.zeros((6, 6))
    invert6(m, a, np.zeros((6, 12)), out)
    assert np.allclose(out, np.linalg.inv(m + a), rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("kernel", [hull_planing, invert6], ids=lambda k: k.py_func.__name__)
def test_kernels_compile_without_reference_counting(kernel):
    """Called from the loads loop: compiled as hot kernels (dvpp.core.jit, test_hot_kernels)."""
    from numba.core.compiler import Flags

    flags = Flags()
    kernel.targetdescr.options.parse_as_flags(flags, kernel.targetoptions)
    assert flags.nrt is False


def test_hull_probes_never_prove_a_wet_hull_dry(ultime32):
    """dvpp.core.planing_hull.proved_dry is a proof (the surface moves at most sum A k per
    metre and sum A omega per second from a probe, dvpp.core.waves "Probes"): over 300 states
    of ultime32 in the JONSWAP sea of scenarios/jonswap.yaml, from clear of the water to
    touching down, each hull is evaluated once (which leaves probes at its keel-line nodes)
    and then at a state up to 0.2 m higher or lower, up to 0.5 m further along x0 and up to
    0.05 s later. With those probes hull_planing gives bit for bit what it gives with none
    (every hull within reach evaluated), and the probes do prove hulls dry and leave wet ones
    to the evaluation (so the check can fail both ways)."""
    from dvpp.core.waves import PR_T
    from dvpp.run import load_case

    repo = Path(__file__).resolve().parents[2]
    _, sc = load_case(repo / "boats" / "ultime32.yaml", repo / "scenarios" / "jonswap.yaml")
    model = build_model(ultime32, sc).model

    def planing(h, x, r, t, scr, load, a):
        return hull_planing(h, x, r, model.hull_par, model.plan_sec, 1025.0, t, model.wave,
                            sea_of(scr, model.wave_par), scr.plan_z[0], scr.plan_z[1],
                            scr.plan_work, scr.plan_out, load, a)

    rng = np.random.default_rng(7)
    n_proved = n_wet = 0
    for _ in range(300):
        x, r = touchdown_state(model, immersion=rng.uniform(-3.0, 0.3),
                               trim_deg=rng.uniform(-4.0, 2.0))
        x[X0] = rng.uniform(-200.0, 200.0)
        t = rng.uniform(20.0, 300.0)
        moved = x.copy()
        moved[Z0] += rng.uniform(-0.2, 0.2)
        moved[X0] += rng.uniform(0.0, 0.5)
        t_moved = t + rng.uniform(0.0, 0.05)
        for h in range(model.hull_par.shape[0]):
            kept = make_scratch(model)
            planing(h, x, r, t, kept, np.zeros(6), np.zeros((6, 6)))
            probed = np.any(kept.plan_probe[:, PR_T] == t)  # the hull was within reach
            outs = []
            for scr in (kept, make_scratch(model)):
                load, a = np.zeros(6), np.zeros((6, 6))
                outs.append((planing(h, moved, r, t_moved, scr, load, a), load, a))
            assert outs[0][0] == outs[1][0]
            np.testing.assert_array_equal(outs[0][1], outs[1][1])
            np.testing.assert_array_equal(outs[0][2], outs[1][2])
            n_wet += outs[0][0]
            n_proved += probed and not np.any(kept.plan_probe[:, PR_T] == t_moved)
    print(f"wet {n_wet}, proved dry on the probes {n_proved}")
    assert n_wet > 20 and n_proved > 50


def touching_state_in_waves(model, rng):
    """(x, r_0b, t): a random state of ultime32 near the surface (immersion -0.5 to 0.5 m,
    trim -6 to 3 deg, heel up to 10 deg, some roll and pitch rate, anywhere within 200 m
    along x0) at a random time after the ramp-in of scenarios/jonswap.yaml."""
    x, r = touchdown_state(model, immersion=rng.uniform(-0.5, 0.5),
                           trim_deg=rng.uniform(-6.0, 3.0))
    heel = math.radians(rng.uniform(-10.0, 10.0))
    x[3] = heel
    rotation_zyx(heel, x[THETA], 0.0, r)
    x[X0] = rng.uniform(-200.0, 200.0)
    x[W + 1] = rng.uniform(-0.2, 0.2)
    return x, r, rng.uniform(20.0, 300.0)


def test_keel_surface_from_the_chord_line_is_the_keel_points_to_second_order(ultime32):
    """In waves hull_planing evaluates the surface on the keel's chord line, at nodes every
    node_stride sections with cubic Hermite interpolation between them, and moves eta and
    d eta/dt to each keel point's horizontal position o by their slopes (module doc of
    dvpp.core.planing_hull). Against the sea summed here with numpy at the keel points
    themselves (theta = k (x cos a + y sin a) - omega t + eps, ramp 1), over 300 states of
    ultime32 in the JONSWAP sea of scenarios/jonswap.yaml (heel up to 10 deg, trim -6 to 3 deg),
    zeta and zeta_dot agree within Taylor's remainder of the first-order move,
    1/2 sum(A k^2) |o|^2 and 1/2 sum(A omega k^2) |o|^2, plus the interpolation's bounds
    (node_stride: Hermite's remainder, (s ds)^4 / 384 times the fourth derivatives' bounds),
    plus 1e-10 of round-off (the phases advance by up to 128 complex multiplications).
    A hull within reach that keel_surface proves dry from its nodes' values has, by the same
    bounds, no section under the true surface."""
    from dvpp.core.planing_hull import node_stride
    from dvpp.core.waves import PR_T, WC_A, WC_CX, WC_CY, WC_EPS, WC_K, WC_OMEGA
    from dvpp.run import load_case

    repo = Path(__file__).resolve().parents[2]
    _, sc = load_case(repo / "boats" / "ultime32.yaml", repo / "scenarios" / "jonswap.yaml")
    model = build_model(ultime32, sc).model
    wave = model.wave
    amp, om, k = wave[WC_A], wave[WC_OMEGA], wave[WC_K]
    curv_eta, curv_rate = 0.5 * np.sum(amp * k * k), 0.5 * np.sum(amp * om * k * k)
    rng = np.random.default_rng(11)
    n_checked = n_proved = 0
    worst = 0.0
    for _ in range(300):
        x, r, t = touching_state_in_waves(model, rng)
        for h in range(model.hull_par.shape[0]):
            scr = make_scratch(model)
            scr.plan_z[:] = np.nan
            hull_planing(h, x, r, model.hull_par, model.plan_sec, 1025.0, t, model.wave,
                         sea_of(scr, model.wave_par), scr.plan_z[0], scr.plan_z[1],
                         scr.plan_work, scr.plan_out, np.zeros(6), np.zeros((6, 6)))
            n = int(model.hull_par[h, H_NPS])
            if not np.any(scr.plan_probe[:, PR_T] == t):
                continue  # out of reach of the sum of the amplitudes: no pass at the nodes
            sec = model.plan_sec[h, :n]
            pts = (x[:3, None] + r @ np.stack([sec[:, PS_X], sec[:, PS_Y], sec[:, PS_Z]]))
            theta = (k[:, None] * (pts[0] * wave[WC_CX, :, None] + pts[1] * wave[WC_CY, :, None])
                     - om[:, None] * t + wave[WC_EPS, :, None])
            eta = np.sum(amp[:, None] * np.cos(theta), axis=0)
            eta_t = np.sum((amp * om)[:, None] * np.sin(theta), axis=0)
            nu = x[U:U + 6]
            vel = nu[:3, None] + np.cross(nu[3:], np.stack([sec[:, PS_X], sec[:, PS_Y],
                                                           sec[:, PS_Z]]).T).T
            zeta = eta - pts[2]
            zeta_dot = eta_t - r[2] @ vel
            rz_line = sec[0, PS_Z] + (sec[-1, PS_Z] - sec[0, PS_Z]) * (
                (sec[:, PS_X] - sec[0, PS_X]) / (sec[-1, PS_X] - sec[0, PS_X]))
            o2 = (sec[:, PS_Z] - rz_line) ** 2 * (r[0, 2] ** 2 + r[1, 2] ** 2)
            stride, eta_bound, rate_bound = node_stride(h, model.hull_par, model.wave_par)
            assert stride == 4  # 1 m between nodes in this sea (test_node_stride)
            if np.isnan(scr.plan_z[0, 0]):  # proved dry from the nodes' values
                assert np.all(zeta <= curv_eta * o2 + eta_bound + 1e-10)
                n_proved += 1
                continue
            err = np.abs(scr.plan_z[0, :n] - zeta)
            assert np.all(err <= curv_eta * o2 + eta_bound + 1e-10)
            assert np.all(np.abs(scr.plan_z[1, :n] - zeta_dot)
                          <= curv_rate * o2 + rate_bound + 1e-10)
            worst = max(worst, err.max())
            n_checked += 1
    print(f"worst zeta error {worst:.2e} m over {n_checked} hulls; {n_proved} proved dry")
    assert n_checked > 100 and n_proved > 20
    assert 0.0 < worst < 1e-3  # the documented "a few 1e-4 m" (module doc)


def test_node_stride_interpolation_against_every_section_summed(ultime32):
    """dvpp.core.planing_hull.node_stride and keel_surface: the sea summed at nodes every
    s sections and interpolated (cubic Hermite) between them, against the same pass with
    every section a node (s = 1, forced by an infinite sum(A k^4)), over 300 states of ultime32 in the JONSWAP sea of scenarios/jonswap.yaml.

    - The stride and its bounds are Hermite's remainder (h^4 / 384 max |f''''|, e.g.
      de Boor, A Practical Guide to Splines, 2001, ch. II) with the fourth derivatives bounded
      by the sea's sums, recomputed here with numpy: s = 4 (1 m between nodes) in this sea,
      8 (the most) in the long regular wave of scenarios/head_seas.yaml, 1 in a sea 10^4
      times steeper in k^4.
    - zeta and zeta_dot differ by at most those bounds (0.8 mm and 2.8 mm/s here), by
      round-off at the nodes, and by something at the sections between them (the
      interpolation is really used)."""
    from dvpp.core.planing_hull import MAX_NODE_STRIDE, NODE_TOL_ETA, node_stride
    from dvpp.core.waves import WC_A, WC_K, WC_OMEGA, WP_K4, WP_K5
    from dvpp.run import load_case

    repo = Path(__file__).resolve().parents[2]
    _, sc = load_case(repo / "boats" / "ultime32.yaml", repo / "scenarios" / "jonswap.yaml")
    model = build_model(ultime32, sc).model
    wave = model.wave
    amp, k, om = wave[WC_A], wave[WC_K], wave[WC_OMEGA]
    bounds = {}
    for h in range(model.hull_par.shape[0]):
        n = int(model.hull_par[h, H_NPS])
        sec = model.plan_sec[h, :n]
        line = sec[0, PS_Z] + (sec[-1, PS_Z] - sec[0, PS_Z]) * (
            (sec[:, PS_X] - sec[0, PS_X]) / (sec[-1, PS_X] - sec[0, PS_X]))
        off_max = np.abs(sec[:, PS_Z] - line).max()
        ds = math.hypot(sec[-1, PS_X] - sec[0, PS_X], sec[-1, PS_Z] - sec[0, PS_Z]) / (n - 1)
        length4 = (4 * ds) ** 4 / 384.0
        expected = (length4 * np.sum(amp * (k ** 4 + off_max * k ** 5)),
                    length4 * np.sum(amp * om * (k ** 4 + off_max * k ** 5)))
        stride, eta_bound, rate_bound = node_stride(h, model.hull_par, model.wave_par)
        assert stride == 4
        np.testing.assert_allclose((eta_bound, rate_bound), expected, rtol=1e-12)
        assert eta_bound <= NODE_TOL_ETA
        steep = model.wave_par.copy()
        steep[WP_K4] *= 1e4
        assert node_stride(h, model.hull_par, steep) == (1, 0.0, 0.0)
        bounds[h] = (eta_bound, rate_bound)
    _, head = load_case(repo / "boats" / "ultime32.yaml", repo / "scenarios" / "head_seas.yaml")
    head_model = build_model(ultime32, head).model
    assert node_stride(0, head_model.hull_par, head_model.wave_par)[0] == MAX_NODE_STRIDE

    par_nodes = model.wave_par
    par_every = par_nodes.copy()
    par_every[WP_K4] = par_every[WP_K5] = math.inf  # every section a node
    rng = np.random.default_rng(5)
    worst = np.zeros(2)
    worst_node = 0.0
    n_checked = 0
    for _ in range(300):
        x, r, t = touching_state_in_waves(model, rng)
        for h in range(model.hull_par.shape[0]):
            n = int(model.hull_par[h, H_NPS])
            z = []
            for par in (par_nodes, par_every):
                scr = make_scratch(model)
                scr.plan_z[:] = np.nan
                hull_planing(h, x, r, model.hull_par, model.plan_sec, 1025.0, t, model.wave,
                             sea_of(scr, par), scr.plan_z[0], scr.plan_z[1], scr.plan_work,
                             scr.plan_out, np.zeros(6), np.zeros((6, 6)))
                z.append(scr.plan_z[:, :n].copy())
            if np.isnan(z[0][0, 0]) or np.isnan(z[1][0, 0]):
                continue  # out of reach of the sum of the amplitudes, or proved dry at the nodes
            diff = np.abs(z[0] - z[1])
            assert np.all(diff[0] <= bounds[h][0] + 1e-10)
            assert np.all(diff[1] <= bounds[h][1] + 1e-10)
            nodes = np.r_[np.arange(0, n, 4), n - 1]
            worst_node = max(worst_node, diff[:, nodes].max())
            worst = np.maximum(worst, diff.max(axis=1))
            n_checked += 1
    print(f"worst zeta {worst[0]:.2e} m, zeta_dot {worst[1]:.2e} m/s, at nodes {worst_node:.1e}")
    assert n_checked > 100
    assert worst_node < 1e-10
    assert worst[0] > 1e-6 and worst[1] > 1e-6
