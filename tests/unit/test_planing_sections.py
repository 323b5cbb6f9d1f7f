"""Station offsets -> 2D+t sections (dvpp.preprocess.planing_sections)."""

import numpy as np

from dvpp.core.planing import section_added_mass
from dvpp.preprocess.hull_geometry import box_stations, wigley_stations
from dvpp.preprocess.planing_sections import planing_sections


def test_order_and_tables():
    st = wigley_stations(10.0, 1.0, 0.5, n_stations=11, n_points=6)
    x, z_keel, tab, dz = planing_sections(st, n_z=11)
    assert np.all(np.diff(x) < 0.0) and x[0] == 10.0 and x[-1] == 0.0
    assert np.allclose(z_keel, 0.0)
    mid = 5
    z, hb = st[mid][1], st[mid][2]
    assert np.allclose(tab[mid], np.interp(dz[mid] * np.arange(11), z, hb))


def test_box_section_is_chine_wetted_at_once():
    st = box_stations(4.0, 2.0, 1.0, n_stations=3, n_points=3)
    _, _, tab, dz = planing_sections(st, n_z=5)
    m, dm = section_added_mass(0.1, tab[1], dz[1], 1.0, 1025.0)
    assert m == 0.5 * 1025.0 * np.pi * 1.0 and dm == 0.0
