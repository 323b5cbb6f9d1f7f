"""YD-41 canoe body (boats/tools/yd41_offsets.py, boats/data/yd41_canoe_offsets.csv) against the
published particulars and python-vpp's righting arm.

Sources (tests/data/yd41/SOURCE.md): Larsson & Eliasson, *Principles of Yacht Design*, the YD-41,
as python-vpp 1.0 (marinlauber/Python-VPP runVPP.py) models it: particulars and GZ curve.
Hydrostatics computed by dvpp.core.hydrostatics.hull_properties (the same kernel dvpp's hull
tables use) on the offsets as dvpp reads them (dvpp.config.tables.read_offsets).
"""

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from dvpp.config.tables import read_offsets
from dvpp.core import hydrostatics as hs
from dvpp.preprocess.hull_geometry import pack_stations

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parents[1] / "data" / "yd41"
CSV = ROOT / "boats" / "data" / "yd41_canoe_offsets.csv"


def _tool():
    spec = importlib.util.spec_from_file_location("yd41_offsets", ROOT / "boats/tools/yd41_offsets.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def hull():
    st, problems = read_offsets(CSV)
    assert not problems
    return st, pack_stations(st)


@pytest.fixture(scope="module")
def particulars():
    return json.loads((DATA / "YD41_particulars.json").read_text())


def _props(h, z, ph=0.0):
    out = np.empty(hs.N_OUT)
    hs.hull_properties(*h, float(z), 0.0, float(ph), out)
    return out


def test_committed_offsets_are_the_tools_output(tmp_path):
    tool = _tool()
    path = tool.write_csv(tmp_path / "yd41.csv")
    assert path.read_text() == CSV.read_text()


def test_hydrostatics_match_the_particulars(hull, particulars):
    """At the design waterline (z = 0, upright, level): tolerances 1 % on the quantities the
    generator solves for (volume, draught, beam, Cp, Cm: only the station discretisation of the
    integrals separates them), 0.5 % of LWL on the LCB (assumed 3.5 % aft of midship), 3 % on the
    wetted area (the generator's one tuned parameter trades it against the GZ shape: 27.6 m2)."""
    st, h = hull
    o = _props(h, 0.0)
    p = particulars
    lwl = p["Lwl_m"]
    assert o[hs.IDX_VOLUME] == pytest.approx(p["Vol_canoe_m3"], rel=0.01)
    assert o[hs.IDX_LWL] == pytest.approx(lwl, rel=0.01)
    assert o[hs.IDX_DEPTH] == pytest.approx(p["Tc_m"], rel=0.01)
    bwl = 2.0 * max(float(np.interp(0.0, z, hb)) for _, z, hb in st)
    assert bwl == pytest.approx(p["Bwl_m"], rel=0.01)
    assert o[hs.IDX_WETTED_AREA] == pytest.approx(p["WSA_m2"], rel=0.03)
    lcb_from_aft = o[hs.IDX_VX] / o[hs.IDX_VOLUME]
    assert abs(lcb_from_aft / lwl - (0.5 - 0.035)) < 0.005
    # maximum section area (trapezoids below z = 0) -> Cm, Cp
    amax = max(2.0 * np.trapezoid(hb[z <= 0.0], z[z <= 0.0]) for _, z, hb in st)
    assert amax == pytest.approx(p["Amax_m2"], rel=0.01)
    cp = o[hs.IDX_VOLUME] / (amax * lwl)
    assert cp == pytest.approx(p["Vol_canoe_m3"] / (p["Amax_m2"] * lwl), rel=0.01)


def test_righting_arm_against_python_vpp(hull, particulars):
    """GZ at constant displacement (6500 kg in sea water, 1025 kg/m3), zero trim, with the
    generator's vertical CG (ZG, fitted once to these three points: one parameter, so the
    curve's shape is the hull's): within 5 % at 10, 20, 30 deg (issue 19's tolerance; the
    reference is another programme's input curve, not a measurement)."""
    _, h = hull
    tool = _tool()
    ref = json.loads((DATA / "YD41_righting_moment_pythonvpp.json").read_text())
    disp = particulars["Mass_kg"] / 1025.0
    for heel, gz_ref in zip(ref["Heel"], ref["GZ"]):
        if heel == 0.0 or heel > 30.0:
            continue
        ph = math.radians(heel)
        z = brentq(lambda z: _props(h, z, ph)[hs.IDX_VOLUME] - disp, -2.0, 2.0, xtol=1e-12)
        o = _props(h, z, ph)
        yb = (math.cos(ph) * o[hs.IDX_VY] - math.sin(ph) * o[hs.IDX_VZ]) / o[hs.IDX_VOLUME]
        gz = -math.sin(ph) * tool.ZG - yb  # earth y of G minus that of B (starboard down)
        assert gz == pytest.approx(gz_ref, rel=0.05), heel
