"""Polar file formats: writers and readers for the routing programmes and for data exchange.

``write(ds, path, format)`` and ``read(path, format)`` on the polar Dataset of
:mod:`dvpp.polar.dataset`. Formats (docs/polars.md, "Formats", gives each one's source):

* ``opencpn``: OpenCPN weather-routing plugin polar (weather_routing_pi ``Polar::Open``): a header
  ``TWA\\TWS,<tws>...`` then one row per TWA ``<twa>,<speed>...`` [kn, deg], comma-separated.
  OpenCPN splits on runs of ``;, \\t``, so a blank field would shift the row: an invalid point is
  written as boat speed 0 (the router's "cannot sail this heading"), and read back as invalid.
* ``qtvlm``: qtVlm ``.pol``: the same table, tab-separated, header ``TWA\\TWS``; invalid = 0.
* ``expedition``: Expedition polar text: a ``!`` comment line, then one tab-separated row per
  TWS: ``<tws> <twa1> <bsp1> <twa2> <bsp2> ...``. Each row lists its own angles, so an invalid
  point is simply left out.
* ``csv``: generic long CSV, one row per (TWS, TWA) with every grid variable and the TWS's best
  VMG; an invalid point has empty numeric fields, ``valid`` 0 and its ``reason``.
* ``json``: ``{"tws_kn": [...], "twa_deg": [...], <var>: [[...] per TWS], "best_vmg_upwind":
  {"twa_deg": [...], "vmg_kn": [...]}, "best_vmg_downwind": {...}, "attrs": {...}}``; NaN as
  ``null``, ``stable_fixed_controls`` as true / false / null.
* ``netcdf``: the Dataset itself (xarray, netCDF4): NaN floats, empty strings, ``valid`` stored as
  int8 0/1 and decoded to bool.

The three routing formats carry the boat speed only: read back, their other variables are NaN /
empty, ``valid`` is where the speed is positive and ``reason`` of the others ``not in file``.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import xarray as xr

from .dataset import (BEST_VARS, EXTRA_STR_VARS, FLOAT_VARS, GRID_VARS, STR_VARS, check_polar,
                      extra_names, is_float_extra, polar_dataset)

__all__ = ["FORMATS", "write", "read"]

FORMATS = ("opencpn", "qtvlm", "expedition", "csv", "json", "netcdf")
_NOT_IN_FILE = "not in file"


def _fmt(x):
    return f"{float(x):.6g}"


def _table_speeds(ds):
    """TWA x TWS boat-speed table with invalid points at 0 [kn]."""
    v = np.where(ds["valid"].values, ds["boat_speed_kn"].values, 0.0)
    return np.nan_to_num(v, nan=0.0).T


def _write_table(ds, path, delim):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, delimiter=delim, lineterminator="\n")
        w.writerow(["TWA\\TWS"] + [_fmt(t) for t in ds["tws_kn"].values])
        for twa, row in zip(ds["twa_deg"].values, _table_speeds(ds)):
            w.writerow([_fmt(twa)] + [_fmt(v) for v in row])


def _read_table(path):
    """Read a TWA x TWS table (comma, semicolon, tab or space separated; header ``TWA\\TWS``,
    ``TWA/TWS`` or ``TWA``, optional description lines before it)."""
    lines = Path(path).read_text(encoding="utf-8-sig").splitlines()
    split = lambda s: [t for t in s.replace(";", " ").replace(",", " ").replace("\t", " ").split() if t]
    for k, line in enumerate(lines):
        tok = split(line)
        if tok and tok[0].replace("°", "").lower() in ("twa\\tws", "twa/tws", "twa"):
            break
    else:
        raise ValueError(f"{path}: no 'TWA\\TWS' header line")
    tok = split(lines[k])
    if len(tok) > 1 and tok[1] == "\\" and len(tok) > 2 and tok[2].lower() == "tws":
        tok = ["TWA\\TWS"] + tok[3:]  # hrosailing writes "TWA \ TWS"
    tws = np.array([float(t) for t in tok[1:]])
    twa, rows = [], []
    for line in lines[k + 1:]:
        tok = split(line)
        if not tok:
            continue
        vals = [float(t.replace("°", "")) for t in tok]
        if len(vals) != tws.size + 1:
            raise ValueError(f"{path}: row '{line}' has {len(vals) - 1} speeds for {tws.size} TWS")
        twa.append(vals[0])
        rows.append(vals[1:])
    bsp = np.array(rows).T
    return _speeds_only(tws, np.array(twa), bsp)


def _speeds_only(tws, twa, bsp):
    valid = np.isfinite(bsp) & (bsp > 0.0)
    reason = np.where(valid, "", _NOT_IN_FILE)
    return polar_dataset(tws, twa, np.where(valid, bsp, np.nan), valid, reason=reason)


def _write_expedition(ds, path):
    with open(path, "w", newline="") as f:
        f.write("!Expedition polar - dvpp: TWS [kn] then TWA [deg] / boat speed [kn] pairs; "
                "angles with no valid state are left out\n")
        bsp, valid, twa = ds["boat_speed_kn"].values, ds["valid"].values, ds["twa_deg"].values
        for i, tws in enumerate(ds["tws_kn"].values):
            pairs = [f"{_fmt(a)}\t{_fmt(v)}" for a, v, ok in zip(twa, bsp[i], valid[i]) if ok]
            f.write("\t".join([_fmt(tws)] + pairs) + "\n")


def _read_expedition(path):
    tws, rows = [], []
    for line in Path(path).read_text(encoding="utf-8-sig").splitlines():
        s = line.strip()
        if not s or s.startswith("!"):
            continue
        vals = [float(t) for t in s.replace(",", " ").split()]
        if len(vals) % 2 != 1:
            raise ValueError(f"{path}: row '{line}' is not TWS followed by TWA/speed pairs")
        tws.append(vals[0])
        rows.append(dict(zip(vals[1::2], vals[2::2])))
    twa = np.array(sorted({a for r in rows for a in r}))
    bsp = np.array([[r.get(a, np.nan) for a in twa] for r in rows])
    return _speeds_only(np.array(tws), twa, bsp)


_CSV_COLS = ("tws_kn", "twa_deg") + GRID_VARS + BEST_VARS


def _extras(ds):
    return extra_names(ds.variables)


def _write_csv(ds, path):
    extras = _extras(ds)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(_CSV_COLS + extras)
        for i, tws in enumerate(ds["tws_kn"].values):
            best = ["" if math.isnan(ds[k].values[i]) else _fmt(ds[k].values[i]) for k in BEST_VARS]
            for j, twa in enumerate(ds["twa_deg"].values):
                row = [_fmt(tws), _fmt(twa)]
                for k in GRID_VARS:
                    v = ds[k].values[i, j]
                    if k in FLOAT_VARS:
                        row.append("" if math.isnan(v) else repr(float(v)))
                    elif k in ("valid", "stable_fixed_controls"):
                        row.append(str(int(v)))
                    else:
                        row.append(str(v))
                more = []
                for k in extras:
                    v = ds[k].values[i, j]
                    more.append(("" if math.isnan(v) else repr(float(v))) if is_float_extra(k)
                                else str(v))
                w.writerow(row + best + more)


def _read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or set(_CSV_COLS) - set(rows[0]):
        raise ValueError(f"{path}: not a dvpp polar CSV (columns {', '.join(_CSV_COLS)})")
    tws = np.array(sorted({float(r["tws_kn"]) for r in rows}))
    twa = np.array(sorted({float(r["twa_deg"]) for r in rows}))
    shape = (tws.size, twa.size)
    arr = {k: np.full(shape, np.nan) for k in FLOAT_VARS}
    arr.update({k: np.full(shape, "", dtype=object) for k in STR_VARS})
    extras = extra_names(rows[0])
    ext = {k: (np.full(shape, np.nan) if is_float_extra(k) else np.full(shape, "", dtype=object))
           for k in extras}
    valid = np.zeros(shape, dtype=bool)
    stable = np.full(shape, -1, dtype=np.int8)
    for r in rows:
        i = int(np.searchsorted(tws, float(r["tws_kn"])))
        j = int(np.searchsorted(twa, float(r["twa_deg"])))
        for k in FLOAT_VARS:
            arr[k][i, j] = float(r[k]) if r[k] != "" else np.nan
        for k in STR_VARS:
            arr[k][i, j] = r[k]
        valid[i, j] = r["valid"] == "1"
        stable[i, j] = int(r["stable_fixed_controls"])
        for k in extras:
            ext[k][i, j] = (float(r[k]) if r[k] != "" else np.nan) if is_float_extra(k) else r[k]
    return polar_dataset(tws, twa, arr["boat_speed_kn"], valid, heel_deg=arr["heel_deg"],
                         leeway_deg=arr["leeway_deg"], ride_height_m=arr["ride_height_m"],
                         branch=arr["branch"], sail_set=arr["sail_set"], reason=arr["reason"],
                         active_limits=arr["active_limits"], stable_fixed_controls=stable,
                         extra=ext)


def _jsonable(a):
    if a.dtype.kind == "f":
        return [[None if math.isnan(x) else float(x) for x in row] for row in a]
    if a.dtype.kind == "b":
        return [[bool(x) for x in row] for row in a]
    return [[str(x) for x in row] for row in a]


def _write_json(ds, path):
    out = {"tws_kn": ds["tws_kn"].values.tolist(), "twa_deg": ds["twa_deg"].values.tolist()}
    for k in GRID_VARS + _extras(ds):
        if k == "stable_fixed_controls":
            out[k] = [[None if x < 0 else bool(x) for x in row] for row in ds[k].values]
        else:
            out[k] = _jsonable(ds[k].values)
    for side in ("upwind", "downwind"):
        out[f"best_vmg_{side}"] = {
            q: [None if math.isnan(x) else float(x) for x in ds[f"best_vmg_{side}_{q}"].values]
            for q in ("twa_deg", "vmg_kn")}
    out["attrs"] = {k: (v if isinstance(v, (str, int, float, bool)) else str(v))
                    for k, v in ds.attrs.items()}
    Path(path).write_text(json.dumps(out, indent=1, allow_nan=False))


def _read_json(path):
    d = json.loads(Path(path).read_text())
    missing = [k for k in ("tws_kn", "twa_deg") + GRID_VARS if k not in d]
    if missing:
        raise ValueError(f"{path}: not a dvpp polar JSON (missing {', '.join(missing)})")
    f = {k: np.array([[np.nan if x is None else x for x in row] for row in d[k]], dtype=np.float64)
         for k in FLOAT_VARS}
    stable = np.array([[-1 if x is None else int(x) for x in row] for row in d["stable_fixed_controls"]])
    return polar_dataset(d["tws_kn"], d["twa_deg"], f["boat_speed_kn"], np.array(d["valid"], dtype=bool),
                         heel_deg=f["heel_deg"], leeway_deg=f["leeway_deg"],
                         ride_height_m=f["ride_height_m"], branch=d["branch"], sail_set=d["sail_set"],
                         reason=d["reason"], active_limits=d["active_limits"],
                         stable_fixed_controls=stable, attrs=d.get("attrs"),
                         extra={k: (np.array([[np.nan if x is None else x for x in row]
                                              for row in d[k]], dtype=np.float64)
                                    if is_float_extra(k) else d[k])
                                for k in extra_names(d)})


def _write_netcdf(ds, path):
    out = ds.copy()
    for k in STR_VARS + tuple(k for k in EXTRA_STR_VARS if k in ds.variables):
        out[k] = out[k].astype(object)
    out["valid"] = out["valid"].astype(np.int8)
    out["valid"].attrs["flag_values"] = "0: no valid state, 1: valid"
    out.to_netcdf(path, engine="netcdf4")


def _read_netcdf(path):
    with xr.open_dataset(path, engine="netcdf4") as src:
        ds = src.load()
    ds["valid"] = ds["valid"].astype(bool)
    for k in STR_VARS + tuple(k for k in EXTRA_STR_VARS if k in ds.variables):
        ds[k] = ds[k].fillna("").astype(str)
    ds["stable_fixed_controls"] = ds["stable_fixed_controls"].astype(np.int8)
    return ds


_WRITERS = {
    "opencpn": lambda ds, p: _write_table(ds, p, ","),
    "qtvlm": lambda ds, p: _write_table(ds, p, "\t"),
    "expedition": _write_expedition,
    "csv": _write_csv,
    "json": _write_json,
    "netcdf": _write_netcdf,
}
_READERS = {
    "opencpn": _read_table,
    "qtvlm": _read_table,
    "expedition": _read_expedition,
    "csv": _read_csv,
    "json": _read_json,
    "netcdf": _read_netcdf,
}


def _check_format(fmt):
    if fmt not in FORMATS:
        raise ValueError(f"unknown polar format {fmt!r}: allowed {', '.join(FORMATS)}")


def write(ds, path, format):
    """Write the polar Dataset ``ds`` to ``path`` in ``format`` (one of FORMATS)."""
    _check_format(format)
    check_polar(ds)
    _WRITERS[format](ds, Path(path))


def read(path, format):
    """Read a polar file into the polar Dataset (routing formats: boat speed only)."""
    _check_format(format)
    return _READERS[format](Path(path))
