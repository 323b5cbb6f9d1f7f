"""``dvpp surfaces fit`` (dvpp.surfaces.fit): an analytic function with noise recovered
within the noise, the report's numbers against a direct computation, the refusal of too few
points, the convex hull against the domain, and the command end to end."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from dvpp.config.table_file import read_table
from dvpp.surfaces.fit import (FitError, fit_output, fit_points, fit_table, hull_fraction,
                               n_terms)

KN = 1852.0 / 3600.0


def _truth(s, h):  # a resistance-like surface: speed [m/s], heel [rad]
    return 40.0 * s ** 2 + 150.0 * s * h ** 2 + 300.0 * h


def test_polynomial_recovers_an_analytic_function_within_the_noise():
    rng = np.random.default_rng(7)
    n, sigma = 80, 25.0
    x = np.column_stack([rng.uniform(1.0, 6.0, n), rng.uniform(0.0, 0.5, n)])
    y = _truth(x[:, 0], x[:, 1]) + rng.normal(0.0, sigma, n)
    res = fit_points(x, {"fx": y}, ["speed", "heel"], method="poly", degree=3)
    s = res.stats["fx"]
    grid = np.column_stack([g.ravel() for g in np.meshgrid(np.linspace(1, 6, 15),
                                                           np.linspace(0, 0.5, 15))])
    err = res.surfaces["fx"].predict(grid) - _truth(grid[:, 0], grid[:, 1])
    assert np.sqrt(np.mean(err ** 2)) < sigma  # the surface is closer than the noise
    assert 0.7 * sigma < s["rms"] < 1.1 * sigma  # the residuals are the noise
    assert 0.8 * sigma < s["cv_rms"] < 1.5 * sigma
    assert s["r2"] > 0.99


def test_rbf_recovers_a_smooth_surface_from_many_noisy_points():
    rng = np.random.default_rng(8)
    n, sigma = 300, 10.0
    x = np.column_stack([rng.uniform(1.0, 6.0, n), rng.uniform(0.0, 0.5, n)])
    y = _truth(x[:, 0], x[:, 1]) + rng.normal(0.0, sigma, n)
    res = fit_points(x, {"fx": y}, ["speed", "heel"])  # auto: rbf at 300 points
    assert res.stats["fx"]["method"] == "rbf"
    inner = np.column_stack([g.ravel() for g in np.meshgrid(np.linspace(1.5, 5.5, 9),
                                                            np.linspace(0.05, 0.45, 9))])
    err = res.surfaces["fx"].predict(inner) - _truth(inner[:, 0], inner[:, 1])
    assert np.sqrt(np.mean(err ** 2)) < sigma
    assert 0.8 * sigma < res.stats["fx"]["cv_rms"] < 1.5 * sigma


def test_report_numbers_against_a_direct_computation():
    """A straight line through 10 points: R^2, RMS and maximum error from numpy.polyfit, and
    the leave-one-out errors (10 points = 10 folds) from the hat matrix, e_i / (1 - h_ii)."""
    rng = np.random.default_rng(9)
    x = np.sort(rng.uniform(0.0, 10.0, 10))
    y = 3.0 + 2.0 * x + rng.normal(0.0, 0.5, 10)
    res = fit_points(x[:, None], {"fx": y}, ["speed"], method="poly", degree=1)
    s = res.stats["fx"]
    p = np.polyfit(x, y, 1)
    r = np.polyval(p, x) - y
    assert s["rms"] == pytest.approx(np.sqrt(np.mean(r ** 2)), rel=1e-10)
    assert s["max_abs_error"] == pytest.approx(np.abs(r).max(), rel=1e-10)
    assert s["r2"] == pytest.approx(1 - np.sum(r ** 2) / np.sum((y - y.mean()) ** 2), rel=1e-12)
    a = np.column_stack([np.ones_like(x), x])
    h = np.diag(a @ np.linalg.inv(a.T @ a) @ a.T)
    loo = r / (1.0 - h)
    assert s["cv_rms"] == pytest.approx(np.sqrt(np.mean(loo ** 2)), rel=1e-9)


def test_too_few_points_are_refused_with_one_line():
    rng = np.random.default_rng(1)
    x = rng.uniform(0.0, 1.0, (8, 3))
    assert n_terms(3, 2) == 10
    with pytest.raises(FitError) as err:
        fit_output(x, x.sum(axis=1), ["speed", "leeway", "heel"], "poly", 2, output="fy")
    text = str(err.value)
    assert "\n" not in text and "output 'fy': 8 points for the 10 terms" in text


def test_convex_hull_fraction_of_the_grid():
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.2, 0.2]])
    g = np.linspace(0.0, 1.0, 41)
    nodes = np.column_stack([a.ravel() for a in np.meshgrid(g, g)])
    inside = np.mean(nodes.sum(axis=1) <= 1.0 + 1e-12)
    assert hull_fraction(tri, nodes) == pytest.approx(inside, abs=1e-12)
    assert inside == pytest.approx(0.5, abs=0.03)


def _data_csv(path, n=60, seed=3):
    rng = np.random.default_rng(seed)
    s = rng.uniform(2.0, 12.0, n)  # kn
    h = rng.uniform(0.0, 25.0, n)  # deg
    fx = _truth(s * KN, np.radians(h)) + rng.normal(0.0, 5.0, n)
    fy = 500.0 * np.radians(h) * s * KN + rng.normal(0.0, 5.0, n)
    lines = ["# frame: flow", "# reference_point: 5.5 m, 0 m, 0 m",
             "speed [kn],heel [deg],fx [N],fy [kN]"]
    lines += [f"{a:.6f},{b:.6f},{c:.6f},{d / 1000:.9f}" for a, b, c, d in zip(s, h, fx, fy)]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_fit_table_writes_a_table_its_report_and_plot(tmp_path):
    data = _data_csv(tmp_path / "runs.csv")
    out = tmp_path / "hull.nc"
    report = fit_table(data, "hull", ["speed", "heel"], ["fx", "fy"], out, nodes=7)
    tab = read_table(out, "hull")
    assert tab.axis_names == ["speed", "heel"] and tab.frame == "flow"
    assert tab.not_provided == ("fz", "mx", "my", "mz")
    np.testing.assert_allclose(tab.axes[0][1][[0, -1]], [report["domain"]["speed"][0],
                                                          report["domain"]["speed"][1]])
    assert tab.axes[0][1][-1] < 12.0 * KN + 1e-9  # SI
    i, j = 3, 4
    want = _truth(tab.axes[0][1][i], tab.axes[1][1][j])
    assert tab.values[i, j, 0] == pytest.approx(want, abs=15.0)  # 3 sigma of the noise
    saved = json.loads(out.with_suffix(".fit.json").read_text())
    assert set(saved["outputs"]) == {"fx", "fy"} and saved["outputs"]["fy"]["r2"] > 0.99
    assert 0.0 < saved["table_nodes_inside_data_convex_hull"] <= 1.0
    assert out.with_suffix(".fit.png").stat().st_size > 1000


def test_cli_surfaces_fit_and_its_errors(tmp_path):
    data = _data_csv(tmp_path / "runs.csv", n=40)
    out = tmp_path / "t.nc"
    cmd = [sys.executable, "-m", "dvpp", "surfaces", "fit", str(data), "--element-kind",
           "hull", "--inputs", "speed,heel", "--outputs", "fx", "--out", str(out)]
    ok = subprocess.run(cmd, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert "fx: poly" in ok.stdout and out.exists()
    few = subprocess.run(cmd + ["--method", "poly", "--degree", "8"], capture_output=True,
                         text=True)
    assert few.returncode == 2
    lines = few.stderr.strip().splitlines()
    assert len(lines) == 1 and "too few points" in lines[0], few.stderr
    bad = subprocess.run(cmd[:-6] + ["--inputs", "speed,height", "--outputs", "fx", "--out",
                                     str(out)], capture_output=True, text=True)
    assert bad.returncode == 2 and "no column 'height'" in bad.stderr
    assert math.isfinite(read_table(out, "hull").values[0, 0, 0])
