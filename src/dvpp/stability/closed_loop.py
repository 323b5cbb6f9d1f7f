"""Linearisation of the controlled right-hand side: the closed loop of the scenario's
``control:`` laws and the boat's actuators about an equilibrium.

The open loop (dvpp.stability.linearize) holds the controls at their trimmed values. The
closed loop is the same right-hand side with u from the controller element
(dvpp.core.controllers.control_vector: the schedule, the laws on the measured state, the
actuators' actual values), and the state extended by the controller's own states (integrals,
derivative filters, sensor delays, actuators' actual values; BuiltModel
``controller_state_names``):

    r_dot = f(r, u(r, z)),   z_dot = g(r, z)

with r the reduced coordinates of dvpp.stability.linearize and z the controller's states.
A_cl is the central difference of that map at the equilibrium, with the steps of
``linearize.STEP`` (the controller states with the control step); the controller's states
there are those a run starts from (dvpp.simulation.internal.controller_start: integrals 0,
filters and delays at their measurement, each actuator at its command), so the equilibrium
of the open loop is one of the closed loop. It is evaluated at t = T_STEADY (< 0: the
schedule's baseline, no sensor noise, which starts at t = 0).
"""

import numpy as np

from dvpp.core.controllers import control_vector
from dvpp.core.model import n_controller_states, n_states
from dvpp.simulation.internal import with_internal_states
from dvpp.simulation.simulate import run_model
from dvpp.stability.linearize import STEP, T_STEADY, Linearisation, ReducedSystem


class ClosedLoopSystem:
    """(r, z) -> (r_dot, z_dot) of the controlled right-hand side about ``x_eq`` with the
    control baseline ``u_eq`` (module docstring)."""

    def __init__(self, built, x_eq, u_eq):
        self.built = built
        self.model = run_model(built, np.asarray(x_eq, dtype=float), np.asarray(u_eq, float))
        self.body = ReducedSystem(built, x_eq)
        self.x_full = with_internal_states(self.model, x_eq)
        n_x = n_states(self.model)
        self.z_index = np.arange(n_x - n_controller_states(self.model), n_x)
        self.u = np.zeros(max(len(built.control_names), 1))
        self.dz = np.zeros(n_x)

    def state(self):
        """(r, z) at the equilibrium."""
        return self.body.reduce(self.x_full[:12]), self.x_full[self.z_index].copy()

    def controls(self, t, r, z):
        """The control vector [rad or -] the controller gives at (r, z), and z_dot."""
        x = self.x_full.copy()
        x[:12] = self.body.expand(r)
        x[self.z_index] = z
        self.dz[:] = 0.0
        m = self.model
        control_vector(t, x, m.ctrl_t, m.ctrl_v, m.ctrl_n, m.ctrl_law, m.ctrl_tab, m.wind_par,
                       m.wind_t, m.wind_f, m.wind_d, True, self.u, self.dz, m.ctrl_model)
        return self.u[:len(self.built.control_names)].copy(), self.dz[self.z_index].copy()

    def __call__(self, t, y):
        n = len(self.body.names)
        r, z = y[:n], y[n:]
        u, z_dot = self.controls(t, r, z)
        return np.concatenate([self.body(t, r, u), z_dot])


def linearize_closed_loop(built, x_eq, u_eq):
    """A of the closed loop (a :class:`Linearisation` with an empty B) of ``built``'s
    scenario laws and boat actuators about the full state ``x_eq`` and controls ``u_eq``."""
    system = ClosedLoopSystem(built, x_eq, u_eq)
    r0, z0 = system.state()
    y0 = np.concatenate([r0, z0])
    h = np.concatenate([system.body.steps(), np.full(z0.size, STEP["control"])])
    n = y0.size
    a = np.zeros((n, n))
    for j in range(n):
        dy = np.zeros(n)
        dy[j] = h[j]
        a[:, j] = (system(T_STEADY, y0 + dy) - system(T_STEADY, y0 - dy)) / (2 * h[j])
    names = list(system.body.names) + list(built.controller_state_names)
    units = list(system.body.units) + ["SI"] * z0.size
    return Linearisation(a=a, b=np.zeros((n, 0)), state_names=names, state_units=units,
                         control_names=[], x_eq=np.asarray(x_eq, dtype=float).copy(),
                         u_eq=np.asarray(u_eq, dtype=float).copy())
