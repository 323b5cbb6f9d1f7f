"""Immersed (hydrostatic) properties of a hull described by station offsets.

Frames and pose
---------------
Hull frame Rh: origin = the hull's offsets origin, x forward, y to port, z up.
Earth frame: calm water plane z0 = 0, z0 up.  A point p = (x, y, z) of Rh is at
earth height

    z0(p) = z_h - sin(theta) x + cos(theta) sin(phi) y + cos(theta) cos(phi) z

(z_h earth height of the Rh origin, theta trim positive bow down, phi heel
positive starboard down; the z-row of R = Rz(psi) Ry(theta) Rx(phi)).  A point
is immersed where z0(p) < 0.  |theta| < 90 deg is assumed.

Geometry
--------
Stations are sections x = st_x[i] (strictly increasing), each a list of
st_n[i] points (z_j, hb_j), z strictly increasing keel -> sheer, hb >= 0 the
half-breadth, packed in padded arrays st_z[ns, npmax], st_hb[ns, npmax].
The section polygon is closed and symmetric; it is traversed counter-clockwise
in the (y, z) plane: port side (y = +hb_j) from keel to sheer, across the deck
to the starboard sheer, starboard side (y = -hb_j) down to the keel, and back
across the keel (a zero-length edge if hb_0 = 0).

Method
------
Per station, the polygon is expressed in the heeled section coordinates
    s =  cos(phi) y - sin(phi) z     (along the waterline chord, ~port)
    w =  sin(phi) y + cos(phi) z     (normal to the waterline in the section)
in which z0 = z_h - sin(theta) x + cos(theta) w, i.e. the immersed part is the
half plane w < w_c(x) = (sin(theta) x - z_h) / cos(theta).  Each polygon edge is
clipped to that half plane (single-plane Sutherland-Hodgman); area and first
moments follow from Green's theorem with the origin shifted onto the cut line
(the closing cut segments then contribute nothing), the immersed girth is the
summed length of the clipped edges, and the cut (waterline chord) measures
  chord = int ds,  int s ds,  int s^2 ds
are accumulated from the crossing points alone (+F(s) at exits, -F(s) at
entries, F = s, s^2/2, s^3/3): on a line a 1-chain is fixed by its boundary,
so this is exact for non-convex sections (several wet lobes) with no pairing
of crossings and no allocation.  Everything is a continuous function of the
pose: each contribution vanishes continuously as an edge leaves the water.

Integration along x uses the trapezoidal rule on the section quantities
(exact for a prismatic hull and for section properties varying linearly
between stations; a hull whose end stations have zero area gets the right
volume).  Integrands of the form q(x)*x and q(x)*x^2 (V x_B, A_wp x_F and the
longitudinal second moment) are instead integrated exactly for q piecewise
linear between stations (the x-centroid of the area curve that gives V), which
makes a trimmed wall-sided box exact for any number of stations, where the
trapezoidal rule on q_i x_i^2 would overestimate I_L of a 2-station box 3x.
Consequences for the discrete model: the identities dV/dz_h = -A_wp,
d(V r_B)/dz_h = -A_wp r_F, dV/dphi = -cos(theta) A_wp s_F and BM_T = I_T/V
(heel) hold exactly; those involving trim (dV/dtheta = A_wp X_F,
BM_L = I_L/V) hold to O(h^2) (h the station spacing; ~0.5 % on BM_L for a
25-station Wigley hull).

The waterplane (the section of the hull by z0 = 0, a horizontal plane) is
inclined by theta to the hull x-axis: moving dx along the hull moves dx/cos(theta)
in the waterplane.  All waterplane quantities below are *true* in-plane values
(hence dV/dz_h = -A_wp exactly, the heave stiffness is rho g A_wp).

Continuity: every output is a continuous function of (z_h, theta, phi) except
where the physical quantity itself jumps: the waterplane quantities and the
wetted area when a horizontal flat element (flat bottom, deck) reaches the
water level all at once (level pose), and L_wl when a horizontal keel line
does.  V, V r_B and T are always continuous (V is C^1: dV/dz_h = -A_wp).

Tables
------
:func:`hull_properties_table` tabulates the outputs on a regular grid of
(q0, theta, phi), q0 = earth height of a reference point (x_ref, 0, z_ref) of
Rh (:func:`reference_height`; x_ref = z_ref = 0 gives z_h itself).  A
reference point at mid-length makes V nearly linear in trim at fixed q0 and
halves the heave range the grid must span.  :func:`hydrostatics_lookup` maps a
pose to q0 and interpolates (hot path, no allocation).

Outputs (``out`` indices, see the IDX_* constants and OUTPUT_NAMES)
-------------------------------------------------------------------
 0 V        immersed volume [m^3]
 1 V*x_B    first moments of the immersed volume in Rh [m^4]
 2 V*y_B
 3 V*z_B
 4 S        wetted area = int(immersed girth) dx [m^2] (neglects the
            longitudinal slope of the surface and any immersed transom face)
 5 A_wp     true waterplane area = int(chord) dx / cos(theta) [m^2]
 6 I_T      second moment of the waterplane about the line through its
            centroid parallel to the waterplane's longitudinal direction
            (projection of the hull x-axis); BM_T = I_T / V [m^4]
 7 L_wl     waterline length [m], measured along x in Rh: the wetted length
            of the station range, i.e. the sum over station intervals of
            the whole interval if both stations are wet (some point below
            the water), else the part on the wet side of the zero of the
            linearly interpolated station immersion depth.  Equals the x-extent
            of the wetted stations (ends interpolated) when they are contiguous;
            continuous in the pose (except when a horizontal keel line touches
            the water all at once, where the physical quantity jumps).
 8 T        maximum immersion depth max(-z0) over the station points, 0 if dry [m]
 9 A*x_F    first moments of the waterplane area (its centroid F in Rh) [m^3]
10 A*y_F
11 A*z_F
12 I_L      second moment of the waterplane about the transverse line through
            its centroid (true in-plane); BM_L = I_L / V [m^4]
All outputs are 0 when the hull is clear of the water.
"""

import math

import numba
import numpy as np

from dvpp.core import jit  # noqa: F401  (its import installs dvpp.core.inline_scope)
from dvpp.core.interp import trilinear

IDX_VOLUME = 0
IDX_VX = 1
IDX_VY = 2
IDX_VZ = 3
IDX_WETTED_AREA = 4
IDX_WATERPLANE_AREA = 5
IDX_I_T = 6
IDX_LWL = 7
IDX_DEPTH = 8
IDX_AX = 9
IDX_AY = 10
IDX_AZ = 11
IDX_I_L = 12
N_OUT = 13

OUTPUT_NAMES = (
    "volume",
    "vol_moment_x",
    "vol_moment_y",
    "vol_moment_z",
    "wetted_area",
    "waterplane_area",
    "waterplane_I_T",
    "waterline_length",
    "max_depth",
    "wp_moment_x",
    "wp_moment_y",
    "wp_moment_z",
    "waterplane_I_L",
)


@numba.njit(cache=True, inline="always", error_model="numpy")
def _edge(sp, wp, sq, wq, area2, ms, mw, girth, chord, c1, c2):
    """Accumulate the immersed part (w < 0) of the edge P -> Q.

    Green's-theorem terms of the clipped edge, its length, and +F(s) / -F(s)
    (F = s, s^2, s^3) at an exit / entry crossing of the line w = 0.
    """
    if wp < 0.0:
        if wq < 0.0:
            bs = sq
            bw = wq
        else:  # exit at I = (si, 0)
            si = sp + wp / (wp - wq) * (sq - sp)
            bs = si
            bw = 0.0
            s2 = si * si
            chord += si
            c1 += s2
            c2 += s2 * si
        cross = sp * bw - bs * wp
        area2 += cross
        ms += (sp + bs) * cross
        mw += (wp + bw) * cross
        ds = bs - sp
        dw = bw - wp
        girth += math.sqrt(ds * ds + dw * dw)
    elif wq < 0.0:  # entry at I = (si, 0), computed from the wet end as for
        # an exit, so that an edge traversed both ways (zero-width stem) cancels
        # exactly
        si = sq + wq / (wq - wp) * (sp - sq)
        s2 = si * si
        chord -= si
        c1 -= s2
        c2 -= s2 * si
        cross = si * wq
        area2 += cross
        ms += (si + sq) * cross
        mw += wq * cross
        ds = sq - si
        girth += math.sqrt(ds * ds + wq * wq)
    return area2, ms, mw, girth, chord, c1, c2


@numba.njit(cache=True, error_model="numpy")
def _section(st_z, st_hb, i, n, sphi, cphi, w_c):
    """Immersed properties of station ``i`` (polygon clipped to w < w_c).

    Returns, in the heeled section frame (s, w) with w' = w - w_c:
      area, int s dA, int w' dA, girth, chord, int s ds, int s^2 ds, min w'
    (min w' over the polygon vertices; +inf for an empty station).
    """
    if n <= 0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, math.inf
    # Pre-pass: lowest vertex (w' of the point on the lower side, port or stbd).
    ash = abs(sphi)
    wmin = math.inf
    for j in range(n):
        wj = cphi * st_z[i, j] - ash * st_hb[i, j]
        if wj < wmin:
            wmin = wj
    wmin -= w_c
    if wmin >= 0.0:  # station entirely clear of the water
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, wmin

    area2 = 0.0
    ms = 0.0
    mw = 0.0
    girth = 0.0
    chord = 0.0
    c1 = 0.0
    c2 = 0.0
    # closing edge across the keel: starboard keel (-hb_0, z_0) -> port keel
    y = st_hb[i, 0]
    zz = st_z[i, 0]
    sp = -cphi * y - sphi * zz
    wp = -sphi * y + cphi * zz - w_c
    # port side, keel -> sheer (y = +hb)
    for k in range(n):
        y = st_hb[i, k]
        zz = st_z[i, k]
        sq = cphi * y - sphi * zz
        wq = sphi * y + cphi * zz - w_c
        area2, ms, mw, girth, chord, c1, c2 = _edge(
            sp, wp, sq, wq, area2, ms, mw, girth, chord, c1, c2
        )
        sp = sq
        wp = wq
    # deck, then starboard side, sheer -> keel (y = -hb)
    for k in range(n - 1, -1, -1):
        y = st_hb[i, k]
        zz = st_z[i, k]
        sq = -cphi * y - sphi * zz
        wq = -sphi * y + cphi * zz - w_c
        area2, ms, mw, girth, chord, c1, c2 = _edge(
            sp, wp, sq, wq, area2, ms, mw, girth, chord, c1, c2
        )
        sp = sq
        wp = wq
    return (
        0.5 * area2,
        ms / 6.0,
        mw / 6.0,
        girth,
        chord,
        0.5 * c1,
        c2 / 3.0,
        wmin,
    )


@numba.njit(cache=True, error_model="numpy")
def _prepare_pose(st_n, st_z, st_hb, sph, cph, ps, pw, pl, pfull):
    """Rotate every station polygon into (s, w) for one heel (table builder).

    ps[i, k], pw[i, k]: vertex k of the closed polygon of station i (k < 2n);
    pl[i, k]: length of the edge from vertex k-1 (mod 2n) to vertex k;
    pfull[i] = (area, int s dA, int w dA, perimeter, min w, max w) of the
    whole section.
    """
    ns = st_n.shape[0]
    for i in range(ns):
        n = st_n[i]
        m = 2 * n
        wmin = math.inf
        wmax = -math.inf
        for k in range(m):
            if k < n:
                y = st_hb[i, k]
                zz = st_z[i, k]
            else:
                jj = m - 1 - k
                y = -st_hb[i, jj]
                zz = st_z[i, jj]
            s = cph * y - sph * zz
            w = sph * y + cph * zz
            ps[i, k] = s
            pw[i, k] = w
            if w < wmin:
                wmin = w
            if w > wmax:
                wmax = w
        area2 = 0.0
        ms = 0.0
        mw = 0.0
        per = 0.0
        if m > 0:
            sp = ps[i, m - 1]
            wp = pw[i, m - 1]
            for k in range(m):
                sq = ps[i, k]
                wq = pw[i, k]
                cross = sp * wq - sq * wp
                area2 += cross
                ms += (sp + sq) * cross
                mw += (wp + wq) * cross
                ds = sq - sp
                dw = wq - wp
                ln = math.sqrt(ds * ds + dw * dw)
                pl[i, k] = ln
                per += ln
                sp = sq
                wp = wq
        pfull[i, 0] = 0.5 * area2
        pfull[i, 1] = ms / 6.0
        pfull[i, 2] = mw / 6.0
        pfull[i, 3] = per
        pfull[i, 4] = wmin
        pfull[i, 5] = wmax


@numba.njit(cache=True, error_model="numpy")
def _section_pre(ps, pw, pl, pfull, i, n, w_c):
    """Same as :func:`_section` from the pre-rotated polygon of station i."""
    if n <= 0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, math.inf
    wmin = pfull[i, 4] - w_c
    if wmin >= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, wmin
    if pfull[i, 5] - w_c < 0.0:  # entirely immersed: no crossing
        a = pfull[i, 0]
        return a, pfull[i, 1], pfull[i, 2] - w_c * a, pfull[i, 3], 0.0, 0.0, 0.0, wmin
    area2 = 0.0
    ms = 0.0
    mw = 0.0
    girth = 0.0
    chord = 0.0
    c1 = 0.0
    c2 = 0.0
    m = 2 * n
    sp = ps[i, m - 1]
    wp = pw[i, m - 1] - w_c
    for k in range(m):
        sq = ps[i, k]
        wq = pw[i, k] - w_c
        if wp < 0.0 and wq < 0.0:  # wholly immersed edge: stored length
            cross = sp * wq - sq * wp
            area2 += cross
            ms += (sp + sq) * cross
            mw += (wp + wq) * cross
            girth += pl[i, k]
        else:
            area2, ms, mw, girth, chord, c1, c2 = _edge(
                sp, wp, sq, wq, area2, ms, mw, girth, chord, c1, c2
            )
        sp = sq
        wp = wq
    return 0.5 * area2, ms / 6.0, mw / 6.0, girth, chord, 0.5 * c1, c2 / 3.0, wmin


@numba.njit(cache=True, error_model="numpy")
def hull_properties(st_x, st_n, st_z, st_hb, z_h, theta, phi, out):
    """Immersed properties of the hull at pose (z_h, theta, phi).

    Signature: ``hull_properties(st_x, st_n, st_z, st_hb, z_h, theta, phi, out)``

    st_x  float64[ns]         station abscissae in Rh, strictly increasing
    st_n  int64[ns]           number of points of each station
    st_z  float64[ns, npmax]  point heights (first st_n[i] used), increasing
    st_hb float64[ns, npmax]  half-breadths >= 0
    z_h   earth height of the Rh origin [m]; theta trim, phi heel [rad]
    out   float64[>= N_OUT]   overwritten with the outputs listed in the module
                              docstring (indices IDX_*).  No allocation.
    """
    _hull_properties_impl(
        st_x, st_n, st_z, st_hb, z_h,
        math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi),
        out, st_z, st_z, st_z, st_z, False,
    )


@numba.njit(cache=True, error_model="numpy")
def _hull_properties_impl(
    st_x, st_n, st_z, st_hb, z_h, sth, cth, sph, cph, out, ps, pw, pl, pfull, use_pre
):
    """Kernel of :func:`hull_properties` (angles given by sine and cosine).

    With ``use_pre`` the sections are evaluated from the pre-rotated polygons
    ``ps, pw, pl, pfull`` of :func:`_prepare_pose` (same heel), else directly
    from the offsets (the three arrays are then unused placeholders).
    """
    ns = st_x.shape[0]

    vol = 0.0
    vx = 0.0
    vy = 0.0
    vz = 0.0
    wet = 0.0
    awp = 0.0
    ax = 0.0
    axx = 0.0
    ay = 0.0
    az = 0.0
    as1 = 0.0
    as2 = 0.0
    depth_max = 0.0
    lwl = 0.0

    # previous-station values
    xp = 0.0
    a_p = 0.0
    my_p = 0.0
    mz_p = 0.0
    g_p = 0.0
    ch_p = 0.0
    cy_p = 0.0
    cz_p = 0.0
    c1_p = 0.0
    c2_p = 0.0
    d_p = 0.0

    for i in range(ns):
        x = st_x[i]
        w_c = (sth * x - z_h) / cth
        if use_pre:
            a, ms, mw, g, ch, c1, c2, wmin = _section_pre(ps, pw, pl, pfull, i, st_n[i], w_c)
        else:
            a, ms, mw, g, ch, c1, c2, wmin = _section(st_z, st_hb, i, st_n[i], sph, cph, w_c)
        mw_abs = mw + w_c * a  # int w dA
        my = cph * ms + sph * mw_abs
        mz = -sph * ms + cph * mw_abs
        # chord first moments in y, z: the chord lies on w = w_c
        cy = cph * c1 + sph * w_c * ch
        cz = -sph * c1 + cph * w_c * ch
        d = -cth * wmin  # maximum immersion depth of the station (-inf if empty)

        if d > depth_max:
            depth_max = d

        if i > 0:
            h = x - xp
            # wetted length of [xp, x]: whole if both stations are wet, else
            # the part on the wet side of the zero of the linearly
            # interpolated station depth (continuous in the pose)
            if d > 0.0:
                if d_p > 0.0:
                    lwl += h
                else:
                    lwl += h * d / (d - d_p)
            elif d_p > 0.0:
                lwl += h * d_p / (d_p - d)
            h2 = 0.5 * h
            h6 = h / 6.0
            h12 = h / 12.0
            vol += h2 * (a_p + a)
            vx += h6 * (a_p * (2.0 * xp + x) + a * (xp + 2.0 * x))
            vy += h2 * (my_p + my)
            vz += h2 * (mz_p + mz)
            wet += h2 * (g_p + g)
            awp += h2 * (ch_p + ch)
            ax += h6 * (ch_p * (2.0 * xp + x) + ch * (xp + 2.0 * x))
            xpx = xp * x
            axx += h12 * (
                ch_p * (3.0 * xp * xp + 2.0 * xpx + x * x)
                + ch * (xp * xp + 2.0 * xpx + 3.0 * x * x)
            )
            ay += h2 * (cy_p + cy)
            az += h2 * (cz_p + cz)
            as1 += h2 * (c1_p + c1)
            as2 += h2 * (c2_p + c2)

        xp = x
        a_p = a
        my_p = my
        mz_p = mz
        g_p = g
        ch_p = ch
        cy_p = cy
        cz_p = cz
        c1_p = c1
        c2_p = c2
        d_p = d

    inv_c = 1.0 / cth
    i_t = 0.0
    i_l = 0.0
    if awp > 0.0:
        i_t = (as2 - as1 * as1 / awp) * inv_c
        i_l = (axx - ax * ax / awp) * inv_c * inv_c * inv_c
        if i_t < 0.0:
            i_t = 0.0
        if i_l < 0.0:
            i_l = 0.0
    else:
        awp = 0.0
        ax = 0.0
        ay = 0.0
        az = 0.0

    out[0] = vol if vol > 0.0 else 0.0  # rounding can give -1e-20 at emergence
    out[1] = vx
    out[2] = vy
    out[3] = vz
    out[4] = wet
    out[5] = awp * inv_c
    out[6] = i_t
    out[7] = lwl
    out[8] = depth_max
    out[9] = ax * inv_c
    out[10] = ay * inv_c
    out[11] = az * inv_c
    out[12] = i_l


@numba.njit(cache=True, error_model="numpy")
def reference_height(z_h, theta, phi, x_ref, z_ref):
    """Earth height of the hull point (x_ref, 0, z_ref): the first table axis.

    q0 = z_h - sin(theta) x_ref + cos(theta) cos(phi) z_ref.
    """
    return z_h - math.sin(theta) * x_ref + math.cos(theta) * math.cos(phi) * z_ref


@numba.njit(cache=True, error_model="numpy")
def hydrostatics_lookup(table, lo, step, x_ref, z_ref, z_h, theta, phi, out):
    """Interpolate a table of :func:`hull_properties_table` at a pose.

    Signature: ``hydrostatics_lookup(table, lo, step, x_ref, z_ref, z_h, theta,
    phi, out) -> int`` with the table's reference point (x_ref, z_ref); writes
    the N_OUT outputs (same layout as :func:`hull_properties`) into ``out`` and
    returns the trilinear out-of-domain flag (1 = some coordinate clamped).
    No allocation (hot path).
    """
    q0 = z_h - math.sin(theta) * x_ref + math.cos(theta) * math.cos(phi) * z_ref
    return trilinear(table, lo, step, q0, theta, phi, out)


@numba.njit(cache=True, error_model="numpy")
def hull_properties_table(
    st_x, st_n, st_z, st_hb,
    q_lo, q_step, nq,
    th_lo, th_step, nth,
    ph_lo, ph_step, nph,
    x_ref=0.0, z_ref=0.0,
):
    """Tabulate :func:`hull_properties` on a regular (q0, theta, phi) grid.

    Signature: ``hull_properties_table(st_x, st_n, st_z, st_hb, q_lo, q_step,
    nq, th_lo, th_step, nth, ph_lo, ph_step, nph, x_ref=0.0, z_ref=0.0)``.

    Returns float64[nq, nth, nph, N_OUT]; node (i, j, k) is the pose
    theta = th_lo + j*th_step, phi = ph_lo + k*ph_step and heave such that the
    reference point (x_ref, 0, z_ref) of Rh is at earth height
    q0 = q_lo + i*q_step, i.e.
        z_h = q0 + sin(theta) x_ref - cos(theta) cos(phi) z_ref
    (see :func:`reference_height`; with x_ref = z_ref = 0 the first axis is
    z_h itself).  A reference point mid-length keeps the volume close to
    linear in trim (a trim change then rotates about mid-length instead of the
    offsets origin), which is what makes trilinear interpolation accurate.
    Use ``lo = (q_lo, th_lo, ph_lo)``, ``step = (q_step, th_step, ph_step)``
    with :func:`hydrostatics_lookup`, or :func:`dvpp.core.interp.trilinear` on
    (q0, theta, phi).  Runs once (preprocessing); allocates the table.
    """
    table = np.empty((nq, nth, nph, N_OUT))
    buf = np.empty(N_OUT)
    sub = np.empty(N_OUT)
    ns = st_x.shape[0]
    mmax = 2 * st_z.shape[1]
    ps = np.empty((ns, mmax))
    pw = np.empty((ns, mmax))
    pl = np.empty((ns, mmax))
    pfull = np.empty((ns, 6))
    for k in range(nph):
        ph = ph_lo + k * ph_step
        sph = math.sin(ph)
        cph = math.cos(ph)
        _prepare_pose(st_n, st_z, st_hb, sph, cph, ps, pw, pl, pfull)
        for j in range(nth):
            th = th_lo + j * th_step
            sth = math.sin(th)
            cth = math.cos(th)
            shift = sth * x_ref - cth * cph * z_ref  # z_h = q0 + shift
            # Whole-hull shortcuts: clear of the water for z_h >= z_clear,
            # entirely immersed for z_h < z_sub (outputs then independent of
            # z_h except the depth, which decreases one-for-one with z_h).
            z_clear = -math.inf
            z_sub = math.inf
            for ii in range(ns):
                if st_n[ii] > 0:
                    xs = sth * st_x[ii]
                    zc = xs - cth * pfull[ii, 4]
                    zs = xs - cth * pfull[ii, 5]
                    if zc > z_clear:
                        z_clear = zc
                    if zs < z_sub:
                        z_sub = zs
            have_sub = False
            z_sub_ref = 0.0
            for i in range(nq):
                z_h = q_lo + i * q_step + shift
                if z_h >= z_clear:
                    for m in range(N_OUT):
                        table[i, j, k, m] = 0.0
                    continue
                if z_h < z_sub and have_sub:
                    for m in range(N_OUT):
                        table[i, j, k, m] = sub[m]
                    table[i, j, k, IDX_DEPTH] = sub[IDX_DEPTH] + (z_sub_ref - z_h)
                    continue
                _hull_properties_impl(
                    st_x, st_n, st_z, st_hb, z_h, sth, cth, sph, cph,
                    buf, ps, pw, pl, pfull, True,
                )
                for m in range(N_OUT):
                    table[i, j, k, m] = buf[m]
                if z_h < z_sub:
                    have_sub = True
                    z_sub_ref = z_h
                    for m in range(N_OUT):
                        sub[m] = buf[m]
    return table
