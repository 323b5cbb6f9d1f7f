"""Internal element states integrated with the body states (numba): the circulation lag.

State layout (dvpp.core.layout): x = (eta (6), nu (6), internal block). The internal block
holds, for every lagged lifting surface s (a row of ``model.lag_par``), the two R. T. Jones
lag states x1, x2 [rad] of dvpp.core.unsteady_lift at ``x[lag_par[s, LG_STATE]]`` and the next
index. A state vector of exactly N_STATE entries (what the equilibrium solver and the
linearisation pass) means quasi-steady: no correction is applied, which is what the lag gives
at an equilibrium, where both states equal the surface's quasi-steady angle.

Per loads evaluation, for each surface (a panel of an appendage):

- each wet strip i writes its quasi-steady angle alpha_i, its section speed q_i and its lift
  per unit angle w_i = a_i A_i q_i^2 into ``strip_lag`` (layout.LS_*);
- :func:`lag_corrections` forms alpha_qs = sum w_i alpha_i / sum w_i (the lift-weighted mean:
  the circulatory lift of the panel is linear in it, sum w_i alpha_i = alpha_qs sum w_i) and
  the weighted mean speed U, stores them in ``lag_qs[s]`` and writes the correction
  dalpha = lag_deficit(x1, x2, alpha_qs) = alpha_eff - alpha_qs for every strip of the panel;
- the appendage kernel adds dalpha to each strip's circulatory angle;
- :func:`internal_derivative` writes (dx1, dx2) = lag_derivative(x1, x2, alpha_qs, U, c).

A dry panel (no wet strip) has alpha_qs = 0 at the body speed: its circulation decays, so that
a panel re-entering the water builds its lift from zero along Wagner's function. A raised
(inactive) appendage keeps alpha_qs = 0 too.
"""

import math

from .jit import hot_kernel
from .layout import (LG_APP, LG_CHORD, LG_NSTRIP, LG_STATE, LG_STRIP0, LS_ALPHA, LS_DALPHA,
                     LS_SPEED, LS_WEIGHT, N_STATE, U)
from .unsteady_lift import lag_deficit, lag_derivative


@hot_kernel(inline=True)
def reset_lag_inputs(x, lag_par, lag_qs):
    """Every surface at alpha_qs = 0 [rad] and the body speed [m/s] (overwritten by the
    appendage kernels for the wet panels of active appendages)."""
    speed_b = math.sqrt(x[U] * x[U] + x[U + 1] * x[U + 1] + x[U + 2] * x[U + 2])
    for s in range(lag_par.shape[0]):
        lag_qs[s, 0] = 0.0
        lag_qs[s, 1] = speed_b


@hot_kernel(inline=True)
def lag_corrections(a, x, lag_par, strip_lag, lag_qs):
    """alpha_qs [rad] and U [m/s] of the surfaces of appendage ``a`` into ``lag_qs`` and the
    correction of each of their strips into ``strip_lag[:, LS_DALPHA]`` (0 when ``x`` carries
    no internal state). Returns True if a correction applies (``x`` has the lag states)."""
    active = x.shape[0] > N_STATE
    for s in range(lag_par.shape[0]):
        if int(lag_par[s, LG_APP]) != a:
            continue
        i0 = int(lag_par[s, LG_STRIP0])
        n = int(lag_par[s, LG_NSTRIP])
        sw = 0.0
        sa = 0.0
        sq = 0.0
        for i in range(i0, i0 + n):
            w = strip_lag[i, LS_WEIGHT]
            sw += w
            sa += w * strip_lag[i, LS_ALPHA]
            sq += w * strip_lag[i, LS_SPEED]
        if sw > 0.0:
            lag_qs[s, 0] = sa / sw
            lag_qs[s, 1] = sq / sw
        d = 0.0
        if active:
            k = int(lag_par[s, LG_STATE])
            d = lag_deficit(x[k], x[k + 1], lag_qs[s, 0])
        for i in range(i0, i0 + n):
            strip_lag[i, LS_DALPHA] = d
    return active


@hot_kernel(inline=True)
def internal_derivative(x, lag_par, lag_qs, dx):
    """Derivatives of the internal states of ``x`` into ``dx`` (nothing if x has none)."""
    if x.shape[0] <= N_STATE:
        return
    for s in range(lag_par.shape[0]):
        k = int(lag_par[s, LG_STATE])
        d1, d2 = lag_derivative(x[k], x[k + 1], lag_qs[s, 0], lag_qs[s, 1], lag_par[s, LG_CHORD])
        dx[k] = d1
        dx[k + 1] = d2
