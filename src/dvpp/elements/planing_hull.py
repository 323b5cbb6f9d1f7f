"""Hull offsets -> the 2D+t section table of dvpp.core.planing_hull (model.plan_sec).

The offset stations (dvpp.preprocess.planing_sections gives their keel heights and half-breadth
tables) are resampled to sections every :data:`SECTION_SPACING` along the hull, bow to transom
(keel height and half-breadths linear in x between stations), on one immersion grid of
layout.N_PS_Z heights from the keel to the deepest station's sheer. Why resample: 2D+t takes
x-derivatives of the immersion and of the entry velocity, and a touch-down wets a few metres;
ultime32's 25 stations (1.33 m apart) leave four sections in the water at 3 deg of trim. Each
section's keel point (on the hull's centreline) is in Rb about the design CG.
"""

import math

import numpy as np

from dvpp.core.layout import N_PS, N_PS_Z, PS_DZ, PS_HB0, PS_X, PS_Y, PS_Z
from dvpp.preprocess.planing_sections import planing_sections

#: pile-up factor k_w of each ``hulls[i].pile_up`` option
PILE_UP = {"wagner": math.pi / 2.0, "von_karman": 1.0}
#: largest distance between two 2D+t sections [m]
SECTION_SPACING = 0.25


def pack_planing_sections(hull, cg_design, spacing=SECTION_SPACING):
    """(n_section, N_PS) 2D+t section table of a validated hull, Rb about ``cg_design`` [m]."""
    xs, z_keel, tab, dz = planing_sections(hull.stations, n_z=N_PS_Z)
    # one immersion grid for all sections, so that the tables can be interpolated along x
    dz_c = float(dz.max())
    imm = dz_c * np.arange(N_PS_Z)
    common = np.array([np.interp(imm, dz[k] * np.arange(N_PS_Z), tab[k])
                       for k in range(xs.size)])
    n = max(int(math.ceil((xs[0] - xs[-1]) / spacing)) + 1, 2)
    xf = np.linspace(xs[0], xs[-1], n)  # bow to transom
    pos = np.asarray(hull.position, float) - np.asarray(cg_design, float)
    out = np.zeros((n, N_PS))
    out[:, PS_X] = pos[0] + xf
    out[:, PS_Y] = pos[1]
    out[:, PS_Z] = pos[2] + np.interp(-xf, -xs, z_keel)
    out[:, PS_DZ] = dz_c
    for j in range(N_PS_Z):
        out[:, PS_HB0 + j] = np.interp(-xf, -xs, common[:, j])
    return out


def pack_planing(hulls, cg_design, hull_rows):
    """The (n_hull, n_sec, N_PS) table of every hull; sets each row's H_PLAN, H_KW, H_NPS and
    the keel's chord-line geometry H_PDS, H_POFF (dvpp.core.planing_hull.node_stride)."""
    from dvpp.core.layout import H_KW, H_NPS, H_PDS, H_PLAN, H_POFF

    tabs = [pack_planing_sections(h, cg_design) for h in hulls]
    n_sec = max(t.shape[0] for t in tabs)
    out = np.zeros((len(tabs), n_sec, N_PS))
    for i, (h, t) in enumerate(zip(hulls, tabs)):
        out[i, :t.shape[0]] = t
        hull_rows[i][H_PLAN] = 1.0 if h.dynamic_lift == "planing" else 0.0
        hull_rows[i][H_KW] = PILE_UP[h.pile_up]
        hull_rows[i][H_NPS] = t.shape[0]
        x, z = t[:, PS_X], t[:, PS_Z]
        chord_z = z[0] + (z[-1] - z[0]) * (x - x[0]) / (x[-1] - x[0])
        hull_rows[i][H_PDS] = math.hypot(x[-1] - x[0], z[-1] - z[0]) / (t.shape[0] - 1)
        hull_rows[i][H_POFF] = float(np.abs(z - chord_z).max())
    return out
