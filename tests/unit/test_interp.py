"""Unit tests for dvpp.core.interp (1-D and trilinear table interpolation)."""

import math

import numba
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dvpp.core.interp import interp1, interp1_flag, trilinear

RTOL = 1e-12  # pure rounding: the interpolants are exact on the test functions


# --------------------------------------------------------------------------- 1-D
@pytest.fixture
def grid1():
    x = np.array([-2.0, -1.5, 0.0, 0.1, 1.0, 3.5])
    return x


def test_interp1_exact_on_linear(grid1):
    y = 3.0 * grid1 - 0.7
    for x in np.linspace(grid1[0], grid1[-1], 101):
        assert interp1(grid1, y, x) == pytest.approx(3.0 * x - 0.7, rel=RTOL, abs=RTOL)
        v, flag = interp1_flag(grid1, y, x)
        assert flag == 0
        assert v == pytest.approx(3.0 * x - 0.7, rel=RTOL, abs=RTOL)


def test_interp1_nodes_and_piecewise(grid1):
    y = np.array([1.0, -1.0, 4.0, 0.0, 2.0, 2.5])
    for xi, yi in zip(grid1, y):
        assert interp1(grid1, y, xi) == yi
    # midpoint of each interval is the mean of its end values
    for i in range(grid1.size - 1):
        xm = 0.5 * (grid1[i] + grid1[i + 1])
        assert interp1(grid1, y, xm) == pytest.approx(0.5 * (y[i] + y[i + 1]), rel=RTOL)


def test_interp1_clamping_and_flag(grid1):
    y = grid1**2
    v, f = interp1_flag(grid1, y, -10.0)
    assert (v, f) == (y[0], 1)
    v, f = interp1_flag(grid1, y, 10.0)
    assert (v, f) == (y[-1], 1)
    v, f = interp1_flag(grid1, y, grid1[0])
    assert (v, f) == (y[0], 0)
    v, f = interp1_flag(grid1, y, grid1[-1])
    assert (v, f) == (y[-1], 0)
    assert interp1(grid1, y, -1e300) == y[0]
    v, f = interp1_flag(grid1, y, math.nan)
    assert math.isnan(v) and f == 1


def test_interp1_single_point():
    x = np.array([1.0])
    y = np.array([5.0])
    assert interp1_flag(x, y, 1.0) == (5.0, 0)
    assert interp1_flag(x, y, 0.0) == (5.0, 1)


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(-100, 100, allow_nan=False), min_size=2, max_size=30, unique=True),
    st.floats(-200, 200, allow_nan=False),
    st.integers(0, 2**31 - 1),
)
def test_interp1_matches_numpy(xs, xq, seed):
    x = np.sort(np.array(xs))
    if np.any(np.diff(x) <= 1e-9):
        return
    y = np.random.default_rng(seed).normal(size=x.size)
    ref = np.interp(xq, x, y)  # np.interp also clamps to the end values
    v, f = interp1_flag(x, y, xq)
    assert v == pytest.approx(ref, rel=1e-9, abs=1e-9)
    assert f == (1 if (xq < x[0] or xq > x[-1]) else 0)


# ----------------------------------------------------------------------- trilinear
def _multilinear(q0, q1, q2, c):
    """Most general function linear in each coordinate separately."""
    return (
        c[0] + c[1] * q0 + c[2] * q1 + c[3] * q2
        + c[4] * q0 * q1 + c[5] * q0 * q2 + c[6] * q1 * q2 + c[7] * q0 * q1 * q2
    )


def _make_table(lo, step, shape, coefs):
    n_out = len(coefs)
    tab = np.empty(tuple(shape) + (n_out,))
    g = [lo[d] + step[d] * np.arange(shape[d]) for d in range(3)]
    Q0, Q1, Q2 = np.meshgrid(*g, indexing="ij")
    for m, c in enumerate(coefs):
        tab[..., m] = _multilinear(Q0, Q1, Q2, c)
    return tab


@pytest.fixture
def table3():
    rng = np.random.default_rng(1)
    lo = np.array([-1.0, 0.2, -3.0])
    step = np.array([0.25, 0.1, 1.5])
    shape = (5, 7, 4)
    coefs = [rng.normal(size=8) for _ in range(3)]
    return _make_table(lo, step, shape, coefs), lo, step, shape, coefs


def test_trilinear_exact_on_multilinear(table3):
    tab, lo, step, shape, coefs = table3
    hi = lo + step * (np.array(shape) - 1)
    rng = np.random.default_rng(2)
    out = np.empty(tab.shape[3])
    for _ in range(500):
        q = lo + rng.random(3) * (hi - lo)
        flag = trilinear(tab, lo, step, q[0], q[1], q[2], out)
        assert flag == 0
        for m, c in enumerate(coefs):
            assert out[m] == pytest.approx(_multilinear(*q, c), rel=1e-11, abs=1e-11)


def test_trilinear_nodes_and_upper_faces(table3):
    tab, lo, step, shape, coefs = table3
    out = np.empty(tab.shape[3])
    for i in (0, 2, shape[0] - 1):
        for j in (0, shape[1] - 1):
            for k in (1, shape[2] - 1):
                q = lo + step * np.array([i, j, k])
                assert trilinear(tab, lo, step, q[0], q[1], q[2], out) == 0
                np.testing.assert_allclose(out, tab[i, j, k], rtol=1e-12, atol=1e-12)


def test_trilinear_clamping_and_flag(table3):
    tab, lo, step, shape, coefs = table3
    hi = lo + step * (np.array(shape) - 1)
    out = np.empty(tab.shape[3])
    ref = np.empty(tab.shape[3])
    inside = 0.5 * (lo + hi)
    for d in range(3):
        for off, edge in ((-0.37, lo[d]), (+5.0, hi[d])):
            q = inside.copy()
            q[d] = (lo[d] if off < 0 else hi[d]) + off
            flag = trilinear(tab, lo, step, q[0], q[1], q[2], out)
            assert flag == 1
            qc = inside.copy()
            qc[d] = edge
            assert trilinear(tab, lo, step, qc[0], qc[1], qc[2], ref) == 0
            np.testing.assert_allclose(out, ref, rtol=1e-12, atol=1e-12)
    # all three out of range: corner value
    q = lo - 1.0
    assert trilinear(tab, lo, step, q[0], q[1], q[2], out) == 1
    np.testing.assert_allclose(out, tab[0, 0, 0], rtol=1e-12)
    q = hi + 1.0
    assert trilinear(tab, lo, step, q[0], q[1], q[2], out) == 1
    np.testing.assert_allclose(out, tab[-1, -1, -1], rtol=1e-12)


def test_trilinear_nan_query(table3):
    tab, lo, step, shape, coefs = table3
    out = np.zeros(tab.shape[3])
    assert trilinear(tab, lo, step, 0.0, math.nan, 0.0, out) == 1
    assert np.all(np.isnan(out))


def test_trilinear_singleton_axis():
    lo = np.array([0.0, 0.0, 0.0])
    step = np.array([1.0, 1.0, 1.0])
    c = np.array([1.0, 2.0, 0.0, -1.0, 0.5, 0.0, 0.0, 0.0])  # no q1 dependence
    tab = _make_table(lo, step, (3, 1, 2), [c])
    out = np.empty(1)
    assert trilinear(tab, lo, step, 1.3, 0.0, 0.4, out) == 0
    assert out[0] == pytest.approx(_multilinear(1.3, 0.0, 0.4, c), rel=1e-12)
    assert trilinear(tab, lo, step, 1.3, 2.0, 0.4, out) == 1  # q1 clamped
    assert out[0] == pytest.approx(_multilinear(1.3, 0.0, 0.4, c), rel=1e-12)


def test_trilinear_callable_from_jitted_code(table3):
    tab, lo, step, shape, coefs = table3

    @numba.njit
    def many(tab, lo, step, out, n):
        acc = 0.0
        flags = 0
        for i in range(n):
            flags += trilinear(tab, lo, step, -1.0 + 1e-3 * i, 0.5, -2.0, out)
            acc += out[0]
        return acc, flags

    out = np.empty(tab.shape[3])
    acc, flags = many(tab, lo, step, out, 1000)
    assert flags == 0
    ref = sum(_multilinear(-1.0 + 1e-3 * i, 0.5, -2.0, coefs[0]) for i in range(1000))
    assert acc == pytest.approx(ref, rel=1e-10)
