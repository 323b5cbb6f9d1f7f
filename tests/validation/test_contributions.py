"""Element contributions to the heave and pitch stiffness and damping (dvpp.stability.contributions).

* Hydrostatics (closed form): a hull floating upright at rest has the heave stiffness
  rho g A_wp, A_wp its waterplane area (e.g. Faltinsen, Sea Loads on Ships and Offshore
  Structures, 1990, ch. 3: C33 = rho g A_wp). A_wp is integrated here from the YD-41's offsets
  (trapezoids of the stations' breadth at the waterline), independently of the hydrostatic
  tables the hull element interpolates; 1 % covers the tables' z step (a secant over one cell).
* Quasi-steady lift: a deep foil moving vertically at w sees its angle change by w / U, so
  its heave damping is its lift slope divided by the speed, c_z = (dL/dalpha) / U.
* Convergence in the L-foil shaft's strip count (issue 20 item 5: the derivatives change by
  less than 5 % when the count doubles), at the demo trim: from 24 to 48 strips every
  contribution of the leeward foil changes by less than 5 % (measured 0.2-3.3 %). The default
  boat's 6 strips are not converged (heave stiffness 128 -> 100 -> 89 -> 92 kN/m for 6, 12,
  24, 48 strips): a strict xfail that fails the day the default is converged.
* The rows add up (elements, ``other`` and ``total``), and the command line prints them.
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import avl_appendages as av
from dvpp.core import layout as L
from dvpp.probe import element_loads
from dvpp.run import load_case, scenario_equilibrium_case
from dvpp.simulation.model import build_model
from dvpp.stability.contributions import QUANTITIES, element_contributions

REPO = Path(__file__).resolve().parents[2]


def test_a_floating_hull_has_the_heave_stiffness_of_its_waterplane():
    boat, scenario = load_case(REPO / "boats" / "yd41.yaml")
    built = build_model(boat, scenario)
    hull = boat.hulls[0]
    x = np.zeros(L.N_STATE)
    # upright at rest with the design waterline (hull frame z = 0 at position z) on the surface
    x[L.Z0] = boat.mass.cg[2] - hull.position[2]
    stations = sorted(hull.stations, key=lambda s: s.x)
    xs = np.array([s.x for s in stations])
    breadth = np.array([2.0 * np.interp(0.0, s.z, s.half_breadth, left=0.0, right=np.nan)
                        for s in stations])
    a_wp = float(np.sum(0.5 * (breadth[1:] + breadth[:-1]) * np.diff(xs)))
    shares = element_contributions(built, x)
    rho, g = boat.environment.water_density, boat.environment.gravity
    k = float(shares["heave_stiffness"].sel(element=hull.name))
    assert k == pytest.approx(rho * g * a_wp, rel=0.01)


def test_a_deep_foils_heave_damping_is_its_lift_slope_over_the_speed():
    entry = av.prepare_appendage(av.rectangular_wing(8.0), "none")
    built = build_model(av.single_appendage_boat(entry), av.SCENARIO)
    x = av.dvpp_state(built, 0, av.SPEED, 0.0, 0.0, 10.0)
    h = av.STEP_DEG * np.pi / 180.0
    lift_slope = (element_loads(built, 0, av.dvpp_state(built, 0, av.SPEED, h, 0.0, 10.0))[0][2]
                  - element_loads(built, 0, av.dvpp_state(built, 0, av.SPEED, -h, 0.0,
                                                          10.0))[0][2]) / (2 * h)
    shares = element_contributions(built, x)
    c_z = float(shares["heave_damping"].sel(element=entry["name"]))
    assert c_z == pytest.approx(lift_slope / av.SPEED, rel=2e-3)  # sin h / h over 2 deg


def test_the_rows_add_up_at_the_demo_trim():
    built, eq = scenario_equilibrium_case(REPO / "boats" / "ultime32.yaml",
                                          REPO / "scenarios" / "heave_dirac.yaml", None, None)
    shares = element_contributions(built, eq.state, eq.controls)
    parts = shares.drop_sel(element="total").sum("element")
    for name in QUANTITIES:
        assert float(parts[name]) == pytest.approx(float(shares[name].sel(element="total")),
                                                   rel=1e-9)
        assert shares[name].attrs["units"] == QUANTITIES[name][3]
    # the flying trim: the leeward foil and the rudders' elevators carry the heave stiffness
    assert float(shares["heave_stiffness"].sel(element="foil_starboard")) > 0.0
    assert float(shares["pitch_stiffness"].sel(element="rudder_central")) > 0.5 * float(
        shares["pitch_stiffness"].sel(element="total"))


def _with_shaft_strips(n, folder):
    data = yaml.safe_load((REPO / "boats" / "ultime32.yaml").read_text())
    for app in data["appendages"]:
        if app["kind"] == "l_foil":
            app["shaft"]["n_strips"] = n
    shutil.copytree(REPO / "boats" / "data", Path(folder) / "data", dirs_exist_ok=True)
    path = Path(folder) / f"ultime32_shaft{n}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _foil_shares(n, folder):
    built, eq = scenario_equilibrium_case(_with_shaft_strips(n, folder),
                                          REPO / "scenarios" / "heave_dirac.yaml", None, None)
    shares = element_contributions(built, eq.state, eq.controls)
    return {k: float(shares[k].sel(element="foil_starboard")) for k in QUANTITIES}


@pytest.mark.slow
def test_the_foils_contributions_converge_in_the_shafts_strips(tmp_path):
    coarse, fine = _foil_shares(24, tmp_path), _foil_shares(48, tmp_path)
    for name in QUANTITIES:
        assert fine[name] == pytest.approx(coarse[name], rel=0.05), name


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="the default boat's 6-strip L-foil shaft is not "
                   "converged: foil heave stiffness 128 kN/m at 6 strips, 100 at 12 (-22 %), "
                   "89 at 24, 92 at 48 (docs/models.md §8b)")
def test_the_default_shaft_is_converged(tmp_path):
    default = yaml.safe_load((REPO / "boats" / "ultime32.yaml").read_text())
    n = next(a for a in default["appendages"] if a["kind"] == "l_foil")["shaft"]["n_strips"]
    coarse, fine = _foil_shares(n, tmp_path), _foil_shares(2 * n, tmp_path)
    for name in QUANTITIES:
        assert fine[name] == pytest.approx(coarse[name], rel=0.05), name


def test_dvpp_modes_prints_the_contributions():
    out = subprocess.run([sys.executable, "-m", "dvpp", "modes", str(REPO / "boats" /
                          "ultime32.yaml"), "--scenario", str(REPO / "scenarios" /
                          "heave_dirac.yaml"), "--contributions", "--json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)["contributions"]
    assert data["units"]["heave_stiffness"] == "N/m"
    assert set(data["elements"]) >= {"foil_starboard", "rudder_central", "other", "total"}
    total = data["elements"]["total"]["heave_stiffness"]
    assert total == pytest.approx(sum(v["heave_stiffness"] for k, v in data["elements"].items()
                                      if k != "total"), rel=1e-9)
