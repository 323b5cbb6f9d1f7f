"""dvpp.polar.compute on boats/yd41.yaml (a small grid): every valid point a converged
equilibrium on the polar's course angle, invalid points never filled in, the rule, and a polar
interrupted and resumed equal to one run straight through (in process and on 2 dask workers).

The grid (TWS 8, 14 kn x TWA 40, 90, 150 deg) is solved once per module (about 10 s warm);
the resume and dask tests solve it again.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp import polar
from dvpp.config import units as u
from dvpp.equilibrium import DEG, KN, RESIDUAL_TOL
from dvpp.polar.dataset import EXTRA_VARS, GRID_VARS
from dvpp.polar.driver import (PolarError, _built, check_grid, compute, make_spec,
                               parse_values, row_case_id)
from dvpp.polar.point import COURSE_TOL_DEG, PointResult, point_residual, solve_point
from dvpp.simulation.model import with_true_wind
from dvpp.simulation.state import state_from_attitude
from dvpp.stability import is_stable, linearize
from dvpp.studies.store import Store, StoreMismatch

REPO = Path(__file__).resolve().parents[2]
YD41 = REPO / "boats" / "yd41.yaml"
TWS, TWA = [8.0, 14.0], [40.0, 90.0, 150.0]


@pytest.fixture(scope="module")
def straight(tmp_path_factory):
    """(Dataset, store directory) of the grid run straight through, in this process."""
    store = tmp_path_factory.mktemp("polar") / "yd41.json.store"
    ds = compute(YD41, TWS, TWA, store_dir=store)
    return ds, store


def _assert_same_polar(a, b):
    for k in GRID_VARS + EXTRA_VARS:
        if a[k].dtype.kind == "f":
            np.testing.assert_array_equal(a[k].values, b[k].values, err_msg=k)
        else:
            assert (a[k].values == b[k].values).all(), k
    for k in ("best_vmg_upwind_twa_deg", "best_vmg_upwind_vmg_kn", "best_vmg_downwind_twa_deg",
              "best_vmg_downwind_vmg_kn"):
        np.testing.assert_array_equal(a[k].values, b[k].values, err_msg=k)


def test_parse_values_and_grid_checks():
    assert parse_values("6:30:2", "--tws", None) == [float(v) for v in range(6, 31, 2)]
    assert parse_values("30:180:5", "--twa", None)[-1] == 180.0
    assert parse_values("12, 8,12", "--tws", None) == [8.0, 12.0]
    for text, match in (("10:6", "empty range"), ("6:30:0", "step must be > 0"), ("", "empty"),
                        ("a:b", "--tws")):
        with pytest.raises(PolarError, match=match):
            parse_values(text, "--tws", u.SPEED, 1852.0 / 3600.0)
    with pytest.raises(PolarError, match="--twa: 190 deg is out of range"):
        check_grid([10.0], [30.0, 190.0])
    with pytest.raises(PolarError, match="--tws: 0 kn is out of range"):
        check_grid([0.0, 10.0], [90.0])
    with pytest.raises(PolarError, match="no sail set 'spinnaker'; allowed: all, upwind, downwind"):
        make_spec(YD41, [10.0], [90.0], sail_sets="upwind,spinnaker")
    with pytest.raises(PolarError, match="--rule"):
        make_spec(YD41, [10.0], [90.0], rule="slowest")


def test_every_valid_point_is_a_converged_equilibrium_on_the_course_angle(straight):
    ds, store = straight
    assert ds["valid"].values.all(), ds["reason"].values  # the YD-41 sails all of this grid
    assert (ds["residual"].values < RESIDUAL_TOL).all()
    course = ds["heading_twa_deg"].values + ds["leeway_deg"].values
    np.testing.assert_allclose(course, np.broadcast_to(ds["twa_deg"].values, course.shape),
                               atol=COURSE_TOL_DEG)
    # the stored states, re-evaluated independently with their sail set's model
    spec = make_spec(YD41, TWS, TWA)
    with Store(store) as st:
        rows = {r["case_id"]: r for r in st.rows()}
    for i in range(len(TWS)):
        for d in rows[row_case_id(i)]["outputs"]["points"]:
            p = PointResult.from_dict(d)
            assert point_residual(_built(spec, p.sail_set), p) < RESIDUAL_TOL
            assert p.sail_set in ("upwind", "downwind") and p.branch == "displacement"
            assert p.hulls_in_water  # a monohull: its canoe body
            # the stability reported is the linearisation's at the point's own wind
            built = _built(spec, p.sail_set)
            case = with_true_wind(built, p.tws_kn * KN, math.radians(p.heading_twa_deg))
            x = state_from_attitude(p.boat_speed_kn * KN, p.leeway_deg * DEG, p.heel_deg * DEG,
                                    p.trim_deg * DEG, p.z0_m, case.scenario.heading,
                                    case.tack_sign)
            lin = linearize(case, x, np.asarray(p.controls), controls=False)
            assert p.stable_fixed_controls is bool(is_stable(lin.eigenvalues))
            # the YD-41's crew trims its flat and reef (boats/yd41.yaml sailing:) within its
            # 35 deg heel limit
            assert p.settings["flat"] is not None and p.settings["reef"] is not None
            assert p.heel_deg <= 35.0 + 0.02
            # the cavitation flag: the keel and rudder at 6-9 kn are far from inception
            assert p.cavitating == [] and p.min_cavitation_margin > 1.0
    v = ds["boat_speed_kn"].values
    np.testing.assert_allclose(ds["vmg_kn"].values, v * np.cos(np.radians(TWA))[None, :])
    assert (ds["aws_kn"].values > 0).all() and (ds["awa_deg"].values > 0).all()
    assert v[1].max() > v[0].max()  # more wind, more speed
    assert ds["sail_set"].values[0, 2] == "downwind"  # the kite at 150 deg
    assert (ds["cavitating"].values == "").all() and (ds["min_cavitation_margin"].values > 1).all()


def test_invalid_point_keeps_its_reason_and_is_not_filled(straight):
    """A point without a state (TWA 0: head to wind) is invalid with the search's reason."""
    spec = make_spec(YD41, [8.0], [0.0])
    p = solve_point(_built(spec, "upwind"), 8.0, 0.0, "upwind", "fastest")
    assert not p.valid and p.reason and math.isnan(p.boat_speed_kn)
    assert p.branch == "" and p.stable_fixed_controls is None


def test_fastest_stable_rule_returns_stable_states_or_says_why():
    spec = make_spec(YD41, [8.0], [40.0, 150.0], rule="fastest_stable")
    for twa, sail_set in ((40.0, "upwind"), (150.0, "downwind")):
        p = solve_point(_built(spec, sail_set), 8.0, twa, sail_set, "fastest_stable")
        assert (p.valid and p.stable_fixed_controls is True) or \
            (not p.valid and "stable" in p.reason), p


def test_interrupted_and_resumed_equals_straight_run(straight, tmp_path):
    ds, _ = straight
    store = tmp_path / "r.store"

    def stop_after_first_row(done, failed, total):
        if done >= 1:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        compute(YD41, TWS, TWA, store_dir=store, progress=stop_after_first_row)
    with Store(store) as st:
        assert st.counts() == {"done": 1, "failed": 0}
    with pytest.raises(StoreMismatch, match="--resume"):  # a store is never mixed silently
        compute(YD41, TWS, TWA, store_dir=store)
    with pytest.raises(StoreMismatch, match="changed"):
        compute(YD41, TWS, TWA, rule="fastest_stable", store_dir=store, resume=True)
    resumed = compute(YD41, TWS, TWA, store_dir=store, resume=True)
    assert resumed.attrs["rows_resumed"] == 1 and resumed.attrs["rows_computed"] == 1
    _assert_same_polar(ds, resumed)


@pytest.mark.slow
def test_two_dask_workers_equal_one_process(straight, tmp_path):
    """The rows on a 2-worker LocalCluster (the study runner's) give the same polar."""
    ds, store = straight
    on_dask = compute(YD41, TWS, TWA, workers=2, store_dir=tmp_path / "d.store")
    _assert_same_polar(ds, on_dask)


def test_library_write_read_round_trip(straight, tmp_path):
    ds, _ = straight
    for fmt in ("json", "netcdf", "csv"):
        path = tmp_path / f"p.{fmt}"
        polar.write(ds, path, fmt)
        back = polar.read(path, fmt)
        _assert_same_polar(ds, back)


def test_a_point_invalid_with_every_sail_set_stays_a_point():
    """dvpp.polar.driver._better keeps an invalid result when there is nothing better (a row
    whose point had no state with any set failed with AttributeError before)."""
    from dvpp.polar.driver import _better

    bad = PointResult(tws_kn=6.0, twa_deg=180.0, reason="none")
    assert _better(None, bad) is bad
    assert _better(bad, None) is bad
    good = PointResult(tws_kn=6.0, twa_deg=180.0, valid=True, boat_speed_kn=3.0)
    assert _better(bad, good) is good and _better(good, bad) is good
