"""Linearisation and modes against closed forms: a box as a linear mass-spring-damper.

References
----------
[Thomson]   W.T. Thomson, M.D. Dahleh, *Theory of Vibration with Applications*, 5th ed., 1998,
            §2.6: the viscously damped oscillator M x'' + c x' + k x = 0 has the eigenvalues
            lambda = -c / (2M) +- i sqrt(k/M - (c/2M)^2).
[Faltinsen] O.M. Faltinsen, *Sea Loads on Ships and Offshore Structures*, CUP 1990, ch. 7:
            heave restoring C33 = rho g A_wp; roll restoring C44 = rho g V GM_T.
[Biran]     A. Biran, *Ship Hydrostatics and Stability*, 2003, ch. 2 and 6: a wall-sided box
            of beam B and draught T has KB = T/2 and BM = B^2 / (12 T).

The box of tests/conftest.py (10 m x 2 m, wall-sided, 6 t, heave added mass 1.5 t) in calm
water with no wind and a vanishing viscosity (tests/validation/test_undamped.py explains why:
the ITTC friction then vanishes), so that heave and roll are exactly linear oscillators about
the equilibrium: the hydrostatic tables of a wall-sided box are exact for linear volume laws.
"""

import math

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.core.layout import H_PSTEP, H_ZSTEP
from dvpp.equilibrium import solve_equilibrium
from dvpp.simulation.model import build_model
from dvpp.stability import ReducedSystem, is_stable, linearize, mode_table

MASS, A33, A44 = 6000.0, 1500.0, 900.0  # [kg], [kg], [kg m^2]
KG, K_ROLL = 0.4, 0.8  # CG height above the keel [m], roll radius of gyration [m]


def _boat(box_boat, heave_damping=0.0, roll_damping=0.0):
    mass = {"lightship": f"{MASS} kg", "cg": ["5 m", "0 m", f"{KG} m"],
            "gyradius": [f"{K_ROLL} m", "2.5 m", "2.6 m"],
            "added_mass": {"heave": f"{A33} kg", "roll": f"{A44} kg m^2"},
            "linear_damping": {"heave": f"{heave_damping} N s/m",
                               "roll": f"{roll_damping} N m s"}}
    return box_boat(mass=mass, environment={"water_kinematic_viscosity": "1e-300 m^2/s"})


def _built(boat, free):
    sc = ScenarioConfig.model_validate({
        "name": "box", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": [d for d in ("surge", "sway", "heave", "roll", "pitch", "yaw")
                            if d not in free]},
        "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                          "trim": "0 deg", "leeway": "0 deg"}}})
    built = build_model(boat, sc)
    return built, solve_equilibrium(built)


def _oscillator(m, c, k):
    """[Thomson] §2.6 eigenvalues of M x'' + c x' + k x = 0 (underdamped)."""
    sigma = -c / (2 * m)
    omega = math.sqrt(k / m - sigma ** 2)
    return complex(sigma, omega)


def _rho_g(boat):
    return boat.environment.water_density * boat.environment.gravity


@pytest.mark.parametrize("damping", [0.0, 4000.0])
def test_heave_eigenvalues_of_a_box_are_the_damped_oscillator(box_boat, damping):
    """[Thomson] with k = rho g L B [Faltinsen] and M = m + A33. Tolerance 1e-5 relative: the
    loads are linear in heave and velocity, so the central difference is exact but for
    round-off on loads of order 6e4 N with steps of 1e-4 m."""
    boat = _boat(box_boat, heave_damping=damping)
    built, eq = _built(boat, ["heave"])
    lin = linearize(built, eq.state, eq.controls)
    assert lin.state_names == ["heave", "heave_velocity"]
    expected = _oscillator(MASS + A33, damping, _rho_g(boat) * 10.0 * 2.0)
    lam = lin.eigenvalues
    upper = lam[np.argmax(lam.imag)]
    assert upper.real == pytest.approx(expected.real, abs=1e-5 * abs(expected))
    assert upper.imag == pytest.approx(expected.imag, rel=1e-5)
    assert is_stable(lam) == (damping > 0.0)


def test_roll_eigenvalues_of_a_box_use_its_metacentric_height(box_boat):
    """Roll of the box, heave free too (decoupled by symmetry): k44 = rho g V GM_T with
    GM_T = T/2 + B^2/(12 T) - KG [Biran], inertia m k_x^2 + A44 + the sail's roll added mass (the point masses
    of the fixture are none). Tolerance: the hull tables are interpolated linearly between nodes in
    the hull's height z and in heel. The buoyancy moment of the upright box is
    rho g (I_T + V (KB - KG)) phi, and V KB = L B T^2 / 2 is quadratic in the draught: linear
    interpolation over a height step h_z misses up to L B h_z^2 / 8 of it; in heel, the
    wall-sided term BM tan^2(phi) / 2 [Biran ch. 6] adds BM tan^2(h_phi) / 2 over the first
    heel step. Relative to V GM_T these bound the stiffness error; the frequency error is half
    of it."""
    boat = _boat(box_boat, roll_damping=2000.0)
    built, eq = _built(boat, ["heave", "roll"])
    lin = linearize(built, eq.state, eq.controls)
    rho_g = _rho_g(boat)
    draught = MASS * boat.environment.gravity / (rho_g * 20.0)
    gm = draught / 2 + 2.0 ** 2 / (12 * draught) - KG
    k44 = rho_g * 20.0 * draught * gm
    # plus the air's roll added mass of the box's 1 m^2 sail (eq. 73 generalised,
    # dvpp.elements.added_mass.sail_added_mass; 0.05 % of the inertia here)
    i44 = MASS * K_ROLL ** 2 + A44 + built.mass.sail_added_mass[3, 3]
    expected_roll = _oscillator(i44, 2000.0, k44)
    expected_heave = _oscillator(MASS + A33, 0.0, rho_g * 20.0)
    h_phi, h_z = built.model.hull_par[0, H_PSTEP], built.model.hull_par[0, H_ZSTEP]
    volume = 20.0 * draught
    tol = 0.5 * (20.0 * h_z ** 2 / 8 / (volume * gm)
                 + 2.0 ** 2 / (12 * draught) * math.tan(h_phi) ** 2 / (2 * gm)) + 1e-5
    mp = built.mass
    modes = mode_table(lin, math.sqrt(np.trace(mp.inertia) / (3 * mp.mass)))
    by_name = {m["name"]: m for m in modes}
    assert set(by_name) == {"roll", "heave"}
    assert by_name["roll"]["imag_1_s"] == pytest.approx(expected_roll.imag, rel=tol)
    assert by_name["roll"]["real_1_s"] == pytest.approx(expected_roll.real, rel=1e-5)
    assert by_name["roll"]["damping_ratio"] == pytest.approx(
        2000.0 / (2 * math.sqrt(k44 * i44)), rel=tol)
    assert by_name["heave"]["imag_1_s"] == pytest.approx(expected_heave.imag, rel=1e-5)
    assert by_name["roll"]["period_s"] == pytest.approx(2 * math.pi / expected_roll.imag,
                                                        rel=tol)


def test_reduced_coordinates_round_trip_and_vanish_at_equilibrium(ultime32):
    """On the constraint manifold expand(reduce(x)) = x, and the reduced right-hand side
    vanishes at an equilibrium (to the solver's tolerance, 1e-7 g)."""
    sc = ScenarioConfig.model_validate({
        "name": "x", "wind": {"tws": "8 kn", "twa": "120 deg"}, "dofs": {"locked": ["yaw"]}})
    built = build_model(ultime32, sc)
    eq = solve_equilibrium(built)
    system = ReducedSystem(built, eq.state)
    r = system.reduce(eq.state)
    np.testing.assert_allclose(system.expand(r), eq.state, atol=1e-12)
    f = system(-1.0, r, eq.controls)
    assert np.max(np.abs(f)) < 1e-5
    assert "heading" not in system.names and "yaw_rate" not in system.names
