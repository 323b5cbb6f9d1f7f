"""The build cache (dvpp.preprocess.cache): a rebuild with the same geometry reuses the hull
tables and lifting-line matrices and gives a bit-identical model; a changed appendage
recomputes that appendage's matrices only."""

from pathlib import Path

import numpy as np

from dvpp.preprocess import cache
from dvpp.run import load_case
from dvpp.simulation.model import build_model

REPO = Path(__file__).resolve().parents[2]


def _models_equal(a, b):
    for name in a._fields:
        x, y = getattr(a, name), getattr(b, name)
        if not np.array_equal(x, y):
            return name
    return None


def test_cached_build_is_identical_and_rebuilds_only_what_changed():
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml",
                               REPO / "scenarios" / "heave_dirac.yaml")
    cache.clear()
    first = build_model(boat, scenario)
    n_hull, n_app = len(boat.hulls), len(boat.appendages)
    # the two floats have the same offsets and table grid: one table serves both
    assert cache.STATS["hull_table"] == {"hits": 1, "misses": 2} and n_hull == 3
    assert cache.STATS["lifting_line"]["hits"] == 0
    ll_misses = cache.STATS["lifting_line"]["misses"]
    assert 1 <= ll_misses <= n_app
    second = build_model(boat, scenario)
    assert _models_equal(first.model, second.model) is None
    assert cache.STATS["hull_table"]["hits"] == 1 + n_hull
    assert cache.STATS["lifting_line"]["hits"] == ll_misses
    # a longer central elevator: only rudder_central's matrices are recomputed
    rudder = boat.appendage("rudder_central")
    elevator = rudder.elevator.model_copy(update={"span": rudder.elevator.span * 1.2})
    apps = [a.model_copy(update={"elevator": elevator}) if a.name == "rudder_central" else a
            for a in boat.appendages]
    changed = boat.model_copy(update={"appendages": apps})
    cache.clear()
    build_model(boat, scenario)
    build_model(changed, scenario)
    assert cache.STATS["lifting_line"]["misses"] == ll_misses + 1
    assert cache.STATS["hull_table"] == {"hits": 1 + n_hull, "misses": 2}
    fresh = build_model(changed, scenario)
    cache.clear()
    uncached = build_model(changed, scenario)
    assert _models_equal(fresh.model, uncached.model) is None
