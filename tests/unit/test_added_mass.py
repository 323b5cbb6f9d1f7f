"""Appendage added mass from the geometry (dvpp.elements.added_mass; thesis §II.4.3 eq. 58:
A_app = pi rho s c^2 / 4 along the plate's normal), carried to the CG with its couplings
A = sum m_a [n; r x n][n; r x n]^T, checked by hand."""

import math

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.elements.added_mass import plate_added_mass, strip_generalised_added_mass
from dvpp.simulation.model import build_model

RHO = 1025.0
CG = np.array([5.0, 0.0, 0.3])  # box boat CG, design frame [m] (tests/conftest.py)


def scenario(tack="port"):
    return ScenarioConfig.model_validate({"name": "s", "wind": {"tws": "0 kn", "twa": "90 deg",
                                                                "tack": tack}})


def test_horizontal_plate_by_hand():
    """One horizontal plate (normal up), chord 0.5 m, span 2 m, at 3 m aft of and 2 m below
    the CG, 1 m to port: eq. 58 in heave, and the couplings r x n = (y, -x, 0)."""
    m = 0.25 * math.pi * RHO * 0.5 ** 2 * 2.0
    assert plate_added_mass(RHO, 0.5, 2.0) == pytest.approx(m, rel=1e-15)
    assert m == pytest.approx(402.52, abs=0.01)
    a = strip_generalised_added_mass(RHO, np.array([-3.0, 1.0, -2.0]), np.array([0, 0, 1.0]),
                                     0.5, 2.0)
    expected = np.zeros((6, 6))
    g = np.array([0, 0, 1.0, 1.0, 3.0, 0])  # heave, roll lever y = 1, pitch lever -x = 3
    expected += m * np.outer(g, g)
    assert np.allclose(a, expected, rtol=1e-14, atol=1e-10)
    assert a[2, 2] == pytest.approx(m) and a[4, 4] == pytest.approx(9.0 * m)
    assert a[2, 4] == pytest.approx(3.0 * m)  # heave up with the stern going up: pitch bow down


def t_rudder_boat(box_boat, extension=1.0):
    """Box boat with one centre T-rudder: blade 1.2 m x 0.3 m (constant chord), elevator
    0.8 m x 0.2 m, no incidence, root 0.2 m below the DWL at x = 1 m."""
    return box_boat(appendages=[{
        "name": "rudder", "kind": "t_rudder", "root": ["1 m", "0 m", "-0.2 m"],
        "extension": extension,
        "blade": {"span": "1.2 m", "chord_root": "0.3 m", "chord_tip": "0.3 m", "n_strips": 6},
        "elevator": {"span": "0.8 m", "chord_root": "0.2 m", "chord_tip": "0.2 m",
                     "n_strips": 4},
    }])


def test_t_rudder_blade_and_elevator_by_hand(box_boat):
    """Vertical blade (normal +y) at a lever arm: sway, roll from its depths, yaw from its
    distance aft, and the sway-roll, sway-yaw, roll-yaw couplings; horizontal elevator: heave,
    pitch, heave-pitch and roll from its spanwise strips. Every term by hand."""
    built = build_model(t_rudder_boat(box_boat), scenario())
    a = built.mass.appendage_added_mass
    x_r = 1.0 - CG[0]  # -4 m: aft of the CG
    m_b = 0.25 * math.pi * RHO * 0.3 ** 2 * 1.2
    z_b = -0.2 - CG[2] - (np.arange(6) + 0.5) * 0.2  # blade strip centres in Rb
    m_e = 0.25 * math.pi * RHO * 0.2 ** 2 * 0.8
    y_e = (np.arange(4) + 0.5) * 0.2 - 0.4
    hand = np.zeros((6, 6))
    # blade: g = [0, 1, 0, -z, 0, x]
    hand[1, 1] = m_b
    hand[1, 3] = hand[3, 1] = -m_b / 6 * z_b.sum()
    hand[1, 5] = hand[5, 1] = m_b * x_r
    hand[3, 3] = m_b / 6 * (z_b ** 2).sum()
    hand[3, 5] = hand[5, 3] = -m_b / 6 * z_b.sum() * x_r
    hand[5, 5] = m_b * x_r ** 2
    # elevator: g = [0, 0, 1, y, -x, 0] (its depth does not enter: r x n has no z term)
    hand[2, 2] += m_e
    hand[2, 4] = hand[4, 2] = -m_e * x_r
    hand[4, 4] += m_e * x_r ** 2
    hand[3, 3] += m_e / 4 * (y_e ** 2).sum()
    hand[2, 3] = hand[3, 2] = m_e / 4 * y_e.sum()  # 0 by symmetry
    hand[3, 4] = hand[4, 3] = -m_e / 4 * y_e.sum() * x_r
    print(np.array2string(a, precision=2))
    assert np.allclose(a, hand, rtol=1e-12, atol=1e-9)
    assert a[2, 2] == pytest.approx(25.76, abs=0.01)  # eq. 58: pi/4 * 1025 * 0.2^2 * 0.8
    assert np.all(np.linalg.eigvalsh(a) > -1e-9)  # positive semi-definite


def test_generalised_mass_and_minv_include_both(box_boat, ultime32):
    """M = M_rb + the boat file's added mass + the appendages' + the sails'; the model's minv is
    its inverse."""
    built = build_model(ultime32, scenario())
    mp = built.mass
    m_rb = np.zeros((6, 6))
    m_rb[:3, :3] = mp.mass * np.eye(3)
    m_rb[3:, 3:] = mp.inertia
    total = m_rb + mp.added_mass + mp.appendage_added_mass + mp.sail_added_mass
    assert not mp.added_mass.any()  # the file sets no extra term (eq. 73 is computed)
    # the sails' roll term is pi/4 rho_air c A z_CE^2 summed over the set (test_sail_added_mass)
    assert mp.sail_added_mass[3, 3] > 1e5
    # regression check of the figure quoted in docs/models.md §4.1 (its validation is the
    # single-plate tests above)
    assert mp.appendage_added_mass[2, 2] == pytest.approx(2057.0, abs=1.0)
    assert np.allclose(built.model.minv @ total, np.eye(6), atol=1e-12)


def test_partly_immersed_and_retracted(box_boat):
    """A board whose root is 0.5 m above the DWL counts its 1.5 m below it: of its five 0.4 m
    strips the first is dry, the second wet over 0.3 m (centred 0.15 m below the DWL), the
    others wet at 0.5, 0.9 and 1.3 m below; extension 0.5 on the T-rudder keeps only the
    blade's lower half out of the hull, and the elevator."""
    board = box_boat(appendages=[{
        "name": "board", "kind": "board", "root": ["5 m", "0 m", "0.5 m"],
        "blade": {"span": "2 m", "chord_root": "0.4 m", "chord_tip": "0.4 m", "n_strips": 5}}])
    a = build_model(board, scenario()).mass.appendage_added_mass
    m = 0.25 * math.pi * RHO * 0.4 ** 2 * 1.5
    assert a[1, 1] == pytest.approx(m, rel=1e-12)
    lengths = np.array([0.3, 0.4, 0.4, 0.4])
    z_rb = -np.array([0.15, 0.5, 0.9, 1.3]) - CG[2]
    m_i = 0.25 * math.pi * RHO * 0.4 ** 2 * lengths
    assert a[3, 3] == pytest.approx((m_i * z_rb ** 2).sum(), rel=1e-12)
    assert a[1, 3] == pytest.approx(-(m_i * z_rb).sum(), rel=1e-12)
    full = build_model(t_rudder_boat(box_boat), scenario()).mass.appendage_added_mass
    half = build_model(t_rudder_boat(box_boat, 0.5), scenario()).mass.appendage_added_mass
    m_b = 0.25 * math.pi * RHO * 0.3 ** 2 * 1.2
    assert half[1, 1] == pytest.approx(0.5 * m_b, rel=1e-12)
    assert half[2, 2] == pytest.approx(full[2, 2], rel=1e-12)  # the elevator, moved up
    assert half[4, 4] == pytest.approx(full[4, 4], rel=1e-12)  # same x lever arm


def test_windward_foil_excluded_and_tacks_mirror(ultime32):
    """The windward L-foil and float rudder are raised (retract_when_windward): they add
    nothing; the starboard-tack matrix is the port-tack one mirrored (y -> -y: sway, roll,
    yaw change sign), A_s = D A_p D with D = diag(1, -1, 1, -1, 1, -1)."""
    a_p = build_model(ultime32, scenario("port")).mass.appendage_added_mass
    a_s = build_model(ultime32, scenario("starboard")).mass.appendage_added_mass
    d = np.diag([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
    assert np.allclose(a_s, d @ a_p @ d, rtol=1e-12, atol=1e-6)
    assert abs(a_p[2, 3]) > 1e3  # heave-roll coupling from the one foil down
    both = ultime32.model_copy(deep=True)
    for app in both.appendages:
        app.retract_when_windward = False
    a_both = build_model(both, scenario("port")).mass.appendage_added_mass
    assert a_both[2, 2] > a_p[2, 2] + 1000.0  # the second foil tip and float elevator
    assert abs(a_both[2, 3]) < 1e-6 * a_both[3, 3]  # symmetric: no heave-roll coupling
