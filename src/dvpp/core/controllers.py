"""The controller element: the control vector u of the right-hand side f(t, x, u) (numba).

Every run's controls come from here: ``controls(t, x, model, u)`` writes u (one value per
control channel, dvpp.simulation.model's ``control_names``) at time ``t`` [s] and state
``x``. The default controller replays the schedule (the trimmed settings, with the scenario's
control steps and ramps, ``model.ctrl_t``, ``ctrl_v``, ``ctrl_n``); each row of
``model.ctrl_law`` (layout.CL_*) then adds a feedback law on one channel:

* proportional: u_c = u_c,schedule - K_p (s y - y_ref)
* PI: the same minus K_i z, with z = integral of (s y - y_ref) dt an internal state of the
  controller, integrated with the body states (its index CL_STATE, after the element
  states; ``controller_derivative``)

with y = x[CL_SENSOR] the measured state, s = CL_SIGN, and the result clamped to the
channel's range [CL_LO, CL_HI]. Laws are applied in row order, so two laws on one channel
add. The equilibrium solver and the linearisation do not call this: they pass u
explicitly (open loop), as the right-hand side's u is an input there. This is the plug point
of the flight and heading controllers (issue 20): a new law is a new ``LAW_*`` branch here
and its schema and packer in dvpp.elements.controllers.
"""

from .jit import hot_kernel
from .layout import (CL_CHANNEL, CL_HI, CL_KI, CL_KIND, CL_KP, CL_LO, CL_REF, CL_SENSOR,
                     CL_SIGN, CL_STATE, LAW_PI)
from .interp import interp_row


def n_law_states(ctrl_law):
    """Number of controller states of the laws ``ctrl_law`` (one per PI law)."""
    return int(sum(1 for row in ctrl_law if row[CL_KIND] == LAW_PI))


@hot_kernel(inline=True)
def controls(t, x, model, u):
    """The control vector ``u`` [rad or -] at time ``t`` [s] and state ``x`` (module doc): tuple
    glue, inlined; the work is :func:`control_vector`, a called kernel."""
    control_vector(t, x, model.ctrl_t, model.ctrl_v, model.ctrl_n, model.ctrl_law, u)


@hot_kernel
def control_vector(t, x, ctrl_t, ctrl_v, ctrl_n, law, u):
    """The schedule at ``t`` [s] plus the laws ``law`` at the state ``x`` into ``u``."""
    for c in range(ctrl_t.shape[0]):
        u[c] = interp_row(ctrl_t, ctrl_v, c, int(ctrl_n[c]), t)
    for j in range(law.shape[0]):
        c = int(law[j, CL_CHANNEL])
        error = law[j, CL_SIGN] * x[int(law[j, CL_SENSOR])] - law[j, CL_REF]
        value = u[c] - law[j, CL_KP] * error
        k = int(law[j, CL_STATE])
        if k >= 0 and k < x.shape[0]:
            value -= law[j, CL_KI] * x[k]
        u[c] = min(max(value, law[j, CL_LO]), law[j, CL_HI])


@hot_kernel(inline=True)
def controller_derivative(x, model, dx):
    """Derivatives of the controllers' internal states of ``x`` into ``dx``: the measured error
    of each PI law (nothing for a state vector without them)."""
    law = model.ctrl_law
    for j in range(law.shape[0]):
        k = int(law[j, CL_STATE])
        if k >= 0 and k < x.shape[0]:
            dx[k] = law[j, CL_SIGN] * x[int(law[j, CL_SENSOR])] - law[j, CL_REF]
