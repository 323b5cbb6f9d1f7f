"""Element-by-element heave and pitch stiffness and damping at an equilibrium.

Which hull, foil, rudder or sail makes a flying trim stiff or soft in heave and pitch, and
which damps it, is what a designer asks of an eigenvalue (issue 20 item 5; thesis Part III
§2: the foil and rudder elevator shares of the heave and pitch stiffness). For every element
of the build and for the boat as a whole this module differentiates the loads function (the
one of the simulation and the linearisation, dvpp.core.loads.loads) about a state, by
central differences with the steps of dvpp.stability.linearize.STEP, reading each element's
loads (``scr.elem``: Rb, about the CG):

* ``heave_stiffness`` k_z = -dF_z/dz0 [N/m] and ``heave_damping`` c_z = -dF_z/dw [N s/m];
* ``pitch_stiffness`` k_theta = -dM_y/dtheta [N m/rad] and ``pitch_damping``
  c_theta = -dM_y/dq [N m s/rad];
* the couplings ``heave_pitch_coupling`` -dF_z/dtheta [N/rad] and ``pitch_heave_coupling``
  -dM_y/dz0 [N m/m].

F_z and M_y are the Rb components (z up, y to port: a positive theta and a positive M_y are
bow down, docs/conventions.md), z0 the CG's earth height, w and q the Rb heave velocity and
pitch rate; a positive stiffness or damping restores or resists. The derivatives are the
quasi-static ones: the internal states (circulation lag, radiation memory, controllers) are
held at their values in ``x``, and the added mass is not in them (it is in the
linearisation's mass matrix). The row ``other`` is the total minus the elements (gravity, the
linear damping matrix), ``total`` the loads function's own sum, so that the rows add up.
"""

import numpy as np
import xarray as xr

from dvpp.core import layout as L
from dvpp.core.loads import loads
from dvpp.stability.linearize import STEP, T_STEADY

#: quantity -> (force (2) or moment (4) row of the loads, state index, step key, unit)
QUANTITIES = {
    "heave_stiffness": (2, L.Z0, "heave", "N/m"),
    "heave_damping": (2, L.W, "velocity", "N s/m"),
    "pitch_stiffness": (4, L.THETA, "angle", "N m/rad"),
    "pitch_damping": (4, L.Q, "rate", "N m s/rad"),
    "heave_pitch_coupling": (2, L.THETA, "angle", "N/rad"),
    "pitch_heave_coupling": (4, L.Z0, "heave", "N m/m"),
}


def element_contributions(built, x, ctrl=None):
    """xarray.Dataset of the QUANTITIES (variables, SI, with ``units``) over ``element``
    (the build's element names, then ``other`` and ``total``) at the full state ``x`` and
    controls ``ctrl`` (default: the boat's)."""
    x = np.asarray(x, dtype=float)
    ctrl = built.control_base if ctrl is None else np.asarray(ctrl, dtype=float)
    scr = built.scratch()
    tau = np.zeros(6)
    n_elem = len(built.element_names)

    def rows(state):
        loads(T_STEADY, state, ctrl, built.model, scr, False, tau)
        elem = scr.elem[:n_elem].copy()
        return np.vstack([elem, tau - elem.sum(axis=0), tau])

    data = {}
    for name, (row, index, step_key, unit) in QUANTITIES.items():
        h = STEP[step_key]
        up, down = x.copy(), x.copy()
        up[index] += h
        down[index] -= h
        deriv = (rows(up)[:, row] - rows(down)[:, row]) / (2.0 * h)
        data[name] = xr.DataArray(-deriv, dims="element", attrs={"units": unit})
    return xr.Dataset(data, coords={"element": list(built.element_names) + ["other", "total"]})
