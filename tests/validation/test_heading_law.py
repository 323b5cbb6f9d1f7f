"""A TWA law on the rudder with yaw free (scenarios/twa_hold.yaml), and the TWA sensor.

With every DOF free, the crew's trim at the demo's wind (20 kn TWA 140 deg; ``adjust: crew``,
the rudders balancing the yaw moment) is unstable with fixed controls (a heave-yaw
oscillation, +0.222 +- 0.349i 1/s); two laws fly it (docs/control.md): a PI law on the central
T-rudder's angle measuring the true wind angle, and the LQR ride-height law on the rakes that
`dvpp tune --without heading,surge_velocity` designs with yaw free, the heading left to the
TWA law and the speed free to follow the wind. Checked:

* every closed-loop eigenvalue is negative (dvpp.stability.closed_loop) from 18 to 23 kn of
  wind (slowest -0.112, -0.131 and -0.144 1/s at 18, 20, 23 kn, measured 2026-12-22);
* in the time domain the laws hold the trim for 300 s through a 2 deg yaw Dirac: the heading
  within 0.02 deg of its trim from 20 s on and 0.001 deg from 30 s on (measured 0.009 and
  0.0006 deg), the ride height within 1 cm (7 mm); with fixed controls the same run departs (the
  unstable mode grows to a capsize, the run stopped by the boat file's heel limit at 62 s);
* after a 5 deg shift of the wind's direction (ramped over 5 s), the TWA law turns the boat by
  the shift and the boat comes back to its trim, rotated: the sensed TWA, the speed and the
  ride height of the trim within 0.01 deg, 0.01 kn and 1 mm. A ride-height law that also fed
  back the heading (the default design, without ``--without``) would hold the rakes
  off their trim by its heading gain times the shift instead; at this trim it brought the
  boat down onto its hulls within 60 s of the shift.

The TWA sensor (dvpp.core.controllers.true_wind_angle) is checked against the scenario's
own definition: at any heading and on either tack, the sensed TWA of the start state is the
scenario's TWA (the wind's direction chi is built from it, dvpp.simulation.model).
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.core import layout as L
from dvpp.core.controllers import sensor_value
from dvpp.config.scenario_schema import WindChangeConfig
from dvpp.run import load_case, scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.results import STATES
from dvpp.simulation.simulate import simulate
from dvpp.stability.closed_loop import linearize_closed_loop

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("tack", ["port", "starboard"])
@pytest.mark.parametrize("heading", [0.0, 35.0, -150.0])
def test_twa_sensor_reads_the_scenarios_twa(tack, heading):
    boat, _ = load_case(REPO / "boats" / "ultime32.yaml")
    data = {"name": "twa", "wind": {"tws": "20 kn", "twa": "120 deg", "tack": tack},
            "heading": f"{heading} deg",
            "control": [{"name": "hold", "law": "proportional", "sensor": "twa",
                         "control": "rudder_central.rudder_angle", "gain": "1 deg/deg"}]}
    built = build_model(boat, scenario_from_dict(data))
    x = np.zeros(L.N_STATE)
    x[L.PSI] = math.radians(heading)
    m = built.model
    twa = sensor_value(0.0, x, m.ctrl_law, 0, m.wind_par, m.wind_t, m.wind_f, m.wind_d)
    assert twa == pytest.approx(math.radians(120.0), abs=1e-12)
    x[L.PSI] += 0.01  # a larger heading: on port the wind comes more from ahead
    after = sensor_value(0.0, x, m.ctrl_law, 0, m.wind_par, m.wind_t, m.wind_f, m.wind_d)
    assert after - twa == pytest.approx(-0.01 if tack == "port" else 0.01, abs=1e-12)


KN = 1852.0 / 3600.0


def _twa_case(**update):
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "twa_hold.yaml")
    return boat, scenario.model_copy(update=update)


@pytest.mark.slow
def test_twa_law_flies_the_yaw_free_crew_trim():
    boat, scenario = _twa_case()
    built = build_model(boat, scenario)
    res = simulate(built)
    assert res.status == "completed"
    eq = res.equilibrium
    assert np.max(eq.eigenvalues.real) > 0.0  # unstable with fixed controls, yaw free
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    assert "heading" in lin.state_names
    assert np.max(lin.eigenvalues.real) < 0.0  # stable in closed loop
    ds = res.dataset
    t, psi = ds["time"].values, ds["psi"].values - eq.state[L.PSI]
    assert t[-1] == pytest.approx(300.0)
    assert np.max(np.abs(psi)) <= math.radians(2.0) + 1e-9
    # the stated band (the slowest closed-loop mode with yaw in it, -0.33 +- 0.26i 1/s, takes
    # the 2 deg to 0.02 deg in about 15 s)
    assert np.max(np.abs(psi[t > 20.0])) < math.radians(0.02)
    assert np.max(np.abs(psi[t > 30.0])) < math.radians(0.001)
    ride = ds["ride_height"].values
    assert np.max(np.abs(ride - ride[0])) < 0.01
    fixed = build_model(boat, scenario.model_copy(update={"control": []}))
    res0 = simulate(fixed, equilibrium=eq)
    ds0 = res0.dataset
    t0, psi0 = ds0["time"].values, ds0["psi"].values - eq.state[L.PSI]
    late = np.max(np.abs(psi0[(t0 > t0[-1] - 20.0)]))
    assert res0.status != "completed" or late > math.radians(2.0), late  # departs without


@pytest.mark.slow
@pytest.mark.parametrize("tws", ["18 kn", "23 kn"])
def test_twa_law_is_stable_over_the_gust_range(tws):
    """The laws were chosen for a loop that stays stable from 18 to 23 kn of wind at TWA 140
    (scenarios/twa_hold.yaml): the closed-loop eigenvalues at both ends of that range, at the
    crew's trim of each wind."""
    boat, scenario = _twa_case()
    wind = scenario.wind.model_copy(update={"tws": float(tws.split()[0]) * KN})
    built = build_model(boat, scenario.model_copy(update={"wind": wind}))
    eq = simulate(built).equilibrium  # the scenario's trim: the crew's
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    assert np.max(lin.eigenvalues.real) < -0.05


@pytest.mark.slow
def test_twa_law_turns_with_a_wind_shift():
    boat, scenario = _twa_case(perturbations=[])
    shift = WindChangeConfig(at="10 s", kind="ramp", duration="5 s", direction_change="5 deg")
    shifted = scenario.model_copy(update={"wind": scenario.wind.model_copy(
        update={"changes": [shift]})})
    built = build_model(boat, shifted)
    res = simulate(built)
    assert res.status == "completed"
    eq, ds = res.equilibrium, res.dataset
    m = built.model
    x_end = np.zeros(L.N_STATE)
    for name, index, *_ in STATES:
        x_end[index] = ds[name].values[-1]
    twa_end = sensor_value(300.0, x_end, m.ctrl_law, 0, m.wind_par, m.wind_t, m.wind_f,
                           m.wind_d)
    assert math.degrees(twa_end) == pytest.approx(140.0, abs=0.01)  # the TWA held
    turned = ds["psi"].values[-1] - eq.state[L.PSI]
    assert abs(math.degrees(turned)) == pytest.approx(5.0, abs=0.01)  # by the shift
    assert ds["boat_speed"].values[-1] / KN == pytest.approx(eq.quantities["boat_speed"] / KN,
                                                             abs=0.01)
    assert ds["ride_height"].values[-1] == pytest.approx(eq.quantities["ride_height"], abs=1e-3)


@pytest.mark.slow
def test_free_heading_gust_holds_heel_and_heading():
    """scenarios/free_heading_gust.yaml (issue 20 item 6): every DOF free, the gust 20 -> 23 kn
    at 10 s. With the three laws the run completes flying (no event), the heading within 0.2
    deg of the trim's (0.12 measured), the ride height within 3 cm (0.02), the heel within 0.5
    deg (0.41) while the boat accelerates by more than 4 kn (45.9 -> 50.3 kn); without the
    heel law the gust heels the boat more than 2 deg (2.6) off its trim and its leeward float
    touches the water (58 litres immersed): the law is what holds it. The hulls stay out of the water but for the leeward float's transom, which skims at
    the crew's trim already (bow up 4 deg at the 0.5 m ride-height limit): at most 1 litre
    immersed (0.14 measured)."""
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "free_heading_gust.yaml")
    runs = {}
    for label, laws in (("all", scenario.control),
                        ("no heel law", [c for c in scenario.control
                                         if c.name != "heel_on_sheet"])):
        built = build_model(boat, scenario.model_copy(update={"control": laws}))
        runs[label] = res = simulate(built)
        assert res.status == "completed" and res.events == []
    res = runs["all"]
    assert res.dataset["hull_volume"].values.max() < 1e-3
    eq, ds = res.equilibrium, res.dataset
    lin = linearize_closed_loop(build_model(boat, scenario), eq.state, eq.controls)
    assert np.max(lin.eigenvalues.real) < 0.0
    psi = ds["psi"].values - eq.state[L.PSI]
    assert np.max(np.abs(psi)) < math.radians(0.2)
    ride = ds["ride_height"].values
    assert np.max(np.abs(ride - ride[0])) < 0.03
    speed = ds["boat_speed"].values
    assert speed[-1] - speed[0] > 4.0 * KN
    heel0 = eq.quantities["heel"]
    assert np.max(np.abs(ds["heel"].values - heel0)) < math.radians(0.5)
    free = runs["no heel law"].dataset
    assert np.max(np.abs(free["heel"].values - heel0)) > math.radians(2.0)
    assert free["hull_volume"].values.max() > 0.01  # the leeward float touches (58 litres)


@pytest.mark.slow
def test_the_demo_flies_the_crews_trim_through_its_heave_dirac():
    """scenarios/demo.yaml (`make demo`): the crew's trim at 20 kn TWA 140 with the 1.5 m
    ride-height limit of scenarios/jonswap_flown.yaml, every DOF free, unstable with fixed
    controls and stable with the TWA and ride-height laws; after the thesis's 20 cm heave
    Dirac the run converges (4.0 s measured, 2026-12-22; the README prints it), the hulls dry
    and the heading within 0.5 deg."""
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "demo.yaml")
    built = build_model(boat, scenario)
    res = simulate(built)
    assert res.status == "completed" and res.events == []
    eq = res.equilibrium
    assert eq.quantities["ride_height"] >= 1.5 - 0.005
    assert np.max(eq.eigenvalues.real) > 0.0
    assert np.max(linearize_closed_loop(built, eq.state, eq.controls).eigenvalues.real) < 0.0
    assert res.convergence_time is not None and res.convergence_time < 30.0
    ds = res.dataset
    assert ds["hull_volume"].values.max() < 1e-3
    assert np.max(np.abs(ds["psi"].values - eq.state[L.PSI])) < math.radians(0.5)
