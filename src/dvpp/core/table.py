"""Response-surface tables of element loads: N-D interpolation and the table element kernel.

A **table element** is a hull, appendage or sail whose loads come from a table on a
rectilinear grid (``model: table`` in the boat file; docs/surfaces.md) instead of, or for a
hull in addition to the hydrostatics of, its physical model. Each table has up to
``NAX_MAX`` named input axes (layout.TQ_* quantities, SI) and six outputs: forces [N] and
moments [N m], or their coefficients on ``1/2 rho V^2`` times a reference area (and length
for the moments), in the body frame Rb or the flow frame at the table's reference point.

Interpolation (:func:`interp_nd`) is multilinear (exact on functions linear in each input
separately) or a monotone cubic: on each axis a cubic Hermite whose node slopes are the
derivatives of the Lagrange cubic through the 4 nodes around the cell (exact on cubics),
limited by the Hyman (1983) filter |d| <= 3 min(|secants|), d = 0 at a local extremum of the
data (no overshoot of monotone data; C0 across cells where the data is not a cubic). Axes of
fewer than 4 nodes fall back to quadratic, linear or constant. Tensor-product evaluation by
collapsing the stencil one axis at a time in ``buf`` (no allocation).

Out of the domain, per table (``TP_POLICY``): ``clamp`` to the edge, ``extrapolate_linear``
(the edge cell's linear slope along that axis), or ``error`` (the loads are NaN: a simulation
stops there with its NaN event, an equilibrium there fails); every evaluation outside
counts one in ``oob[table, axis]`` whatever the policy.

Everything is in SI and the frames of docs/conventions.md; nothing here allocates.
"""

import math

from numba import njit

from .frames import effective_angles
from .hull import VOLUME_EPS
from .interp import trilinear_row
from .jit import hot_kernel
from .layout import (AX_CTRL, AX_GOFF, AX_N, AX_QTY, AX_STRIDE, DG_APP_AOA, DG_APP_AOA_EFF,
                     DG_APP_IMMERSION, DG_APP_SIDESLIP, DG_APP_WETTED_AREA,
                     DG_SAIL_AWA, DG_SAIL_AWS, H_OX, H_OY, H_OZ, H_PLO, H_PSTEP, H_TLO, H_TSTEP,
                     H_ZLO, H_ZSTEP, HT_VOL, N_TABLE_OUT, P, PHI, POL_ERROR,
                     POL_EXTRAPOLATE, PSI, Q, R, THETA, TK_APPENDAGE, TK_HULL, TK_SAIL,
                     TP_CX, TP_CY, TP_CZ, TP_ELEM, TP_FRAME, TP_KIND, TP_LREF, TP_METHOD,
                     TP_MIRROR, TP_NDIM, TP_NPT, TP_NX, TP_NY, TP_NZ, TP_PT0, TP_ROW, TP_RX,
                     TP_RY, TP_RZ, TP_COEF, TP_POLICY, TP_SREF, TP_VOFF, TP_VREF, TP_ZMIN,
                     TQ_AOA, TQ_AWA, TQ_AWS, TQ_CONTROL, TQ_HEEL, TQ_HEIGHT, TQ_IMMERSION,
                     TQ_LEEWAY, TQ_SIDESLIP, TQ_SINKAGE, TQ_SPEED, TQ_TRIM, U, V, W, Z0,
                     FRAME_FLOW, METHOD_CUBIC)
from .wind import gradient_factor

_TOL = 1e-9  # relative to the axis range: a query this close to an edge is inside


@njit(cache=True, error_model="numpy", inline="always")
def _cell(grid, g0, n, q):
    """Index i of the cell [grid[g0+i], grid[g0+i+1]] holding q (clamped to 0..n-2)."""
    lo = 0
    hi = n - 1
    if q <= grid[g0]:
        return 0
    if q >= grid[g0 + n - 1]:
        return n - 2
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if grid[g0 + mid] <= q:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, error_model="numpy", inline="always")
def _lagrange_weights(xs0, xs1, xs2, xs3, w, xe):
    """Weights (4) of the node values in the derivative at ``xe`` of the Lagrange polynomial
    through the first ``w`` (2-4) nodes (0 for the unused ones)."""
    xs = (xs0, xs1, xs2, xs3)
    wt0 = wt1 = wt2 = wt3 = 0.0
    for j in range(w):
        # d/dx prod_{m != j} (x - x_m) / (x_j - x_m) at xe
        denom = 1.0
        for m in range(w):
            if m != j:
                denom *= xs[j] - xs[m]
        s = 0.0
        for k in range(w):
            if k == j:
                continue
            p = 1.0
            for m in range(w):
                if m != j and m != k:
                    p *= xe - xs[m]
            s += p
        if j == 0:
            wt0 = s / denom
        elif j == 1:
            wt1 = s / denom
        elif j == 2:
            wt2 = s / denom
        else:
            wt3 = s / denom
    return wt0, wt1, wt2, wt3


@njit(cache=True, error_model="numpy", inline="always")
def _limit(d, left, right, has_left, has_right):
    """Hyman (1983) monotonicity filter of the node slope ``d`` against its secants."""
    if has_left and has_right:
        if left * right <= 0.0:
            return 0.0
        m = min(abs(left), abs(right))
        sgn = 1.0 if left > 0.0 else -1.0
    else:
        sec = left if has_left else right
        if sec == 0.0:
            return 0.0
        m = abs(sec)
        sgn = 1.0 if sec > 0.0 else -1.0
    if d * sgn <= 0.0:
        return 0.0
    return sgn * min(abs(d), 3.0 * m)


@njit(cache=True, error_model="numpy", inline="always")
def _cubic_group(buf, b, nout, w, c, wa, wb, h, hl, hr, h00, h10, h01, h11):
    """Monotone cubic Hermite value on cell ``c`` (nodes c, c+1) of the ``w`` (3 or 4) values
    ``buf[b + l * nout]``: node slopes from the Lagrange-derivative weights ``wa`` (at node c)
    and ``wb`` (at node c + 1), Hyman-limited against the secants (cell width ``h``, the
    neighbouring widths ``hl`` and ``hr``, 0 where the stencil has no neighbour), combined
    with the Hermite basis values h00 ... h11 at the query."""
    y0 = buf[b]
    y1 = buf[b + nout]
    y2 = buf[b + 2 * nout]
    y3 = buf[b + 3 * nout] if w == 4 else 0.0
    d0 = wa[0] * y0 + wa[1] * y1 + wa[2] * y2 + wa[3] * y3
    d1 = wb[0] * y0 + wb[1] * y1 + wb[2] * y2 + wb[3] * y3
    ys = (y0, y1, y2, y3)
    ya, yb = ys[c], ys[c + 1]
    sec = (yb - ya) / h
    left = (ya - ys[c - 1]) / hl if c >= 1 else 0.0
    right = (ys[c + 2] - yb) / hr if c + 2 < w else 0.0
    d0 = _limit(d0, left, sec, c >= 1, True)
    d1 = _limit(d1, sec, right, True, c + 2 < w)
    return h00 * ya + h10 * h * d0 + h01 * yb + h11 * h * d1


@njit(cache=True, error_model="numpy", inline="always")
def monotone_cubic_1d(xs0, xs1, xs2, xs3, ys0, ys1, ys2, ys3, w, c, q, n_left, n_right):
    """Monotone cubic Hermite value at ``q`` on cell ``c`` (nodes c, c+1) of a stencil of
    ``w`` (3 or 4) nodes (the one-dimensional form of :func:`interp_nd`'s cubic, for tests
    and the user layer; ``n_left`` / ``n_right`` unused, kept for the call's shape)."""
    xs = (xs0, xs1, xs2, xs3)
    x0, x1 = xs[c], xs[c + 1]
    h = x1 - x0
    hl = x0 - xs[c - 1] if c >= 1 else 0.0
    hr = xs[c + 2] - x1 if c + 2 < w else 0.0
    wa = _lagrange_weights(xs0, xs1, xs2, xs3, w, x0)
    wb = _lagrange_weights(xs0, xs1, xs2, xs3, w, x1)
    t = (q - x0) / h
    t2 = t * t
    t3 = t2 * t
    ys = (ys0, ys1, ys2, ys3)
    y0, y1 = ys[c], ys[c + 1]
    d0 = wa[0] * ys0 + wa[1] * ys1 + wa[2] * ys2 + wa[3] * ys3
    d1 = wb[0] * ys0 + wb[1] * ys1 + wb[2] * ys2 + wb[3] * ys3
    sec = (y1 - y0) / h
    left = (y0 - ys[c - 1]) / hl if c >= 1 else 0.0
    right = (ys[c + 2] - y1) / hr if c + 2 < w else 0.0
    d0 = _limit(d0, left, sec, c >= 1, True)
    d1 = _limit(d1, sec, right, True, c + 2 < w)
    return ((2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * h * d0
            + (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * d1)


@njit(cache=True, error_model="numpy", inline="always")
def interp_nd(tab_ax, row, grid, values, voff, ndim, method, policy, q, out, buf, axw, oob):
    """Interpolate table ``row`` at the query ``q`` (ndim,) into ``out`` (N_TABLE_OUT,).

    ``tab_ax[row, k]`` describes axis k (layout.AX_*: its nodes ``grid[goff:goff+n]``, its
    stride in ``values``), ``values[voff:]`` holds the node values in C order over the axes,
    the outputs last. ``method`` 0 multilinear, 1 monotone cubic; ``policy`` 0 clamp,
    1 extrapolate_linear, 2 error. ``buf`` ((4^NAX_MAX) * N_TABLE_OUT,) and ``axw``
    (NAX_MAX, 6) are scratch. Each axis outside its range adds 1 to ``oob[row, k]``.
    Returns 1 if a coordinate was outside the domain (or NaN), else 0.
    """
    outside = 0
    total = 1
    for k in range(ndim):
        n = int(tab_ax[row, k, AX_N])
        g0 = int(tab_ax[row, k, AX_GOFF])
        x = q[k]
        lo_v, hi_v = grid[g0], grid[g0 + n - 1]
        tol = _TOL * (hi_v - lo_v) if n > 1 else 0.0
        out_k = 0
        if x != x:
            out_k = 1
            x = lo_v
        elif x < lo_v - tol or x > hi_v + tol:
            out_k = 1
        if out_k:
            oob[row, k] += 1.0
            outside = 1
        extrap = out_k == 1 and policy == POL_EXTRAPOLATE and x == x and n > 1
        if not extrap:
            x = min(max(x, lo_v), hi_v)
        if n == 1:
            axw[k, 0], axw[k, 1], axw[k, 2], axw[k, 3] = 0.0, 1.0, 0.0, x
            total *= 1
            continue
        i = _cell(grid, g0, n, x)
        if method == METHOD_CUBIC and n >= 3 and not extrap:
            w = min(n, 4)
            s = min(max(i - 1, 0), n - w)
        else:
            w = 2
            s = i
        axw[k, 0] = float(s)
        axw[k, 1] = float(w)
        axw[k, 2] = float(i - s)
        axw[k, 3] = x
        total *= w
    nout = N_TABLE_OUT
    # gather the stencil (axis 0 slowest), then collapse from the last axis; j's digits in
    # the axes' widths, a bit for a width of 2 (every axis of a multilinear table: a shift,
    # not an integer division), added to the stencil's first node
    base = voff  # the stencil's first node
    for k in range(ndim):
        base += int(axw[k, 0]) * int(tab_ax[row, k, AX_STRIDE])
    for j in range(total):
        rem = j
        off = base
        for k in range(ndim - 1, -1, -1):
            w = int(axw[k, 1])
            if w == 1:
                continue
            if w == 2:
                dgt = rem & 1
                rem >>= 1
            else:
                dgt = rem % w
                rem //= w
            if dgt:
                off += dgt * int(tab_ax[row, k, AX_STRIDE])
        for m in range(nout):
            buf[j * nout + m] = values[off + m]
    size = total
    for k in range(ndim - 1, -1, -1):
        w = int(axw[k, 1])
        if w == 1:
            continue
        g0 = int(tab_ax[row, k, AX_GOFF])
        n = int(tab_ax[row, k, AX_N])
        s = int(axw[k, 0])
        c = int(axw[k, 2])
        x = axw[k, 3]
        groups = size // w
        if w == 2:
            xa, xb = grid[g0 + s], grid[g0 + s + 1]
            f = (x - xa) / (xb - xa)
            for g in range(groups):
                for m in range(nout):
                    va = buf[(g * 2) * nout + m]
                    vb = buf[(g * 2 + 1) * nout + m]
                    buf[g * nout + m] = va + f * (vb - va)
        else:  # the axis's weights and basis once, then every group and output
            xs0 = grid[g0 + s]
            xs1 = grid[g0 + s + 1]
            xs2 = grid[g0 + s + 2]
            xs3 = grid[g0 + s + 3] if w == 4 else 0.0
            xs = (xs0, xs1, xs2, xs3)
            xa, xb = xs[c], xs[c + 1]
            h = xb - xa
            hl = xa - xs[c - 1] if c >= 1 else 0.0
            hr = xs[c + 2] - xb if c + 2 < w else 0.0
            wa = _lagrange_weights(xs0, xs1, xs2, xs3, w, xa)
            wb = _lagrange_weights(xs0, xs1, xs2, xs3, w, xb)
            tt = (x - xa) / h
            t2 = tt * tt
            t3 = t2 * tt
            h00, h10 = 2.0 * t3 - 3.0 * t2 + 1.0, t3 - 2.0 * t2 + tt
            h01, h11 = -2.0 * t3 + 3.0 * t2, t3 - t2
            for g in range(groups):
                for m in range(nout):
                    buf[g * nout + m] = _cubic_group(buf, g * w * nout + m, nout, w, c, wa, wb,
                                                     h, hl, hr, h00, h10, h01, h11)
        size = groups
    if outside and policy == POL_ERROR:
        for m in range(nout):
            out[m] = math.nan
    else:
        for m in range(nout):
            out[m] = buf[m]
    return outside


@njit(cache=True, error_model="numpy", inline="always")
def _flow_frame(vx, vy, vz, ez0, ez1, ez2):
    """Flow axes in Rb: x_f along the fluid velocity (vx, vy, vz), z_f the earth vertical
    (ez, Rb components) made normal to x_f, y_f = z_f ^ x_f (9 floats: x_f, y_f, z_f)."""
    sp = math.sqrt(vx * vx + vy * vy + vz * vz)
    if sp < 1e-12:
        return 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    fx, fy, fz = vx / sp, vy / sp, vz / sp
    d = ez0 * fx + ez1 * fy + ez2 * fz
    zx, zy, zz = ez0 - d * fx, ez1 - d * fy, ez2 - d * fz
    zn = math.sqrt(zx * zx + zy * zy + zz * zz)
    if zn < 1e-12:  # vertical flow: any horizontal normal
        zx, zy, zz, zn = 0.0, 0.0, 1.0, 1.0
    zx, zy, zz = zx / zn, zy / zn, zz / zn
    yx, yy, yz = zy * fz - zz * fy, zz * fx - zx * fz, zx * fy - zy * fx
    return fx, fy, fz, yx, yy, yz, zx, zy, zz


@hot_kernel(python=False)
def all_table_loads(x, r_0b, ctrl, tab, hull_par, hull_tab, wind_par, wind_ref_x, wind_ref_y,
                    rho_w, rho_a, want_diag, tau, elem, diag, work, hwork):
    """Loads of every table element (dvpp.core.model.TableData ``tab``, rows layout.TP_*),
    added to ``tau`` (Rb, about the CG) and written to ``elem[e]`` (added to a hull's
    hydrostatic loads, which its physical kernel computed; replacing an appendage's or a
    sail's, whose physical kernels skip it or carry no area).

    Inputs at the table's reference point r (Rb), quasi-steady, calm water (the module and
    docs/surfaces.md define each quantity): the relative water velocity -(v + omega ^ r), or
    for a sail the apparent wind as dvpp.core.sail (mast-normal plane). An emerged element:
    a hull whose immersed volume (from its geometry) is below VOLUME_EPS carries no table
    load, scaled by V / V_ref when the table states a reference volume; an appendage whose
    probe points are all above the calm surface carries none, and with no immersion axis its
    loads scale with the wetted fraction of its probe points' weights; with an immersion axis
    whose lowest node is above 0 they fade linearly to 0 at zero immersion. The inputs of
    each table's last evaluation (after the mirror) are left in ``work.qlog[t]``.
    """
    par, ax, grid, vals, pts = tab.tab_par, tab.tab_ax, tab.tab_grid, tab.tab_val, tab.tab_pts
    q, out, buf, axw, oob, qlog = work.q, work.out, work.buf, work.axw, work.oob, work.qlog
    for t in range(par.shape[0]):
        e = int(par[t, TP_ELEM])
        kind = int(par[t, TP_KIND])
        ndim = int(par[t, TP_NDIM])
        rx, ry, rz = par[t, TP_RX], par[t, TP_RY], par[t, TP_RZ]
        pp, qq, rr = x[P], x[Q], x[R]
        vx = -(x[U] + qq * rz - rr * ry)
        vy = -(x[V] + rr * rx - pp * rz)
        vz = -(x[W] + pp * ry - qq * rx)
        scale = 1.0
        if kind == TK_SAIL:
            z_ce = x[Z0] + r_0b[2, 0] * rx + r_0b[2, 1] * ry + r_0b[2, 2] * rz
            grad = gradient_factor(z_ce, wind_par)
            w0x, w0y = wind_ref_x * grad, wind_ref_y * grad
            vx += r_0b[0, 0] * w0x + r_0b[1, 0] * w0y
            vy += r_0b[0, 1] * w0x + r_0b[1, 1] * w0y
            vz = 0.0  # the mast-normal plane (dvpp.core.sail)
        # velocity in R0 of the water past the point, and the boat's over the water
        v0x = r_0b[0, 0] * vx + r_0b[0, 1] * vy + r_0b[0, 2] * vz
        v0y = r_0b[1, 0] * vx + r_0b[1, 1] * vy + r_0b[1, 2] * vz
        cps, sps = math.cos(x[PSI]), math.sin(x[PSI])
        bx_h = -(cps * v0x + sps * v0y)  # heading frame, boat over water
        by_h = -(-sps * v0x + cps * v0y)
        speed_h = math.sqrt(bx_h * bx_h + by_h * by_h)
        speed3 = math.sqrt(vx * vx + vy * vy + vz * vz)
        aoa = sideslip = 0.0
        depth = 0.0
        wet_w = 1.0
        wet_area = 0.0
        if kind == TK_APPENDAGE:
            cx, cy, cz = par[t, TP_CX], par[t, TP_CY], par[t, TP_CZ]
            nx, ny, nz = par[t, TP_NX], par[t, TP_NY], par[t, TP_NZ]
            sxe = vx * cx + vy * cy + vz * cz
            yx, yy, yz = ny * cz - nz * cy, nz * cx - nx * cz, nx * cy - ny * cx
            sye = vx * yx + vy * yy + vz * yz
            sze = vx * nx + vy * ny + vz * nz
            _, psi_e, theta_e, _ = effective_angles(sxe, sye, sze, work.rot)
            aoa, sideslip = -theta_e, psi_e
            p0 = int(par[t, TP_PT0])
            w_all = 0.0
            w_wet = 0.0
            for k in range(p0, p0 + int(par[t, TP_NPT])):
                z0 = (x[Z0] + r_0b[2, 0] * pts[k, 0] + r_0b[2, 1] * pts[k, 1]
                      + r_0b[2, 2] * pts[k, 2])
                w_all += pts[k, 3]
                if z0 < 0.0:
                    w_wet += pts[k, 3]
                    if -z0 > depth:
                        depth = -z0
            wet_w = w_wet / w_all if w_all > 0.0 else 0.0
            wet_area = w_wet
        sign = 1.0
        for k in range(ndim):
            code = int(ax[t, k, AX_QTY])
            if code == TQ_SPEED:
                v = speed3 if kind == TK_APPENDAGE else speed_h
            elif code == TQ_LEEWAY:
                v = math.atan2(by_h, bx_h) if speed_h > 1e-12 else 0.0
            elif code == TQ_HEEL:
                v = x[PHI]
            elif code == TQ_TRIM:
                v = x[THETA]
            elif code == TQ_HEIGHT:
                v = x[Z0] + r_0b[2, 0] * rx + r_0b[2, 1] * ry + r_0b[2, 2] * rz
            elif code == TQ_SINKAGE:
                v = -(x[Z0] + r_0b[2, 0] * rx + r_0b[2, 1] * ry + r_0b[2, 2] * rz)
            elif code == TQ_AOA:
                v = aoa
            elif code == TQ_SIDESLIP:
                v = sideslip
            elif code == TQ_IMMERSION:
                v = depth
            elif code == TQ_AWA:
                v = math.atan2(-vy, -vx)
            elif code == TQ_AWS:
                v = math.sqrt(vx * vx + vy * vy)
            elif code == TQ_CONTROL:
                v = ctrl[int(ax[t, k, AX_CTRL])]
            else:
                v = math.nan
            q[k] = v
        # a table given for one side only: mirror about the xz plane of Rb (y -> -y)
        mirror = int(par[t, TP_MIRROR])
        if mirror >= 0 and q[mirror] < 0.0:
            sign = -1.0
            for k in range(ndim):
                code = int(ax[t, k, AX_QTY])
                if (code == TQ_LEEWAY or code == TQ_HEEL or code == TQ_AWA
                        or code == TQ_SIDESLIP):
                    q[k] = -q[k]
        for k in range(ndim):
            qlog[t, k] = q[k]
        interp_nd(ax, t, grid, vals, int(par[t, TP_VOFF]), ndim, int(par[t, TP_METHOD]),
                  int(par[t, TP_POLICY]), q, out, buf, axw, oob)
        fx, fy, fz, mx, my, mz = out[0], sign * out[1], out[2], sign * out[3], out[4], sign * out[5]
        if par[t, TP_COEF] != 0.0:
            rho = rho_a if kind == TK_SAIL else rho_w
            sp = speed3 if kind != TK_HULL else speed_h
            qs = 0.5 * rho * sp * sp * par[t, TP_SREF]
            lref = par[t, TP_LREF]
            fx, fy, fz = qs * fx, qs * fy, qs * fz
            mx, my, mz = qs * lref * mx, qs * lref * my, qs * lref * mz
        if int(par[t, TP_FRAME]) == FRAME_FLOW:
            ax0, ax1, ax2, ay0, ay1, ay2, az0, az1, az2 = _flow_frame(
                vx, vy, vz, r_0b[2, 0], r_0b[2, 1], r_0b[2, 2])
            fx, fy, fz = (fx * ax0 + fy * ay0 + fz * az0, fx * ax1 + fy * ay1 + fz * az1,
                          fx * ax2 + fy * ay2 + fz * az2)
            mx, my, mz = (mx * ax0 + my * ay0 + mz * az0, mx * ax1 + my * ay1 + mz * az1,
                          mx * ax2 + my * ay2 + mz * az2)
        # emerged element (docstring)
        if kind == TK_HULL:
            h = int(par[t, TP_ROW])
            lo, step = hwork.lo, hwork.step
            ox, oy, oz = hull_par[h, H_OX], hull_par[h, H_OY], hull_par[h, H_OZ]
            z_h = x[Z0] + r_0b[2, 0] * ox + r_0b[2, 1] * oy + r_0b[2, 2] * oz
            lo[0], lo[1], lo[2] = hull_par[h, H_ZLO], hull_par[h, H_TLO], hull_par[h, H_PLO]
            step[0], step[1] = hull_par[h, H_ZSTEP], hull_par[h, H_TSTEP]
            step[2] = hull_par[h, H_PSTEP]
            trilinear_row(hull_tab, h, lo, step, z_h, x[THETA], x[PHI], hwork.hyd)
            vol = hwork.hyd[HT_VOL]
            if vol < VOLUME_EPS:
                scale = 0.0
            elif par[t, TP_VREF] > 0.0:
                scale = min(1.0, vol / par[t, TP_VREF])
        elif kind == TK_APPENDAGE:
            if wet_w == 0.0:
                scale = 0.0
            elif par[t, TP_ZMIN] < 0.0:  # no immersion axis: the wetted fraction
                scale = wet_w
            elif depth < par[t, TP_ZMIN]:
                scale = depth / par[t, TP_ZMIN]
            for k in range(6):
                elem[e, k] = 0.0
            if want_diag:
                diag[e, DG_APP_WETTED_AREA] = wet_area
                diag[e, DG_APP_AOA] = aoa
                diag[e, DG_APP_SIDESLIP] = sideslip
                diag[e, DG_APP_AOA_EFF] = aoa
                diag[e, DG_APP_IMMERSION] = depth
        else:
            for k in range(6):
                elem[e, k] = 0.0
            if want_diag:
                diag[e, DG_SAIL_AWA] = math.atan2(-vy, -vx)
                diag[e, DG_SAIL_AWS] = math.sqrt(vx * vx + vy * vy)
        fx, fy, fz = scale * fx, scale * fy, scale * fz
        mx, my, mz = scale * mx, scale * my, scale * mz
        # moments about the CG
        mx += ry * fz - rz * fy
        my += rz * fx - rx * fz
        mz += rx * fy - ry * fx
        loads = (fx, fy, fz, mx, my, mz)
        for k in range(6):
            elem[e, k] += loads[k]
            tau[k] += loads[k]
