"""A hull's 2D+t dynamic lift in the loads loop, and the state-dependent generalised mass (numba).

Wiring of dvpp.core.planing (Faltinsen 2005 ch. 9, Zarnick 1978) into ``total_loads``: for
every hull with ``hull_par[h, H_PLAN] == 1``, each 2D+t section's keel point (model.plan_sec,
Rb from the CG, bow to transom) gets its immersion zeta below the local surface and its rate
zeta_dot (:func:`dvpp.core.planing.section_immersion`; in waves eta and d eta/dt at the keel
point's horizontal position, else 0), and :func:`dvpp.core.planing.planing_loads` gives the
normal force Fz along zb and its moment, plus the added mass A33, A35, A55.

Split with the other hull loads (dvpp.core.hull), so that nothing is counted twice:

* buoyancy: the hydrostatic table only (2D+t has no hydrostatic term);
* dynamic lift: 2D+t only, a force along zb through the sections (no longitudinal part: the
  pressure drag of the lift, -f tan(tau), is left out, as the residuary resistance of the hull's
  table is a towing-tank total that already holds its mean);
* resistance: friction + residuary (dvpp.core.hull), along the flow.

The force acts at the sections' keel points, so its moment about the CG is
(ry Fz, My, 0) with ry the hull's lateral offset (all its sections share it) and My = -sum x f.
The added mass acts along g = (0, 0, 1, ry, -x, 0) per section, so that

    A[2, 2] = A33, A[2, 3] = ry A33, A[3, 3] = ry^2 A33,
    A[2, 4] = A35, A[3, 4] = ry A35, A[4, 4] = A55        (symmetric)

is added to ``scr.hull_a`` and ``scr.hull_wet[0]`` is set. ``accelerations`` then solves
(M_rb + A_const + A_planing(x)) nu_dot = F by :func:`invert6` instead of using the constant
``model.minv``. A hull whose keel points are all above the surface (above the sum of the
amplitudes in waves, above z = 0 in calm water) is skipped after one pass over its keel heights;
in calm water the pass is not even made when the hydrostatic table says the hull is dry, so the
flying path costs what it did. In waves a hull within reach of the sum of the amplitudes gets
the surface at every section from nodes along its keel (:func:`keel_surface`, below), unless
the probes its last pass left at those nodes prove the whole hull dry without evaluating the
sea (:func:`proved_dry`, dvpp.core.waves "Probes"): a flying hull is evaluated once per tens
of evaluations. A hull whose nodes' values bound the interpolated surface below every keel
point stops after the nodes, before the sections. Neither proof changes a load.

In waves the surface is evaluated on the keel's chord line (the straight line through the
bow and transom keel points, in Rb) and moved from there to each keel point's horizontal
position, off * zb_h (off the keel's height above its chord line, zb_h the horizontal part of
zb), by its slope: exact to first order in the offset, the remainder at most
1/2 sum(A k^2) |off zb_h|^2 in eta and 1/2 sum(A omega k^2) |off zb_h|^2 in d eta/dt. Along
the line the sea is summed only at nodes every few sections (:func:`keel_surface`), equally
spaced, so that a node costs one complex multiplication per component instead of a cos/sin
pair (dvpp.core.waves.surface_node); between nodes eta, d eta/dt and their slopes along zb_h
are cubic Hermite interpolants from their values and derivatives along the line at the two
nodes. The stride (:func:`node_stride`) is the largest, up to 8 sections, whose bound on
Hermite's remainder is within 1 mm on eta and 1 cm/s on d eta/dt; 4 sections (1 m) in the
JONSWAP sea of scenarios/jonswap.yaml, whose shortest component is 4.9 m long, for a bound of
0.8 mm and 2.8 mm/s. Both approximations together were at most 0.46 mm over 300 states of
ultime32 in that sea (0.6 m of rocker, up to 10 deg of heel; tested), well inside the 2D+t
model's own approximation of taking zeta vertically. The probes' proof carries both
remainders, so it never skips a hull the pass at the nodes would find wet (tested bit for
bit).

Simplifications are those of dvpp.core.planing (docs/models.md "Planing"); in addition the
sections' zeta is taken vertically (the keel normal to first order in heel and trim), the ramp's
time derivative is not in d eta/dt, and a hull going astern (u < 0) gets u = 0 (no 2D+t).
"""

import math

from .frames import earth_xy
from .jit import hot_kernel
from .layout import H_KW, H_NPS, H_PDS, H_POFF, PS_DZ, PS_HB0, PS_X, PS_Y, PS_Z, U, Z0
from .planing import PL_A33, PL_A35, PL_A55, PL_FZ, PL_MY, planing_loads, section_immersion
from .waves import (N_PROBE_COL, STEP_TOL, WP_AMAX, WP_CURV, WP_K4, WP_K5, WP_RATE_K4,
                    WP_RATE_K5, WP_SLOPE, elevation, probe_store, ramp_factor, surface_node,
                    surface_upper_bound)


#: the most sections between two nodes of the keel-line surface (:func:`node_stride`)
MAX_NODE_STRIDE = 8
#: [m] and [m/s]: the bounds the interpolated surface's error must stay within, on eta and
#: on d eta/dt (:func:`node_stride`): 1 mm, and 1 cm/s against touch-down rates of order 1 m/s
NODE_TOL_ETA = 1e-3
NODE_TOL_RATE = 1e-2


@hot_kernel(inline=True)
def node_stride(h, hull_par, wave_par):
    """(stride, eta_bound, rate_bound): the number of sections between two nodes of hull
    ``h``'s keel-line surface in this sea, and the bounds [m, m/s] on the error of its
    interpolation at a keel point.

    Between nodes a stride of s sections apart (s ds along the chord line, ds the sections'
    spacing there, hull_par H_PDS), the surface eta and its rate are cubic Hermite
    interpolants from their values and derivatives along the line at both nodes, and so are
    the slopes that move them off the line to the keel (module doc). Hermite's remainder is at
    most (s ds)^4 / 384 times the fourth derivative along the line: sum(A k^4) for eta,
    sum(A k^5) for its slope (times the keel's largest offset from its chord line, H_POFF, as
    |zb_h| <= 1), and the same with A omega for the rate. The stride is the largest, up to
    MAX_NODE_STRIDE, whose bounds are within NODE_TOL_ETA and NODE_TOL_RATE; it depends on the
    sea and the hull's geometry only (not on the state), so the loads stay smooth in the
    state."""
    ds, off_max = hull_par[h, H_PDS], hull_par[h, H_POFF]
    per_eta = (wave_par[WP_K4] + off_max * wave_par[WP_K5]) / 384.0  # [1/m^3] per (s ds)^4
    per_rate = (wave_par[WP_RATE_K4] + off_max * wave_par[WP_RATE_K5]) / 384.0
    stride = MAX_NODE_STRIDE
    while stride > 1:
        length4 = (stride * ds) ** 4
        if per_eta * length4 <= NODE_TOL_ETA and per_rate * length4 <= NODE_TOL_RATE:
            return stride, per_eta * length4, per_rate * length4
        stride -= 1
    return 1, 0.0, 0.0  # every section is a node: nothing is interpolated


#: columns of a hull's probe row after the probe's own (dvpp.core.waves PR_*): the rigid
#: geometry of the sections nearest to its node (Rb, for the stride in PN_STRIDE; NaN until
#: :func:`proved_dry` first needs it): the largest distance from the node's point to a keel
#: point [m], the largest |rx - rx_node| [m], the smallest and largest keel offset from the
#: chord line [m]
PN_STRIDE, PN_RHO, PN_HALF, PN_OFF_LO, PN_OFF_HI = (N_PROBE_COL, N_PROBE_COL + 1,
                                                     N_PROBE_COL + 2, N_PROBE_COL + 3,
                                                     N_PROBE_COL + 4)
N_PLAN_PROBE_COL = N_PROBE_COL + 5


@hot_kernel(inline=True)
def node_window(h, plan_sec, n, stride, node, row, probe):
    """The section of node ``node`` of hull ``h`` (every ``stride`` sections and the last one);
    the rigid geometry of the sections nearest to it into ``probe`` row ``row`` (PN_* columns)
    unless the row holds that of this stride already (a scratch serves one model, so its
    hulls' geometry does not change)."""
    kn = min(node * stride, n - 1)
    if probe[row, PN_STRIDE] != stride:
        k_prev = max(kn - stride, 0) if kn < n - 1 else ((n - 2) // stride) * stride
        lo = 0 if kn == 0 else (k_prev + kn) // 2 + 1
        hi = n - 1 if kn == n - 1 else (kn + min(kn + stride, n - 1)) // 2
        rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
        chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
        rxn = plan_sec[h, kn, PS_X]
        rzn = rz0 + chord_slope * (rxn - rx0)
        rho2 = half = 0.0
        off_lo = off_hi = plan_sec[h, lo, PS_Z] - (rz0 + chord_slope * (plan_sec[h, lo, PS_X] - rx0))
        for k in range(lo, hi + 1):
            rx, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Z]
            rho2 = max(rho2, (rx - rxn) * (rx - rxn) + (rz - rzn) * (rz - rzn))
            half = max(half, abs(rx - rxn))
            off = rz - (rz0 + chord_slope * (rx - rx0))
            off_lo = min(off_lo, off)
            off_hi = max(off_hi, off)
        probe[row, PN_RHO] = math.sqrt(rho2)
        probe[row, PN_HALF] = half
        probe[row, PN_OFF_LO] = off_lo
        probe[row, PN_OFF_HI] = off_hi
        probe[row, PN_STRIDE] = stride
    return kn


@hot_kernel
def proved_dry(h, x, r_0b, plan_sec, n, t, wave_par, probe, row0, stride, margin):
    """True if the probes of hull ``h``'s keel-line nodes (``probe`` rows ``row0`` + node, as
    :func:`keel_surface` last left them) prove every section dry now, so that the hull needs
    no evaluation of the sea at all (dvpp.core.waves, "Probes").

    Each section is checked against its nearest node (the nodes every ``stride`` sections and
    at the last one, on the keel's chord line): the bound B at the node's point now
    (dvpp.core.waves.surface_upper_bound), plus S(t) sum(A k) rho (rho the largest distance
    from the node's point to a keel point of its sections, a rigid distance taken in Rb), plus
    1/2 sum(A k^2) |o|^2, the most by which the chord-line surface :func:`keel_surface` moves
    to a keel point can exceed the true one there (module doc), plus ``margin`` [m], the most
    by which its interpolation between nodes can exceed that (:func:`node_stride`); the
    lowest keel point of those sections must be above that. A keel point r_n + (a, b) in Rb
    from the node's point r_n, with b = chord_slope a + off, is at height
    z_n + (e0 + e2 chord_slope) a + e2 off (e the earth-z row of R_0b), so the lowest is at
    least z_n - |e0 + e2 chord_slope| max|a| + min(e2 off) over the sections: a bound from
    the window's rigid geometry (:func:`node_window`, kept in the probe row), without a loop
    over the sections."""
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
    chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
    tilt = abs(e0 + e2 * chord_slope)
    zb_h2 = r_0b[0, 2] * r_0b[0, 2] + r_0b[1, 2] * r_0b[1, 2]
    ramped_slope = ramp_factor(t, wave_par) * wave_par[WP_SLOPE]
    half_curv = 0.5 * wave_par[WP_CURV]
    ry = plan_sec[h, 0, PS_Y]
    z_side = x[Z0] + e1 * ry
    n_nodes = -(-(n - 1) // stride) + 1
    for node in range(n_nodes):
        row = row0 + node
        kn = node_window(h, plan_sec, n, stride, node, row, probe)
        rxn = plan_sec[h, kn, PS_X]
        rzn = rz0 + chord_slope * (rxn - rx0)  # the node's point, on the chord line
        px, py = earth_xy(x, r_0b, rxn, ry, rzn)
        off_lo, off_hi = probe[row, PN_OFF_LO], probe[row, PN_OFF_HI]
        off2 = max(off_lo * off_lo, off_hi * off_hi)
        z_low = (z_side + e0 * rxn + e2 * rzn - tilt * probe[row, PN_HALF]
                 + min(e2 * off_lo, e2 * off_hi))
        top = (surface_upper_bound(probe, row, wave_par, px, py, t)
               + ramped_slope * probe[row, PN_RHO] + half_curv * off2 * zb_h2 + margin)
        if z_low <= top + STEP_TOL:
            return False
    return True


#: the first of the eight rows of ``hull_planing``'s ``work`` that hold the node sums of
#: :func:`keel_surface` (rows 0-3 are planing_loads'), and the number of rows
NODE_ROWS = 4
N_PLAN_WORK = NODE_ROWS + 8
#: the largest |h10(u)| = u (1 - u)^2 and |h11(u)| = u^2 (1 - u) of cubic Hermite on [0, 1]
HERMITE_TANGENT_MAX = 4.0 / 27.0


@hot_kernel
def keel_surface(h, x, r_0b, plan_sec, n, t, wave, wave_par, cs, stride, eta_out, rate_out,
                 probe, row0, work):
    """eta [m] and d eta/dt [m/s] at the keel point of every section of hull ``h`` into
    ``eta_out[k]``, ``rate_out[k]``, and True; or False, with nothing written there, if the
    nodes' values prove every section dry. Each node's elevation goes to its ``probe`` row,
    ``row0`` + node (:func:`proved_dry`); its eight sums to ``work`` rows NODE_ROWS on.

    The sea is summed at nodes every ``stride`` sections (and at the last section) on the
    keel's chord line: equally spaced, so that a node costs one complex multiplication per
    component (dvpp.core.waves.surface_node). Between nodes, at u = (k - a) / (b - a) of the
    interval [a, b], eta, eta_t and the slopes along zb_h (the horizontal part of zb) are
    cubic Hermite interpolants, and the keel point, off * zb_h from its line point, gets
    eta + off (zb_h . grad eta) and the same for the rate (module doc; error bounds in
    :func:`node_stride`). With ``stride`` 1 every section is a node, summed exactly.

    The proof bounds the interpolants themselves, so it changes no load: on [0, 1] the
    weights h00, h01 of the values are in [0, 1] and sum to 1, those of the derivatives are
    at most 4/27 in magnitude, so in an interval eta <= max(eta_a, eta_b) + 4/27 (|eta'_a| +
    |eta'_b|) and likewise |slope| (derivatives per unit of u). A section whose keel is above
    that plus |off| times the slope's bound has zeta < 0 (dry) in the full pass."""
    rx0, rz0 = plan_sec[h, 0, PS_X], plan_sec[h, 0, PS_Z]
    chord_slope = (plan_sec[h, n - 1, PS_Z] - rz0) / (plan_sec[h, n - 1, PS_X] - rx0)
    ry = plan_sec[h, 0, PS_Y]
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    z_side = x[Z0] + e1 * ry
    zb_x, zb_y = r_0b[0, 2], r_0b[1, 2]  # earth-horizontal part of zb per metre along it
    px, py = earth_xy(x, r_0b, rx0, ry, rz0)
    # one section's step along the line (the sections are equally spaced), for the derivatives
    qx, qy = earth_xy(x, r_0b, plan_sec[h, n - 1, PS_X], ry, plan_sec[h, n - 1, PS_Z])
    dx, dy = (qx - px) / (n - 1), (qy - py) / (n - 1)
    elevation(wave, wave_par, px, py, t, cs)
    nan = math.nan
    sums = surface_node(wave, wave_par, nan, 0.0, t, cs, False, dx, dy, zb_x, zb_y)
    for r in range(8):
        work[NODE_ROWS + r, 0] = sums[r]
    probe_store(probe, row0, wave_par, px, py, t, sums[0])
    step_x = step_y = nan  # the last node step, whose phasor is in the scratch
    maybe_wet = False
    node = 0
    a = 0
    while a < n - 1:  # the nodes, and the proof
        b = min(a + stride, n - 1)
        rxb = plan_sec[h, b, PS_X]
        bx, by = earth_xy(x, r_0b, rxb, ry, rz0 + chord_slope * (rxb - rx0))
        sx, sy = bx - px, by - py
        same = abs(sx - step_x) < STEP_TOL and abs(sy - step_y) < STEP_TOL
        if same:
            sx, sy = step_x, step_y
        px, py = px + sx, py + sy
        step_x, step_y = sx, sy
        sums = surface_node(wave, wave_par, sx, sy, t, cs, same, dx, dy, zb_x, zb_y)
        node += 1
        for r in range(8):
            work[NODE_ROWS + r, node] = sums[r]
        probe_store(probe, row0 + node, wave_par, px, py, t, sums[0])
        if not maybe_wet:
            tan = HERMITE_TANGENT_MAX * float(b - a)
            ea, eb = work[NODE_ROWS, node - 1], sums[0]
            eta_top = max(ea, eb) + tan * (abs(work[NODE_ROWS + 2, node - 1]) + abs(sums[2]))
            slope_top = (max(abs(work[NODE_ROWS + 4, node - 1]), abs(sums[4]))
                         + tan * (abs(work[NODE_ROWS + 6, node - 1]) + abs(sums[6])))
            for k in range(a, b + 1):
                rx, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Z]
                off = rz - (rz0 + chord_slope * (rx - rx0))
                if z_side + e0 * rx + e2 * rz <= eta_top + slope_top * abs(off) + STEP_TOL:
                    maybe_wet = True
                    break
        a = b
    if not maybe_wet:
        return False
    a = 0
    node = 0
    while a < n - 1:  # the interpolation between nodes node and node + 1
        b = min(a + stride, n - 1)
        m = float(b - a)  # derivatives per unit of u: m sections of (dx, dy)
        # per node: eta, eta_t, their derivatives along d, then the same for the slope along zb_h
        r0 = NODE_ROWS
        eta_a, rate_a, eta_da, rate_da = (work[r0, node], work[r0 + 1, node],
                                          work[r0 + 2, node], work[r0 + 3, node])
        g_a, gr_a, g_da, gr_da = (work[r0 + 4, node], work[r0 + 5, node],
                                  work[r0 + 6, node], work[r0 + 7, node])
        eta_b, rate_b, eta_db, rate_db = (work[r0, node + 1], work[r0 + 1, node + 1],
                                          work[r0 + 2, node + 1], work[r0 + 3, node + 1])
        g_b, gr_b, g_db, gr_db = (work[r0 + 4, node + 1], work[r0 + 5, node + 1],
                                  work[r0 + 6, node + 1], work[r0 + 7, node + 1])
        last = b + 1 if b == n - 1 else b
        for k in range(a, last):
            u = (k - a) / m
            u2 = u * u
            u3 = u2 * u
            h00 = 2.0 * u3 - 3.0 * u2 + 1.0
            h10 = (u3 - 2.0 * u2 + u) * m
            h01 = 3.0 * u2 - 2.0 * u3
            h11 = (u3 - u2) * m
            eta = h00 * eta_a + h10 * eta_da + h01 * eta_b + h11 * eta_db
            rate = h00 * rate_a + h10 * rate_da + h01 * rate_b + h11 * rate_db
            slope = h00 * g_a + h10 * g_da + h01 * g_b + h11 * g_db
            slope_rate = h00 * gr_a + h10 * gr_da + h01 * gr_b + h11 * gr_db
            rx = plan_sec[h, k, PS_X]
            off = plan_sec[h, k, PS_Z] - (rz0 + chord_slope * (rx - rx0))
            eta_out[k] = eta + slope * off
            rate_out[k] = rate + slope_rate * off
        node += 1
        a = b
    return True


@hot_kernel
def hull_planing(h, x, r_0b, hull_par, plan_sec, rho, t, wave, sea, pz, pzd, work, out, load,
                 a_pl):
    """2D+t dynamic lift of hull ``h``: True if a section is wet, then ``load`` (6) [N, N m]
    (Rb about the CG) and the added mass added into ``a_pl`` (6, 6) [kg, kg m, kg m^2].

    ``pz``, ``pzd`` (n_sec,) (zeta, zeta_dot per section), ``work`` (N_PLAN_WORK, n_sec) and ``out``
    (N_PLANING_OUT,) are scratch. ``wave`` is the sea's component table, None in calm water
    (the sea's code is then not compiled into this kernel); ``sea`` (dvpp.core.model.SeaData)
    holds its parameters, the phase scratch and ``sea.plan_probe``, the hulls' probes
    (N_PLAN_PROBE_COL columns: dvpp.core.waves' PR_* then the PN_* geometry; hull ``h``'s
    nodes from row h * the longest hull's number of sections, :func:`proved_dry`).
    """
    n = int(hull_par[h, H_NPS])
    e0, e1, e2 = r_0b[2, 0], r_0b[2, 1], r_0b[2, 2]
    waves = wave is not None
    z_wet = 0.0
    if waves:
        z_wet = sea.wave_par[WP_AMAX]
    lowest = 1e300
    for k in range(n):
        zk = x[Z0] + e0 * plan_sec[h, k, PS_X] + e1 * plan_sec[h, k, PS_Y] + e2 * plan_sec[h, k, PS_Z]
        if zk < lowest:
            lowest = zk
    if lowest >= z_wet:
        return False
    row0 = h * plan_sec.shape[1]  # one probe per node, at most one per section (stride 1)
    if waves:
        wave_par, probe = sea.wave_par, sea.plan_probe
        stride, margin, _ = node_stride(h, hull_par, wave_par)
        if proved_dry(h, x, r_0b, plan_sec, n, t, wave_par, probe, row0, stride, margin):
            return False
        if not keel_surface(h, x, r_0b, plan_sec, n, t, wave, wave_par, sea.cs, stride, pz, pzd,
                            probe, row0, work):
            return False
    nu = x[U:U + 6]
    any_wet = False
    for k in range(n):
        rx, ry, rz = plan_sec[h, k, PS_X], plan_sec[h, k, PS_Y], plan_sec[h, k, PS_Z]
        eta = pz[k] if waves else 0.0  # keel_surface's
        eta_dot = pzd[k] if waves else 0.0
        zeta, zeta_dot = section_immersion(rx, ry, rz, e0, e1, e2, x[Z0], nu, eta, eta_dot)
        pz[k] = zeta
        pzd[k] = zeta_dot
        if zeta > 0.0:
            any_wet = True
    if not any_wet:
        return False
    u = x[U] if x[U] > 0.0 else 0.0
    planing_loads(plan_sec[h, :n, PS_X], pz[:n], pzd[:n], plan_sec[h, :n, PS_HB0:],
                  plan_sec[h, :n, PS_DZ], hull_par[h, H_KW], rho, u, work[:NODE_ROWS, :n], out)
    ry = plan_sec[h, 0, PS_Y]
    fz = out[PL_FZ]
    load[0] = 0.0
    load[1] = 0.0
    load[2] = fz
    load[3] = ry * fz
    load[4] = out[PL_MY]
    load[5] = 0.0
    a33, a35, a55 = out[PL_A33], out[PL_A35], out[PL_A55]
    a_pl[2, 2] += a33
    a_pl[2, 3] += ry * a33
    a_pl[3, 2] += ry * a33
    a_pl[3, 3] += ry * ry * a33
    a_pl[2, 4] += a35
    a_pl[4, 2] += a35
    a_pl[3, 4] += ry * a35
    a_pl[4, 3] += ry * a35
    a_pl[4, 4] += a55
    return True


@hot_kernel
def invert6(m, a, gj, out):
    """``out`` = (m + a)^-1 of two 6x6 matrices by Gauss-Jordan with partial pivoting.

    ``gj`` (6, 12) scratch. The generalised mass is symmetric positive definite, so the pivots
    never vanish.
    """
    for i in range(6):
        for j in range(6):
            gj[i, j] = m[i, j] + a[i, j]
            gj[i, 6 + j] = 1.0 if i == j else 0.0
    for c in range(6):
        piv = c
        best = abs(gj[c, c])
        for r in range(c + 1, 6):
            if abs(gj[r, c]) > best:
                best = abs(gj[r, c])
                piv = r
        if piv != c:
            for j in range(12):
                tmp = gj[c, j]
                gj[c, j] = gj[piv, j]
                gj[piv, j] = tmp
        inv_p = 1.0 / gj[c, c]
        for j in range(12):
            gj[c, j] *= inv_p
        for r in range(6):
            if r != c:
                f = gj[r, c]
                if f != 0.0:
                    for j in range(12):
                        gj[r, j] -= f * gj[c, j]
    for i in range(6):
        for j in range(6):
            out[i, j] = gj[i, 6 + j]
