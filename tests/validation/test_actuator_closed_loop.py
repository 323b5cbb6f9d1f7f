"""Actuators and the closed loop on the toy foiler of tests/data/toy_foiler, through the
simulator and ``dvpp modes --scenario``'s linearisation (dvpp.stability.closed_loop).

1. **Actuator**: a first-order servo with a rate limit (dvpp.core.controllers),
   a' = clamp((c - a) / T, -r, r), answers a command step of Delta (> r T) with the ramp
   a = a0 + r t until |c - a| = r T, at t1 = (Delta - r T) / r, then the exponential
   a = c - r T exp(-(t - t1) / T): the closed form of the two linear pieces (the textbook
   rate-limited first-order servo; e.g. Franklin, Powell & Emami-Naeini, *Feedback Control of
   Dynamic Systems*, §4.2 for the first-order lag). With every DOF locked the actuator's state
   is the recorded 'front.rake.actual' and the control the loads see (yaw is free, as
   6 locked DOFs are refused, and the centre-line foils give it no moment). The command step
   itself is sampled by RK4's stages: the response starts dt / 6 late (the step's first
   stage, of weight 1/6, sees the old command), which the closed form takes into account.
   Tolerance 2e-6 rad: RK4
   at dt = 1 ms is exact on the ramp and O((dt / T)^4) ~ 4e-11 on the exponential, but the
   step in which the rate limit ends is integrated across the kink of the right-hand side,
   where RK4 falls to first order locally, an error of order r dt^2 / T ~ 2e-7 rad; measured
   2.4e-9.
2. **Closed-loop eigenvalues against the time domain**: the toy, free in heave only, flown by
   a PI ride-height law on the front T-foil's rake through that actuator and a delayed
   sensor. Its closed-loop linearisation (body, integral, delay and actuator states) has a
   least-damped mode whose real part sigma must be the decay rate of the heave after a small
   (5 mm) Dirac in the simulation with the same controller (linear systems theory: once the
   faster modes have died out relative to it, |z - z_eq| ~ exp(sigma t); e.g. Franklin,
   Powell & Emami-Naeini §3.3). Tolerance 10 % (the issue's), on an envelope fitted over the
   window where the slowest mode dominates by more than 10:1; measured -0.404 1/s against
   sigma = -0.417 1/s (3 %).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.config.checks import check_scenario_against_boat
from dvpp.config.control_schema import ActuatorConfig
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate
from dvpp.stability.closed_loop import linearize_closed_loop

TOY = Path(__file__).resolve().parents[1] / "data" / "toy_foiler" / "toy_foiler.yaml"
RHO, G = 1025.0, 9.81
RATE = math.radians(2.0)  # [rad/s]
LAG = 0.2  # [s]
STEP = math.radians(3.0)  # [rad]


def _boat(rate="2 deg/s", lag="0.2 s"):
    boat = load_boat(TOY)
    act = ActuatorConfig.model_validate({"name": "front_servo", "controls": ["front.rake"],
                                         "rate": rate, "lag": lag})
    return boat.model_copy(update={"actuators": [act]})


def _trim_speed(boat):
    """U [m/s] at which the two elevators' lifts carry the weight (as in
    test_controller_hook_closed_form)."""
    from dvpp.elements.appendage import helmbold_slope

    lift = 0.0
    for span, inc in ((2.0, math.radians(2.265588767649479)), (1.6, math.radians(1.5))):
        area = 0.25 * span
        lift += area * helmbold_slope(6.0, span ** 2 / area) * inc
    return math.sqrt(2.0 * boat.total_mass() * G / (RHO * lift))


def test_rate_limited_lagged_actuator_follows_its_closed_form():
    boat = _boat()
    speed = _trim_speed(boat)
    scenario = scenario_from_dict({
        "name": "servo", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "heave", "roll", "pitch"]},  # yaw: no moment
        "simulation": {"duration": "3 s", "dt": "0.001 s", "record_every": "0.001 s",
                       "start": "state",
                       "initial_state": {"boat_speed": f"{speed} m/s", "ride_height": "0.5 m"}},
        "perturbations": [{"type": "control", "at": "0.5 s", "target": "front.rake",
                           "value": f"{math.degrees(STEP)} deg"}],
    })
    assert check_scenario_against_boat(boat, scenario) == []
    built = build_model(boat, scenario)
    assert built.controller_state_names == ["front.rake.actual"]
    ds = simulate(built).dataset
    t = ds["time"].values
    a = ds["controller_state_value"].sel(controller_state="front.rake.actual").values
    seen = ds["control_value"].sel(control="front.rake").values
    np.testing.assert_array_equal(seen, a)  # the loads see the actuator's actual value
    command = ds["control_command"].sel(control="front.rake").values
    np.testing.assert_allclose(command, np.where(t < 0.5 + 1e-6, 0.0, STEP), atol=1e-12)
    a0 = a[0]
    assert a0 == pytest.approx(0.0)  # started at its command (the boat's rake)
    # RK4 samples the command step at its stages: in the step from 0.5 s the first stage (of
    # weight 1/6) sees the old command, so the ramp starts dt / 6 late, exactly
    tau = t - 0.5 - 0.001 / 6.0
    t1 = (STEP - RATE * LAG) / RATE
    expected = np.where(tau <= 0.0, 0.0, np.where(
        tau <= t1, RATE * tau, STEP - RATE * LAG * np.exp(-(tau - t1) / LAG)))
    err = np.max(np.abs(a - a0 - expected))
    assert err < 2e-6, err
    # the ramp is the rate limit, not a lag: its slope is r while the error exceeds r T
    ramp = (tau > 0.1) & (tau < t1 - 0.1)
    np.testing.assert_allclose(np.gradient(a[ramp], t[ramp]), RATE, rtol=1e-6)


def _heave_scenario(dirac):
    boat = _boat(rate="20 deg/s", lag="0.05 s")
    speed = _trim_speed(boat)
    data = {
        "name": "pi_ride_height", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
        "simulation": {"duration": "12 s", "dt": "0.002 s", "record_every": "0.01 s",
                       "start": "state",
                       "initial_state": {"boat_speed": f"{speed} m/s", "ride_height": "0.5 m"}},
        "perturbations": ([{"type": "dirac", "at": "0.5 s", "dof": "heave",
                            "amount": f"{dirac} m"}] if dirac else []),
        "control": [{"name": "ride_height", "law": "pi", "control": "front.rake",
                     "sensor": "heave", "gain": "1.5 rad/m", "integral_gain": "0.6 rad/m/s",
                     "sensor_delay": "0.02 s"}],
    }
    scenario = scenario_from_dict(data)
    assert check_scenario_against_boat(boat, scenario) == []
    return build_model(boat, scenario)


def test_closed_loop_eigenvalues_give_the_decay_of_a_heave_dirac():
    dirac = 0.005
    built = _heave_scenario(dirac)
    assert built.controller_state_names == ["ride_height.integral", "ride_height.sensor_delay",
                                            "front.rake.actual"]
    res = simulate(built)
    assert res.status == "completed"
    ds = res.dataset
    x0 = np.zeros(12)
    x0[:] = [ds[n].values[0] for n in ("x0", "y0", "z0", "phi", "theta", "psi",
                                        "u", "v", "w", "p", "q", "r")]
    lin = linearize_closed_loop(built, x0, built.control_base)
    assert lin.state_names == ["heave", "heave_velocity"] + built.controller_state_names
    lam = lin.eigenvalues
    assert np.all(lam.real < 0)  # stable in closed loop
    # without the law the heave has no stiffness at all (the strip model has no depth effect)
    k_slow = int(np.argmax(lam.real))
    sigma = lam[k_slow].real
    others = np.delete(lam, k_slow)
    others = others[np.abs(others - np.conj(lam[k_slow])) > 1e-9]
    gap = np.max(others.real) - sigma  # < 0: how much faster the next mode decays
    assert gap < 0
    t, z = ds["time"].values, ds["z0"].values - ds["z0"].values[0]
    # the window: from when the next mode is 10x smaller relative to the slowest one
    # (exp(gap t) < 0.1, with unit modal amplitudes; the amplitudes are of one order here)
    # until |z| falls to 1e-4 of the Dirac (the round-off floor is far below)
    start = 0.5 + math.log(0.1) / gap
    window = (t > start) & (np.abs(z) > 1e-4 * dirac)
    assert window.sum() > 50, (start, sigma, lam)
    a = np.abs(z[window])
    tw = t[window]
    if abs(lam[k_slow].imag) > 1e-9:  # oscillatory: fit the envelope through the peaks
        peaks = np.nonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:]))[0] + 1
        assert peaks.size >= 3
        tw, a = tw[peaks], a[peaks]
    rate = np.polyfit(tw, np.log(a), 1)[0]
    assert rate == pytest.approx(sigma, rel=0.10), (rate, sigma, lam)


def test_an_idle_actuator_leaves_the_run_bit_for_bit():
    """An actuator starts at its command: without a scheduled change or a law its state's
    derivative is exactly 0, so the run is the run without it (issue 20: runs stay
    bit-identical when no controller acts)."""
    boat = _boat()
    speed = _trim_speed(boat)
    data = {"name": "idle", "wind": {"tws": "0 kn", "twa": "90 deg"},
            "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
            "simulation": {"duration": "1 s", "dt": "0.002 s", "record_every": "0.01 s",
                           "start": "state",
                           "initial_state": {"boat_speed": f"{speed} m/s",
                                             "ride_height": "0.5 m"}},
            "perturbations": [{"type": "dirac", "at": "0.2 s", "dof": "heave",
                               "amount": "0.01 m"}]}
    scenario = scenario_from_dict(data)
    with_act = simulate(build_model(boat, scenario)).dataset
    without = simulate(build_model(load_boat(TOY), scenario)).dataset
    for name in ("z0", "w", "theta"):
        np.testing.assert_array_equal(with_act[name].values, without[name].values)
    np.testing.assert_array_equal(with_act["control_value"].values,
                                  without["control_value"].values)


def test_seeded_sensor_noise_is_reproducible_and_held_between_samples():
    def run(seed):
        boat = _boat(rate="20 deg/s", lag="0.05 s")
        data = {"name": "noisy", "wind": {"tws": "0 kn", "twa": "90 deg"},
                "dofs": {"locked": ["surge", "sway", "heave", "roll", "pitch"]},
                "simulation": {"duration": "1 s", "dt": "0.01 s", "record_every": "0.01 s",
                               "start": "state",
                               "initial_state": {"boat_speed": f"{_trim_speed(boat)} m/s",
                                                 "ride_height": "0.5 m"}},
                "control": [{"name": "hold", "law": "proportional", "control": "rear.rake",
                             "sensor": "heading", "gain": "1 rad/rad",
                             "sensor_noise": "0.01 rad", "noise_seed": seed,
                             "noise_interval": "0.1 s"}]}
        scenario = scenario_from_dict(data)
        assert check_scenario_against_boat(boat, scenario) == []
        built = build_model(boat, scenario)
        return simulate(built).dataset["control_value"].sel(control="rear.rake").values

    a, b, c = run(3), run(3), run(4)
    np.testing.assert_array_equal(a, b)
    assert np.max(np.abs(a - c)) > 1e-3
    # the heading does not move (no yaw moment on the centre line): the control is -K_p
    # times the noise, each sample held for 0.1 s (10 records)
    samples = np.random.default_rng(3).standard_normal(11)
    np.testing.assert_allclose(a[1:10], -0.01 * samples[0], rtol=1e-12)
    np.testing.assert_allclose(a[11:20], -0.01 * samples[1], rtol=1e-12)
