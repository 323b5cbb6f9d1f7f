"""The static stability indices and the heave-pitch eigenvalues of a two-surface toy foiler,
derived by hand (thesis Part III §1.4-1.5, eq. 74-82; strip model of docs/models.md §4).

The toy (tests/data/toy_foiler/toy_foiler.yaml, SOURCE.md there): mass m = 1 t, pitch radius of
gyration 1.5 m; two T-foils on the centre line, strip model, no profile or spray drag
(cd0 = cd2 = 0, C_spray = 0); elevators i = f (front) and r (rear) of chord c = 0.25 m, spans
b_f = 2.0 m and b_r = 1.6 m (S_i = b_i c), at x_f = +2 m and x_r = -4 m from the CG and at the
CG's depth (z_i = 0 in Rb), incidences i_f = 2.2656 deg and i_r = 1.5 deg; vertical blades of
chord 0.2 m; a sail with zero coefficients. Surge, sway, roll and yaw are locked; the trim is
solved at ride height 1 m and the speed U where the two lifts carry the weight at theta = 0.

Hand formulas (first order in the perturbations; q_d = rho U^2 / 2):

* Lift slopes (Helmbold): a_i = a0 A_i / (a0/pi + sqrt(A_i^2 + (a0/pi)^2)), a0 = 6,
  A_i = b_i^2 / S_i (elevator, free at both tips); blades A = 2 span^2 / area.
  C_L,i = a_i i_i and C_D,i = k_i C_L,i^2 with k_i = 1 / (pi 0.9 A_i).
* Trim: the moment balance x_f S_f a_f i_f = |x_r| S_r a_r i_r holds by the choice of i_f, and
  m g = q_d (S_f C_L,f + S_r C_L,r) fixes U: theta = 0 is the equilibrium.
* Strip kernel at a horizontal elevator with the body-frame flow (-U, 0, -e), e = w_b - q x_i
  (w_b the body heave velocity, q the pitch rate): alpha = i - e/U and
  F_z,b = q_d S (C_L - C_D e / U), F_x,b = -q_d S (C_D + C_L e / U); with z_i = 0 only F_z
  has a pitching arm: M_y = -x_i F_z.
* Vstab (eq. 76-79): no sail force, so l_i = x_i: Vstab = |x_r| S_r / (x_f S_f) = 1.6.
* dM_y/d eta5 (eq. 74) at fixed horizontal velocity: a trim theta gives e = U theta, so
  dM_y/dtheta = q_d sum x_i S_i (a_i + C_D,i) (stable, < 0).
* Istab (eq. 80) = 0: fully immersed flat foils have no heave stiffness in the strip model (no
  free-surface effect) and nothing carries a side force, so the leeway does not move either.
* Heel (eq. 82), h = 1 deg, port tack (phi = h): in the heading frame F_y = cos h Y - sin h L
  and F_z = sin h Y + cos h L with Y the blades' side force and L the elevators' lift (both
  body-frame). Iso-F_y: Y = L tan h; the blades (2, wet length d_G / cos h with d_G = 1.5 m the
  CG's depth, body-frame angle lambda cos h) give lambda = L tan h / (q_d a_b A_b cos h), and the
  leeway turns the body-frame flow by e/U = lambda sin h, so
  L = m g - q_d sum S_i (a_i + C_D,i) lambda sin h and F_z = L / cos h. Positive and negative
  heel give opposite signs of the same value: sigma dF_z/dP is odd in sigma here.
* Heave-pitch eigenvalues in (z0, theta, w_b, q): z0_dot = w_b - U theta, theta_dot = q and
  M2 (w_b_dot, q_dot) = (Z_w w_b + Z_q q + Z_theta theta + m U q, M_w w_b + M_q q) with
  Z_w = -q_d/U sum S_i (a_i + C_D,i), Z_q = M_w = q_d/U sum S_i (a_i + C_D,i) x_i and
  M_q = -q_d/U sum S_i (a_i + C_D,i) x_i^2 (from M_y = -x_i F_z,i); Z_theta = D = q_d sum S_i C_D,i is the drag tilted by theta (the
  locked surge's constraint force stays horizontal), m U q the centripetal term of the rigid
  body; M2 the heave-pitch block of m + the eq. 58 added mass of the elevators
  (m_a = pi/4 rho c^2 b along n = (-sin i, 0, cos i): A_zz = sum m_a cos^2 i,
  A_ztheta = -sum m_a x_i cos^2 i, A_thetatheta = sum m_a x_i^2 cos^2 i). One eigenvalue is 0:
  the heave is neutral (Istab = 0).

Tolerances: the hand formulas are first order; the neglected terms are of relative order
alpha^2 (< 3e-3 for the indices that are a derivative of a linear law, smaller where noted) or
the central-difference truncation of dvpp.stability.linearize (relative 1e-6).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.core import layout as L
from dvpp.equilibrium.problem import SteadyProblem
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.state import z0_for_ride_height
from dvpp.stability import linearize
from dvpp.studies.indices import HEEL_STEP, static_indices

BOAT = Path(__file__).parents[1] / "data" / "toy_foiler" / "toy_foiler.yaml"
RHO, G, MASS = 1025.0, 9.81, 1000.0
CHORD, SPANS, X = 0.25, (2.0, 1.6), (2.0, -4.0)
INCIDENCE = (math.radians(2.265588767649479), math.radians(1.5))
BLADE_CHORD, BLADE_SPAN, CG_DEPTH = 0.2, 2.5, 1.5
RIDE_HEIGHT = 1.0


def helmbold(a0, aspect):
    k = a0 / math.pi
    return a0 * aspect / (k + math.sqrt(aspect ** 2 + k ** 2))


def hand():
    """The toy's hand-derived quantities (module docstring)."""
    s = [b * CHORD for b in SPANS]
    a = [helmbold(6.0, b * b / si) for b, si in zip(SPANS, s)]
    k = [1.0 / (math.pi * 0.9 * b * b / si) for b, si in zip(SPANS, s)]
    cl = [ai * ii for ai, ii in zip(a, INCIDENCE)]
    cd = [ki * c * c for ki, c in zip(k, cl)]
    speed = math.sqrt(MASS * G / (0.5 * RHO * sum(si * c for si, c in zip(s, cl))))
    return dict(s=s, a=a, cl=cl, cd=cd, speed=speed, qd=0.5 * RHO * speed ** 2)


@pytest.fixture(scope="module")
def toy():
    h = hand()
    boat = load_boat(BOAT)
    scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                   "dofs": {"locked": ["surge", "sway", "roll", "yaw"]}})
    built = build_model(boat, scenario)
    problem = SteadyProblem(built)
    z0 = float(z0_for_ride_height(RIDE_HEIGHT, 0.0, 0.0, built.tack_sign,
                                  built.main_hull_points_b))
    err, u, fixed, n = problem.solve(dict(boat_speed=h["speed"], leeway=0.0, heel=0.0,
                                          trim=0.0, z0=z0))
    assert err < 1e-12
    eq = problem.finish(u, fixed, n)
    return built, eq, h


def test_trim_is_level_at_the_hand_speed(toy):
    """The hand trim: theta = 0 and the CG 1.5 m deep (ride height 1 m) at speed U."""
    _, eq, h = toy
    assert abs(eq.quantities["trim"]) < 1e-10
    assert eq.quantities["boat_speed"] == pytest.approx(h["speed"], rel=1e-12)
    assert eq.state[L.Z0] == pytest.approx(-CG_DEPTH, abs=1e-9)


def test_vstab_and_surfaces(toy):
    """Eq. 79 with l_i = x_i (no sail force): exact up to round-off."""
    built, eq, h = toy
    ind = static_indices(built, eq)
    assert ind["area_front"] == pytest.approx(h["s"][0], rel=1e-12)
    assert ind["area_rear"] == pytest.approx(h["s"][1], rel=1e-12)
    assert ind["x_front"] == pytest.approx(X[0], abs=1e-9)
    assert ind["x_rear"] == pytest.approx(X[1], abs=1e-9)
    assert ind["cg_shift"] == 0.0
    assert ind["vstab"] == pytest.approx(abs(X[1]) * h["s"][1] / (X[0] * h["s"][0]),
                                         rel=1e-9)
    assert ind["vstab"] == pytest.approx(1.6, rel=1e-9)


def test_dmy_deta5(toy):
    """Eq. 74 against q_d sum x_i S_i (a_i + C_D,i); the central difference (step 1e-3 rad)
    and the first-order formula agree to O(alpha^2) ~ 1e-5 relative (tolerance 1e-4)."""
    built, eq, h = toy
    ind = static_indices(built, eq)
    expected = h["qd"] * sum(x * s * (a + cd) for x, s, a, cd in zip(X, h["s"], h["a"], h["cd"]))
    assert expected < 0.0
    assert ind["dmy_deta5"] == pytest.approx(expected, rel=1e-4)


def test_istab_heave_is_zero(toy):
    """Eq. 80: no heave stiffness and no leeway change (round-off of loads ~1e4 N only)."""
    built, eq, h = toy
    ind = static_indices(built, eq)
    assert abs(ind["istab_heave"]) < 1e-6 * MASS * G
    assert abs(ind["istab_heave_fixed_leeway"]) < 1e-6 * MASS * G
    assert abs(ind["leeway_index_heave"]) < 1e-9


def test_heel_indices(toy):
    """Eq. 82 at h = 1 deg against the hand heel balance (module docstring). The neglected
    terms are O(lambda^2, alpha^2) of the leeway effect (lambda = 7e-4 rad) and O(h^2) of the
    blade angle: tolerance 1 % on the index (whose two parts nearly cancel: 85 and -213 N/rad),
    and 1e-3 on the leeway index."""
    built, eq, hd = toy
    ind = static_indices(built, eq)
    h = HEEL_STEP
    blade_slope = helmbold(6.0, 2.0 * BLADE_SPAN ** 2 / (BLADE_SPAN * BLADE_CHORD))
    blade_area = 2 * BLADE_CHORD * CG_DEPTH / math.cos(h)
    lift0 = MASS * G
    lam = lift0 * math.tan(h) / (hd["qd"] * blade_slope * blade_area * math.cos(h))
    lift = lift0 - hd["qd"] * sum(s * (a + cd) for s, a, cd in zip(hd["s"], hd["a"], hd["cd"])) \
        * lam * math.sin(h)
    expected = (lift / math.cos(h) - lift0) / h
    assert ind["leeway_index_heel_pos"] == pytest.approx(lam / h, rel=1e-3)
    assert ind["leeway_index_heel_neg"] == pytest.approx(-lam / h, rel=1e-3)
    assert ind["istab_heel_pos"] == pytest.approx(expected, rel=1e-2)
    assert ind["istab_heel_neg"] == pytest.approx(-expected, rel=1e-2)


def hand_matrix(built, h):
    """The heave-pitch system matrix in (z0, theta, w_b, q) (module docstring)."""
    u, qd = h["speed"], h["qd"]
    slope = [s * (a + cd) for s, a, cd in zip(h["s"], h["a"], h["cd"])]
    z_w = -qd / u * sum(slope)
    z_q = qd / u * sum(sl * x for sl, x in zip(slope, X))
    m_w = z_q  # M_y = -x_i F_z,i
    m_q = -qd / u * sum(sl * x * x for sl, x in zip(slope, X))
    z_theta = qd * sum(s * cd for s, cd in zip(h["s"], h["cd"]))
    m_a = [0.25 * math.pi * RHO * CHORD ** 2 * b * math.cos(i) ** 2
           for b, i in zip(SPANS, INCIDENCE)]
    iyy = MASS * 1.5 ** 2
    m2 = np.array([[MASS + sum(m_a), -sum(ma * x for ma, x in zip(m_a, X))],
                   [-sum(ma * x for ma, x in zip(m_a, X)),
                    iyy + sum(ma * x * x for ma, x in zip(m_a, X))]])
    forces = np.array([[0.0, z_theta, z_w, z_q + MASS * u], [0.0, 0.0, m_w, m_q]])
    a = np.zeros((4, 4))
    a[0, 2], a[0, 1] = 1.0, -u
    a[1, 3] = 1.0
    a[2:, :] = np.linalg.solve(m2, forces)
    return a


def test_added_mass_is_eq58(toy):
    """The model's heave-pitch added mass is the elevators' eq. 58 (blades add none to it)."""
    built, _, h = toy
    m_a = [0.25 * math.pi * RHO * CHORD ** 2 * b * math.cos(i) ** 2
           for b, i in zip(SPANS, INCIDENCE)]
    gm = built.mass.generalised_mass
    assert gm[2, 2] == pytest.approx(MASS + sum(m_a), rel=1e-12)
    assert gm[2, 4] == pytest.approx(-sum(ma * x for ma, x in zip(m_a, X)), rel=1e-9)
    assert gm[4, 4] == pytest.approx(MASS * 1.5 ** 2 + sum(ma * x * x for ma, x in
                                                            zip(m_a, X)), rel=1e-12)


def test_heave_pitch_eigenvalues(toy):
    """dvpp.stability.linearize against the hand matrix: the same four real eigenvalues, a
    fast heave and a fast pitch root (about -21 and -58 1/s), the slow root of the tilted drag
    (about -2e-4 1/s) and 0 (the neutral heave). Tolerances: 1e-6 relative on the fast roots
    and 1e-4 on the slow one (central differences of linearize, steps 1e-4 to 1e-5, against a
    first-order hand model whose neglected terms are O(alpha^2) of the drag terms); the zero
    root to 1e-8 1/s."""
    built, eq, h = toy
    lin = linearize(built, eq.state, eq.controls, controls=False)
    assert lin.state_names == ["heave", "trim", "heave_velocity", "pitch_rate"]
    lam_code = np.sort(lin.eigenvalues.real)
    lam_hand = np.sort(np.linalg.eigvals(hand_matrix(built, h)).real)
    assert np.all(np.abs(lin.eigenvalues.imag) < 1e-9)
    np.testing.assert_allclose(lam_code[:2], lam_hand[:2], rtol=1e-6)
    assert lam_hand[0] < -50.0 and lam_hand[1] < -20.0
    assert lam_code[2] == pytest.approx(lam_hand[2], rel=1e-4)
    assert -1e-3 < lam_hand[2] < -1e-4
    assert abs(lam_code[3]) < 1e-8 and abs(lam_hand[3]) < 1e-12


# --- Istab at iso-F_y of a canted L-foil (toy_foiler_canted.yaml) ---------------------------
CANTED = BOAT.parent / "toy_foiler_canted.yaml"
GAMMA = math.radians(20.0)
SHAFT_CHORD, SHAFT_SPAN = 0.3, 3.5
ROOT_ABOVE_CG = 2.5  # the roots (hull bottom, z = -0.5 m) above the CG (z = -3 m) [m]
LEEWAY0 = math.radians(4.0)


def _section_normal_force(slope, aspect, q2, alpha, area):
    """Strip-kernel normal force [N] (along z_e) of a wet panel, cd0 = cd2 = 0:
    1/2 rho A q^2 (C_D sin(alpha) + C_L cos(alpha)), C_L = a alpha, C_D = C_L^2 / (pi 0.9 A)."""
    cl = slope * alpha
    cd = cl * cl / (math.pi * 0.9 * aspect)
    return 0.5 * RHO * area * q2 * (cd * math.sin(alpha) + cl * math.cos(alpha))


def canted_hand_forces(speed, z0, leeway):
    """(F_y, F_z) [N] of the canted toy in closed form at CG height ``z0`` and ``leeway``
    (port tack, upright, level; docstring of test_istab_canted_foil)."""
    shaft_aspect = 2.0 * SHAFT_SPAN / SHAFT_CHORD
    blade_aspect = 2.0 * BLADE_SPAN / BLADE_CHORD
    rear_aspect = SPANS[1] / CHORD
    elbow_depth = -(z0 + ROOT_ABOVE_CG - SHAFT_SPAN * math.cos(GAMMA))
    shaft_wet = elbow_depth / math.cos(GAMMA)
    blade_wet = -z0
    u2 = speed * speed
    q2_shaft = u2 * (math.cos(leeway) ** 2 + (math.sin(leeway) * math.cos(GAMMA)) ** 2)
    alpha_shaft = math.atan(math.tan(leeway) * math.cos(GAMMA))
    n_shaft = _section_normal_force(helmbold(6.0, shaft_aspect), shaft_aspect, q2_shaft,
                                    alpha_shaft, SHAFT_CHORD * shaft_wet)
    n_blade = _section_normal_force(helmbold(6.0, blade_aspect), blade_aspect, u2, leeway,
                                    BLADE_CHORD * blade_wet)
    lift_rear = 0.5 * RHO * SPANS[1] * CHORD * u2 * math.cos(leeway) ** 2 \
        * helmbold(6.0, rear_aspect) * INCIDENCE[1]
    return (n_shaft * math.cos(GAMMA) + n_blade,
            n_shaft * math.sin(GAMMA) + lift_rear)


@pytest.fixture(scope="module")
def canted():
    from scipy.optimize import brentq

    speed = hand()["speed"]
    boat = load_boat(CANTED)
    scenario = scenario_from_dict({
        "name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]}})
    built = build_model(boat, scenario)
    problem = SteadyProblem(built)
    z0 = float(z0_for_ride_height(RIDE_HEIGHT, 0.0, 0.0, built.tack_sign,
                                  built.main_hull_points_b))
    err, u, fixed, n = problem.solve(dict(boat_speed=speed, leeway=LEEWAY0, heel=0.0,
                                          trim=0.0, z0=z0))
    assert err < 1e-12
    eq = problem.finish(u, fixed, n)
    z_hand = brentq(lambda z: canted_hand_forces(speed, z, LEEWAY0)[1] - MASS * G, -3.0, -0.5,
                    xtol=1e-14)
    return built, eq, speed, z_hand


def test_canted_trim_by_hand(canted):
    """The heave trim: the canted shaft's lift (F_z = N_shaft sin Gamma, Appendix A) and the rear
    elevator carry the weight; the solver's CG height equals the hand root to 1e-9 m."""
    _, eq, _, z_hand = canted
    assert eq.state[L.Z0] == pytest.approx(z_hand, abs=1e-9)


def test_istab_canted_foil(canted):
    """Istab (eq. 80) of the canted toy in closed form. Upright and level at leeway lambda the
    strip kernel gives (port tack: the water comes from starboard, V = (-U cos l, U sin l, 0)):

    * shaft (normal (0, cos G, sin G)): alpha = atan(tan l cos G), q^2 = U^2 (cos^2 l +
      sin^2 l cos^2 G), normal force N_s = 1/2 rho c l_w q^2 (C_D sin alpha + C_L cos alpha),
      wet length l_w = (elbow depth) / cos G; F_y = N_s cos G, F_z = N_s sin G;
    * blades (normal y): alpha = lambda, q = U, N_b likewise with the wet length -z0 (the
      blade's lower end is at the CG's depth); F_y = N_b;
    * rear elevator: alpha = i_r, q = U cos l: F_z = 1/2 rho S_r U^2 cos^2 l a_r i_r;
    * the level tip (beta = 90 deg + G, no rake), the dry hull and the zero sail: nothing.

    Iso-F_y: lambda(z0 +- h) solved on the closed form (h = 5 cm), Istab = -(F_z(+h) -
    F_z(-h)) / 2h. With the shaft alone the leeway would keep N_s, hence F_z, constant
    (Istab = 0, §1.5's leeway mechanism exactly cancelling the area loss of a canted shaft); the
    blades lose a larger share of their area and make it slightly negative. Tolerance 1e-7
    relative: both sides are the same finite difference, solved to 1e-13 rad."""
    from scipy.optimize import brentq

    built, eq, speed, _ = canted
    ind = static_indices(built, eq)
    h = ind["heave_step"]
    z0 = eq.state[L.Z0]
    fy0, fz0 = canted_hand_forces(speed, z0, LEEWAY0)
    out = []
    for dz in (h, -h):
        lw = brentq(lambda lw_: canted_hand_forces(speed, z0 + dz, lw_)[0] - fy0,
                    LEEWAY0 - 0.1, LEEWAY0 + 0.1, xtol=1e-15)
        out.append((lw, canted_hand_forces(speed, z0 + dz, lw)[1]))
    istab = -(out[0][1] - out[1][1]) / (2 * h)
    leeway_index = (out[0][0] - out[1][0]) / (2 * h)
    fixed = -(canted_hand_forces(speed, z0 + h, LEEWAY0)[1]
              - canted_hand_forces(speed, z0 - h, LEEWAY0)[1]) / (2 * h)
    assert ind["istab_heave"] == pytest.approx(istab, rel=1e-7)
    assert ind["leeway_index_heave"] == pytest.approx(leeway_index, rel=1e-7)
    assert ind["istab_heave_fixed_leeway"] == pytest.approx(fixed, rel=1e-9)
    # at fixed leeway the shaft's lost area is lost lift (Appendix A: -dF_z/dz > 0, here
    # N_s tan(G) / l_w); at iso-F_y the leeway takes nearly all of it back
    assert fixed > 0.0
    assert abs(ind["istab_heave"]) < 0.2 * fixed


def test_vstab_sail_term_eq76(tmp_path):
    """Eq. 76 with a sail force: the toy with a 10 m^2 sail of constant drag coefficient
    (cl = 0, cd = 0.8 at every AWA) in no true wind. The apparent wind is the boat's own,
    -U along x_b (AWA 0), so F_sx = -1/2 rho_air U^2 A cd (a drag), at the CE 5 m above the CG
    (flat = reef = 1: the CE height is not scaled). Then cg_shift = z_CE F_sx / (M g) < 0 and
    Vstab = (|x_r| + d) S_r / ((x_f - d) S_f), d = cg_shift, exact up to round-off. (The state
    is the sail-free toy's trim: the sail's pitching moment unbalances it, which the indices do
    not need.)"""
    import yaml

    h = hand()
    data = yaml.safe_load(BOAT.read_text())
    data["sails"][0]["coefficients"] = "data/drag_sail.csv"
    data["sails"][0]["area"] = "10 m^2"
    (tmp_path / "data").mkdir()
    for f in (BOAT.parent / "data").iterdir():
        (tmp_path / "data" / f.name).write_bytes(f.read_bytes())
    (tmp_path / "data" / "drag_sail.csv").write_text("awa_deg,cl,cd\n0,0.0,0.8\n180,0.0,0.8\n")
    path = tmp_path / "toy_sail.yaml"
    path.write_text(yaml.safe_dump(data))
    scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "0 kn", "twa": "90 deg"},
                                   "dofs": {"locked": ["surge", "sway", "roll", "yaw"]}})
    built = build_model(load_boat(path), scenario)
    problem = SteadyProblem(built)
    z0 = -CG_DEPTH
    eq = problem.finish(np.array([z0, 0.0]), dict(boat_speed=h["speed"], leeway=0.0, heel=0.0,
                                                 trim=0.0, z0=z0), 0)
    ind = static_indices(built, eq)
    drive = -0.5 * 1.225 * h["speed"] ** 2 * 10.0 * 0.8
    shift = 5.0 * drive / (MASS * G)
    assert ind["sail_drive"] == pytest.approx(drive, rel=1e-12)
    assert ind["z_ce"] == pytest.approx(5.0, rel=1e-12)
    assert ind["cg_shift"] == pytest.approx(shift, rel=1e-12)
    assert ind["lever_front"] == pytest.approx(X[0] - shift, rel=1e-12)
    assert ind["lever_rear"] == pytest.approx(-X[1] + shift, rel=1e-12)
    assert ind["vstab"] == pytest.approx((-X[1] + shift) * h["s"][1]
                                         / ((X[0] - shift) * h["s"][0]), rel=1e-12)
