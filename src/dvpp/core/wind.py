"""True wind in R0: speed, direction, vertical gradient and time variation (numba).

The wind blows horizontally. Its speed at height z0 [m] above the calm surface is
``tws(t) * gradient(z0)`` and the air moves toward the R0 angle ``chi(t)`` measured from x0
(North) toward y0 (West). The time table (``wind_t`` [s], ``wind_f`` speed factor [-],
``wind_d`` change of chi [rad]) is piecewise linear and holds its end values outside.

Gradient laws, with z_ref the reference height where tws is given:
  power: (z / z_ref)^a                  (z clamped to >= 0.5 m)
  log:   ln(z / z0) / ln(z_ref / z0)    (z clamped to >= 2 z0)
"""

import math

from numba import njit

from .interp import interp_n
from .layout import LAW_LOG, LAW_POWER, W_CHI, W_EXP, W_LAW, W_NTAB, W_TWS, W_Z0, W_ZREF


@njit(cache=True, error_model="numpy", inline="always")
def gradient_factor(z0, wind_par):
    """Ratio of the wind speed at height ``z0`` [m] to the speed at the reference height."""
    law = int(wind_par[W_LAW])
    if law == LAW_POWER:
        z = z0 if z0 > 0.5 else 0.5
        return (z / wind_par[W_ZREF]) ** wind_par[W_EXP]
    if law == LAW_LOG:
        rough = wind_par[W_Z0]
        z = z0 if z0 > 2.0 * rough else 2.0 * rough
        return math.log(z / rough) / math.log(wind_par[W_ZREF] / rough)
    return 1.0


@njit(cache=True, error_model="numpy", inline="always")
def time_factors(t, wind_par, wind_t, wind_f, wind_d):
    """Speed factor [-] and direction change [rad] of the true wind at time ``t`` [s]."""
    n = int(wind_par[W_NTAB])
    if n == 0:
        return 1.0, 0.0
    return interp_n(wind_t, wind_f, n, t), interp_n(wind_t, wind_d, n, t)


@njit(cache=True, error_model="numpy", inline="always")
def true_wind_velocity(z0, speed_factor, direction_change, wind_par):
    """True wind velocity (w_x0, w_y0) [m/s] in R0 at height ``z0`` [m]."""
    speed = wind_par[W_TWS] * speed_factor * gradient_factor(z0, wind_par)
    chi = wind_par[W_CHI] + direction_change
    return speed * math.cos(chi), speed * math.sin(chi)
