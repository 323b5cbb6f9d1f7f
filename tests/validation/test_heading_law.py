"""A TWA law on the rudder with yaw free (scenarios/twa_hold.yaml), and the TWA sensor.

With every DOF free, the demo's trim (20 kn TWA 140 deg, 3.0 m ride height) has a growing
yaw-sway oscillation with fixed controls (the open loop's eigenvalues: +0.109 +- 0.53i 1/s);
a PID law on the central T-rudder's angle measuring the true wind angle (docs/control.md)
makes every closed-loop eigenvalue negative (dvpp.stability.closed_loop), and in the time
domain takes a 2 deg yaw Dirac back: the heading returns to within 0.01 deg of its trim
within 60 s (the closed-loop heading mode, -0.100 +- 0.80i 1/s, divides the Dirac's 2 deg by
400 in 60 s; the slower sway mode, -0.049 1/s, has 2 % of yaw), while with fixed controls
the same Dirac grows.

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
    assert np.max(np.abs(psi)) <= math.radians(2.0) + 1e-9
    # 60 s after the Dirac: 2 deg x exp(-0.100 x 60) = 0.005 deg by the heading mode
    assert np.max(np.abs(psi[t > 65.0])) < math.radians(0.01)
    fixed = build_model(boat, scenario.model_copy(update={"control": []}))
    ds0 = simulate(fixed, equilibrium=eq).dataset
    t0, psi0 = ds0["time"].values, ds0["psi"].values - eq.state[L.PSI]
    late = np.max(np.abs(psi0[(t0 > t0[-1] - 20.0)]))
    assert late > math.radians(2.0), late  # the oscillation grows without the law

