"""Sail added mass (dvpp.elements.added_mass.sail_added_mass; thesis §II.7 eq. 73:
A_sail = -pi/4 rho_air c A_sail z_CE, the sway-roll term of a flat plate of mean chord c in the
centre plane lumped at its centre of effort), checked by hand and on the ultime32 sail plan."""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.elements.added_mass import sail_added_mass, sail_generalised_added_mass, sail_mean_chord
from dvpp.elements.mass import mass_properties

RHO_AIR = 1.225
REPO = Path(__file__).resolve().parents[2]


def test_one_sail_by_hand():
    """A 400 m^2 sail, 33 m high (c = 12.12 m), CE 0.5 m aft of and 14 m above the CG."""
    c = sail_mean_chord(400.0, 33.0)
    assert c == pytest.approx(400.0 / 33.0)
    m_a = math.pi / 4.0 * RHO_AIR * c * 400.0
    a = sail_generalised_added_mass(RHO_AIR, 400.0, 33.0, [-0.5, 0.0, 14.0])
    # eq. 73 as printed is the sway-roll coupling, negative (zb up: a roll to starboard, p > 0,
    # moves the CE to starboard, -yb)
    assert a[1, 3] == pytest.approx(-math.pi / 4.0 * RHO_AIR * c * 400.0 * 14.0, rel=1e-14)
    assert a[1, 1] == pytest.approx(m_a, rel=1e-14)
    assert a[3, 3] == pytest.approx(m_a * 14.0 ** 2, rel=1e-14)
    assert a[5, 5] == pytest.approx(m_a * 0.25, rel=1e-14)
    assert a[1, 5] == pytest.approx(-0.5 * m_a, rel=1e-14)  # g_yaw = x_CE
    assert a[3, 5] == pytest.approx(-14.0 * -0.5 * m_a, rel=1e-14)
    # nothing in surge, heave or pitch: the plate's normal is yb
    for i in (0, 2, 4):
        assert not a[i].any() and not a[:, i].any()
    assert np.allclose(a, a.T, rtol=0.0, atol=0.0)
    assert np.linalg.eigvalsh(a).min() >= -1e-9 * a.max()


def test_sails_sum_and_follow_the_cg():
    boat = load_boat(REPO / "boats" / "ultime32.yaml")
    sails = boat.sails_in_set("upwind")
    cg = np.array([13.0, 0.0, 1.5])
    total = sail_added_mass(sails, cg, RHO_AIR)
    parts = sum(sail_generalised_added_mass(RHO_AIR, s.area, s.effective_height,
                                            np.asarray(s.ce) - cg) for s in sails)
    assert np.allclose(total, parts, rtol=1e-14)
    lower = sail_added_mass(sails, cg + [0.0, 0.0, 1.0], RHO_AIR)
    assert lower[3, 3] < total[3, 3]  # a higher CG: shorter lever arms


def test_ultime32_figures():
    """The figures quoted in docs/models.md (main 400 m^2 / 33 m, J2 210 m^2 / 24 m)."""
    boat = load_boat(REPO / "boats" / "ultime32.yaml")
    mp = mass_properties(boat)
    a = sail_added_mass(boat.sails_in_set("upwind"), mp.cg_design, boat.environment.air_density)
    main = math.pi / 4 * 1.225 * 400.0 / 33.0 * 400.0
    jib = math.pi / 4 * 1.225 * 210.0 / 24.0 * 210.0
    assert a[1, 1] == pytest.approx(main + jib, rel=1e-12)
    assert a[1, 1] == pytest.approx(6.43e3, rel=1e-3)
    assert a[3, 3] == pytest.approx(1.081e6, rel=1e-3)
    assert a[1, 3] == pytest.approx(-8.24e4, rel=1e-3)
