"""Reading and checking the CSV tables referenced by a boat file.

* Hull offsets: header ``x_m,z_m,half_breadth_m`` [m], rows grouped by station
  x (x along the hull from its origin, z up from its origin).  Returned as a
  tuple of :class:`~dvpp.config.schema.Station` sorted by x; z must increase
  strictly within a station (in file order), half-breadths must be >= 0, at
  least 2 stations of at least 2 points.
* Sail coefficients: header ``awa_deg,cl,cd``; AWA in degrees, strictly
  increasing, within 0..180; cd >= 0; at least 2 rows.  Returned as
  :class:`~dvpp.config.schema.SailCoefficients` with AWA in radians.

Blank lines and lines starting with ``#`` are ignored.  Each reader returns
``(table or None, problems)``; a problem is a one-line message naming the CSV
file and, where it applies, its line number.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from dvpp import limits

from .schema import SailCoefficients, Station
from .units import LENGTH, PLAIN_LIMIT

OFFSET_COLUMNS = ("x_m", "z_m", "half_breadth_m")
SAIL_COLUMNS = ("awa_deg", "cl", "cd")
MAX_PROBLEMS = 10


def _frozen(values: list[float]) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    arr.setflags(write=False)
    return arr


def _read_rows(path: Path, columns: tuple[str, ...]) -> tuple[list[tuple[int, dict[str, float]]], list[str]]:
    """Rows as ``(line number, {column: value})``; problems as messages."""
    name = str(path)
    problem = limits.path_name_problem(path)
    if problem:
        return [], [f"{name[:80]}: {problem}"]
    try:
        if not path.is_file():
            return [], [f"file not found: {name}"]
        size = path.stat().st_size
        if size > limits.MAX_CSV_BYTES:
            return [], [f"{name}: the file is {size} bytes (allowed at most "
                        f"{limits.MAX_CSV_BYTES} for a CSV table)"]
        text = path.read_text(encoding="utf-8-sig")
    except PermissionError:
        return [], [f"{name}: cannot be read (permission denied)"]
    except UnicodeDecodeError:
        return [], [f"{name}: cannot be read (not UTF-8 text)"]
    except OSError as err:
        return [], [f"{name}: cannot be read ({(err.strerror or type(err).__name__).lower()})"]
    lines = [(i + 1, line) for i, line in enumerate(text.splitlines())
             if line.strip() and not line.lstrip().startswith("#")]
    expected = ",".join(columns)
    if not lines:
        return [], [f"{name} is empty (needs the header {expected})"]
    header_no, header_line = lines[0]
    header = [h.strip() for h in next(csv.reader([header_line]))]
    missing = [c for c in columns if c not in header]
    extra = [h for h in header if h not in columns]
    if missing or extra or len(header) != len(set(header)):
        what = []
        if missing:
            what.append("missing " + ", ".join(missing))
        if extra:
            what.append("unexpected " + ", ".join(repr(h) for h in extra))
        if not what:
            what.append("duplicate column names")
        return [], [f"{name} line {header_no}: wrong columns ({'; '.join(what)}); "
                    f"the header must be {expected}"]
    rows, problems = [], []
    for no, line in lines[1:]:
        cells = [c.strip() for c in next(csv.reader([line]))]
        if len(cells) != len(header):
            problems.append(f"{name} line {no}: expected {len(header)} values ({expected}), got {len(cells)}")
            continue
        row: dict[str, float] = {}
        for col, cell in zip(header, cells):
            try:
                value = float(cell)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                problems.append(f"{name} line {no}: {col} = {cell!r} is not a finite number")
            elif col.endswith("_m") and abs(value) > LENGTH.limit_si:
                problems.append(f"{name} line {no}: {col} = {cell!r} is beyond the physical "
                                f"bounds of a length (allowed -{LENGTH.limit} to "
                                f"{LENGTH.limit}; refused as a mistake)")
                value = math.nan
            elif abs(value) > PLAIN_LIMIT:
                problems.append(f"{name} line {no}: {col} = {cell!r} is beyond the bounds of "
                                f"a plain number (allowed at most {PLAIN_LIMIT:g} in "
                                f"magnitude; refused as a mistake)")
                value = math.nan
            row[col] = value
        if all(math.isfinite(v) for v in row.values()):
            rows.append((no, row))
    return rows, problems


def _capped(problems: list[str], name: str) -> list[str]:
    if len(problems) > MAX_PROBLEMS:
        extra = len(problems) - MAX_PROBLEMS
        return problems[:MAX_PROBLEMS] + [f"{name}: {extra} more problem(s) not shown"]
    return problems


def read_offsets(path: Path) -> tuple[tuple[Station, ...] | None, list[str]]:
    """Read a hull offsets CSV; stations sorted by x (metres, hull frame)."""
    rows, problems = _read_rows(path, OFFSET_COLUMNS)
    name = str(path)
    if problems:  # unreadable file or rows: structure checks would only repeat them
        return None, _capped(problems, name)
    if not rows:
        problems.append(f"{name} has no data rows (needs at least 2 stations of 2 points)")
    groups: dict[float, list[tuple[int, float, float]]] = {}
    for no, row in rows:
        if row["half_breadth_m"] < 0:
            problems.append(f"{name} line {no}: half_breadth_m = {row['half_breadth_m']:g} is negative "
                            f"(allowed >= 0)")
        groups.setdefault(row["x_m"], []).append((no, row["z_m"], row["half_breadth_m"]))
    if rows and len(groups) < 2:
        problems.append(f"{name} has {len(groups)} station(s); at least 2 stations (distinct x_m) are needed")
    for x, points in sorted(groups.items()):
        if len(points) < 2:
            problems.append(f"{name} line {points[0][0]}: station x_m = {x:g} has {len(points)} point; "
                            f"at least 2 are needed")
        for (_, z0, _), (no, z1, _) in zip(points, points[1:]):
            if z1 <= z0:
                problems.append(f"{name} line {no}: station x_m = {x:g}: z_m = {z1:g} after {z0:g}; "
                                f"z must increase strictly within a station")
    if problems:
        return None, _capped(problems, name)
    stations = tuple(
        Station(float(x), _frozen([p[1] for p in pts]), _frozen([p[2] for p in pts]))
        for x, pts in sorted(groups.items()))
    return stations, []


def read_sail_coefficients(path: Path) -> tuple[SailCoefficients | None, list[str]]:
    """Read a sail coefficient CSV; AWA converted from degrees to radians."""
    rows, problems = _read_rows(path, SAIL_COLUMNS)
    name = str(path)
    if problems:
        return None, _capped(problems, name)
    if len(rows) < 2:
        problems.append(f"{name} has {len(rows)} data row(s); at least 2 are needed")
    previous = None
    for no, row in rows:
        awa = row["awa_deg"]
        if not 0.0 <= awa <= 180.0:
            problems.append(f"{name} line {no}: awa_deg = {awa:g} is out of range (allowed 0 to 180)")
        if previous is not None and awa <= previous:
            problems.append(f"{name} line {no}: awa_deg = {awa:g} after {previous:g}; "
                            f"awa_deg must increase strictly")
        if row["cd"] < 0:
            problems.append(f"{name} line {no}: cd = {row['cd']:g} is negative (allowed >= 0)")
        previous = awa
    if problems:
        return None, _capped(problems, name)
    return SailCoefficients(
        _frozen([math.radians(r["awa_deg"]) for _, r in rows]),
        _frozen([r["cl"] for _, r in rows]), _frozen([r["cd"] for _, r in rows])), []
