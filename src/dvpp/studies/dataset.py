"""Study results as an xarray Dataset over the sweep dimensions (DIR/study.nc) and a CSV.

A ``product`` sweep gives one dimension per parameter, whose coordinate holds the levels as
written in the study file (numbers, unit strings or scale factors), with the SI value of the
validated config beside it (``<parameter>_si``, units attribute). A ``zip`` sweep (or none)
gives a single ``case`` dimension with the parameters as coordinates. Every scalar output of
the cases (dvpp.studies.responses, the static indices) is a variable, NaN where a case failed,
is missing, or has no value (a convergence time of a case that did not converge: its
``*_converged`` flag is 0); flags are 1/0, texts are strings, and the eigenvalues at the trim
are ``eigenvalue_real`` / ``eigenvalue_imag`` over a ``mode`` dimension. ``case_id``,
``status`` ('done', 'failed' or 'missing') and ``error`` say what happened to each case.
"""

import re

import numpy as np
import xarray as xr

import dvpp

_SUFFIX_UNITS = [("_m_s", "m/s"), ("_1_s", "1/s"), ("_rad", "rad"), ("_s", "s"), ("_m", "m")]
_TRIM_UNITS = {"trim_boat_speed": "m/s", "trim_leeway": "rad", "trim_heel": "rad",
               "trim_trim": "rad", "trim_ride_height": "m", "trim_flat": "1"}


def _index_units():
    try:
        from dvpp.studies.indices import INDEX_UNITS  # issue 7 part 1, optional here
    except ImportError:
        return {}
    return dict(INDEX_UNITS)


def units_of(key, extra=None):
    """The SI unit of an output key (from its name; '1' for counts, ratios and flags)."""
    if extra and key in extra:
        return extra[key]
    if key in _TRIM_UNITS:
        return _TRIM_UNITS[key]
    for suffix, unit in _SUFFIX_UNITS:
        if key.endswith(suffix):
            return unit
    return "1"


def si_units_of_level(level):
    """SI unit of a raw level ('25 deg in' -> rad, '2 m' -> m; numbers and factors -> '1')."""
    if not isinstance(level, str):
        return "1"
    from dvpp.config import units as u

    text = re.sub(r"\s+(in|out|up|down)\s*$", "", level.strip())
    for kind in (u.LENGTH, u.ANGLE, u.SPEED, u.MASS, u.TIME, u.AREA, u.INERTIA, u.FORCE,
                 u.MOMENT):
        try:
            u.parse_quantity(text, kind)
            return kind.si
        except u.UnitError:
            continue
    return "1"


def _coord_values(levels):
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in levels):
        return np.asarray(levels, dtype=float)
    return np.asarray([str(v) for v in levels], dtype=object)


def _first_finite(a):
    """First finite value of each row of a 2-D array (NaN for a row without any)."""
    out = np.full(a.shape[0], np.nan)
    for i, r in enumerate(a):
        fin = r[np.isfinite(r)]
        if fin.size:
            out[i] = fin[0]
    return out


def _classify(rows):
    """Output keys by kind: numbers, flags, texts."""
    numbers, flags, texts = set(), set(), set()
    for r in rows:
        for k, v in (r.get("outputs") or {}).items():
            if isinstance(v, bool):
                flags.add(k)
            elif isinstance(v, (int, float)):
                numbers.add(k)
            elif isinstance(v, str):
                texts.add(k)
            elif v is None and k not in texts and k not in flags:
                numbers.add(k)  # a null number (None): refined below if another row has a type
    numbers -= flags | texts
    return sorted(numbers), sorted(flags), sorted(texts)


def study_dataset(study, rows):
    """The Dataset of a study (dvpp.studies.spec.Study) from its store rows."""
    params = study.spec.sweep.parameters
    by_id = {r["case_id"]: r for r in rows}
    product = study.spec.sweep.mode == "product" and params
    if product:
        dims = [p.label for p in params]
        shape = tuple(len(p.levels()) for p in params)
    else:
        dims, shape = ["case"], (len(study.cases),)
    pos = {c.case_id: (c.index if product else (n,)) for n, c in enumerate(study.cases)}
    numbers, flags, texts = _classify(rows)
    extra_units = _index_units()
    data = {}
    n_modes = max((len((r.get("outputs") or {}).get("eigenvalues") or []) for r in rows),
                  default=0)

    def filled(kind):
        return np.full(shape, np.nan) if kind == "num" else np.full(shape, "", dtype=object)

    arrays = {k: filled("num") for k in numbers + flags}
    arrays.update({k: filled("txt") for k in texts})
    status, case_id, error = filled("txt"), filled("txt"), filled("txt")
    eig_re = np.full(shape + (n_modes,), np.nan)
    eig_im = np.full(shape + (n_modes,), np.nan)
    si = {p.label: filled("num") for p in params}
    for c in study.cases:
        i = pos[c.case_id]
        case_id[i] = c.case_id
        r = by_id.get(c.case_id)
        status[i] = r["status"] if r else "missing"
        if r is None:
            continue
        error[i] = r.get("error") or ""
        for label, v in (r.get("inputs_si") or {}).items():
            if label in si and v is not None:
                si[label][i] = v
        out = r.get("outputs") or {}
        for k in numbers + flags:
            v = out.get(k)
            if v is not None and not isinstance(v, str):
                arrays[k][i] = float(v)
        for k in texts:
            v = out.get(k)
            arrays[k][i] = "" if v is None else str(v)
        for m, lam in enumerate(out.get("eigenvalues") or []):
            eig_re[i + (m,)], eig_im[i + (m,)] = lam
    for k in numbers:
        data[k] = (dims, arrays[k], {"units": units_of(k, extra_units)})
    for k in flags:
        data[k] = (dims, arrays[k], {"units": "1", "flag_values": "1 true, 0 false, NaN no value"})
    for k in texts:
        data[k] = (dims, arrays[k].astype(str))
    data["case_id"] = (dims, case_id.astype(str))
    data["status"] = (dims, status.astype(str), {"flag_meanings": "done failed missing"})
    data["error"] = (dims, error.astype(str))
    if n_modes:
        data["eigenvalue_real"] = (dims + ["mode"], eig_re, {"units": "1/s"})
        data["eigenvalue_imag"] = (dims + ["mode"], eig_im, {"units": "1/s"})
    coords = {}
    for p in params:
        levels = p.levels()
        unit = si_units_of_level(levels[0]) if p.scale is None else "1"
        paths = ", ".join(p.paths)
        if product:
            coords[p.label] = (p.label, _coord_values(levels),
                               {"long_name": f"{'scale of ' if p.scale else ''}{paths}",
                                "units": "1" if p.scale or unit == "1" else "as written"})
            si_1d = _first_finite(np.moveaxis(si[p.label], dims.index(p.label), 0).reshape(
                len(levels), -1))
            first = dict(study.cases[0].overrides)[p.paths[0]]
            coords[f"{p.label}_si"] = (p.label, si_1d, {
                "units": si_units_of_level(first) if p.scale else unit, "long_name": paths})
        else:
            coords[p.label] = ("case", _coord_values([c.inputs[p.label] for c in study.cases]),
                               {"long_name": paths})
            first = dict(study.cases[0].overrides)[p.paths[0]] if study.cases else None
            coords[f"{p.label}_si"] = ("case", si[p.label], {
                "long_name": paths, "units": si_units_of_level(first) if p.scale else unit})
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update({"title": f"dvpp study {study.spec.name}", "study_file": str(study.path),
                     "boat": str(study.boat_path), "scenario": str(study.scenario_path),
                     "sweep_mode": study.spec.sweep.mode, "dvpp_version": dvpp.__version__,
                     "perturbations": ", ".join(p.name for p in study.spec.perturbation_specs()),
                     "convergence_null": "NaN convergence time with *_converged = 0: did not "
                                         "converge within the run (the thesis's infinity)"})
    return ds


def study_table(study, rows):
    """One row per case (pandas DataFrame): id, status, levels, SI values, outputs, error."""
    import pandas as pd

    by_id = {r["case_id"]: r for r in rows}
    recs = []
    for c in study.cases:
        r = by_id.get(c.case_id)
        rec = {"case_id": c.case_id, "status": r["status"] if r else "missing"}
        for label, level in c.inputs.items():
            rec[label] = level
            rec[f"{label}_si"] = (r.get("inputs_si") or {}).get(label) if r else None
        for k, v in ((r or {}).get("outputs") or {}).items():
            if not isinstance(v, (list, dict)):
                rec[k] = v
        rec["error"] = (r or {}).get("error")
        recs.append(rec)
    return pd.DataFrame(recs)


def write_study_outputs(study, rows, out_dir):
    """Write DIR/study.nc and DIR/study.csv; return their paths."""
    from pathlib import Path

    out = Path(out_dir)
    ds = study_dataset(study, rows)
    nc = out / "study.nc"
    tmp = out / "study.nc.tmp"
    ds.to_netcdf(tmp)
    tmp.replace(nc)
    csv = out / "study.csv"
    study_table(study, rows).to_csv(csv, index=False, float_format="%.8g")
    return [nc, csv]
