"""The default foilers' crew-trimmed polars against issue 19's bands (item 3).

Sources of the bands (issue 19 item 3, docs/models.md §8a "The redesigned foilers"):

* upwind, TWA 45-50 in 16-20 kn: 25 kn or more at 10 deg of heel or less (the 32 m trimarans
  sail upwind at roughly 25-30 kn, foiling or hybrid, at 5-10 deg of heel);
* downwind, TWA 140-155 in 20 kn: 30 kn or more;
* reaching, 20 kn TWA 110-130: 38-46 kn (Gitana 17 "flying at 35-36 knots", Yachting World,
  January 2018; 35 kn at TWA 135 for the Ultim Gitana, boatsnews.com);
* take-off when reaching (the flying branch the fastest) between 10 and 14 kn of wind;
* plausibility over the grid: no state beyond a sailing limit, no jump above 15 % of the boat
  speed between neighbouring TWAs on one branch.

Each point is the crew trim of dvpp.polar (dvpp.equilibrium.trim, the course held, both the
upwind and the reaching sail sets tried). The bands the redesigned boats do not meet are
marked, per boat, as strict expected failures with what is measured (so that the test fails,
and tells, the day they are met): the reaching speed (48 kn, above 46: both boats are held
there by cavitation inception on the L-foil), the take-off (the flying branch is the fastest
from 8-9 kn) and, on ultime30, TWA 155 downwind (no flying state found). docs/models.md §8a
explains them with the loads.
"""

import functools

import numpy as np
import pytest

from box_boat import REPO
from dvpp.polar import compute

pytestmark = pytest.mark.slow

BOATS = {"ultime32": REPO / "boats" / "ultime32.yaml", "ultime30": REPO / "boats" / "ultime30.yaml"}
#: every 5 deg upwind, where the speed climbs fastest with the angle, every 10 deg beyond
TWA_DEG = [45.0, 50.0, 55.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0,
           155.0]
TWS_KN = [16.0, 20.0]
SETS = "upwind,reaching"
#: a heel limit holds to the optimiser's tolerance (dvpp.equilibrium.trim.LIMIT_TOL: 0.02 deg)
HEEL_TOL_DEG = 0.05
JUMP = 0.15


@functools.lru_cache(maxsize=None)
def _polar(boat):
    return compute(BOATS[boat], TWS_KN, TWA_DEG, sail_sets=SETS)


@functools.lru_cache(maxsize=None)
def _take_off(boat):
    return compute(BOATS[boat], [9.0, 14.0], [120.0], sail_sets=SETS)


def _miss(boat, reason):
    """A band this boat is measured not to meet: a strict expected failure (docs/models.md
    §8a), so that the test fails, and tells, the day it is met."""
    return pytest.param(boat, marks=pytest.mark.xfail(strict=True, reason=reason))


@pytest.fixture(scope="module", params=sorted(BOATS))
def polar(request):
    return request.param, _polar(request.param)


def _at(ds, tws, twa, name="boat_speed_kn"):
    return ds[name].sel(tws_kn=tws, twa_deg=twa).item()


def test_every_point_is_valid_and_within_the_sailing_limits(polar):
    boat, ds = polar
    assert bool(ds["valid"].all()), ds["reason"].values
    assert float(ds["residual"].max()) < 1e-6
    heel = ds["heel_deg"].values
    assert np.all(heel <= 10.0 + HEEL_TOL_DEG)  # sailing.max_heel
    assert np.all(heel >= -1.0 - HEEL_TOL_DEG)  # sailing.max_windward_heel
    assert np.all(ds["leeway_deg"].values <= 8.0 + HEEL_TOL_DEG)  # sailing.max_leeway
    flying = ds["branch"].values == "flying"
    assert np.all(ds["ride_height_m"].values[flying] >= 0.5 - 0.005)  # sailing.min_ride_height


def test_every_flying_point_is_stable_in_closed_loop(polar):
    """Issue 20 item 5: the flying crew trims, every tip and elevator a chord deep (the
    sailing limits above), are flown stably by the ride-height LQR designed at each point
    (``closed_loop_slowest_1_s``, dvpp.polar.point.closed_loop_slowest: every closed-loop
    eigenvalue's real part negative), where none is stable with fixed controls (measured, not
    asserted: docs/models.md §8a). Measured 2026-12-22: slowest -0.071 1/s on ultime32, -0.059 on
    ultime30 (16 kn TWA 45)."""
    boat, ds = polar
    flying = ds["branch"].values == "flying"
    assert flying.sum() >= 20
    slowest = ds["closed_loop_slowest_1_s"].values[flying]
    assert np.all(slowest < 0.0), slowest


def test_no_jump_above_15_percent_on_one_branch(polar):
    _, ds = polar
    v, branch = ds["boat_speed_kn"].values, ds["branch"].values
    for i, tws in enumerate(TWS_KN):
        for j in range(len(TWA_DEG) - 1):
            if branch[i, j] == branch[i, j + 1]:
                step = abs(v[i, j + 1] - v[i, j]) / min(v[i, j], v[i, j + 1])
                assert step <= JUMP, (tws, TWA_DEG[j], TWA_DEG[j + 1], v[i, j], v[i, j + 1])


def test_upwind_at_25_knots_or_more_and_10_deg_or_less(polar):
    _, ds = polar
    for tws in (16.0, 20.0):
        for twa in (45.0, 50.0):
            assert _at(ds, tws, twa) >= 25.0, (tws, twa)
            assert _at(ds, tws, twa, "heel_deg") <= 10.0 + HEEL_TOL_DEG
            assert _at(ds, tws, twa, "branch") == "flying"


@pytest.mark.parametrize("boat", ["ultime32", _miss(
    "ultime30", "measured: 47.2 and 44.0 kn at TWA 140 and 150, but no flying state found at 155 "
    "(13.9 kn on its hulls)")])
def test_downwind_at_30_knots_or_more_in_20_knots(boat):
    ds = _polar(boat)
    for twa in (140.0, 150.0, 155.0):
        assert _at(ds, 20.0, twa) >= 30.0, twa


def test_the_leeward_foils_shaft_carries_most_of_the_side_force_in_flight():
    """20 kn TWA 110 on ultime32: the board is raised out of the water (its extension is a
    crew setting) and the L-foil carries more side force than the three rudders together."""
    from dvpp.run import equilibrium_case

    built, eq = equilibrium_case(BOATS["ultime32"], "20 kn", "110 deg", adjust="crew")
    names = built.element_names
    fy = {n: abs(float(eq.element_loads[names.index(n), 1])) for n in names}
    foils = [n for n in names if n.startswith("foil_")]
    rudders = [n for n in names if n.startswith("rudder_")]
    assert eq.branch == "flying"
    assert fy["board"] < 0.05 * max(fy[f] for f in foils)
    assert max(fy[f] for f in foils) > sum(fy[r] for r in rudders)


@pytest.mark.parametrize("boat", [
    _miss("ultime32", "measured 47.9-48.3 kn at 20 kn TWA 110-130, held at cavitation inception"),
    _miss("ultime30", "measured 48.0-48.2 kn at 20 kn TWA 110-130, held at cavitation inception")])
def test_reaching_within_38_to_46_knots(boat):
    ds = _polar(boat)
    for twa in (110.0, 120.0, 130.0):
        assert 38.0 <= _at(ds, 20.0, twa) <= 46.0, twa


@pytest.mark.parametrize("boat", sorted(BOATS))
def test_flying_is_the_fastest_in_14_knots_reaching(boat):
    assert _at(_take_off(boat), 14.0, 120.0, "branch") == "flying"


@pytest.mark.parametrize("boat", [
    _miss("ultime32", "measured: the flying branch is the fastest from 8 kn (26.6 kn at TWA 110)"),
    _miss("ultime30", "measured: the flying branch is the fastest from 9 kn")])
def test_no_take_off_below_10_knots(boat):
    assert _at(_take_off(boat), 9.0, 120.0, "branch") != "flying"

