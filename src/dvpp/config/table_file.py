"""Response-surface tables of element loads: the file formats, read and written (SI inside).

A table gives the six loads of one element (a hull, an appendage or a sail) on a rectilinear
grid of named input axes (docs/surfaces.md). Two formats:

* **netCDF** (``.nc``, written by dvpp: ``dvpp surfaces fit``, :func:`write_table`): one
  dimension and coordinate per axis (attribute ``units``), one variable per output over all
  axes (``fx fy fz mx my mz`` [N, N m] or ``cfx cfy cfz cmx cmy cmz`` [1]), and global
  attributes ``element_kind``, ``frame`` (``body`` or ``flow``), ``reference_point``
  (``"x m, y m, z m"``, the boat file's design frame), ``load_type`` (``forces`` or
  ``coefficients``, then ``reference_area`` and ``reference_length`` with units), optionally
  ``symmetric`` (``"yes"``: given for one side, mirrored), ``reference_volume`` (hull),
  ``not_provided`` (outputs absent from the data, taken as 0, listed on purpose) and the
  provenance (``source``, ``dvpp_version``, ...).
* **CSV on a regular grid**: ``# key: value`` lines with the same attributes, then a header
  ``name [unit],...`` (axes first, then outputs) and one row per grid node, every combination
  of the axes' values exactly once, in any order.

Every problem is a :class:`TableFileError` whose message is one line naming the file and what
is wrong (a missing axis, a non-monotonic axis, a NaN, a wrong unit, no output frame, ...).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import units as u

#: Input quantities of each element kind: name -> SI unit (docs/surfaces.md defines each).
INPUTS = {
    "hull": {"speed": "m/s", "leeway": "rad", "heel": "rad", "trim": "rad", "height": "m",
             "sinkage": "m"},
    "appendage": {"speed": "m/s", "aoa": "rad", "sideslip": "rad", "immersion": "m",
                  "heel": "rad", "rake": "rad", "rudder_angle": "rad", "extension": "1",
                  "flap": "rad"},
    "sail": {"awa": "rad", "aws": "m/s", "heel": "rad", "flat": "1", "reef": "1"},
}
#: Inputs that are the element's control settings (read from the control vector).
CONTROL_INPUTS = ("rake", "rudder_angle", "extension", "flap", "flat", "reef")
#: Inputs whose sign flips in the port/starboard mirror of a symmetric table.
ODD_INPUTS = ("leeway", "heel", "awa", "sideslip")
FORCE_OUTPUTS = ("fx", "fy", "fz", "mx", "my", "mz")
COEFFICIENT_OUTPUTS = ("cfx", "cfy", "cfz", "cmx", "cmy", "cmz")
OUTPUT_UNITS = {"fx": "N", "fy": "N", "fz": "N", "mx": "N*m", "my": "N*m", "mz": "N*m"}
FRAMES = ("body", "flow")
KINDS = tuple(INPUTS)
MAX_AXES = 6  # dvpp.core.layout.NAX_MAX
#: An appendage's ``heel`` (phi: the roll of Rb relative to the calm surface) beyond it has
#: the boat on its side: no table node there [rad].
MAX_HEEL = 0.5 * math.pi


class TableFileError(ValueError):
    """A bad table file: one line, '<file>: <what is wrong>'."""


@dataclass
class ResponseTable:
    """A validated table in SI: ``axes`` [(name, nodes)], ``values`` (n_1, ..., n_d, 6) in
    the order of FORCE_OUTPUTS (or COEFFICIENT_OUTPUTS), and its attributes."""

    element_kind: str
    axes: list
    values: np.ndarray
    frame: str
    reference_point: tuple
    load_type: str = "forces"
    reference_area: float = 0.0
    reference_length: float = 0.0
    symmetric: bool = False
    reference_volume: float = 0.0
    not_provided: tuple = ()
    attrs: dict = field(default_factory=dict)
    path: str = ""

    @property
    def axis_names(self):
        return [a[0] for a in self.axes]

    @property
    def outputs(self):
        return COEFFICIENT_OUTPUTS if self.load_type == "coefficients" else FORCE_OUTPUTS

    def domain(self):
        """{axis: (lo, hi)} in SI."""
        return {n: (float(v[0]), float(v[-1])) for n, v in self.axes}


def _si_factor(unit, si, where):
    """Factor from ``unit`` to the SI unit ``si`` ('1' for a plain number)."""
    unit = (unit or "").strip()
    if si == "1":
        if unit not in ("", "1", "-"):
            raise TableFileError(f"{where}: unit '{unit}', expected a plain number (1)")
        return 1.0
    if not unit:
        raise TableFileError(f"{where}: no unit, expected one of {si}'s dimension")
    try:
        q = u.ureg.Quantity(1.0, unit.replace(" ", "*"))
        return float(q.to(si).magnitude)
    except Exception:
        raise TableFileError(f"{where}: unit '{unit}' is not {si} or convertible to it") from None


def _parse_point(text, where):
    parts = [p for p in str(text).split(",") if p.strip()]
    if len(parts) != 3:
        raise TableFileError(f"{where}: reference_point must be 'x m, y m, z m'")
    try:
        return tuple(u.parse_quantity(p.strip(), u.LENGTH) for p in parts)
    except u.UnitError as exc:
        raise TableFileError(f"{where}: reference_point: {exc}") from None


def _parse_scalar(text, kind, where, name):
    try:
        return u.parse_quantity(str(text).strip(), kind)
    except u.UnitError as exc:
        raise TableFileError(f"{where}: {name}: {exc}") from None


def _build(path, kind, attrs, axes, outputs):
    """Validate and assemble: ``axes`` [(name, unit, nodes)], ``outputs`` {name: (unit,
    array over the axes)}."""
    where = Path(path).name
    file_kind = str(attrs.get("element_kind", kind)).strip()
    if kind is not None and file_kind != kind:
        raise TableFileError(f"{where}: a table of a {file_kind}, used for a {kind}")
    kind = file_kind
    if kind not in INPUTS:
        raise TableFileError(f"{where}: element_kind '{kind}' is not one of {', '.join(KINDS)}")
    frame = attrs.get("frame")
    if frame is None or str(frame).strip() == "":
        raise TableFileError(f"{where}: no output frame given (attribute 'frame': "
                             f"{' or '.join(FRAMES)})")
    frame = str(frame).strip()
    if frame not in FRAMES:
        raise TableFileError(f"{where}: frame '{frame}' is not one of {', '.join(FRAMES)}")
    if "reference_point" not in attrs:
        raise TableFileError(f"{where}: no reference_point of the loads given")
    point = _parse_point(attrs["reference_point"], where)
    load_type = str(attrs.get("load_type", "forces")).strip()
    if load_type not in ("forces", "coefficients"):
        raise TableFileError(f"{where}: load_type '{load_type}' is not forces or coefficients")
    if not axes:
        raise TableFileError(f"{where}: no input axis")
    if len(axes) > MAX_AXES:
        raise TableFileError(f"{where}: {len(axes)} axes, at most {MAX_AXES}")
    known = INPUTS[kind]
    out_axes = []
    for name, unit, nodes in axes:
        if name not in known:
            raise TableFileError(f"{where}: axis '{name}' is not an input of a {kind} "
                                 f"({', '.join(known)})")
        nodes = np.asarray(nodes, dtype=float) * _si_factor(unit, known[name],
                                                             f"{where}: axis '{name}'")
        if not np.all(np.isfinite(nodes)):
            raise TableFileError(f"{where}: axis '{name}' has a NaN or infinite node")
        if nodes.size > 1 and not np.all(np.diff(nodes) > 0.0):
            raise TableFileError(f"{where}: axis '{name}' is not strictly increasing")
        if kind == "appendage" and name == "heel" and np.any(np.abs(nodes) > MAX_HEEL):
            raise TableFileError(f"{where}: axis 'heel' has a node beyond +-90 deg (the "
                                 f"appendage's roll relative to the calm surface)")
        out_axes.append((name, nodes))
    if len({a[0] for a in out_axes}) != len(out_axes):
        raise TableFileError(f"{where}: an axis is given twice")
    names = COEFFICIENT_OUTPUTS if load_type == "coefficients" else FORCE_OUTPUTS
    stray = [o for o in outputs if o not in names]
    if stray:
        raise TableFileError(f"{where}: output '{stray[0]}' is not one of {', '.join(names)} "
                             f"(load_type {load_type})")
    np_listed = tuple(s.strip() for s in str(attrs.get("not_provided", "")).replace(
        ",", " ").split() if s.strip())
    shape = tuple(a[1].size for a in out_axes)
    values = np.zeros(shape + (6,))
    for m, name in enumerate(names):
        if name not in outputs:
            if name not in np_listed:
                raise TableFileError(f"{where}: output '{name}' missing (list it in "
                                     f"'not_provided' to take it as 0)")
            continue
        unit, arr = outputs[name]
        arr = np.asarray(arr, dtype=float)
        if arr.shape != shape:
            raise TableFileError(f"{where}: output '{name}' has shape {arr.shape}, the axes "
                                 f"{shape}")
        if not np.all(np.isfinite(arr)):
            raise TableFileError(f"{where}: output '{name}' has a NaN or infinite value")
        si = "1" if load_type == "coefficients" else OUTPUT_UNITS[name]
        values[..., m] = arr * _si_factor(unit, si, f"{where}: output '{name}'")
    sref = lref = 0.0
    if load_type == "coefficients":
        if "reference_area" not in attrs or "reference_length" not in attrs:
            raise TableFileError(f"{where}: coefficients need reference_area and "
                                 f"reference_length")
        sref = _parse_scalar(attrs["reference_area"], u.AREA, where, "reference_area")
        lref = _parse_scalar(attrs["reference_length"], u.LENGTH, where, "reference_length")
        if sref <= 0.0 or lref <= 0.0:
            raise TableFileError(f"{where}: reference_area and reference_length must be > 0")
    vref = 0.0
    if "reference_volume" in attrs and str(attrs["reference_volume"]).strip():
        vref = u.ureg.Quantity(str(attrs["reference_volume"]).strip()).to("m**3").magnitude
    symmetric = str(attrs.get("symmetric", "no")).strip().lower() in ("yes", "true", "1")
    if symmetric and kind == "appendage":
        raise TableFileError(f"{where}: an appendage table cannot be symmetric (a foil is not "
                             f"its own mirror image)")
    rest = {k: v for k, v in attrs.items() if k not in (
        "element_kind", "frame", "reference_point", "load_type", "reference_area",
        "reference_length", "reference_volume", "symmetric", "not_provided")}
    return ResponseTable(kind, out_axes, values, frame, point, load_type, sref, lref,
                         symmetric, float(vref), np_listed, rest, str(path))


def _split_header(col):
    """'speed [kn]' -> ('speed', 'kn'); 'aoa' -> ('aoa', '')."""
    col = col.strip()
    if "[" in col and col.endswith("]"):
        name, _, unit = col[:-1].partition("[")
        return name.strip(), unit.strip()
    return col, ""


def read_annotated_csv(path, blank_is_nan=False):
    """(file name, ``# key: value`` attributes, header [(name, unit)], data (n, columns)) of
    a CSV with optional ``# key: value`` lines, a ``name [unit],...`` header and rows of
    numbers; an empty cell is NaN when ``blank_is_nan`` (scattered runs: not measured).
    Raises TableFileError (one line) for an unreadable file, a row that is not numbers or of
    the wrong length, or no header or rows."""
    where = Path(path).name
    attrs, rows, header = {}, [], None
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as exc:
        raise TableFileError(f"{where}: cannot be read ({exc.strerror})") from None
    for line in lines:
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            key, sep, value = s[1:].partition(":")
            if sep:
                attrs[key.strip()] = value.strip()
            continue
        if header is None:
            header = [_split_header(c) for c in s.split(",")]
            continue
        try:
            rows.append([math.nan if blank_is_nan and not v.strip() else float(v)
                         for v in s.split(",")])
        except ValueError:
            raise TableFileError(f"{where}: a row is not numbers: '{s[:40]}'") from None
    if header is None or not rows:
        raise TableFileError(f"{where}: no header or no data rows")
    if any(len(r) != len(header) for r in rows):
        n = next(len(r) for r in rows if len(r) != len(header))
        raise TableFileError(f"{where}: {n} values a row, {len(header)} columns")
    return where, attrs, header, np.array(rows, dtype=float)


def read_csv_table(path, kind=None):
    """A table from a CSV on a regular grid (module doc)."""
    where, attrs, header, data = read_annotated_csv(path)
    outs = FORCE_OUTPUTS + COEFFICIENT_OUTPUTS  # every other column is an axis
    axes_cols = [i for i, (n, _) in enumerate(header) if n not in outs]
    out_cols = [i for i, (n, _) in enumerate(header) if n in outs]
    if not np.all(np.isfinite(data[:, axes_cols])):
        raise TableFileError(f"{where}: an axis value is NaN")
    axes = []
    index = []
    for i in axes_cols:
        nodes, inv = np.unique(data[:, i], return_inverse=True)
        axes.append((header[i][0], header[i][1], nodes))
        index.append(inv)
    shape = tuple(a[2].size for a in axes)
    if int(np.prod(shape)) != data.shape[0]:
        raise TableFileError(f"{where}: {data.shape[0]} rows, not the regular grid of the "
                             f"axes' {' x '.join(map(str, shape))} values")
    flat = np.ravel_multi_index(tuple(index), shape) if axes else np.zeros(0, int)
    if np.unique(flat).size != flat.size:
        raise TableFileError(f"{where}: a grid node is given twice")
    outputs = {}
    for i in out_cols:
        arr = np.full(int(np.prod(shape)), np.nan)
        arr[flat] = data[:, i]
        outputs[header[i][0]] = (header[i][1], arr.reshape(shape))
    return _build(path, kind, attrs, axes, outputs)


def read_netcdf_table(path, kind=None):
    """A table from a netCDF file (module doc)."""
    import xarray as xr

    where = Path(path).name
    try:
        ds = xr.open_dataset(path)
    except (OSError, ValueError) as exc:
        raise TableFileError(f"{where}: cannot be read as netCDF ({exc})") from None
    with ds:
        attrs = {k: v for k, v in ds.attrs.items()}
        axes = [(str(d), str(ds[d].attrs.get("units", "")), np.asarray(ds[d].values))
                for d in ds[list(ds.data_vars)[0]].dims] if ds.data_vars else []
        outputs = {}
        for name, var in ds.data_vars.items():
            if tuple(var.dims) != tuple(a[0] for a in axes):
                var = var.transpose(*[a[0] for a in axes])
            outputs[str(name)] = (str(var.attrs.get("units", "")), np.asarray(var.values))
    return _build(path, kind, attrs, axes, outputs)


def read_table(path, kind=None):
    """A validated :class:`ResponseTable` from a ``.nc`` or ``.csv`` file."""
    path = Path(path)
    if not path.is_file():
        raise TableFileError(f"{path.name}: no such table file ({path})")
    if path.suffix.lower() == ".csv":
        return read_csv_table(path, kind)
    return read_netcdf_table(path, kind)


def _fmt_si(value, unit):
    return f"{value!r} {unit}"


def write_csv_table(table, path, attrs):
    """Write ``table`` (SI) as a CSV on its grid: ``# key: value`` lines, then one row per
    node (axes in SI units, outputs in N, N m or 1; those not provided left out)."""
    names = table.axis_names
    outs = [(m, n) for m, n in enumerate(table.outputs) if n not in table.not_provided]
    units = {n: INPUTS[table.element_kind][n] for n in names}
    head = [f"{n} [{units[n]}]" if units[n] != "1" else n for n in names]
    head += [f"{n} [{'1' if table.load_type == 'coefficients' else OUTPUT_UNITS[n]}]"
             for _, n in outs]
    lines = [f"# {k}: {v}" for k, v in attrs.items()] + [",".join(head)]
    mesh = np.meshgrid(*[v for _, v in table.axes], indexing="ij")
    flat = [g.ravel() for g in mesh]
    vals = table.values.reshape(-1, 6)
    for i in range(vals.shape[0]):
        lines.append(",".join([repr(float(f[i])) for f in flat]
                              + [repr(float(vals[i, m])) for m, _ in outs]))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text("\n".join(lines) + "\n")
    return Path(path)


def write_table(table, path, provenance=None):
    """Write ``table`` (SI) at ``path``: netCDF (axes in SI units, provenance attributes), or
    a CSV on its grid when ``path`` ends in .csv."""
    import xarray as xr

    names = table.axis_names
    coords = {n: (n, np.asarray(v), {"units": INPUTS[table.element_kind][n]})
              for n, v in table.axes}
    out_names = table.outputs
    data = {}
    for m, name in enumerate(out_names):
        if name in table.not_provided:
            continue
        unit = "1" if table.load_type == "coefficients" else OUTPUT_UNITS[name]
        data[name] = (names, np.asarray(table.values[..., m]), {"units": unit})
    attrs = {"element_kind": table.element_kind, "frame": table.frame,
             "reference_point": ", ".join(_fmt_si(c, "m") for c in table.reference_point),
             "load_type": table.load_type, "symmetric": "yes" if table.symmetric else "no"}
    if table.load_type == "coefficients":
        attrs["reference_area"] = _fmt_si(table.reference_area, "m^2")
        attrs["reference_length"] = _fmt_si(table.reference_length, "m")
    if table.reference_volume > 0.0:
        attrs["reference_volume"] = _fmt_si(table.reference_volume, "m^3")
    if table.not_provided:
        attrs["not_provided"] = " ".join(table.not_provided)
    attrs.update({k: str(v) for k, v in (table.attrs or {}).items()})
    attrs.update({k: str(v) for k, v in (provenance or {}).items()})
    if Path(path).suffix.lower() == ".csv":
        return write_csv_table(table, path, {k: v.replace("\n", " ") for k, v in attrs.items()})
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path)
    return Path(path)


def degrees(value):
    """[rad] -> [deg], for messages."""
    return math.degrees(value)
