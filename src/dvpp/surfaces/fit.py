"""Fitting scattered CFD, tank or AVL runs onto a regular table (``dvpp surfaces fit``).

Two methods, from scipy and numpy, chosen per case (``method='auto'``):

* ``poly``: a least-squares polynomial response surface of total degree d in the inputs
  scaled to [-1, 1] (numpy.linalg.lstsq). The classic response surface of towing-tank and CFD
  series (the DSYHS regressions are polynomials): few terms, smooth, and it tolerates the
  noise of a few tens of runs; it needs at least as many points as terms, and refuses
  otherwise. ``auto`` takes it below AUTO_RBF_POINTS points, at the highest degree (<= 3)
  whose terms the points outnumber 3 to 1.
* ``rbf``: scipy.interpolate.RBFInterpolator, thin-plate spline with a linear polynomial tail
  and a smoothing parameter, in the scaled inputs. For hundreds to thousands of runs with
  local features a global polynomial cannot follow; the smoothing (default: chosen by k-fold
  cross-validation among SMOOTHING_CANDIDATES) trades fidelity for noise.

The fit report (:func:`fit_report`): per output R^2, RMS and maximum error on the data,
the k-fold (leave-one-out below K_FOLDS points) cross-validation RMS error, the fraction of
the table's nodes inside the data's convex hull (outside it the table is an extrapolation),
and a residual plot (PNG). The hull fraction is measured on at most HULL_SAMPLE nodes (a
seeded random sample of a larger grid).
"""

import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

AUTO_RBF_POINTS = 200
K_FOLDS = 10
SMOOTHING_CANDIDATES = (0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0)
MAX_DEGREE = 3
HULL_SAMPLE = 5000  # table nodes tested against the data's convex hull, at most


class FitError(ValueError):
    """A fit that cannot be made (one line: too few points, a constant input...)."""


def _monomials(n_inputs, degree):
    """Exponent tuples of every monomial of total degree <= ``degree``."""
    return [e for d in range(degree + 1)
            for e in itertools.product(range(d + 1), repeat=n_inputs) if sum(e) == d]


def n_terms(n_inputs, degree):
    """Number of terms of a full polynomial of total degree ``degree``: C(n + d, d)."""
    return math.comb(n_inputs + degree, degree)


@dataclass
class Scaling:
    """Affine map of each input onto [-1, 1] over the data's range."""

    lo: np.ndarray
    hi: np.ndarray

    @classmethod
    def of(cls, x, names):
        lo, hi = x.min(axis=0), x.max(axis=0)
        flat = [n for n, a, b in zip(names, lo, hi) if not b > a]
        if flat:
            raise FitError(f"input '{flat[0]}' is constant in the data: it cannot be fitted "
                           f"(drop it from --inputs)")
        return cls(lo, hi)

    def __call__(self, x):
        return 2.0 * (np.asarray(x, float) - self.lo) / (self.hi - self.lo) - 1.0


@dataclass
class Fitted:
    """One output's fitted surface: ``predict(x)`` at inputs x (n, d) [SI]."""

    method: str
    scaling: Scaling
    degree: int = 0
    coef: np.ndarray = None
    smoothing: float = 0.0
    rbf: object = None

    def predict(self, x):
        z = self.scaling(np.atleast_2d(x))
        if self.method == "poly":
            return _design(z, self.degree) @ self.coef
        return self.rbf(z)


def _design(z, degree):
    terms = _monomials(z.shape[1], degree)
    return np.column_stack([np.prod(z ** np.asarray(e), axis=1) for e in terms])


def _fit_poly(x, y, scaling, degree):
    a = _design(scaling(x), degree)
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    return Fitted("poly", scaling, degree=degree, coef=coef)


def _fit_rbf(x, y, scaling, smoothing):
    from scipy.interpolate import RBFInterpolator

    rbf = RBFInterpolator(scaling(x), y, kernel="thin_plate_spline", smoothing=smoothing,
                          degree=1)
    return Fitted("rbf", scaling, smoothing=smoothing, rbf=rbf)


def _folds(n, k, seed=0):
    """Index arrays of ``k`` folds of ``n`` points (leave-one-out when n <= k)."""
    idx = np.random.default_rng(seed).permutation(n)
    k = min(k, n)
    return [idx[i::k] for i in range(k)]


def cross_validation(x, y, make, k=K_FOLDS):
    """Out-of-fold predictions of ``make(x_train, y_train) -> Fitted`` over k folds."""
    pred = np.full(y.shape, np.nan)
    for test in _folds(len(y), k):
        train = np.setdiff1d(np.arange(len(y)), test)
        pred[test] = make(x[train], y[train]).predict(x[test])
    return pred


def fit_output(x, y, names, method="auto", degree=None, smoothing=None, output="output"):
    """The Fitted surface of one output ``y`` (n,) over inputs ``x`` (n, d) named ``names``.

    Raises FitError (one line naming the output) when there are fewer points than terms.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n, d = x.shape
    scaling = Scaling.of(x, names)
    if method == "auto":
        method = "poly" if n < AUTO_RBF_POINTS else "rbf"
        if method == "poly" and degree is None:
            fits = [g for g in range(1, MAX_DEGREE + 1) if n >= 3 * n_terms(d, g)]
            degree = fits[-1] if fits else 1
    if method == "poly":
        degree = 2 if degree is None else int(degree)
        terms = n_terms(d, degree)
        if n < terms:
            raise FitError(f"output '{output}': {n} points for the {terms} terms of a degree-"
                           f"{degree} polynomial in {d} inputs: too few points (give more runs "
                           f"or a lower --degree)")
        return _fit_poly(x, y, scaling, degree)
    if method != "rbf":
        raise FitError(f"method '{method}' is not auto, poly or rbf")
    if n < d + 2:
        raise FitError(f"output '{output}': {n} points, the RBF's linear tail in {d} inputs "
                       f"needs at least {d + 2}")
    if smoothing is None:
        best = None
        for s in SMOOTHING_CANDIDATES:
            cv = cross_validation(x, y, lambda a, b, s=s: _fit_rbf(a, b, scaling, s))
            err = float(np.sqrt(np.mean((cv - y) ** 2)))
            if best is None or err < best[0] * (1.0 - 1e-9):
                best = (err, s)
        smoothing = best[1]
    return _fit_rbf(x, y, scaling, float(smoothing))


def _remake(fitted):
    """A function refitting with ``fitted``'s method and settings (for cross-validation)."""
    if fitted.method == "poly":
        return lambda a, b: _fit_poly(a, b, fitted.scaling, fitted.degree)
    return lambda a, b: _fit_rbf(a, b, fitted.scaling, fitted.smoothing)


def statistics(y, pred, cv_pred):
    """R^2, RMS and maximum error on the data, RMS of the cross-validation errors."""
    res = pred - y
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    return {"r2": 1.0 - float(np.sum(res ** 2)) / ss_tot if ss_tot > 0.0 else 1.0,
            "rms": float(np.sqrt(np.mean(res ** 2))),
            "max_abs_error": float(np.max(np.abs(res))),
            "cv_rms": float(np.sqrt(np.mean((cv_pred - y) ** 2))),
            "n_points": int(y.size)}


def hull_fraction(x, nodes):
    """Fraction of the grid ``nodes`` (m, d) inside the convex hull of the data ``x`` (n, d)
    (a 1-D hull is the data's range)."""
    if x.shape[1] == 1:
        return float(np.mean((nodes[:, 0] >= x[:, 0].min()) & (nodes[:, 0] <= x[:, 0].max())))
    from scipy.spatial import ConvexHull, QhullError

    try:
        hull = ConvexHull(x)
    except QhullError:
        return 0.0  # the data is flat in some direction: no node is inside its hull
    a, b = hull.equations[:, :-1], hull.equations[:, -1]
    tol = 1e-9 * max(1.0, float(np.abs(x).max()))
    inside = np.concatenate([np.all(chunk @ a.T + b <= tol, axis=1)
                             for chunk in np.array_split(nodes, max(1, len(nodes) // 1000))])
    return float(np.mean(inside))


@dataclass
class FitResult:
    """The fitted outputs, their statistics and the table's grid."""

    inputs: list
    outputs: list
    surfaces: dict
    stats: dict
    grid: list
    inside_hull: float
    cv_pred: dict = field(default_factory=dict)


def fit_points(x, ys, inputs, method="auto", degree=None, smoothing=None, grid=None,
               n_nodes=11):
    """Fit every output of ``ys`` ({name: (n,) values, NaN where not measured}) over ``x``
    (n, d) [SI]; the table's grid is ``grid`` ([nodes] per input) or ``n_nodes`` uniform
    nodes over each input's range."""
    x = np.asarray(x, float)
    surfaces, stats, cvs = {}, {}, {}
    for name, y in ys.items():
        y = np.asarray(y, float)
        ok = np.isfinite(y) & np.all(np.isfinite(x), axis=1)
        f = fit_output(x[ok], y[ok], inputs, method, degree, smoothing, name)
        cv = cross_validation(x[ok], y[ok], _remake(f))
        surfaces[name] = f
        stats[name] = statistics(y[ok], f.predict(x[ok]), cv)
        stats[name].update(method=f.method, degree=f.degree, smoothing=f.smoothing)
        cvs[name] = cv
    if grid is None:
        grid = [np.linspace(x[:, k].min(), x[:, k].max(), n_nodes) for k in range(x.shape[1])]
    mesh = np.stack(np.meshgrid(*grid, indexing="ij"), axis=-1).reshape(-1, len(grid))
    if mesh.shape[0] > HULL_SAMPLE:  # a seeded sample of the nodes is enough for a fraction
        mesh = mesh[np.random.default_rng(0).choice(mesh.shape[0], HULL_SAMPLE, replace=False)]
    return FitResult(list(inputs), list(ys), surfaces, stats, [np.asarray(g) for g in grid],
                     hull_fraction(x, mesh), cvs)


def table_values(result, output_names):
    """(n_1, ..., n_d, 6) values of the fitted outputs on the grid (0 for the others, which
    the table lists as not provided)."""
    mesh = np.stack(np.meshgrid(*result.grid, indexing="ij"), axis=-1)
    flat = mesh.reshape(-1, len(result.grid))
    values = np.zeros(mesh.shape[:-1] + (6,))
    for m, name in enumerate(output_names):
        if name in result.surfaces:
            values[..., m] = result.surfaces[name].predict(flat).reshape(mesh.shape[:-1])
    return values


def write_report(result, x, ys, path_json, path_png, extra=None):
    """The fit report (JSON) and its residual plot (PNG, one panel per output: residual and
    cross-validation error against the fitted value)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    report = {"inputs": result.inputs, "outputs": result.stats,
              "table_nodes_inside_data_convex_hull": result.inside_hull,
              "domain": {n: [float(g[0]), float(g[-1])] for n, g in zip(result.inputs,
                                                                         result.grid)},
              **(extra or {})}
    Path(path_json).write_text(json.dumps(report, indent=2))
    n = len(result.outputs)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.6), squeeze=False)
    for ax, name in zip(axes[0], result.outputs):
        y = np.asarray(ys[name], float)
        ok = np.isfinite(y)
        pred = result.surfaces[name].predict(np.asarray(x, float)[ok])
        ax.scatter(pred, pred - y[ok], s=10, label="fit - data")
        ax.scatter(pred, result.cv_pred[name] - y[ok], s=10, marker="x",
                   label=f"{K_FOLDS}-fold CV - data")
        ax.axhline(0.0, color="k", lw=0.8)
        s = result.stats[name]
        ax.set_title(f"{name}: R2 {s['r2']:.4f}, CV RMS {s['cv_rms']:.3g}")
        ax.set_xlabel(f"fitted {name} [SI]")
        ax.set_ylabel("residual [SI]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path_png, dpi=110)
    plt.close(fig)
    return report


def read_scattered(path, kind, inputs, outputs):
    """(attributes, x (n, d) [SI], {output: (n,) [SI]}) of a CSV of scattered runs: optional
    ``# key: value`` lines, a header ``name [unit],...`` and one row per run (an empty cell or
    'nan': not measured). Raises dvpp.config.table_file.TableFileError (one line)."""
    from dvpp.config.table_file import (COEFFICIENT_OUTPUTS, INPUTS, OUTPUT_UNITS,
                                        TableFileError, _si_factor, read_annotated_csv)

    where, attrs, header, data = read_annotated_csv(path, blank_is_nan=True)
    cols = {n: (i, unit) for i, (n, unit) in enumerate(header)}
    x = np.zeros((data.shape[0], len(inputs)))
    for k, name in enumerate(inputs):
        if name not in INPUTS[kind]:
            raise TableFileError(f"{where}: input '{name}' is not an input of a {kind} "
                                 f"({', '.join(INPUTS[kind])})")
        if name not in cols:
            raise TableFileError(f"{where}: no column '{name}' (columns: "
                                 f"{', '.join(h[0] for h in header)})")
        i, unit = cols[name]
        x[:, k] = data[:, i] * _si_factor(unit, INPUTS[kind][name], f"{where}: '{name}'")
    ys = {}
    for name in outputs:
        if name not in cols:
            raise TableFileError(f"{where}: no column '{name}'")
        i, unit = cols[name]
        si = "1" if name in COEFFICIENT_OUTPUTS else OUTPUT_UNITS.get(name)
        if si is None:
            raise TableFileError(f"{where}: output '{name}' is not one of fx fy fz mx my mz "
                                 f"or cfx ... cmz")
        ys[name] = data[:, i] * _si_factor(unit, si, f"{where}: '{name}'")
    return attrs, x, ys


def fit_table(data, kind, inputs, outputs, out, method="auto", degree=None, smoothing=None,
              nodes=11, frame=None, reference_point=None, symmetric=None, source=None):
    """``dvpp surfaces fit``: fit the runs of the CSV ``data`` and write the table ``out``
    (netCDF) with its report ``out``.fit.json and residual plot ``out``.fit.png beside it;
    return the report. ``frame`` and ``reference_point`` (a 'x m, y m, z m' string) default
    to the CSV's ``# frame:`` and ``# reference_point:`` lines."""
    import dvpp
    from dvpp.config.table_file import (COEFFICIENT_OUTPUTS, FORCE_OUTPUTS, INPUTS,
                                        OUTPUT_UNITS, TableFileError, _build, write_table)

    attrs, x, ys = read_scattered(data, kind, inputs, outputs)
    frame = frame or attrs.get("frame")
    point = reference_point or attrs.get("reference_point")
    where = Path(data).name
    if not frame:
        raise TableFileError(f"{where}: no output frame (--frame body|flow or '# frame:')")
    if not point:
        raise TableFileError(f"{where}: no reference point (--reference-point or "
                             f"'# reference_point:')")
    coefficients = any(o in COEFFICIENT_OUTPUTS for o in outputs)
    names = COEFFICIENT_OUTPUTS if coefficients else FORCE_OUTPUTS
    result = fit_points(x, ys, inputs, method, degree, smoothing, n_nodes=nodes)
    values = table_values(result, names)
    table_attrs = {"element_kind": kind, "frame": frame, "reference_point": point,
                   "load_type": "coefficients" if coefficients else "forces",
                   "not_provided": " ".join(n for n in names if n not in outputs)}
    for key in ("reference_area", "reference_length", "reference_volume"):
        if key in attrs:
            table_attrs[key] = attrs[key]
    if symmetric is not None:
        table_attrs["symmetric"] = "yes" if symmetric else "no"
    elif "symmetric" in attrs:
        table_attrs["symmetric"] = attrs["symmetric"]
    # validated as any table file is (the axes in SI units, the attributes' units, ...)
    axes = [(n, INPUTS[kind][n].replace("1", ""), g) for n, g in zip(inputs, result.grid)]
    outs = {n: ("1" if coefficients else OUTPUT_UNITS[n], values[..., m])
            for m, n in enumerate(names) if n in outputs}
    table = _build(out, kind, table_attrs, axes, outs)
    out = Path(out)
    provenance = {"source": source or f"dvpp surfaces fit of {Path(data).resolve()}",
                  "dvpp_version": dvpp.__version__,
                  "fit": "; ".join(f"{n}: {s['method']}"
                                   + (f" degree {s['degree']}" if s["method"] == "poly"
                                      else f" smoothing {s['smoothing']:g}")
                                   for n, s in result.stats.items())}
    write_table(table, out, provenance)
    report = write_report(result, x, ys, out.with_suffix(".fit.json"),
                          out.with_suffix(".fit.png"),
                          extra={"data": str(Path(data).resolve()), "table": str(out),
                                 "units": "SI (inputs as the table's axes, outputs N, N m "
                                          "or 1)"})
    return report
