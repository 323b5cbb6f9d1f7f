"""Sections of a hull for the 2D+t planing kernel (dvpp.core.planing) from its station offsets.

Each station becomes one section: its keel height z_keel [m, Rh] (lowest offset) and a table of
half-breadths hb[j] [m] at the immersions j * dz above the keel, dz = (z_top - z_keel) / (m - 1),
z_top the station's highest offset (the sheer): the kernel caps the wetted half-beam at hb[-1].
For a hard-chine hull give offsets up to the chine (or the table ends at the sheer, and the
pile-up is capped there). Stations are returned from the bow to the transom (decreasing x), as
the kernel wants them; the station at the transom must be the last (the momentum leaves there).
"""

import numpy as np


def planing_sections(stations, n_z=24):
    """(x [m, Rh] bow to stern, z_keel [m], hb_tab (n, n_z) [m], dz (n,) [m]) of a station list."""
    items = sorted(((float(x), np.asarray(z, float), np.asarray(hb, float))
                    for x, z, hb in stations), key=lambda t: -t[0])
    n = len(items)
    xs = np.empty(n)
    z_keel = np.empty(n)
    dz = np.empty(n)
    tab = np.empty((n, n_z))
    for k, (x, z, hb) in enumerate(items):
        xs[k] = x
        z_keel[k] = z[0]
        dz[k] = (z[-1] - z[0]) / (n_z - 1)
        tab[k] = np.interp(z[0] + dz[k] * np.arange(n_z), z, hb)
    return xs, z_keel, tab, dz
