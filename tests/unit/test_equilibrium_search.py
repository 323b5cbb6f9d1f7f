"""The branch-aware equilibrium search: selection rule, classification, no model mutation."""

import math

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.equilibrium import BRANCHES, Equilibrium, find_equilibria, select
from dvpp.simulation.model import build_model


def _state(speed, branch, stable):
    eq = Equilibrium(state=np.zeros(12), controls=np.zeros(0), quantities={"boat_speed": speed},
                     residual_force=0.0, residual_moment=0.0)
    eq.branch, eq.stable = branch, stable
    return eq


STATES = [_state(20.0, "flying", False), _state(15.0, "hybrid", True),
          _state(12.0, "flying", True), _state(5.0, "displacement", True),
          _state(4.0, "hybrid", False)]


def test_default_rule_is_the_fastest_stable_state():
    assert select(STATES).quantities["boat_speed"] == 15.0
    assert select(STATES, "fastest").quantities["boat_speed"] == 15.0


@pytest.mark.parametrize("branch, speed", [("flying", 12.0), ("hybrid", 15.0),
                                           ("displacement", 5.0)])
def test_a_named_branch_gives_its_fastest_stable_state(branch, speed):
    assert select(STATES, branch).quantities["boat_speed"] == speed


def test_without_a_stable_state_the_fastest_is_returned_flagged_unstable():
    chosen = select([s for s in STATES if not s.stable])
    assert chosen.quantities["boat_speed"] == 20.0 and chosen.stable is False
    assert select([], "flying") is None


def test_unknown_branch_is_refused():
    with pytest.raises(ValueError, match="flying"):
        select(STATES, "planing")
    assert BRANCHES == ("fastest", "flying", "hybrid", "displacement")


def test_search_never_writes_into_the_model(ultime32):
    """Controls and locked rates are inputs of the right-hand side: after the search every
    array of the packed model is what build_model made."""
    sc = ScenarioConfig.model_validate({"name": "x", "wind": {"tws": "8 kn", "twa": "120 deg"}})
    built = build_model(ultime32, sc)
    before = {k: np.array(v, copy=True) for k, v in built.model._asdict().items()}
    states, _, _ = find_equilibria(built)
    assert states
    for key, value in built.model._asdict().items():
        np.testing.assert_array_equal(value, before[key], err_msg=key)


def test_every_state_is_classified_and_assessed(ultime32):
    """Each state found carries its branch, the hulls in the water (immersed volume above
    0.1 % of the displacement), the foil-borne fraction and its eigenvalues; the hull-borne
    8 kn case has the central hull in the water and is not 'flying'."""
    sc = ScenarioConfig.model_validate({"name": "x", "wind": {"tws": "8 kn", "twa": "120 deg"}})
    built = build_model(ultime32, sc)
    states, _, _ = find_equilibria(built)
    for s in states:
        assert s.branch in ("displacement", "hybrid", "flying")
        assert (s.branch == "flying") == (not s.hulls_in_water)
        assert s.eigenvalues is not None and isinstance(s.stable, bool)
        assert abs(s.quantities["heel"]) <= built.model.body[5] + 1e-12
    slowest = min(states, key=lambda s: s.quantities["boat_speed"])
    assert "central" in slowest.hulls_in_water and slowest.branch != "flying"
    assert all(math.isfinite(s.foil_borne_fraction) for s in states)


def test_a_stalled_least_squares_run_is_stopped_and_a_converging_one_is_not():
    """dvpp.equilibrium.problem._StallStop: with scipy's least_squares on Rosenbrock's residuals
    (a root at (1, 1), 20-odd trf iterations from (-1.2, 1)) the run converges as without it;
    fed a residual history, it stops (StopIteration) exactly when the best residual has not
    halved over STALL_ITERATIONS iterations, and never while it keeps halving."""
    from types import SimpleNamespace

    from scipy.optimize import least_squares

    from dvpp.equilibrium.problem import STALL_ITERATIONS, _StallStop

    def rosenbrock(u):
        return np.array([10.0 * (u[1] - u[0] ** 2), 1.0 - u[0]])

    sol = least_squares(rosenbrock, [-1.2, 1.0], xtol=1e-14, ftol=1e-14, gtol=1e-14,
                        callback=_StallStop())
    assert sol.status > 0 and np.allclose(sol.x, [1.0, 1.0], atol=1e-10)

    def feed(history):
        stop = _StallStop()
        for i, err in enumerate(history):
            try:
                stop(SimpleNamespace(fun=np.array([err, -0.5 * err])))
            except StopIteration:
                return i
        return None

    assert feed([0.3] * 100) == STALL_ITERATIONS  # a flat residual: stopped
    assert feed([0.3 * 0.96 ** i for i in range(100)]) is not None  # 0.96^15 = 0.54: too slow
    assert feed([0.3 * 0.9 ** i for i in range(100)]) is None  # halves within 7 steps
    # a plateau shorter than STALL_ITERATIONS, then convergence: not stopped
    assert feed([0.3] * (STALL_ITERATIONS - 1) + [0.3 * 0.5 ** i for i in range(30)]) is None
