"""bench/peers/run_peers.py: the issue-19 grid and the side-by-side merge (no python-vpp run)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def peers():
    spec = importlib.util.spec_from_file_location("run_peers", ROOT / "bench/peers/run_peers.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_grid_is_issue_19s(peers):
    g = peers.grid()
    assert g["tws_kn"] == [6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]
    assert len(g["twa_deg"]) == 31 and g["twa_deg"][0] == 30.0 and g["twa_deg"][-1] == 180.0
    assert g["twa_deg"][1] == 35.0


def test_merge_differences_and_ratio(peers):
    g = peers.grid()
    shape = (len(g["tws_kn"]), len(g["twa_deg"]))
    a = np.full(shape, 6.0)
    b = np.full(shape, 6.3)
    b[0, 0] = np.nan  # dvpp found no state there: not compared, not filled in
    sail = [["s"] * shape[1] for _ in range(shape[0])]
    side_a = {"s_per_point": 1.0, **peers._point_table(g, a, a, sail)}
    side_b = {"s_per_point": 0.02, **peers._point_table(g, b, b, sail)}
    out = peers.merge(side_a, side_b)
    d = out["difference_dvpp_minus_python_vpp"]
    assert d["boat_speed_kn"][0][0] is None
    assert d["boat_speed_kn"][1][1] == pytest.approx(0.3)
    assert d["boat_speed_rel_max_abs"] == pytest.approx(0.05)
    assert d["points_compared"] == shape[0] * shape[1] - 1
    assert out["speed_ratio_per_point"] == pytest.approx(50.0)
    twa = np.radians(g["twa_deg"][5])
    assert d["vmg_kn"][2][5] == pytest.approx(0.3 * np.cos(twa), abs=1e-4)


def test_on_course_angles_shifts_by_leeway(peers):
    """dvpp's TWA is from the heading: with 5 deg of leeway the speed found at grid TWA a belongs
    to the course angle a + 5; re-gridded, the speed at a grid angle is the interpolation of the
    neighbouring course angles, and angles outside the course range stay NaN."""
    g = peers.grid()
    twa = np.asarray(g["twa_deg"])
    shape = (len(g["tws_kn"]), twa.size)
    v = np.tile(0.1 * twa, (shape[0], 1))  # speed linear in the heading angle
    sail = [["s"] * shape[1] for _ in range(shape[0])]
    side = {**peers._point_table(g, v, v, sail), "leeway_deg": np.full(shape, 5.0).tolist()}
    vs, _ = peers.on_course_angles(g, side)
    assert np.isnan(vs[0, 0])  # course angles start at 35 deg
    np.testing.assert_allclose(vs[0, 1:], 0.1 * (twa[1:] - 5.0), rtol=1e-9)


def test_heel_limited_depowers_until_within_python_vpps_limit(peers):
    class St:
        def __init__(self, v, heel):
            self.v, self.heel = v, heel

        def summary(self):
            return {"boat_speed_kn": self.v, "heel_deg": self.heel}

    calls = []

    def fake_find(built, base, allow_windward, stability):
        calls.append(base)
        flat, reef = base
        return [St(9.0 * flat * reef, 60.0 * flat * reef)], None, 0  # heel falls with power

    def base_at(built, flat, reef):
        return (1.0 if flat is None else flat, 1.0 if reef is None else reef)

    # heels 60, 54, 48, 42, 36 at flat 1.0-0.6, then 30.6 at flat 0.6 reef 0.85: admissible
    eq = peers._heel_limited(None, "upwind", fake_find, base_at)
    assert eq.heel == pytest.approx(30.6) and len(calls) == 6
    with pytest.raises(RuntimeError, match="21.5 deg"):  # the kite's limit
        peers._heel_limited(None, "downwind", lambda *a, **k: ([St(5.0, 30.0)], None, 0), base_at)
