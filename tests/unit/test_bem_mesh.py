"""Hull panel mesh from station offsets and the radiation cache (dvpp.preprocess.bem)."""

import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from dvpp.preprocess.bem import (floating_body, geometry_key, hull_half_mesh, hull_radiation,  # noqa: E402
                                 to_capytaine_frame)
from dvpp.preprocess.hull_geometry import box_stations, wigley_stations  # noqa: E402


def test_box_volume_waterplane_and_normals():
    """A 10 x 2 x 1.5 m box floating at 0.6 m draft: V = L B T, A_wp = L B, C33 = rho g L B."""
    st = box_stations(10.0, 2.0, 1.5, n_stations=3, n_points=4)
    v, f = hull_half_mesh(st, z_waterline=0.6, dx_max=0.5, n_girth=8)
    body = floating_body(v, f, (5.0, 0.0, 0.0))
    hs = body.compute_hydrostatics(rho=1025.0, g=9.81)
    assert hs["disp_volume"] == pytest.approx(10.0 * 2.0 * 0.6, rel=1e-9)
    assert hs["waterplane_area"] == pytest.approx(20.0, rel=1e-9)
    c = np.asarray(hs["hydrostatic_stiffness"])
    assert c[2, 2] == pytest.approx(1025.0 * 9.81 * 20.0, rel=1e-9)
    normals = body.mesh.faces_normals
    centres = body.mesh.faces_centers
    bottom = centres[:, 2] < -0.59
    assert np.allclose(normals[bottom], [0.0, 0.0, -1.0])  # into the water
    assert np.all(normals[centres[:, 1] > 0.999][:, 1] > 0.99)


def test_wigley_volume_and_trim():
    st = wigley_stations(20.0, 2.0, 1.25, n_stations=41, n_points=21)
    v, f = hull_half_mesh(st, z_waterline=1.25, n_girth=16, dx_max=0.5)
    vol = floating_body(v, f, (10.0, 0.0, 0.0), lid=False).volume
    assert vol == pytest.approx(4.0 / 9.0 * 20.0 * 2.0 * 1.25, rel=0.01)
    # the trimmed pose is the untrimmed hull frame's points through to_capytaine_frame
    raw, _ = hull_half_mesh(st, n_girth=16, dx_max=0.5)
    vt, ft = hull_half_mesh(st, z_waterline=1.25, trim=math.radians(1.0), x_ref=10.0, n_girth=16)
    assert np.array_equal(ft, f)
    moved = np.array([to_capytaine_frame(q, 1.25, math.radians(1.0), 10.0) for q in raw])
    assert np.allclose(vt, moved, atol=1e-12)
    p = to_capytaine_frame(np.array([20.0, 0.0, 1.25]), 1.25, math.radians(1.0), 10.0)
    assert p[2] == pytest.approx(-10.0 * math.sin(math.radians(1.0)))


def test_cache_key_and_reuse(tmp_path):
    st = box_stations(4.0, 1.0, 1.0, n_stations=2, n_points=2)
    omegas = np.array([1.0, 2.0])
    first = hull_radiation(st, (2.0, 0.0, 0.3), omegas, z_waterline=0.4, n_girth=4, dx_max=0.5,
                           cache_dir=tmp_path)
    again = hull_radiation(st, (2.0, 0.0, 0.3), omegas, z_waterline=0.4, n_girth=4, dx_max=0.5,
                           cache_dir=tmp_path)
    assert first.attrs["cached"] == 0 and again.attrs["cached"] == 1
    assert np.array_equal(first.added_mass.values, again.added_mass.values)
    assert len(list(tmp_path.glob("radiation-*.nc"))) == 1
    v, f = hull_half_mesh(st, z_waterline=0.4, n_girth=4)
    k = geometry_key(v, f, omegas, 1025.0, 9.81, math.inf, (2.0, 0.0, 0.0), True)
    assert k != geometry_key(v, f, omegas, 1025.0, 9.81, math.inf, (2.0, 0.0, 0.1), True)
    assert k != geometry_key(v * 1.001, f, omegas, 1025.0, 9.81, math.inf, (2.0, 0.0, 0.0), True)
    assert k != geometry_key(v, f, omegas[:1], 1025.0, 9.81, math.inf, (2.0, 0.0, 0.0), True)
