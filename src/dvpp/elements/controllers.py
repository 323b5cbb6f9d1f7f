"""The scenario's control laws -> the packed table of dvpp.core.controllers (model.ctrl_law).

Each law of ``scenario.control`` (dvpp.config.control_schema) becomes one row (layout.CL_*):
its control channel, the state it measures and the sign (the tack's for heel and roll rate:
heel is phi to leeward), the gains in SI, its integral state's index in the state vector
(after the body states and the element states), and the range of the control it drives: the
range its parameterisation allows (flat and extension [0, 1], reef (0, 1], angles within
+/- 90 deg). Actuator limits (rate, lag, stroke) are not modelled here.

A law without a ``reference`` holds the sensed value of the state the run starts from: the
reference is then filled in by :func:`with_references` once that state is known.
"""

import math

import numpy as np

from dvpp.core import layout as L

#: sensor (dvpp.config.control_schema.SENSORS) -> (index of the state it reads, whether the
#: tack signs it: heel and roll rate are phi and p to leeward)
SENSOR_STATE = {"heave": (L.Z0, False), "heel": (L.PHI, True), "trim": (L.THETA, False),
                "heading": (L.PSI, False), "surge_velocity": (L.U, False),
                "heave_velocity": (L.W, False), "roll_rate": (L.P, True),
                "pitch_rate": (L.Q, False), "yaw_rate": (L.R, False)}
#: [lo, hi] of each control's value
CONTROL_RANGE = {"rake": (-0.5 * math.pi, 0.5 * math.pi),
                 "rudder_angle": (-0.5 * math.pi, 0.5 * math.pi),
                 "extension": (0.0, 1.0), "flat": (0.0, 1.0), "reef": (1e-3, 1.0)}


def pack_control_laws(laws, control_names, tack_sign, first_state):
    """(n_law, N_CL) rows of the laws ``laws`` (ControlLawConfig); ``control_names`` the
    channels ('element.control'), ``first_state`` the index of the first controller state in
    the state vector. A missing reference is NaN (see :func:`with_references`)."""
    rows = np.zeros((len(laws), L.N_CL))
    k = first_state
    for j, law in enumerate(laws):
        state, signed = SENSOR_STATE[law.sensor]
        rows[j, L.CL_KIND] = L.LAW_PI if law.law == "pi" else L.LAW_PROPORTIONAL
        rows[j, L.CL_CHANNEL] = control_names.index(law.control)
        rows[j, L.CL_SENSOR] = state
        rows[j, L.CL_SIGN] = tack_sign if signed else 1.0
        rows[j, L.CL_REF] = np.nan if law.reference is None else law.reference
        rows[j, L.CL_KP] = law.gain
        rows[j, L.CL_KI] = law.integral_gain or 0.0
        rows[j, L.CL_STATE] = -1
        if law.law == "pi":
            rows[j, L.CL_STATE] = k
            k += 1
        rows[j, L.CL_LO], rows[j, L.CL_HI] = CONTROL_RANGE[law.control_name]
    return rows


def with_references(ctrl_law, x):
    """A copy of ``ctrl_law`` whose missing references (NaN) hold the sensed value at the
    state ``x``."""
    out = ctrl_law.copy()
    for row in out:
        if np.isnan(row[L.CL_REF]):
            row[L.CL_REF] = row[L.CL_SIGN] * x[int(row[L.CL_SENSOR])]
    return out


def law_state_names(laws):
    """Names of the controllers' internal states ('law.integral'), in state-vector order."""
    return [f"{law.name}.integral" for law in laws if law.law == "pi"]
