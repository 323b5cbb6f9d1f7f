"""Hull radiation in the loads loop (dvpp.core.radiation, dvpp.elements.hull_radiation).

* The scenario block ``hydrodynamics.radiation``: its key-path errors, and the hulls it may
  apply to (one reaching below the DWL, without 2D+t lift).
* The kernel: the fade with the immersed volume (full above half the rest volume, zero dry),
  the perturbation velocity (no input in steady flight at a trim angle), the added mass joined
  to the state-dependent mass, the constant damping and the memory force.
* The rest volume of a box from its offsets: L B T.

The time-domain behaviour through ``simulate`` is validated in
tests/validation/test_cummins_box_decay.py (a floating box against the frequency-domain
solution and against the damped oscillator of constant coefficients).
"""

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.config import check_files
from dvpp.core import layout as L
from dvpp.core.frames import rotation_zyx
from dvpp.core.radiation import hull_radiation, radiation_derivative
from dvpp.elements.hull_radiation import immersed_volume
from dvpp.preprocess.hull_geometry import box_stations

TESTS = Path(__file__).resolve().parents[1]


def _check(tmp_path, monkeypatch, radiation, hull_changes=None):
    shutil.copytree(TESTS / "data" / "config", tmp_path / "cfg", dirs_exist_ok=True)
    monkeypatch.chdir(tmp_path / "cfg")
    boat = yaml.safe_load(Path("full_boat.yaml").read_text())
    boat["hulls"][0].update(hull_changes or {})
    Path("boat.yaml").write_text(yaml.safe_dump(boat, sort_keys=False))
    data = yaml.safe_load(Path("full_scenario.yaml").read_text())
    data["hydrodynamics"] = {"radiation": radiation}
    Path("bad.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    return check_files("boat.yaml", "bad.yaml")


def test_constant_needs_the_encounter_frequency(tmp_path, monkeypatch):
    errors = _check(tmp_path, monkeypatch, {"model": "constant"}, {"dynamic_lift": "none"})
    assert len(errors) == 1 and errors[0].startswith("bad.yaml: hydrodynamics.radiation:")
    assert "encounter_frequency" in errors[0]
    errors = _check(tmp_path, monkeypatch, {"model": "constant", "encounter_frequency": "1 Hz"},
                    {"dynamic_lift": "none"})
    assert errors[0].startswith("bad.yaml: hydrodynamics.radiation.encounter_frequency:")
    assert "rad/s" in errors[0]


def test_surge_is_not_a_radiating_dof(tmp_path, monkeypatch):
    errors = _check(tmp_path, monkeypatch, {"model": "memory", "dofs": ["surge"]})
    assert len(errors) == 1 and errors[0].startswith("bad.yaml: hydrodynamics.radiation.dofs[0]:")
    assert "heave" in errors[0] and "pitch" in errors[0]


def test_hull_choices_name_the_key_path(tmp_path, monkeypatch):
    # the default hull has 2D+t lift: no hull qualifies by default
    errors = _check(tmp_path, monkeypatch, {"model": "memory"})
    assert errors == ["bad.yaml: hydrodynamics.radiation.hulls: no hull qualifies by default "
                      "(one reaching below the DWL with dynamic_lift: none); name the hulls, "
                      "and give them dynamic_lift: none"]
    errors = _check(tmp_path, monkeypatch, {"model": "memory", "hulls": ["hull"]})
    assert len(errors) == 1 and errors[0].startswith("bad.yaml: hydrodynamics.radiation.hulls[0]:")
    assert "dynamic_lift" in errors[0]
    errors = _check(tmp_path, monkeypatch, {"model": "memory", "hulls": ["float"]},
                    {"dynamic_lift": "none"})
    assert errors[0].startswith("bad.yaml: hydrodynamics.radiation.hulls[0]: unknown hull 'float'")
    assert _check(tmp_path, monkeypatch, {"model": "memory"}, {"dynamic_lift": "none"}) == []
    high = {"dynamic_lift": "none", "position": ["0 m", "0 m", "0.6 m"]}  # keel above the DWL
    errors = _check(tmp_path, monkeypatch, {"model": "memory", "hulls": ["hull"]}, high)
    assert errors[0].startswith("bad.yaml: hydrodynamics.radiation.hulls[0]: hull 'hull' is "
                                "above the design waterline")


def test_rest_volume_of_a_box_is_l_b_t():
    stations = box_stations(10.0, 4.0, 3.0, n_stations=5, n_points=4)
    assert immersed_volume(stations, 2.0) == pytest.approx(10.0 * 4.0 * 2.0, rel=1e-12)
    assert immersed_volume(stations, 3.5) == pytest.approx(10.0 * 4.0 * 3.0, rel=1e-12)
    assert immersed_volume(stations, -0.1) == 0.0


def _kernel_case(volume, v_fade=10.0, theta=0.0, nu=(0.0, 0.0, 0.3, 0.0, 0.1, 0.0)):
    rng = np.random.default_rng(3)
    rad_hull = np.array([[0.0, v_fade]])
    # one heave-heave pair of 2 states, then its memory states after the 12 body states
    rad_pair = np.zeros((1, L.N_RAD_PAIR))
    rad_pair[0, [L.RP_HULL, L.RP_I, L.RP_J, L.RP_STATE, L.RP_ROW, L.RP_ORDER]] = (0, 2, 2, 12, 0,
                                                                                  2)
    rad_a = np.array([[-1.0, 0.5], [-0.5, -2.0]])
    rad_b = np.array([1.0, 2.0])
    rad_c = np.array([3.0e4, -1.0e4])
    mass = np.zeros((1, 6, 6))
    mass[0, 2, 2], mass[0, 4, 4], mass[0, 2, 4], mass[0, 4, 2] = 4.0e4, 2.0e6, 1.0e3, 1.0e3
    damp = np.zeros((1, 6, 6))
    damp[0, 2, 2], damp[0, 4, 4] = 5.0e3, 3.0e5
    x = np.zeros(14)
    x[L.THETA] = theta
    x[L.U:L.U + 6] = nu
    x[12:] = rng.normal(size=2)
    r_0b = np.zeros((3, 3))
    rotation_zyx(0.0, theta, 0.0, r_0b)
    rad_in = np.zeros((1, 6))
    hull_a = np.zeros((6, 6))
    load = np.zeros(6)
    wet = hull_radiation(0, x, r_0b, volume, rad_hull, rad_pair, rad_c, mass, damp, rad_in,
                         hull_a, load)
    return wet, x, r_0b, rad_in, hull_a, load, (rad_pair, rad_a, rad_b, rad_c, mass, damp)


def test_fade_with_the_immersed_volume():
    for volume, f in ((25.0, 1.0), (10.0, 1.0), (5.0, 0.5), (0.0, 0.0)):
        wet, x, r_0b, rad_in, hull_a, load, (pair, a, b, c, mass, damp) = _kernel_case(volume)
        assert wet == (f > 0.0)
        z_dot = r_0b[2, 0] * x[L.U] + r_0b[2, 1] * x[L.U + 1] + r_0b[2, 2] * x[L.U + 2]
        nu_p = np.array([0.0, 0.0, z_dot, x[L.U + 3], x[L.U + 4], x[L.U + 5]])
        assert np.allclose(rad_in[0], f * nu_p, rtol=1e-15, atol=0.0)
        assert np.allclose(hull_a, f * mass[0], rtol=1e-15, atol=0.0)
        expected = -f * damp[0] @ nu_p
        expected[2] -= f * c @ x[12:14]
        assert np.allclose(load, expected, rtol=1e-13, atol=0.0)
        dx = np.zeros(14)
        radiation_derivative(x, rad_in, pair, a, b, dx)
        assert np.allclose(dx[12:], a @ x[12:] + b * f * nu_p[2], rtol=1e-13, atol=1e-300)


def test_no_memory_input_in_steady_flight_at_a_trim_angle():
    """At a trim of 2 deg and 20 m/s along the course the body velocity has a w component of
    U sin(theta), but the CG does not move vertically: the heave input is zero."""
    theta, speed = math.radians(2.0), 20.0
    r_0b = np.zeros((3, 3))
    rotation_zyx(0.0, theta, 0.0, r_0b)
    nu = (*(r_0b.T @ np.array([speed, 0.0, 0.0])), 0.0, 0.0, 0.0)  # earth (U, 0, 0) in Rb
    assert abs(nu[2]) > 0.03 * speed
    rad_in = _kernel_case(25.0, theta=theta, nu=nu)[3]
    assert abs(rad_in[0, 2]) < 1e-14 * speed
