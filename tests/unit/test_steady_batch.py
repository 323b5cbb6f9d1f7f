"""The steady residual in batches and the crew trim's compiled strip limits (dvpp.core.entry
OP_STEADY, dvpp.core.strip_limits).

The crew trim's finite-difference Jacobian evaluates its columns as one batch of rows; a batch
must be the rows evaluated one at a time, bit for bit (the loads carry no state from one
evaluation to the next), or the optimiser's path would depend on how its evaluations are
grouped. The compiled limits are checked against the geometry they summarise: the depth of
each tip and elevator strip under the calm surface written out from the strip geometry and
the state, and the smallest cavitation margin of each appendage from the per-strip margins
(whose formulas tests/validation/test_cavitation_inception.py checks against closed forms).
These are regression and consistency checks of the batching, not validations of the physics.
"""

import math

import numpy as np
import pytest

from dvpp.core import layout as L
from dvpp.core.strip_limits import AL_CAVITATION, AL_PART_DEPTH_CHORDS, AL_PART_DEPTH_MAX
from dvpp.equilibrium.cavitation import DRY_MARGIN, strip_margins
from dvpp.equilibrium.problem import SteadyProblem
from dvpp.equilibrium.search import _with_z0, standard_starts
from dvpp.equilibrium.trim import CrewTrim, _ForwardJacobian
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model


@pytest.fixture(scope="module")
def crew(ultime32):
    data = {"name": "batch", "wind": {"tws": "20 kn", "twa": "110 deg"},
            "equilibrium": {"adjust": "crew"}}
    return CrewTrim(build_model(ultime32, scenario_from_dict(data)))


def _rows(crew, n=6, seed=3):
    """Unknown rows around the search's flying start (some foils and elevators wet, some
    strips near inception at 24 m/s)."""
    p = crew.problem
    built = crew.built
    start = dict(standard_starts(built, SteadyProblem(built), None))["flying_high"]
    start = _with_z0(built, p, start)
    p.fixed = {k: start[k] for k in ("boat_speed", "leeway", "z0", "heel", "trim")}
    u0 = np.concatenate([[start[k] for k in p.names], [0.3] * len(crew.settings)])
    u0[p.names.index("boat_speed")] = 24.0
    rng = np.random.default_rng(seed)
    return u0 + rng.normal(scale=0.02, size=(n, u0.size)) * np.abs(crew.scale) / crew.scale[0]


def test_a_batch_is_its_rows_one_at_a_time_bit_for_bit(crew):
    rows = _rows(crew)
    wet = tuple(name for name, _ in crew.elevators)
    r, margins, limits, ride = crew.evaluate_rows(rows, wet)
    for k in range(rows.shape[0]):
        r1, m1, lim1, ride1 = crew.evaluate_rows(rows[k:k + 1], wet)
        assert np.array_equal(r[k], r1[0])
        assert np.array_equal(margins[k], m1[0])
        assert np.array_equal(limits[k], lim1[0], equal_nan=True)
        assert ride[k] == ride1[0]


def test_the_compiled_limits_are_the_strips_depths_and_margins(crew):
    p, model = crew.problem, crew.built.model
    checked_tip = checked_cavitation = False
    for u in _rows(crew):
        _, _, limits, _ = crew.evaluate_rows(u[None, :], ())
        x, geo = p._x, p.scr.strip_geo
        e = np.array([-math.sin(x[L.THETA]), math.cos(x[L.THETA]) * math.sin(x[L.PHI]),
                      math.cos(x[L.THETA]) * math.cos(x[L.PHI])])  # the earth's z in Rb
        depth = -(x[L.Z0] + geo[:, L.G_RX:L.G_RZ + 1] @ e)
        chord = model.strip[:, L.S_CHORD]
        for _, a in crew.tips + crew.elevators:
            rows = np.arange(crew.part0[a], crew.strip0[a] + crew.n_strip[a])
            assert limits[0, a, AL_PART_DEPTH_CHORDS] == pytest.approx(
                np.min(depth[rows] / chord[rows]), rel=1e-12, abs=1e-12)
            assert limits[0, a, AL_PART_DEPTH_MAX] == pytest.approx(np.max(depth[rows]),
                                                                    rel=1e-12, abs=1e-12)
            checked_tip = True
        per_strip = strip_margins(crew.built, x, p.scr)
        for _, a in crew.deployed:
            m = per_strip[crew.strip0[a]:crew.strip0[a] + crew.n_strip[a]]
            finite = m[np.isfinite(m)]
            expected = min(float(np.min(finite)), DRY_MARGIN) if finite.size else DRY_MARGIN
            assert limits[0, a, AL_CAVITATION] == expected
            checked_cavitation |= finite.size > 0 and expected < DRY_MARGIN
    assert checked_tip and checked_cavitation  # the states exercise both


def test_the_batched_forward_jacobian_is_the_column_by_column_one():
    a = np.array([[1.0, -2.0, 0.5], [0.0, 3.0, 1.0]])
    b = np.array([[0.2, 0.0, -1.0]])

    def fun(z):
        return a @ z + np.sin(z[0]), b @ z * z[1]

    def rows(zs):
        return (np.array([fun(z)[0] for z in zs]), np.array([fun(z)[1] for z in zs]))

    z = np.array([0.3, -1.2, 2.0])
    jac = _ForwardJacobian(fun, rows)
    h = 1e-6 * np.maximum(1.0, np.abs(z))  # trim.FD_STEP, scaled as the class scales it
    for k, get in enumerate((jac.first, jac.second)):
        expected = np.column_stack([(fun(z + h[j] * np.eye(3)[j])[k] - fun(z)[k]) / h[j]
                                    for j in range(3)])
        assert np.array_equal(get(z), expected)
