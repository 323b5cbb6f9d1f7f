"""The environment kernel: linear (Airy) waves at any point and time (numba; thesis §II.2).

The sea is a packed array ``wave`` (N_WAVE_COL, n_comp) of components, one column each
(rows ``WC_*`` below, so that a loop over the components reads contiguous memory):
amplitude A [m], circular frequency omega [rad/s], wave number k [rad/m], the unit direction
of propagation (cos alpha, sin alpha) in R0 (alpha from x0 towards y0, eq. 37), phase eps [rad]
and e^{-2 k h} [-] (0 in deep water, h the depth [m]); and a parameter row ``wave_par``
(``WP_*``): the depth h [m] (inf: deep water), the ramp-in time [s], the number of
components, the sum of their amplitudes [m] (a bound on the elevation), the sum of A k
(a bound on the slope of the surface), the sum of A k^2 (a bound on its curvature), the sum of
A omega (a bound on its rate at a fixed point), a fingerprint of the components (so that a
probe of one sea is never read in another) and the sums of A k^4, A k^5, A omega k^4 and
A omega k^5 (bounds on fourth derivatives along a line, for the error of an interpolation
between points: :func:`surface_node`). Each component, with
theta = k (x0 cos alpha + y0 sin alpha) - omega t + eps:

* elevation           eta   = A cos theta                                    (eq. 32)
* horizontal velocity u_h   = A omega F_c(z) cos theta  (along (cos alpha, sin alpha))
* vertical velocity   w     = A omega F_s(z) sin theta
* accelerations       du_h/dt = A omega^2 F_c sin theta,  dw/dt = -A omega^2 F_s cos theta
* dynamic pressure    p_D   = rho g A F_p(z) cos theta                       (eq. 33-34)

with F_c = cosh k(z+h) / sinh kh, F_s = sinh k(z+h) / sinh kh, F_p = cosh k(z+h) / cosh kh
(all -> e^{kz} in deep water, eq. 29), from the potential of eq. 28 and the dispersion
relation omega^2 = g k tanh kh (eq. 30). They are evaluated as e^{kz} (1 +- e^{-2k(z+h)}) /
(1 -+ e^{-2kh}), which neither overflows in deep water nor loses the finite-depth limit.

**Wheeler stretching** above and below the mean surface: a point at height z under the local
crest or trough eta takes the kinematics of the linear field at
z' = (z - eta) h / (h + eta) (deep water: z' = z - eta), so that the surface sees the z = 0
values and the seabed stays still; z' is clamped to <= 0 (a point above the surface sees the
surface values). The dynamic pressure is stretched the same way.

**Ramp-in**: all amplitudes are multiplied by the C1 smoothstep S(t / t_ramp) (1 for
t_ramp = 0), so that a boat trimmed in calm water sails into the sea without a jump; the
ramp's own time derivative is not added to the accelerations.

The kinematics are evaluated in two passes so that each component costs one cos/sin pair
(:func:`sin_cos`, one polynomial evaluation for both) and one exp per point:
:func:`elevation` stores cos theta and sin theta of every component in the scratch ``cs``
(6, n_comp: the phases, then the phasors of two steps; :func:`phase_scratch`) and
:func:`kinematics` reuses them at the stretched height; along equally spaced points
:func:`elevation_step` replaces the cos/sin pair by a complex multiplication, and
:func:`surface_node` does the same while also summing the surface's time derivative and its
derivatives along the line, for an interpolation between such points. With no component (``wave_par[WP_N] == 0``) nothing is evaluated and
callers keep the calm-water path bit for bit.

**Component loops.** Every loop over the components is written once (``_phases_loop``,
``_advance_loop``, ``_kinematic_sums_loop``, ...) and, for seas of at least
:data:`SIMD_MIN_COMPONENTS` components, called as a kernel of its own (``_phases``, ...)
compiled with the LLVM fast-math flags ``reassoc`` and ``contract``
(:data:`COMPONENT_FASTMATH`), on the structure-of-arrays table above: LLVM then evaluates four
components per AVX2 instruction, keeping partial sums per lane; smaller seas (a regular wave)
run the same loop inlined into the caller, without the flags. The two
functions of a component, :func:`sin_cos` and :func:`exp_nonpositive`, are branch-free
polynomials compiled on their own with fused multiply-adds but without reassociation
(:data:`FUNCTION_FASTMATH`: their two-part argument reductions must not be reassociated) and
inlined by LLVM into the loops. So the values differ from the sequential
loops' by rounding only, the same on every call for the same arguments: the partial sums by
a few 1e-16 relative, and each phase, formed with fused multiply-adds, by about an ulp of
itself (2e-12 rad at 1e4 rad, tested). The loops are about 2-5 times faster (docs/performance.md, "Waves: component loops in SIMD").

**Probes: proving a point dry without evaluating the sea.** A probe row (``PR_*``) keeps the
last exact elevation of one point of an element: the sea's fingerprint, the time t1 [s], the
horizontal position (x1, y1) [m, R0] and the elevation without the ramp eta1 [m]. At any later
(or earlier) (x, y, t) of the same sea, each component's phase has moved by
|k (d . c_alpha) - omega (t - t1)| <= k |d| + omega |t - t1| (d the horizontal displacement),
so that

    eta(x, y, t) <= S(t) (eta1 + sum(A k) |d| + sum(A omega) |t - t1|)       (ramp S(t) >= 0)

(:func:`surface_upper_bound`). A point whose height is above that is dry whatever the sea did
in between: an element all of whose points are proved dry this way needs no evaluation at all,
and the next evaluation that cannot prove it refreshes its probes (:func:`probe_store`). For a
foiler's hulls in flight the bound holds for tens of evaluations after each refresh (the
points move 0.2 m per 0.01 s step at 42 kn, and the bound grows by about 0.2 m per step in
the 100-component sea of scenarios/jonswap.yaml); no load changes, only work is skipped.
"""

import math

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

from .jit import hot_kernel

# fdlibm's two-part pi/2 (Cody-Waite reduction) and its sin / cos kernels on [-pi/4, pi/4]
TWO_OVER_PI = 0.63661977236758134308
PIO2_1 = 1.57079632673412561417e+00
PIO2_1T = 6.07710050650619224932e-11
S1, S2, S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
S4, S5, S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
C1, C2, C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
C4, C5, C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11

#: LLVM fast-math flags of :func:`sin_cos` and :func:`exp_nonpositive`: fused multiply-adds
#: only (each a*b + c rounded once), never reassociation, which would undo the two-part
#: argument reductions
FUNCTION_FASTMATH = {"contract"}

WC_A, WC_OMEGA, WC_K, WC_CX, WC_CY, WC_EPS, WC_E2KH = 0, 1, 2, 3, 4, 5, 6
N_WAVE_COL = 7
WP_DEPTH, WP_RAMP, WP_N = 0, 1, 2
WP_AMAX = 3  # sum of the amplitudes [m]: no point higher than this is ever wet
WP_SLOPE = 4  # sum of A k [-]: a bound on the surface's slope |grad eta| anywhere, any time
WP_CURV = 5  # sum of A k^2 [1/m]: a bound on its curvature |u . (grad grad eta) u|, |u| = 1
WP_RATE = 6  # sum of A omega [m/s]: a bound on |d eta / dt| at a fixed point
WP_SEA = 7  # the sea's fingerprint [-] (a 48-bit hash of the component rows): see probes
# sums of A k^4, A k^5 [1/m^3, 1/m^4] and A omega k^4, A omega k^5 [1/(s m^3), 1/(s m^4)]:
# bounds on the fourth derivatives of the surface and of its gradient along any horizontal
# line, for the error of interpolating them between points (dvpp.core.planing_hull)
WP_K4, WP_K5, WP_RATE_K4, WP_RATE_K5 = 8, 9, 10, 11
N_WAVE_PAR = 12
#: [m] two steps between points closer than this are the same step (their phasor is reused)
STEP_TOL = 1e-9


@hot_kernel(fastmath=FUNCTION_FASTMATH)
def sin_cos(x):
    """(sin x, cos x) [-] of a phase x [rad]: Cody-Waite reduction to [-pi/4, pi/4] and
    fdlibm's polynomial kernels. Within 2.3e-16 of libm's sin and cos for |x| up to 1e6 (tested),
    and 2.7x faster than the two libm calls (9.7 against 26 ns here: one reduction for both,
    no branches, docs/performance.md). Compiled on its own with fused multiply-adds only
    (FUNCTION_FASTMATH, see "Component loops"), so that no reassociation touches the two-part
    reduction."""
    fn = np.floor(x * TWO_OVER_PI + 0.5)  # np.floor stays in floating point (math.floor: int)
    r = (x - fn * PIO2_1) - fn * PIO2_1T
    z = r * r
    s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))))
    c = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))))
    # quadrant q = 2 hi + odd (0..3): (s, c), (c, -s), (-s, -c), (-c, s), chosen by exact
    # arithmetic instead of branches (a component's quadrant is random, so branches, even
    # LLVM's for a conditional expression, are mispredicted half the time, docs/performance.md)
    q = fn - 4.0 * np.floor(fn * 0.25)
    hi = np.floor(q * 0.5)
    odd = q - 2.0 * hi
    even = 1.0 - odd
    sin_part = odd * c + even * s  # exact: one product is the value, the other a zero
    cos_part = odd * s + even * c
    flip = hi - odd
    return sin_part * (1.0 - 2.0 * hi), cos_part * (1.0 - 2.0 * flip * flip)


def _bitcast(source, target):
    """An intrinsic reinterpreting a ``source`` value's 64 bits as a ``target`` (an LLVM
    bitcast, no conversion)."""

    @intrinsic
    def cast(typingctx, value):
        if value != source:
            return None

        def codegen(context, builder, signature, args):
            return builder.bitcast(args[0], context.get_value_type(target))

        return target(source), codegen

    return cast


#: the float64 whose IEEE-754 bit pattern is an int64, and the int64 pattern of a float64
_float_from_bits = _bitcast(types.int64, types.float64)
_bits_from_float = _bitcast(types.float64, types.int64)


LOG2_E = 1.4426950408889634
LN2_HI, LN2_LO = 6.93147180369123816490e-01, 1.90821492927058770002e-10  # fdlibm's ln 2
#: 1 / n! for n = 2..13: the Taylor polynomial of e^r on |r| <= ln 2 / 2 (remainder < 1e-16)
E2, E3, E4, E5, E6 = 1 / 2, 1 / 6, 1 / 24, 1 / 120, 1 / 720
E7, E8, E9, E10 = 1 / 5040, 1 / 40320, 1 / 362880, 1 / 3628800
E11, E12, E13 = 1 / 39916800, 1 / 479001600, 1 / 6227020800
#: [-] below this e^x is taken as e^EXP_FLOOR (3e-308, the smallest normal double's order)
EXP_FLOOR = -708.0
#: 1.5 * 2^52: y + SHIFTER rounds y to the nearest integer n (|y| < 2^51), which then sits in
#: the low bits of the sum's bit pattern, bits(SHIFTER) + n
SHIFTER = 6755399441055744.0
SHIFTER_BITS = 0x4338000000000000


@hot_kernel(fastmath=FUNCTION_FASTMATH)
def exp_nonpositive(x):
    """e^x [-] for x <= 0 (the depth factors e^{k z}, z <= 0): Cody-Waite reduction
    x = n ln 2 + r, the Taylor polynomial of e^r to degree 13, and 2^n put in the exponent
    bits. Within 1 ulp of libm's exp on [-700, 0] (tested) and, unlike the libm call,
    vectorised by LLVM inside the component loops (4 components per instruction with AVX2,
    docs/performance.md). Below EXP_FLOOR it returns e^EXP_FLOOR, 3e-308 instead of the
    subnormals or 0: a depth factor that small weighs nothing in any sum. Compiled with
    fused multiply-adds only, as :func:`sin_cos`."""
    x = max(x, EXP_FLOOR)
    # n = round(x / ln 2) by the shifter, not by a float -> int conversion: AVX2 has no
    # vector one, and the four scalar conversions and shuffles per vector it took were about
    # a tenth of the kinematics loop's time (docs/performance.md)
    shifted = x * LOG2_E + SHIFTER
    fn = shifted - SHIFTER
    r = (x - fn * LN2_HI) - fn * LN2_LO
    p = E12 + r * E13
    p = E11 + r * p
    p = E10 + r * p
    p = E9 + r * p
    p = E8 + r * p
    p = E7 + r * p
    p = E6 + r * p
    p = E5 + r * p
    p = E4 + r * p
    p = E3 + r * p
    p = E2 + r * p
    p = 1.0 + r * p
    p = 1.0 + r * p
    return p * _float_from_bits((_bits_from_float(shifted) - SHIFTER_BITS + 1023) << 52)


@njit(cache=True, error_model="numpy", inline="always")
def ramp_factor(t, wave_par):
    """Ramp-in factor [-] at time ``t`` [s]: C1 smoothstep over wave_par[WP_RAMP] [s]."""
    t_ramp = wave_par[WP_RAMP]
    if t_ramp <= 0.0:
        return 1.0
    s = t / t_ramp
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 1.0
    return s * s * (3.0 - 2.0 * s)


PR_SEA, PR_T, PR_X, PR_Y, PR_ETA = 0, 1, 2, 3, 4
N_PROBE_COL = 5


@njit(cache=True, error_model="numpy", inline="always")
def probe_store(probe, i, wave_par, x0, y0, t, eta):
    """Keep in probe row ``i`` the elevation ``eta`` [m] (ramped, as the kernels return it) just
    evaluated at (x0, y0) [m, R0] and time t [s]; at a time when the ramp is 0 the row is
    emptied (the field without the ramp is not known from eta = 0)."""
    ramp = ramp_factor(t, wave_par)
    if ramp > 0.0:
        probe[i, PR_SEA] = wave_par[WP_SEA]
        probe[i, PR_T] = t
        probe[i, PR_X] = x0
        probe[i, PR_Y] = y0
        probe[i, PR_ETA] = eta / ramp
    else:
        probe[i, PR_SEA] = math.nan


@njit(cache=True, error_model="numpy", inline="always")
def surface_upper_bound(probe, i, wave_par, x0, y0, t):
    """An upper bound [m] of the elevation at (x0, y0) [m, R0] and time t [s] from probe row
    ``i`` (module doc, "Probes"); +inf when the row holds nothing of this sea."""
    if probe[i, PR_SEA] != wave_par[WP_SEA]:  # NaN (empty) compares unequal too
        return math.inf
    dx = x0 - probe[i, PR_X]
    dy = y0 - probe[i, PR_Y]
    reach = (wave_par[WP_SLOPE] * math.sqrt(dx * dx + dy * dy)
             + wave_par[WP_RATE] * abs(t - probe[i, PR_T]))
    return ramp_factor(t, wave_par) * (probe[i, PR_ETA] + reach)


#: LLVM fast-math flags of the component loops: ``reassoc`` lets a sum over the components be
#: split into partial sums (SIMD lanes), ``contract`` fuses a multiply and an add; no flag that
#: assumes away NaN or inf, so a NaN state still reaches the events (module doc).
COMPONENT_FASTMATH = {"reassoc", "contract"}
component_loop = hot_kernel(fastmath=COMPONENT_FASTMATH)
#: Seas of fewer components are summed by the same loops inlined into the caller, without the
#: flags: a call costs more than SIMD saves on a few components (one component: a point's
#: elevation, kinematics and step 223 ns through the calls, 107 ns inlined, docs/performance.md).
SIMD_MIN_COMPONENTS = 8


@njit(cache=True, error_model="numpy", inline="always")
def _phases_loop(wave, n, x0, y0, t, cs):
    """cos, sin of each component's phase at (x0, y0, t) into cs rows 0, 1; returns sum A cos."""
    amp, om, k, cx, cy, eps = (wave[WC_A], wave[WC_OMEGA], wave[WC_K], wave[WC_CX],
                               wave[WC_CY], wave[WC_EPS])
    c_row, s_row = cs[0], cs[1]
    eta = 0.0
    for j in range(n):
        s, c = sin_cos(k[j] * (x0 * cx[j] + y0 * cy[j]) - om[j] * t + eps[j])
        c_row[j] = c
        s_row[j] = s
        eta += amp[j] * c
    return eta


@component_loop
def _phases(wave, n, x0, y0, t, cs):
    """:func:`_phases_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _phases_loop(wave, n, x0, y0, t, cs)


@njit(cache=True, error_model="numpy", inline="always")
def _step_phasors_loop(wave, n, dx0, dy0, cs, slot):
    """The phasor e^{i k (dx0 cos alpha + dy0 sin alpha)} of each component's step into step
    slot ``slot`` (cs rows 2 + 2 slot, 3 + 2 slot)."""
    k, cx, cy = wave[WC_K], wave[WC_CX], wave[WC_CY]
    c_row, s_row = cs[2 + 2 * slot], cs[3 + 2 * slot]
    for j in range(n):
        s, c = sin_cos(k[j] * (dx0 * cx[j] + dy0 * cy[j]))
        c_row[j] = c
        s_row[j] = s


@component_loop
def _step_phasors(wave, n, dx0, dy0, cs, slot):
    """:func:`_step_phasors_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _step_phasors_loop(wave, n, dx0, dy0, cs, slot)


@njit(cache=True, error_model="numpy", inline="always")
def _advance_loop(wave, n, cs, slot):
    """Multiply each component's phasor (cs rows 0, 1) by its step (slot ``slot``); returns
    sum A cos of the advanced phases."""
    amp = wave[WC_A]
    c_row, s_row = cs[0], cs[1]
    dc_row, ds_row = cs[2 + 2 * slot], cs[3 + 2 * slot]
    eta = 0.0
    for j in range(n):
        c0, s0 = c_row[j], s_row[j]
        c = c0 * dc_row[j] - s0 * ds_row[j]
        s = s0 * dc_row[j] + c0 * ds_row[j]
        c_row[j] = c
        s_row[j] = s
        eta += amp[j] * c
    return eta


@component_loop
def _advance(wave, n, cs, slot):
    """:func:`_advance_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _advance_loop(wave, n, cs, slot)


@njit(cache=True, error_model="numpy", inline="always")
def _node_sums_loop(wave, n, cs, dx0, dy0, zx, zy):
    """The surface, its rate and their derivatives at the phases in cs rows 0, 1, without the
    ramp (:func:`surface_node`): (eta, eta_t, d.grad eta, d.grad eta_t, z.grad eta,
    z.grad eta_t, d.grad(z.grad eta), d.grad(z.grad eta_t)) for the horizontal vectors
    d = (dx0, dy0) and z = (zx, zy)."""
    amp, om, k, cx, cy = wave[WC_A], wave[WC_OMEGA], wave[WC_K], wave[WC_CX], wave[WC_CY]
    c_row, s_row = cs[0], cs[1]
    eta = eta_t = eta_d = eta_td = g = g_t = g_d = g_td = 0.0
    for j in range(n):
        c, s = c_row[j], s_row[j]
        a_om = amp[j] * om[j]
        kd = k[j] * (cx[j] * dx0 + cy[j] * dy0)
        kz = k[j] * (cx[j] * zx + cy[j] * zy)
        eta += amp[j] * c
        eta_t += a_om * s
        eta_d -= amp[j] * kd * s
        eta_td += a_om * kd * c
        g -= amp[j] * kz * s
        g_t += a_om * kz * c
        g_d -= amp[j] * kz * kd * c
        g_td -= a_om * kz * kd * s
    return eta, eta_t, eta_d, eta_td, g, g_t, g_d, g_td


@component_loop
def _node_sums(wave, n, cs, dx0, dy0, zx, zy):
    """:func:`_node_sums_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _node_sums_loop(wave, n, cs, dx0, dy0, zx, zy)


@njit(cache=True, error_model="numpy", inline="always")
def _kinematic_sums_loop(wave, n, zs, finite_depth, cs):
    """(u, v, w, ax, ay, az, p_d / (rho g)) without the ramp at the stretched height zs [m]
    and the phases in cs rows 0, 1 (:func:`kinematics`)."""
    amp, om, k, cx, cy, e2kh = (wave[WC_A], wave[WC_OMEGA], wave[WC_K], wave[WC_CX],
                                wave[WC_CY], wave[WC_E2KH])
    c_row, s_row = cs[0], cs[1]
    u = v = w = ax = ay = az = pd = 0.0
    if finite_depth:
        for j in range(n):
            ez = exp_nonpositive(k[j] * zs)
            em = e2kh[j] / ez  # e^{-k (z + 2h)}
            fc = (ez + em) / (1.0 - e2kh[j])
            fs = (ez - em) / (1.0 - e2kh[j])
            fp = (ez + em) / (1.0 + e2kh[j])
            c, s = c_row[j], s_row[j]
            a_om = amp[j] * om[j]
            uh = a_om * fc * c
            duh = a_om * om[j] * fc * s
            u += uh * cx[j]
            v += uh * cy[j]
            w += a_om * fs * s
            ax += duh * cx[j]
            ay += duh * cy[j]
            az -= a_om * om[j] * fs * c
            pd += amp[j] * fp * c
    else:
        for j in range(n):
            ez = exp_nonpositive(k[j] * zs)
            c, s = c_row[j], s_row[j]
            a_om_ez = amp[j] * om[j] * ez
            uh = a_om_ez * c
            duh = a_om_ez * om[j] * s
            u += uh * cx[j]
            v += uh * cy[j]
            w += a_om_ez * s
            ax += duh * cx[j]
            ay += duh * cy[j]
            az -= a_om_ez * om[j] * c
            pd += amp[j] * ez * c
    return u, v, w, ax, ay, az, pd


@component_loop
def _kinematic_sums(wave, n, zs, finite_depth, cs):
    """:func:`_kinematic_sums_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _kinematic_sums_loop(wave, n, zs, finite_depth, cs)


@njit(cache=True, error_model="numpy", inline="always")
def _pressure_sum_loop(wave, n, zs, finite_depth, cs):
    """p_D / (rho g) [m] without the ramp at the stretched height zs [m] (:func:`pressure_head`)."""
    amp, k, e2kh, c_row = wave[WC_A], wave[WC_K], wave[WC_E2KH], cs[0]
    pd = 0.0
    if finite_depth:
        for j in range(n):
            ez = exp_nonpositive(k[j] * zs)
            pd += amp[j] * (ez + e2kh[j] / ez) / (1.0 + e2kh[j]) * c_row[j]
    else:
        for j in range(n):
            pd += amp[j] * exp_nonpositive(k[j] * zs) * c_row[j]
    return pd


@component_loop
def _pressure_sum(wave, n, zs, finite_depth, cs):
    """:func:`_pressure_sum_loop` compiled with COMPONENT_FASTMATH (SIMD)."""
    return _pressure_sum_loop(wave, n, zs, finite_depth, cs)


@njit(cache=True, error_model="numpy", inline="always")
def elevation(wave, wave_par, x0, y0, t, cs):
    """Surface elevation eta [m] at (x0, y0) [m, R0] and time t [s]; cos/sin of each
    component's phase into ``cs`` rows 0 and 1 for :func:`kinematics`."""
    n = int(wave_par[WP_N])
    if n == 0:
        return 0.0
    if n < SIMD_MIN_COMPONENTS:
        return ramp_factor(t, wave_par) * _phases_loop(wave, n, x0, y0, t, cs)
    return ramp_factor(t, wave_par) * _phases(wave, n, x0, y0, t, cs)


@njit(cache=True, error_model="numpy", inline="always")
def advance_phases(wave, wave_par, dx0, dy0, cs, same_step):
    """Advance every component's phase (cs rows 0, 1) to the point (dx0, dy0) [m, R0] from the
    one whose phases ``cs`` holds, by the step's phasor (computed into step slot 0 unless
    ``same_step``: the slot holds this step already); exact up to rounding (a few 1e-16 per
    step). Nothing with ``dx0`` NaN: a walk along equally spaced points passes a point whose
    surface is not needed with the same multiplications, so the later points get the values of
    the full walk."""
    if math.isnan(dx0):
        return
    n = int(wave_par[WP_N])
    if n < SIMD_MIN_COMPONENTS:
        if not same_step:
            _step_phasors_loop(wave, n, dx0, dy0, cs, 0)
        _advance_loop(wave, n, cs, 0)
        return
    if not same_step:
        _step_phasors(wave, n, dx0, dy0, cs, 0)
    _advance(wave, n, cs, 0)


@njit(cache=True, error_model="numpy", inline="always")
def elevation_step(wave, wave_par, dx0, dy0, t, cs, same_step, slot=0):
    """eta [m] at the point (dx0, dy0) [m, R0] from the one ``cs`` holds the phases of, as
    :func:`advance_phases` with step slot ``slot`` (0 or 1): points equally spaced along a line,
    such as the strips of one panel or the stations of one hull, cost one complex
    multiplication per component instead of a cos/sin pair."""
    n = int(wave_par[WP_N])
    if n < SIMD_MIN_COMPONENTS:
        if not same_step:
            _step_phasors_loop(wave, n, dx0, dy0, cs, slot)
        return ramp_factor(t, wave_par) * _advance_loop(wave, n, cs, slot)
    if not same_step:
        _step_phasors(wave, n, dx0, dy0, cs, slot)
    return ramp_factor(t, wave_par) * _advance(wave, n, cs, slot)


@njit(cache=True, error_model="numpy", inline="always")
def surface_node(wave, wave_par, step_x, step_y, t, cs, same_step, dx0, dy0, zx, zy):
    """A node of an interpolation of the surface along a horizontal line: at the point
    (step_x, step_y) [m, R0] from the one ``cs`` holds the phases of (as
    :func:`elevation_step`; ``step_x`` NaN: at that point), the elevation eta [m] and its rate
    eta_t [m/s] at the fixed point, their derivatives along d = (dx0, dy0) [m] (d . grad, [m]
    and [m/s]), the slope along z = (zx, zy) [-] (z . grad eta, z . grad eta_t) and its
    derivative along d: eight values, for a cubic Hermite interpolation of eta, eta_t and the
    slopes between nodes d apart per unit of the parameter (dvpp.core.planing_hull)."""
    n = int(wave_par[WP_N])
    advance_phases(wave, wave_par, step_x, step_y, cs, same_step)
    if n < SIMD_MIN_COMPONENTS:
        sums = _node_sums_loop(wave, n, cs, dx0, dy0, zx, zy)
    else:
        sums = _node_sums(wave, n, cs, dx0, dy0, zx, zy)
    ramp = ramp_factor(t, wave_par)
    return (ramp * sums[0], ramp * sums[1], ramp * sums[2], ramp * sums[3], ramp * sums[4],
            ramp * sums[5], ramp * sums[6], ramp * sums[7])


@njit(cache=True, error_model="numpy", inline="always")
def stretched_height(z0, eta, depth):
    """Wheeler-stretched height z' [m] (<= 0) of a point at z0 [m] under the surface eta [m]."""
    if math.isinf(depth):
        zs = z0 - eta
    else:
        zs = (z0 - eta) * depth / (depth + eta)
    return zs if zs < 0.0 else 0.0


@njit(cache=True, error_model="numpy", inline="always")
def kinematics(wave, wave_par, z0, eta, t, cs):
    """(u, v, w, ax, ay, az, p_d / (rho g)) at height z0 [m] below the local surface eta [m].

    Velocities [m/s] and accelerations [m/s^2] of the water in R0, and the dynamic pressure
    head [m] (multiply by rho g for [Pa]); ``cs`` as left by :func:`elevation` at the same
    horizontal position and time.
    """
    n = int(wave_par[WP_N])
    if n == 0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    depth = wave_par[WP_DEPTH]
    zs = stretched_height(z0, eta, depth)
    finite = not math.isinf(depth)
    if n < SIMD_MIN_COMPONENTS:
        u, v, w, ax, ay, az, pd = _kinematic_sums_loop(wave, n, zs, finite, cs)
    else:
        u, v, w, ax, ay, az, pd = _kinematic_sums(wave, n, zs, finite, cs)
    ramp = ramp_factor(t, wave_par)
    return ramp * u, ramp * v, ramp * w, ramp * ax, ramp * ay, ramp * az, ramp * pd


@njit(cache=True, error_model="numpy", inline="always")
def pressure_head(wave, wave_par, z0, eta, t, cs):
    """p_D / (rho g) [m]: the dynamic pressure head of :func:`kinematics` alone (the
    Froude-Krylov pressure integration needs no velocity)."""
    n = int(wave_par[WP_N])
    if n == 0:
        return 0.0
    depth = wave_par[WP_DEPTH]
    zs = stretched_height(z0, eta, depth)
    finite = not math.isinf(depth)
    if n < SIMD_MIN_COMPONENTS:
        return ramp_factor(t, wave_par) * _pressure_sum_loop(wave, n, zs, finite, cs)
    return ramp_factor(t, wave_par) * _pressure_sum(wave, n, zs, finite, cs)


def phase_scratch(wave):
    """The phase scratch ``cs`` (6, n_comp) the kernels take with the component table ``wave``
    (N_WAVE_COL, n_comp) (None: calm water): rows 0, 1 the cos and sin of each phase, rows
    2-5 two step phasors."""
    return np.zeros((6, max(wave.shape[1], 1) if wave is not None else 1))


@njit(cache=True)
def sea_at(wave, wave_par, x0, y0, z0, t, cs, out):
    """Everything at one point, for the user layer and tests: ``out`` (8) receives eta [m],
    (u, v, w) [m/s], (ax, ay, az) [m/s^2] in R0 and the dynamic pressure head [m]."""
    eta = elevation(wave, wave_par, x0, y0, t, cs)
    u, v, w, ax, ay, az, pd = kinematics(wave, wave_par, z0, eta, t, cs)
    out[0] = eta
    out[1], out[2], out[3] = u, v, w
    out[4], out[5], out[6] = ax, ay, az
    out[7] = pd


@njit(cache=True)
def elevation_series(wave, wave_par, x0, y0, times, cs, out):
    """eta [m] at the fixed point (x0, y0) [m, R0] for every time in ``times`` [s]."""
    for i in range(times.shape[0]):
        out[i] = elevation(wave, wave_par, x0, y0, times[i], cs)
