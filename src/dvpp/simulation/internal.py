"""Initial values of the internal element states (dvpp.core.internal) for a simulation.

At an equilibrium (or any start state, taken as steady) the two lag states of every lifting
surface equal its quasi-steady angle alpha_qs: they are derived from one loads evaluation at
the start state, not solved for. The radiation memory states of the hulls (dvpp.core.radiation)
start at zero: at rest, as their input (the perturbation velocity) is zero in a steady state. The equilibrium solver and the linearisation work on the 12
body states alone (a 12-entry state is the quasi-steady model, dvpp.core.internal), so the
linearisation holds the lag states at their equilibrium values (docs/models.md §12.1).
"""

import numpy as np

from dvpp.core import layout as L
from dvpp.core.controllers import control_vector
from dvpp.core.loads import loads
from dvpp.core.model import make_scratch, n_internal, n_states
from dvpp.core.unsteady_lift import N_LAG_STATES


def with_internal_states(model, x_body, t=0.0):
    """The full state (n_states(model)) at time ``t`` [s]: ``x_body`` (12) followed by the
    internal states of a steady start (lag states = each surface's alpha_qs [rad])."""
    x_body = np.asarray(x_body, dtype=float)[:L.N_STATE]
    if n_internal(model) == 0:
        return x_body.copy()
    scr = make_scratch(model)
    # the controls the run starts with: the schedule and the control laws at this state
    control_vector(t, x_body, model.ctrl_t, model.ctrl_v, model.ctrl_n, model.ctrl_law,
                   scr.ctrl)
    loads(t, x_body, scr.ctrl, model, scr, False, scr.tau)
    x = np.zeros(n_states(model))
    x[:L.N_STATE] = x_body
    for s in range(model.lag_par.shape[0]):
        k = int(model.lag_par[s, L.LG_STATE])
        x[k:k + N_LAG_STATES] = scr.lag_qs[s, 0]
    return x
