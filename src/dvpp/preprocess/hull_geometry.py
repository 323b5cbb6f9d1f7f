"""Hull station offsets: packing, analytic test hulls and hydrostatic tables.

User layer (numpy allowed); the numerical kernels live in
:mod:`dvpp.core.hydrostatics` and :mod:`dvpp.core.interp`.

A *station list* is a sequence of ``(x, z, half_breadth)`` with ``x`` a float
(station abscissa in the hull frame Rh: x forward, y to port, z up) and ``z``,
``half_breadth`` 1-D arrays of equal length, ``z`` strictly increasing from the
keel to the sheer, ``half_breadth >= 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dvpp.core.hydrostatics import (
    OUTPUT_NAMES,
    hull_properties_table,
    hydrostatics_lookup,
    reference_height,
)

__all__ = [
    "pack_stations",
    "box_stations",
    "circular_stations",
    "wigley_stations",
    "HydrostaticTable",
    "build_hydrostatic_table",
]


def pack_stations(stations):
    """Pack a station list into padded arrays for the numba kernels.

    Parameters
    ----------
    stations : sequence of (x, z, half_breadth)

    Returns
    -------
    st_x  : float64[ns]          station abscissae, sorted increasingly
    st_n  : int64[ns]            number of points per station
    st_z  : float64[ns, npmax]   heights (padding repeats the last point)
    st_hb : float64[ns, npmax]   half-breadths (same padding)

    Raises ValueError on inconsistent input (duplicate x, non-increasing z,
    negative half-breadth, length mismatch, empty station).
    """
    items = []
    for st in stations:
        x, z, hb = st
        z = np.asarray(z, dtype=np.float64).ravel()
        hb = np.asarray(hb, dtype=np.float64).ravel()
        if z.shape != hb.shape:
            raise ValueError(f"station x={x}: z and half_breadth lengths differ")
        if z.size == 0:
            raise ValueError(f"station x={x}: no points")
        if not (np.all(np.isfinite(z)) and np.all(np.isfinite(hb))):
            raise ValueError(f"station x={x}: non-finite offsets")
        if np.any(np.diff(z) <= 0.0):
            raise ValueError(f"station x={x}: z must be strictly increasing")
        if np.any(hb < 0.0):
            raise ValueError(f"station x={x}: negative half-breadth")
        items.append((float(x), z, hb))
    if not items:
        raise ValueError("no stations")
    items.sort(key=lambda t: t[0])
    xs = np.array([t[0] for t in items])
    if np.any(np.diff(xs) <= 0.0):
        raise ValueError("station abscissae must be distinct")
    ns = len(items)
    npmax = max(t[1].size for t in items)
    st_n = np.empty(ns, dtype=np.int64)
    st_z = np.empty((ns, npmax))
    st_hb = np.empty((ns, npmax))
    for i, (_, z, hb) in enumerate(items):
        n = z.size
        st_n[i] = n
        st_z[i, :n] = z
        st_z[i, n:] = z[-1]
        st_hb[i, :n] = hb
        st_hb[i, n:] = hb[-1]
    return xs, st_n, st_z, st_hb


def box_stations(length, beam, depth, n_stations=2, n_points=2):
    """Rectangular box (pontoon) L x B x D.

    Coordinates: stations evenly spaced from x = 0 (aft end) to x = length
    (forward end), keel (flat bottom) at z = 0, deck at z = depth, sides at
    y = +-beam/2.  Each station has ``n_points`` (>= 2) points evenly spaced
    up the side, all with half-breadth beam/2 (the section is exactly the
    rectangle whatever n_points).
    """
    if n_stations < 2 or n_points < 2:
        raise ValueError("need n_stations >= 2 and n_points >= 2")
    z = np.linspace(0.0, depth, n_points)
    hb = np.full(n_points, 0.5 * beam)
    return [(float(x), z.copy(), hb.copy()) for x in np.linspace(0.0, length, n_stations)]


def circular_stations(length, radius, n_stations=2, n_points=65):
    """Circular cylinder of radius R with its axis along x.

    Coordinates: stations evenly spaced from x = 0 to x = length, axis at
    (y, z) = (0, radius) so the keel is at z = 0 and the top at z = 2R.
    Each station has ``n_points`` points z_j = R (1 - cos b_j),
    hb_j = R sin b_j, b_j = pi j / (n_points - 1): the closed section is the
    regular polygon with N = 2 (n_points - 1) sides inscribed in the circle
    (vertices on the circle), whose area is (N/2) R^2 sin(2 pi / N).
    """
    if n_stations < 2 or n_points < 3:
        raise ValueError("need n_stations >= 2 and n_points >= 3")
    b = np.linspace(0.0, math.pi, n_points)
    z = radius * (1.0 - np.cos(b))
    hb = radius * np.sin(b)
    hb[0] = 0.0
    hb[-1] = 0.0
    return [(float(x), z.copy(), hb.copy()) for x in np.linspace(0.0, length, n_stations)]


def wigley_stations(length, beam, draft, depth=None, n_stations=25, n_points=15):
    """Wigley parabolic hull (a standard analytic test hull).

    Half-breadth below the design waterline
        hb = (B/2) (1 - xi^2) (1 - zeta^2),  xi = 2x/L - 1,  zeta = z/T - 1,
    for 0 <= x <= L, 0 <= z <= T (keel at z = 0, design waterline z = T);
    wall-sided above T up to ``depth`` (default 1.5 T), the deck at z = depth.
    The end stations (x = 0 and x = L) have zero breadth.  ``n_points - 1``
    points are evenly spaced in [0, T] and one more is at z = depth.
    Continuous-hull values at draft T: V = (4/9) L B T, A_wp = (2/3) L B,
    KB = 5T/8; the polygon / trapezoidal discretisation gives exactly
    V (1 - h_xi^2/4)(1 - h_zeta^2/4) (trapezoidal rule on quadratics).
    """
    if depth is None:
        depth = 1.5 * draft
    if not depth > draft:
        raise ValueError("depth must exceed draft")
    if n_stations < 3 or n_points < 3:
        raise ValueError("need n_stations >= 3 and n_points >= 3")
    zw = np.linspace(0.0, draft, n_points - 1)
    z = np.append(zw, depth)
    zeta = zw / draft - 1.0
    out = []
    for x in np.linspace(0.0, length, n_stations):
        xi = 2.0 * x / length - 1.0
        hbw = 0.5 * beam * max(1.0 - xi * xi, 0.0) * (1.0 - zeta * zeta)
        out.append((float(x), z.copy(), np.append(hbw, hbw[-1])))
    return out


@dataclass
class HydrostaticTable:
    """Tabulated :func:`dvpp.core.hydrostatics.hull_properties`.

    ``table[i, j, k, m]`` is output ``names[m]`` at the grid pose
    (q0, theta, phi) = lo + (i, j, k) * step, axis order (q0, theta, phi),
    angles in radians, where q0 is the earth height of the reference point
    (x_ref, 0, z_ref) of the hull frame:

        q0 = z_h - sin(theta) x_ref + cos(theta) cos(phi) z_ref.

    In jitted code use
    ``dvpp.core.hydrostatics.hydrostatics_lookup(table, lo, step, x_ref, z_ref,
    z_h, theta, phi, out)`` (or ``trilinear`` on (q0, theta, phi)).
    """

    table: np.ndarray
    lo: np.ndarray
    step: np.ndarray
    x_ref: float = 0.0
    z_ref: float = 0.0
    names: tuple = field(default=OUTPUT_NAMES)

    @property
    def shape(self):
        return self.table.shape[:3]

    @property
    def hi(self):
        return self.lo + self.step * (np.array(self.shape) - 1)

    def index(self, name):
        return self.names.index(name)

    def q0(self, z_h, theta, phi):
        """First table coordinate for the pose (z_h, theta, phi)."""
        return reference_height(float(z_h), float(theta), float(phi), self.x_ref, self.z_ref)

    def z_h(self, q0, theta, phi):
        """Inverse of :meth:`q0`: hull-origin height for a table coordinate."""
        return q0 + math.sin(theta) * self.x_ref - math.cos(theta) * math.cos(phi) * self.z_ref

    def __call__(self, z_h, theta, phi):
        """Interpolate all outputs at one pose (convenience, Python level).

        Returns (values float64[n_out], out_of_domain int)."""
        out = np.empty(self.table.shape[3])
        flag = hydrostatics_lookup(self.table, self.lo, self.step, self.x_ref, self.z_ref,
                                   float(z_h), float(theta), float(phi), out)
        return out, flag


def _vertices(st_x, st_n, st_z, st_hb):
    xs, ys, zs = [], [], []
    for i in range(st_x.size):
        n = st_n[i]
        for sgn in (1.0, -1.0):
            xs.append(np.full(n, st_x[i]))
            ys.append(sgn * st_hb[i, :n])
            zs.append(st_z[i, :n])
    return np.concatenate(xs), np.concatenate(ys), np.concatenate(zs)


def _height_range(st_x, st_n, st_z, st_hb, thetas, phis, x_ref, z_ref):
    """Range of q0 from fully immersed to fully clear over the given poses.

    With g(p) = z0(p) - z_h over all polygon vertices, the hull is fully
    immersed for z_h < -max g and fully clear for z_h > -min g; q0 = z_h - shift.
    """
    x, y, z = _vertices(st_x, st_n, st_z, st_hb)
    th = np.asarray(thetas)[:, None, None]
    ph = np.asarray(phis)[None, :, None]
    g = -np.sin(th) * x + np.cos(th) * (np.sin(ph) * y + np.cos(ph) * z)
    shift = (np.sin(th) * x_ref - np.cos(th) * np.cos(ph) * z_ref)[..., 0]
    q_sub = -g.max(axis=2) - shift
    q_clear = -g.min(axis=2) - shift
    return float(q_sub.min()), float(q_clear.max())


def build_hydrostatic_table(
    stations,
    z_range=None,
    theta_range=(math.radians(-15.0), math.radians(15.0)),
    phi_range=(math.radians(-40.0), math.radians(40.0)),
    n=(None, 31, 81),
    dz=None,
    x_ref=0.0,
    z_ref=0.0,
):
    """Tabulate the hydrostatic properties on a regular (q0, theta, phi) grid.

    Parameters
    ----------
    stations : station list (see module docstring) or the 4-tuple returned by
        :func:`pack_stations`.
    z_range : (q_lo, q_hi), range of the reference-point height q0 [m];
        default: from the hull fully immersed to fully clear of the water for
        every grid pose in the angle ranges, plus one grid step each side.
    theta_range, phi_range : angle ranges [rad] (defaults +-15 deg, +-40 deg).
    n : (nq, ntheta, nphi); the defaults give 1 deg steps in angle; ``nq=None``
        picks the number of heights from ``dz``.
    dz : target height step [m] when nq is None; default
        clip(hull length / 600, 0.02, 0.05) (2 cm up to a 12 m hull, 5 cm from 30 m).
    x_ref, z_ref : reference point (x_ref, 0, z_ref) in Rh whose earth height q0
        is the first table axis (q0 = z_h - sin(theta) x_ref
        + cos(theta) cos(phi) z_ref).  Default (0, 0): the axis is z_h itself.
        ``x_ref="mid"`` uses the mid-length of the stations.  Put the offsets
        origin (or x_ref) near mid-length: trim then rotates the hull about a
        point of the waterline band, which keeps V nearly linear in trim at
        fixed q0 (accurate trilinear interpolation) and roughly halves the
        height range the grid must span compared with an origin at one end.

    Returns
    -------
    HydrostaticTable
    """
    if isinstance(stations, tuple) and len(stations) == 4 and isinstance(stations[0], np.ndarray):
        st_x, st_n, st_z, st_hb = stations
    else:
        st_x, st_n, st_z, st_hb = pack_stations(stations)
    if isinstance(x_ref, str):
        if x_ref != "mid":
            raise ValueError("x_ref must be a float or 'mid'")
        x_ref = 0.5 * float(st_x[0] + st_x[-1])
    x_ref = float(x_ref)
    z_ref = float(z_ref)
    nq, nth, nph = n
    th_lo, th_hi = float(theta_range[0]), float(theta_range[1])
    ph_lo, ph_hi = float(phi_range[0]), float(phi_range[1])
    if nth is None or nth < 1 or nph is None or nph < 1:
        raise ValueError("angle grid sizes must be >= 1")
    th_step = (th_hi - th_lo) / (nth - 1) if nth > 1 else 1.0
    ph_step = (ph_hi - ph_lo) / (nph - 1) if nph > 1 else 1.0
    thetas = th_lo + th_step * np.arange(nth)
    phis = ph_lo + ph_step * np.arange(nph)

    if dz is None:
        length = float(st_x[-1] - st_x[0])
        dz = min(max(length / 600.0, 0.02), 0.05)
    if z_range is None:
        q_a, q_b = _height_range(st_x, st_n, st_z, st_hb, thetas, phis, x_ref, z_ref)
        q_a -= dz
        q_b += dz
    else:
        q_a, q_b = float(z_range[0]), float(z_range[1])
    if nq is None:
        nq = int(math.ceil((q_b - q_a) / dz)) + 1
    nq = max(int(nq), 1)
    q_step = (q_b - q_a) / (nq - 1) if nq > 1 else 1.0

    table = hull_properties_table(
        st_x, st_n, st_z, st_hb,
        q_a, q_step, nq,
        th_lo, th_step, nth,
        ph_lo, ph_step, nph,
        x_ref, z_ref,
    )
    lo = np.array([q_a, th_lo, ph_lo])
    step = np.array([q_step, th_step, ph_step])
    return HydrostaticTable(table=table, lo=lo, step=step, x_ref=x_ref, z_ref=z_ref,
                            names=OUTPUT_NAMES)
