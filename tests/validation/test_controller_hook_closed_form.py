"""The controller hook: a proportional ride-height law on a toy foiler against its closed form.

The toy foiler of tests/data/toy_foiler (two T-foils on the strip model, no profile or spray
drag, a dry hull, a sail with zero coefficients) sails with every DOF locked but heave, at
the speed U where its elevators' lifts carry its weight. A scenario ``control:`` law sets the
front T-foil's rake from the CG height: delta = delta_0 - K_p (z0 - z_ref)
(dvpp.core.controllers). For small motions each elevator's vertical force is
(strip model, docs/models.md §4: lift along the normal to the flow, induced drag k_i C_L^2
along it, alpha = i + delta - w / U)

    F_z = q A a (alpha - w / U) - q A k_i (a alpha)^2 w / U,   q = 1/2 rho U^2,

so the heave obeys the linear oscillator m_eff z'' + c z' + k (z - z_ref) = 0 with

    c = sum over both elevators of q A (a + k_i a^2 alpha^2) / U,   k = q A_f a_f K_p,

m_eff = m + sum rho pi c_e^2 / 4 s cos^2 i (thesis eq. 58 on the two elevators, normal to the
chord plane, which the incidence i tilts from the vertical), a the Helmbold
slope of each elevator (Helmbold 1942; Anderson, Fundamentals of Aerodynamics, §5.3). Without
the law there is no heave stiffness at all (the strip model has no depth effect): the
oscillation is the law's alone. The closed form is the textbook damped oscillator (e.g.
Meirovitch, Fundamentals of Vibrations, 2001, §2.5). The simulated heave after a 2 cm Dirac
is compared with it over 2.5 s (the decay time is 0.1 s); the tolerance, 0.5 % of the
displacement, covers the terms of second order in w / U and delta - delta_0 (w / U up to 0.03,
delta - delta_0 up to 0.04 rad here, so about 1e-3) and RK4 at dt = 2 ms (omega dt = 0.03);
measured 9e-5.
"""

import math
from pathlib import Path

import numpy as np

from dvpp.config import load_boat
from dvpp.config.checks import check_scenario_against_boat
from dvpp.elements.appendage import helmbold_slope, OSWALD_EFFICIENCY
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate

TOY = Path(__file__).resolve().parents[1] / "data" / "toy_foiler" / "toy_foiler.yaml"
RHO = 1025.0
G = 9.81
KP = 2.0  # [rad/m]: damping ratio 0.63, natural frequency 16.7 rad/s
DIRAC = 0.02  # [m]


def _elevators():
    """(area [m^2], Helmbold slope [1/rad], k_i [-], incidence [rad], span [m]) of the front
    and rear elevators of the toy (its boat file)."""
    out = []
    for span, inc in ((2.0, math.radians(2.265588767649479)), (1.6, math.radians(1.5))):
        area = 0.25 * span
        ar = span ** 2 / area
        out.append((area, helmbold_slope(6.0, ar), 1.0 / (math.pi * OSWALD_EFFICIENCY * ar),
                    inc, span))
    return out


def _trim_speed(elev, mass):
    """U [m/s] at which the two elevators' lifts carry the weight (w = 0)."""
    lift_per_q = sum(area * a * inc for area, a, _, inc, _ in elev)
    return math.sqrt(2.0 * mass * G / (RHO * lift_per_q))


def test_proportional_ride_height_law_is_the_closed_form_oscillator():
    boat = load_boat(TOY)
    elev = _elevators()
    mass = boat.total_mass()
    speed = _trim_speed(elev, mass)
    scenario = scenario_from_dict({
        "name": "p_law", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
        "simulation": {"duration": "3 s", "dt": "0.002 s", "record_every": "0.004 s",
                       "start": "state",
                       "initial_state": {"boat_speed": f"{speed} m/s", "ride_height": "0.5 m"}},
        "perturbations": [{"type": "dirac", "at": "0.5 s", "dof": "heave",
                           "amount": f"{DIRAC} m"}],
        "control": [{"name": "ride_height", "law": "proportional", "control": "front.rake",
                     "sensor": "heave", "gain": f"{KP} rad/m"}],
    })
    assert check_scenario_against_boat(boat, scenario) == []
    built = build_model(boat, scenario)
    result = simulate(built)
    assert result.status == "completed"
    ds = result.dataset
    t, z = ds["time"].values, ds["z0"].values
    z_ref = z[0]
    # closed form
    q = 0.5 * RHO * speed ** 2
    c = sum(q * area * (a + ki * (a * inc) ** 2) / speed for area, a, ki, inc, _ in elev)
    k = q * elev[0][0] * elev[0][1] * KP
    # eq. 58 per elevator, normal to its chord plane, tilted by its incidence from the vertical
    m_eff = mass + sum(RHO * math.pi * 0.25 ** 2 / 4.0 * span * math.cos(inc) ** 2
                       for _, _, _, inc, span in elev)
    np.testing.assert_allclose(built.model.gmass[2, 2], m_eff, rtol=1e-9)  # eq. 58 as packed
    omega_n = math.sqrt(k / m_eff)
    zeta = c / (2.0 * math.sqrt(k * m_eff))
    assert 0.05 < zeta < 0.9  # an oscillation, so that the stiffness is tested, not only c
    omega_d = omega_n * math.sqrt(1.0 - zeta ** 2)
    after = t > 0.5 + 1e-9  # the row at 0.5 s is recorded before the Dirac applies
    tau = t[after] - 0.5
    expected = z_ref + DIRAC * np.exp(-zeta * omega_n * tau) * (
        np.cos(omega_d * tau) + zeta * omega_n / omega_d * np.sin(omega_d * tau))
    err = np.max(np.abs(z[after] - expected))
    assert err < 0.005 * DIRAC, (err, zeta, omega_n)  # measured: 9e-5 of the Dirac
    # the law is what the control channel did: delta - delta_0 = -K_p (z - z_ref)
    rake = ds["control_value"].sel(control="front.rake").values
    np.testing.assert_allclose(rake - rake[0], -KP * (z - z_ref), atol=1e-12)
    # without the law the Dirac is never taken back (no heave stiffness)
    free = build_model(boat, scenario.model_copy(update={"control": []}))
    drift = simulate(free).dataset["z0"].values
    assert abs(drift[-1] - drift[0]) > 0.5 * DIRAC


def test_pi_law_integrates_its_error_as_a_state():
    """A PI law's integral state is integrated with the body states: with the boat held (every
    DOF locked) at a constant error e, z(t) = e (t - t0) and the control moves as
    u0 - K_p e - K_i e (t - t0) (the integrator is exact on this linear ramp)."""
    boat = load_boat(TOY)
    speed = _trim_speed(_elevators(), boat.total_mass())
    scenario = scenario_from_dict({
        "name": "pi_law", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "heave", "roll", "pitch"]},
        "simulation": {"duration": "4 s", "dt": "0.01 s", "record_every": "0.1 s",
                       "start": "state",
                       "initial_state": {"boat_speed": f"{speed} m/s", "ride_height": "0.5 m"}},
        "control": [{"name": "heading_hold", "law": "pi", "control": "front.rake",
                     "sensor": "heading", "reference": "-2 deg", "gain": "0.5 deg/deg",
                     "integral_gain": "0.1 deg/deg/s"}],
    })
    assert check_scenario_against_boat(boat, scenario) == []
    built = build_model(boat, scenario)
    assert built.controller_state_names == ["heading_hold.integral"]
    ds = simulate(built).dataset
    t = ds["time"].values
    error = math.radians(2.0)  # heading 0 against a -2 deg reference
    np.testing.assert_allclose(ds["controller_state_value"].values[:, 0], error * t, rtol=1e-12,
                               atol=1e-15)
    rake = ds["control_value"].sel(control="front.rake").values
    np.testing.assert_allclose(rake, -0.5 * error - 0.1 * error * t, rtol=1e-10, atol=1e-15)
