"""A TWA law on the rudder with yaw free (scenarios/twa_hold.yaml), and the TWA sensor.

With every DOF free, the demo's trim (20 kn TWA 140 deg, 3.0 m ride height) has a growing
yaw-sway oscillation with fixed controls (the open loop's eigenvalues: +0.109 +- 0.53i 1/s);
a PID law on the central T-rudder's angle measuring the true wind angle (docs/control.md)
makes every closed-loop eigenvalue negative (dvpp.stability.closed_loop) from 18 to 23 kn of
wind, and in the time domain holds the trim for 300 s through a 2 deg yaw Dirac: the heading
stays within the Dirac's 2 deg, within 0.05 deg of its trim from 30 s on and within 0.01 deg
from 65 s on (the slowest closed-loop mode, sway, -0.062 1/s, has little yaw; the yaw modes
are at -0.40 +- 0.18i and faster), while with fixed controls the same Dirac grows.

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
from dvpp.run import load_case, scenario_from_dict
from dvpp.simulation.model import build_model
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


@pytest.mark.slow
def test_twa_law_flies_the_yaw_free_demo_trim():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "twa_hold.yaml")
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
    # the stated band: 0.05 deg from 30 s, 0.01 deg from 65 s (2 deg x exp(-0.40 x 60) by the
    # slowest yaw mode is 1e-10 deg: what remains is the sway mode's small share of yaw)
    assert np.max(np.abs(psi[t > 30.0])) < math.radians(0.05)
    assert np.max(np.abs(psi[t > 65.0])) < math.radians(0.01)
    fixed = build_model(boat, scenario.model_copy(update={"control": []}))
    ds0 = simulate(fixed, equilibrium=eq).dataset
    t0, psi0 = ds0["time"].values, ds0["psi"].values - eq.state[L.PSI]
    late = np.max(np.abs(psi0[(t0 > t0[-1] - 20.0)]))
    assert late > math.radians(2.0), late  # the oscillation grows without the law



@pytest.mark.slow
@pytest.mark.parametrize("tws", ["18 kn", "23 kn"])
def test_twa_law_is_stable_over_the_gust_range(tws):
    """The gains were chosen for a loop that stays stable from 18 to 23 kn of wind at TWA 140
    (scenarios/twa_hold.yaml): the closed-loop eigenvalues at both ends of that range."""
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "twa_hold.yaml")
    wind = scenario.wind.model_copy(update={"tws": float(tws.split()[0]) * 1852.0 / 3600.0})
    built = build_model(boat, scenario.model_copy(update={"wind": wind}))
    eq = simulate(built).equilibrium  # the scenario's trim: flat for 3.0 m of ride height
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    assert np.max(lin.eigenvalues.real) < -0.03
