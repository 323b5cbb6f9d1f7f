"""The fitting of ``dvpp surfaces fit`` (dvpp.surfaces.fit) on real tank data: the Delft
Systematic Yacht Hull Series residuary resistance (Gerritsma, Onnink & Versluis 1981; UCI
"Yacht Hydrodynamics", tests/data/dsyhs/ with its SOURCE.md), against the published
regression's accuracy on the same points (Keuning & Sonnenberg 1998, dvpp.preprocess.dsyhs,
as tests/validation/test_dsyhs_worked_example.py evaluates it).

The surface: 1000 Rr/(rho g Vc) over LCB, Cp, L/Vc^(1/3), B/T, L/B and Fn (21 hulls x 14 Fn,
hull #5 dropped as a copy of #4), fitted by the RBF of dvpp.surfaces.fit on log(Rr) (the
residuary resistance spans three decades over the Fn range; a fit of Rr itself spends its
accuracy on the high speeds). The cross-validation that matters for a designer bringing a new
hull is **leave one hull out**: each hull predicted by the surface fitted to the 20 others
(random folds mix a hull's 14 runs between training and test and flatter the fit).

Measured (2026-12-22): mean |relative error| 22.7 % at Fn 0.25-0.30 and 17.7 % at Fn
0.325-0.45 leave-one-hull-out; the K&S 1998 regression on the same 294 points (the assumptions
of test_dsyhs_worked_example._tank_errors): 28.4 % and 11.9 %. The surface fitted to 20 hulls
predicts the 21st about as well as the published regression fitted to the whole series (better
at the lower speeds, worse at the higher). Limits: the regression's stated accuracy band
(shared reference 04/05 SOURCE.md: 10-20 % at Fn >= 0.325; the 40 % that
test_dsyhs_worked_example allows at 0.25-0.30), and no more than twice the regression's mean
error measured here in either band.
"""

import csv
import importlib.util
from pathlib import Path

import numpy as np

from dvpp.surfaces.fit import fit_output, fit_points

DATA = Path(__file__).resolve().parents[1] / "data" / "dsyhs"
NAMES = ["lcb", "cp", "l_vc13", "b_t", "l_b", "fn"]
BANDS = ((0.25, 0.30), (0.325, 0.45))


def _data():
    with open(DATA / "yacht_hydrodynamics.csv") as f:
        rows = [[float(v) for v in r.values()] for r in csv.DictReader(f)]
    rows = rows[:4 * 14] + rows[5 * 14:]  # drop hull #5 (a copy of hull #4's Rr column)
    a = np.array(rows)
    return a[:, :6], a[:, 6], np.repeat(np.arange(a.shape[0] // 14), 14)


def _band_means(fn, rel):
    return [float(np.mean(np.abs(rel[(fn >= lo - 1e-9) & (fn <= hi + 1e-9)]))) for lo, hi in BANDS]


def _regression_errors():
    spec = importlib.util.spec_from_file_location(
        "dsyhs_worked", Path(__file__).with_name("test_dsyhs_worked_example.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    errs = mod._tank_errors("ks1998")
    fn = np.concatenate([[f] * len(v) for f, v in sorted(errs.items())])
    pm = np.concatenate([v for _, v in sorted(errs.items())])
    return _band_means(fn, (pm[:, 0] - pm[:, 1]) / pm[:, 1])


def test_leave_one_hull_out_error_against_the_published_regression():
    x, rr, hull = _data()
    pred = np.zeros_like(rr)
    for h in range(hull.max() + 1):
        train = hull != h
        surface = fit_output(x[train], np.log(rr[train]), NAMES, method="rbf", output="rr")
        pred[~train] = np.exp(surface.predict(x[~train]))
    fit_err = _band_means(x[:, 5], (pred - rr) / rr)
    reg_err = _regression_errors()
    assert fit_err[0] < 0.40 and fit_err[1] < 0.20, (fit_err, reg_err)
    assert fit_err[0] < 2.0 * reg_err[0] and fit_err[1] < 2.0 * reg_err[1], (fit_err, reg_err)


def test_report_of_the_delft_fit():
    """The report's random 10-fold CV on the same data is far smaller than the leave-one-hull-out
    error (the folds share hulls); the fit through the data is close (R^2 of log Rr > 0.99)."""
    x, rr, _ = _data()
    res = fit_points(x, {"log_rr": np.log(rr)}, NAMES, method="rbf")
    s = res.stats["log_rr"]
    assert s["r2"] > 0.99 and s["cv_rms"] < 0.25  # log units: 0.17 measured, ~17 % at 1 sigma
    assert res.inside_hull < 0.2  # the series covers little of the box of its parameters
