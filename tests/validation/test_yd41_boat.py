"""boats/yd41.yaml: the YD-41 as python-vpp 1.0 models it (shared/reference/08_yd41), its data
tables traced to their sources.

* Sail tables: python-vpp's ORC "high" curves (shared/reference/06_sail_coefficients
  pythonvpp_{main,jib,kite}.dat, copied in tests/data/yd41/), values equal.
* Residuary: the DSYHS table (Keuning & Sonnenberg 1998 upright + keel, dvpp.preprocess.dsyhs)
  on the generated hull's measured particulars, as boats/tools/yd41_data.py computes it.
* Mass: 6500 kg in all (python-vpp Mass), whole-boat CG over the canoe body's LCB and at the
  height fitted to python-vpp's GZ (boats/tools/yd41_offsets.ZG), crew moment python-vpp's.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from dvpp.config.load import load_boat

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parents[1] / "data" / "yd41"
BOAT = ROOT / "boats" / "yd41.yaml"


def _tool(name):
    sys.path.insert(0, str(ROOT / "boats" / "tools"))
    try:
        spec = importlib.util.spec_from_file_location(name, ROOT / "boats" / "tools" / f"{name}.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    finally:
        sys.path.pop(0)
    return mod


@pytest.fixture(scope="module")
def boat():
    return load_boat(BOAT)


@pytest.mark.parametrize("sail,dat", [("main", "pythonvpp_main.dat"), ("jib", "pythonvpp_jib.dat"),
                                      ("kite", "pythonvpp_kite.dat")])
def test_sail_tables_are_python_vpps(boat, sail, dat):
    data = _tool("yd41_data")
    awa, cl, cd = data.sail_table(DATA / dat)
    s = next(s for s in boat.sails if s.name == sail)
    tab = s.coefficient_table if hasattr(s, "coefficient_table") else s._coefficient_table
    np.testing.assert_allclose(np.degrees(tab.awa), awa, atol=1e-9)
    np.testing.assert_allclose(tab.cl, cl, atol=1e-9)
    np.testing.assert_allclose(tab.cd, cd, atol=1e-9)


def test_residuary_table_is_the_dsyhs_one(boat):
    data = _tool("yd41_data")
    h, fn, rr = data.residuary()
    res = boat.hulls[0].residuary
    np.testing.assert_allclose(res.froude, fn, atol=5e-4)
    np.testing.assert_allclose(res.rr_over_weight, rr, atol=5e-7)
    # sanity of the DSYHS numbers at the YD-41's hull speed region (Fn 0.35-0.45): Rr between
    # 0.5 % and 7 % of the weight, as for the series' tank data (UCI, Gerritsma et al. 1981:
    # 1000 Rr/W 4-13 at Fn 0.35, 25-62 at Fn 0.45)
    i35, i45 = (int(np.argmin(abs(fn - f))) for f in (0.35, 0.45))
    assert 0.004 < rr[i35] < 0.013 and 0.025 < rr[i45] < 0.062


def test_mass_and_centre_of_gravity(boat):
    offsets = _tool("yd41_offsets")
    m = boat.mass.lightship + sum(p.mass for p in boat.point_masses)
    assert m == pytest.approx(offsets.MASS, rel=1e-9)
    cg = boat.mass.lightship * np.asarray(boat.mass.cg)
    for p in boat.point_masses:
        cg = cg + p.mass * np.asarray(p.position)
    cg = cg / m
    assert cg[2] == pytest.approx(offsets.ZG, abs=2e-3)  # the GZ-fitted height
    lcb = (0.5 - offsets.LCB_AFT_OF_MIDSHIP) * offsets.LWL
    assert cg[0] == pytest.approx(lcb, abs=0.02)
    # python-vpp crew moment: 0.8 x 1.4 BWL x (25.8 LWL^1.4262 + 0.7 x 1.4 BWL x 89), which
    # python-vpp adds to its moments in N m (YachtMod._get_RmC: no g), i.e. / 9.81 in kg m
    bmax = 1.4 * offsets.BWL
    crew = 0.8 * bmax * (25.8 * offsets.LWL ** 1.4262 + 0.7 * bmax * 89.0)
    moment = sum(p.mass * p.position[1] for p in boat.point_masses)
    assert moment * 9.81 == pytest.approx(crew, rel=0.01)
