"""The equilibrium solver's residual kernel (dvpp.core.steady) is the Python composition it
replaced: state_from_attitude, lock_values, accelerations, the scaling by g and l_ref and the
ride height of readable_states, bit for bit, on random unknowns around the demo trim with a
target ride height and with locked DOFs (a regression check of the refactoring; the solver's
physics is validated elsewhere)."""

import numpy as np
import pytest

from dvpp.core.loads import accelerations
from dvpp.equilibrium.problem import T_STEADY, SteadyProblem
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.state import lock_values, readable_states


def _python_residual(pb, u):
    x, ctrl, _ = pb.unpack(u)
    pb.scr.lock_value[:] = lock_values(x, pb.model.locked)
    accelerations(T_STEADY, x, ctrl, pb.model, pb.scr, False)
    acc = pb.scr.acc
    r = np.concatenate([acc[:3] / pb.g, acc[3:] * pb.l_ref / pb.g])
    if pb.adjust == "flat_for_ride_height":
        ride = readable_states(x, pb.built.tack_sign, pb.built.main_hull_points_b)
        r = np.append(r, (ride["ride_height"] - pb.target_ride) / 10.0)
    return r


@pytest.mark.parametrize("scenario", [
    {"equilibrium": {"adjust": "flat_for_ride_height", "target_ride_height": "1 m"}},
    {"dofs": {"locked": ["sway", "yaw"]}},
])
def test_kernel_residual_is_the_python_one_bit_for_bit(ultime32, scenario):
    data = {"name": "r", "wind": {"tws": "20 kn", "twa": "120 deg"}, **scenario}
    pb = SteadyProblem(build_model(ultime32, scenario_from_dict(data)))
    start = {"boat_speed": 20.0, "leeway": 0.05, "z0": 1.5, "heel": 0.02, "trim": 0.0,
             "flat": 0.8, "rudder": 0.0}
    pb.fixed = {n: start[n] for n in ("boat_speed", "leeway", "z0", "heel", "trim")}  # as solve()
    u0 = np.array([start[n] for n in pb.names])
    rng = np.random.default_rng(1)
    for _ in range(50):
        u = u0 + rng.normal(scale=0.05, size=u0.size) * np.maximum(np.abs(u0), 0.1)
        np.testing.assert_array_equal(pb.residual(u), _python_residual(pb, u))
