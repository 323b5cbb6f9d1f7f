"""N-D table interpolation of dvpp.core.table: multilinear exactness, the monotone cubic,
the out-of-domain policies and their counters."""

import numpy as np
import pytest

from dvpp.core import layout as L
from dvpp.core.table import interp_nd


def _pack(axes, values):
    """tab_ax (1, NAX_MAX, N_AX), grid and flat values of one table (values (..., 6))."""
    ax = np.zeros((1, L.NAX_MAX, L.N_AX))
    stride, goff = 6, 0
    offsets = np.cumsum([0] + [a.size for a in axes])
    for k in range(len(axes) - 1, -1, -1):
        ax[0, k, L.AX_N] = axes[k].size
        ax[0, k, L.AX_GOFF] = offsets[k]
        ax[0, k, L.AX_STRIDE] = stride
        stride *= axes[k].size
    del goff
    return ax, np.concatenate(axes), np.ascontiguousarray(values, float).ravel()


def _eval(axes, values, q, method=L.METHOD_LINEAR, policy=L.POL_CLAMP):
    ax, grid, vals = _pack(axes, values)
    out = np.zeros(6)
    oob = np.zeros((1, L.NAX_MAX))
    flag = interp_nd(ax, 0, grid, vals, 0, len(axes), method, policy,
                     np.asarray(q, float), out, np.zeros(4 ** L.NAX_MAX * 6),
                     np.zeros((L.NAX_MAX, 6)), oob)
    return out, flag, oob[0, :len(axes)]


def _grid_values(axes, f):
    mesh = np.meshgrid(*axes, indexing="ij")
    v = f(*mesh)
    return np.stack([v * (m + 1) for m in range(6)], axis=-1)


def test_multilinear_exact_off_grid_non_uniform():
    rng = np.random.default_rng(1)
    axes = [np.array([0.0, 0.3, 1.1, 2.0]), np.array([-1.0, 0.5, 0.7]),
            np.array([2.0, 3.0, 5.0, 9.0, 10.0]), np.array([0.0, 1.0])]

    def f(a, b, c, d):  # linear in each input separately
        return 1.0 + 2 * a - 3 * b + 0.5 * c + a * b - 0.7 * a * c * d + 0.2 * a * b * c * d

    values = _grid_values(axes, f)
    for _ in range(50):
        q = [rng.uniform(a[0], a[-1]) for a in axes]
        out, flag, _ = _eval(axes, values, q)
        assert flag == 0
        np.testing.assert_allclose(out, [f(*q) * (m + 1) for m in range(6)], rtol=1e-12,
                                   atol=1e-12)


def test_monotone_cubic_reproduces_a_cubic():
    axes = [np.array([0.0, 0.5, 1.0, 1.6, 2.0, 3.0]), np.array([1.0, 2.0, 2.5, 4.0])]

    def f(a, b):  # increasing in a and in b (the limiter stays inactive)
        return 1.0 + 2 * a + 0.5 * a ** 2 + 0.1 * a ** 3 + (b + 0.2 * b ** 3) * 0.3

    values = _grid_values(axes, f)
    rng = np.random.default_rng(2)
    for _ in range(40):
        q = [rng.uniform(a[0], a[-1]) for a in axes]
        out, _, _ = _eval(axes, values, q, method=L.METHOD_CUBIC)
        np.testing.assert_allclose(out[0], f(*q), rtol=1e-12)


def test_monotone_cubic_never_overshoots_monotone_data():
    x = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    y = np.array([0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 5.0])  # steps: a plain cubic rings here
    values = np.repeat(y[:, None], 6, axis=1)
    q = np.linspace(0.0, 6.0, 601)
    got = np.array([_eval([x], values, [qi], method=L.METHOD_CUBIC)[0][0] for qi in q])
    assert np.all(np.diff(got) >= -1e-14)
    for i in range(len(x) - 1):
        inside = (q >= x[i]) & (q <= x[i + 1])
        assert got[inside].min() >= min(y[i], y[i + 1]) - 1e-14
        assert got[inside].max() <= max(y[i], y[i + 1]) + 1e-14


@pytest.mark.parametrize("method", [L.METHOD_LINEAR, L.METHOD_CUBIC])
def test_policies_and_counters(method):
    axes = [np.array([0.0, 1.0, 2.0, 3.0]), np.array([0.0, 2.0])]

    def f(a, b):
        return 3.0 * a + b

    values = _grid_values(axes, f)
    inside, flag, oob = _eval(axes, values, [1.5, 1.0], method)
    assert flag == 0 and not oob.any()
    clamp, flag, oob = _eval(axes, values, [4.0, 1.0], method, L.POL_CLAMP)
    assert flag == 1 and list(oob) == [1, 0]
    assert clamp[0] == pytest.approx(f(3.0, 1.0))
    ext, flag, oob = _eval(axes, values, [4.0, -1.0], method, L.POL_EXTRAPOLATE)
    assert flag == 1 and list(oob) == [1, 1]
    assert ext[0] == pytest.approx(f(4.0, -1.0))  # linear data: extrapolation is exact
    err, flag, oob = _eval(axes, values, [1.0, 3.0], method, L.POL_ERROR)
    assert flag == 1 and list(oob) == [0, 1] and np.all(np.isnan(err))
    nan, flag, oob = _eval(axes, values, [np.nan, 1.0], method, L.POL_CLAMP)
    assert flag == 1 and oob[0] == 1 and np.all(np.isfinite(nan))


def test_single_node_axis_is_constant():
    axes = [np.array([0.0, 1.0]), np.array([5.0])]
    values = _grid_values(axes, lambda a, b: 2.0 * a + b)
    out, flag, _ = _eval(axes, values, [0.25, 5.0])
    assert flag == 0 and out[0] == pytest.approx(5.5)
