"""Hulls -> packed parameter rows, hydrostatic tables and residuary tables (dvpp.core.hull).

The hydrostatic table of each hull is built in a frame parallel to Rb whose origin is the
hull's mid-length on its offsets' z = 0: with the origin there, trim moves the waterline band
least, so a regular grid in z_h stays fine (``Z_STEP``) over the whole angular range.
"""

import math

import numpy as np

from dvpp.core.layout import (H_FORM, H_LWL, H_NRR, H_OX, H_PLO, H_PSTEP, H_TLO, H_TSTEP, H_ZLO,
                              H_ZSTEP, N_HULL_PAR)
from dvpp.core.hydrostatics import (IDX_DEPTH, IDX_VOLUME, IDX_VX, IDX_VY, IDX_VZ,
                                    IDX_WETTED_AREA)
from dvpp.preprocess.cache import cached, geometry_key
from dvpp.preprocess.hull_geometry import build_hydrostatic_table, pack_stations

Z_STEP = 0.1  # [m] height step of the hydrostatic tables
ANGLE_STEP = math.radians(2.0)  # [rad] trim and heel steps
ANGLE_MARGIN = math.radians(5.0)  # tables extend this far beyond the capsize / pitch-pole limits
#: Outputs of the hydrostatic tables kept for the load kernel, in the order of layout.HT_*.
RUNTIME_COLUMNS = (IDX_VOLUME, IDX_VX, IDX_VY, IDX_VZ, IDX_WETTED_AREA, IDX_DEPTH)


def hull_offsets_arrays(hull, x_shift=0.0):
    """Packed station arrays (st_x, st_n, st_z, st_hb) of a validated hull, x shifted [m]."""
    return pack_stations([(s.x - x_shift, s.z, s.half_breadth) for s in hull.stations])


def mid_length(hull):
    """x [m] of the hull's mid-length in its offsets frame."""
    xs = [s.x for s in hull.stations]
    return 0.5 * (min(xs) + max(xs))


def table_grid(hulls, theta_max, phi_max):
    """Common grid sizes and each hull's z_h range for tables up to the given angles [rad]."""
    ranges = []
    for h in hulls:
        x_mid = mid_length(h)
        half_len = max(abs(s.x - x_mid) for s in h.stations)
        z_all = np.concatenate([s.z for s in h.stations])
        half_beam = max(float(np.max(s.half_breadth)) for s in h.stations)
        reach = half_len * math.sin(theta_max) + half_beam * math.sin(phi_max)
        ranges.append((-(z_all.max() + reach) - Z_STEP, -z_all.min() + reach + Z_STEP))
    nz = max(int(math.ceil((hi - lo) / Z_STEP)) + 1 for lo, hi in ranges)
    n_theta = 2 * int(math.ceil(theta_max / ANGLE_STEP)) + 1
    n_phi = 2 * int(math.ceil(phi_max / ANGLE_STEP)) + 1
    return ranges, (nz, n_theta, n_phi)


def pack_hull(hull, cg_design, z_range, grid, theta_max, phi_max):
    """Parameter row, hydrostatic table (nz, ntheta, nphi, n_out) and residuary table."""
    x_mid = mid_length(hull)
    stations = hull_offsets_arrays(hull, x_mid)
    # cached by the geometry it depends on (a study case rebuilds only what it changes)
    key = geometry_key(stations, tuple(z_range), tuple(grid), float(theta_max), float(phi_max))
    table = cached("hull_table", key, lambda: build_hydrostatic_table(
        stations, z_range=z_range, theta_range=(-theta_max, theta_max),
        phi_range=(-phi_max, phi_max), n=grid))
    row = np.zeros(N_HULL_PAR)
    row[H_OX:H_OX + 3] = np.asarray(hull.position, dtype=float) + (x_mid, 0.0, 0.0) - cg_design
    row[H_LWL] = hull.lwl
    row[H_FORM] = hull.form_factor
    row[H_ZLO], row[H_TLO], row[H_PLO] = table.lo
    row[H_ZSTEP], row[H_TSTEP], row[H_PSTEP] = table.step
    if hull.residuary is None:  # a hull on a table (dvpp.elements.table): no residuary table
        rr = (np.array([0.0, 1.0]), np.zeros(2))
    else:
        rr = (np.asarray(hull.residuary.froude, float),
              np.asarray(hull.residuary.rr_over_weight, float))
    row[H_NRR] = len(rr[0])
    return row, np.ascontiguousarray(table.table[..., list(RUNTIME_COLUMNS)]), rr
