"""Dispersion of linear water waves: omega^2 = g k tanh(k h) (thesis eq. 30 for h -> inf).

Pure Python and math only, so that the seakeeping tool (``dvpp seakeeping``) and the sea set-up
(dvpp.environment.waves, which re-exports both functions) share it without the former importing
the numba environment kernel.
"""

import math


def wave_number(omega, depth=math.inf, g=9.81):
    """Wave number k [rad/m] of circular frequency ``omega`` [rad/s] at ``depth`` [m] (eq. 30)."""
    omega = float(omega)
    if omega <= 0.0:
        raise ValueError(f"omega must be > 0 rad/s, got {omega}")
    k_deep = omega * omega / g
    if math.isinf(depth):
        return k_deep
    kh0 = k_deep * depth
    # Fenton & McKee explicit start, then Newton on f(k) = g k tanh(kh) - omega^2
    k = k_deep / math.tanh(kh0 ** 0.75) ** (2.0 / 3.0)
    for _ in range(50):
        th = math.tanh(k * depth)
        f = g * k * th - omega * omega
        df = g * th + g * k * depth * (1.0 - th * th)
        dk = f / df
        k -= dk
        if abs(dk) < 1e-14 * k:
            break
    return k


def group_velocity(omega, depth=math.inf, g=9.81):
    """Group velocity c_g [m/s] = d omega / d k = c/2 (1 + 2kh / sinh 2kh)."""
    k = wave_number(omega, depth, g)
    c = omega / k
    if math.isinf(depth) or 2.0 * k * depth > 700.0:
        return 0.5 * c
    return 0.5 * c * (1.0 + 2.0 * k * depth / math.sinh(2.0 * k * depth))
