"""The thesis's own seakeeping numbers (Kerdraon 2017, Part II), and the radiated-wave relations.

* §II.4.5: at V_b = 30 kn in head waves of period 10 s and amplitude 1 m, T_e = 5.03 s and
  delta = 0.08 (printed to two decimals: tolerance half a unit of the last printed digit).
* §II.3.3: omega_lim = 0.159 rad/s at 30 kn (three decimals printed), T_0 = 2 pi / omega_lim =
  40 s; for head to beam seas the lower limit of admissible omega goes from 0.13 (head) to
  0.15 (beam) rad/s (two decimals printed; the beam value is omega_lim = 0.159, which the
  thesis truncates to 0.15).
* Eq. 48-49 consistency: in head seas the incident wave itself is a k3/k4 root of the
  radiated-wave relation at its own encounter frequency (it satisfies the same free-surface
  condition in the boat's frame), so one root equals k to round-off.
"""

import math

import pytest

from dvpp.environment.seakeeping import seakeeping

KN = 1852.0 / 3600.0


def test_head_seas_30_kn_encounter_and_delta():
    r = seakeeping(30 * KN, 10.0, math.pi, 1.0)
    assert r["encounter_period_s"] == pytest.approx(5.03, abs=0.005)
    assert r["delta"] == pytest.approx(0.08, abs=0.005)
    assert r["omega_e_rad_s"] > 0.0
    assert r["wavelength_m"] == pytest.approx(156.13, abs=0.01)  # 2 pi g / omega^2
    assert min(abs(k - r["wave_number_rad_m"]) for k in r["k_rad_m"]) < 1e-12


def test_omega_lim_30_kn():
    r = seakeeping(30 * KN, 10.0, math.pi, 1.0)
    assert r["omega_lim_rad_s"] == pytest.approx(0.159, abs=0.0005)
    assert 2 * math.pi / r["omega_lim_rad_s"] == pytest.approx(40.0, abs=0.5)


@pytest.mark.parametrize("mu_deg, lower", [(180.0, 0.13), (90.0, 0.15)])
def test_admissible_lower_limit_head_to_beam(mu_deg, lower):
    r = seakeeping(30 * KN, 10.0, math.radians(mu_deg), 1.0)
    (lo, hi), = r["admissible_omega_rad_s"]
    assert hi is None
    assert lo == pytest.approx(lower, abs=0.01)
    # closed form of §II.3.3 for head seas: g (1 - sqrt(1 - cos mu)) / (2 V_b cos mu)
    if mu_deg == 180.0:
        v = 30 * KN
        assert lo == pytest.approx(9.81 * (1 - math.sqrt(2.0)) / (-2 * v), rel=1e-12)


def test_following_seas_negative_encounter_and_two_domains():
    """A 6 s following wave (c_w = 9.4 m/s) is overtaken at 30 kn: omega_e < 0. In dead
    following seas gamma <= 1/4 wherever omega_e > 0 (§II.3.3), so only the omega_e < 0 part
    is admissible; at 45 deg the admissible set has two parts (Figure 18)."""
    r = seakeeping(30 * KN, 6.0, 0.0, 1.0)
    assert r["omega_e_rad_s"] < 0.0
    assert r["encounter_period_s"] > 0.0
    (lo, hi), = r["admissible_omega_rad_s"]
    assert hi is None and lo > 2 * math.pi / 6.0 * 0.5
    r = seakeeping(30 * KN, 6.0, math.radians(45.0), 1.0)
    assert len(r["admissible_omega_rad_s"]) == 2
    (a_lo, a_hi), (b_lo, b_hi) = r["admissible_omega_rad_s"]
    assert 0.0 < a_lo < a_hi < b_lo and b_hi is None


def test_radiated_roots_and_group_velocities():
    """gamma < 1/4 gives four real roots, k1 < k2 (eq. 48) and c_g = sqrt(g/k)/2 (eq. 50);
    gamma > 1/4 only k3, k4."""
    low = seakeeping(30 * KN, 40.0, math.radians(90.0), 1.0)  # omega_e = 0.157 < omega_lim
    assert low["gamma"] < 0.25 and len(low["k_rad_m"]) == 4
    for k, cg in zip(low["k_rad_m"], low["group_velocity_m_s"]):
        assert cg == pytest.approx(0.5 * math.sqrt(9.81 / k), rel=1e-12)
    assert len(seakeeping(30 * KN, 10.0, math.pi, 1.0)["k_rad_m"]) == 2
