"""Cavitation margin of every wet lifting strip, at the last loads evaluation (issue 20 item 3,
as a sailing limit of the crew trim: docs/models.md §8a "Cavitation").

A strip cavitates when the local pressure at its suction peak falls to the vapour pressure,
i.e. when its cavitation number falls to minus its minimum pressure coefficient (inception,
e.g. Franc & Michel, *Fundamentals of Cavitation*, 2004, §1.2; Carlton, *Marine Propellers and
Propulsion*, ch. 9):

    sigma   = (p_atm + rho g h - p_v) / (1/2 rho V^2)       h the depth of the strip's wet centre
    sigma_i = -Cp_min = (1 + t/c + |c_l| / 4)^2 - 1

The suction peak's velocity is the thin-aerofoil superposition of the section's thickness and
its loading (Abbott & von Doenhoff, *Theory of Wing Sections*, 1959, §4.4): the thickness
adds t/c (the exact maximum velocity on an ellipse of that thickness ratio; a NACA 16-series
section, designed against cavitation, is close to it), a uniformly loaded (a = 1.0) mean line
adds c_l / 4 on the suction side. The margin is sigma - sigma_i: negative where the strip
cavitates. c_l is the strip's lift coefficient on its wet area at its in-plane speed, from the
force the loads evaluation left in the strip work rows (the force normal to the relative
water velocity: for a lifting-line appendage the lift exactly; for a strip-model appendage,
which does not store its strip forces, the quasi-steady c_l = slope x alpha).

Simplified, stated: the suction peak of the ideal section (no leading-edge peak of an
off-design angle, no roughness or bubble nuclei: inception only, not the cavity's effect on
lift, which issue 20's time-domain model is for); the pressure at the calm surface is the
atmosphere's (no wave); sea water at 15 deg C (the boat's default viscosity): vapour pressure
1.705 kPa (ITTC Recommended Procedures 7.5-02-01-03, 2011).
"""

import numpy as np

from dvpp.core import layout as L
from dvpp.core.strip_limits import (P_ATMOSPHERE, P_VAPOUR,  # noqa: F401 (the formulas)
                                    cavitation_number, inception_number, strip_limits)

#: the margin reported for an appendage with no wet strip (it cannot cavitate): a constant, so
#: that the list of margins keeps its length and smoothness for an optimiser
DRY_MARGIN = 10.0


def lifting_line_strips(model):
    """Boolean per strip: True where its appendage is a lifting line (its strip forces are
    stored, c_l is read from them), False for the strip model (c_l = slope x alpha)."""
    out = np.zeros(model.strip.shape[0], dtype=np.bool_)
    par = model.app_par
    for a in range(par.shape[0]):
        if par[a, L.A_MODEL] == L.MODEL_LIFTING_LINE:
            s0, n = int(par[a, L.A_STRIP0]), int(par[a, L.A_NSTRIP])
            out[s0:s0 + n] = True
    return out


def strip_margins(built, x, scr):
    """sigma - sigma_i of every strip (NaN where dry) at the state ``x`` after a loads
    evaluation that left its strip geometry and work rows in ``scr`` (the Scratch)."""
    model = built.model
    n = model.strip.shape[0]
    depth, out = np.empty(n), np.empty(n)
    strip_limits(np.asarray(x, dtype=float), scr.strip_geo, scr.strip_work, model.strip,
                 lifting_line_strips(model), model.body[L.B_RHO_W], model.body[L.B_G], depth,
                 out)
    return out
