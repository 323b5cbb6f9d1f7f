"""Quantity strings with units -> SI floats.

Every dimensional value in a dvpp YAML file is written as a string holding a
number and a unit, e.g. ``"32 m"``, ``"15 t"``, ``"20 kn"``, ``"120 deg"``,
``"600 kg m^2"``, ``"1.19e-6 m^2/s"``, ``"2e4 N s/m"``.  The string must match
a strict grammar (a decimal number, then unit names with one-digit exponents; no
arithmetic, at most MAX_QUANTITY_CHARS characters); its unit part alone is parsed
with one shared :mod:`pint` registry (:data:`ureg`) and the value converted to SI:
metres, kilograms, seconds, radians, newtons (and products of these). A value
beyond its kind's physical bound (:attr:`Kind.limit`: 10 km, 200 kn, ...) is
refused as a mistake (issue 23).

The module exposes

* :class:`Kind` - a physical kind of quantity (dimension, SI unit, examples),
* :func:`parse_quantity` - string -> SI float, raising :class:`UnitError`,
* :func:`quantity` - builds a pydantic ``Annotated[float, ...]`` type that
  accepts a quantity string of one kind, optionally range-checked (bounds are
  given as quantity strings and quoted in the error message),
* ready-made types ``Length`` [m], ``Mass`` [kg], ``Speed`` [m/s],
  ``Angle`` [rad], ``Time`` [s], ``Area`` [m^2], ``Density`` [kg/m^3],
  ``KinematicViscosity`` [m^2/s], ``Acceleration`` [m/s^2],
  ``Inertia`` [kg m^2], ``MassLength`` [kg m], ``Force`` [N],
  ``Moment`` [N m], ``DampingTranslation`` [N s/m],
  ``DampingRotation`` [N m s], ``DampingCoupling`` [N s],
* :func:`bounded` - a range-checked *plain* (dimensionless) float type,
* :func:`sensed_angle` / ``Cant`` - an angle that must carry its sense in words
  (``"20 deg in"``, ``"5 deg out"``) -> signed float [rad], positive for the first
  word (the appendage cant, see docs/conventions.md).

A bare number for a dimensional quantity is an error ("needs a unit"), a unit
of the wrong dimension is an error naming the expected and the given unit.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import sys
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import AfterValidator, BeforeValidator, PlainSerializer
from pydantic_core import PydanticCustomError


def _import_pint() -> Any:
    """pint, imported without its optional scipy and dask integrations (dvpp uses neither
    through pint): pint's compat module imports both when they are installed, which would
    make ``dvpp check`` import scipy and spend 0.15 s importing dask (issue 18). Where either is
    already imported, pint sees it as usual."""
    blocked = [name for name in ("scipy", "dask") if name not in sys.modules]
    for name in blocked:
        sys.modules[name] = None  # type: ignore[assignment]  (import and find_spec: absent)
    try:
        import pint as module
    finally:
        for name in blocked:
            if name in sys.modules and sys.modules[name] is None:
                del sys.modules[name]
    return module


pint = _import_pint()

#: The one unit registry shared by all of dvpp.
ureg = pint.UnitRegistry()

#: Longest quantity string read [characters]: a number and a unit expression fit in far less.
MAX_QUANTITY_CHARS = 64

# The grammar of a quantity string: a plain decimal number, optional blanks, a unit expression.
# The number is read by float() (no Python expression, no integer powers); the unit expression
# is unit names joined by blanks, '*' or '/', each with an optional one-digit exponent
# ('m^2', 'kg m^-3', 'N s/m', 'm**2'); only a string matching it is handed to pint, and then
# only its unit part, to ``ureg.parse_units``. pint itself evaluates Python-style integer
# powers without limit ('9**9**9 t' runs for hours): nothing else reaches it.
_NUMBER_RE = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")
_NAME = r"(?:%|[A-Za-z_\u00b0\u00b5][A-Za-z0-9_]*)"
_FACTOR = rf"{_NAME}(?:\s*(?:\^|\*\*)\s*[+-]?\d)?"
_UNIT_RE = re.compile(rf"^{_FACTOR}(?:(?:\s*[*/]\s*|\s+){_FACTOR})*$")


class UnitError(ValueError):
    """A quantity string could not be read; ``str(err)`` is a one-line message."""


@dataclass(frozen=True)
class Kind:
    """A physical kind of quantity.

    ``label`` is used in messages ("expected <label> (e.g. ...)"), ``si`` is the
    SI unit the value is converted to, ``examples`` are quantity strings shown
    to the user.  ``angle`` marks plane angles, which pint treats as
    dimensionless: for them the unit itself must be an angle unit.  ``limit``
    (a quantity string) bounds the magnitude of any value of the kind: a value
    beyond it is refused as a mistake (a 1e300 m span, a 1e6 deg rake), never
    computed; it is far beyond any sailing yacht, so that only nonsense meets it.
    """

    label: str
    si: str
    examples: tuple[str, ...]
    angle: bool = False
    limit: str | None = None

    @property
    def hint(self) -> str:
        """``"a speed (e.g. '20 kn', '10 m/s')"``."""
        return f"{self.label} (e.g. {', '.join(repr(e) for e in self.examples)})"

    def unit_suggestions(self, number: str) -> str:
        """``"'20 kn' or '20 m/s'"`` for a bare number ``20``."""
        units = [e.split(None, 1)[1] for e in self.examples]
        return " or ".join(f"'{number} {u}'" for u in units)

    @property
    def limit_si(self) -> float:
        """:attr:`limit` in SI units (inf without a limit)."""
        return math.inf if self.limit is None else _limit_si(self)


# The kinds of quantity and their physical bounds, declared once (|value| <= limit).
LENGTH = Kind("a length", "m", ("12 m",), limit="10 km")
MASS = Kind("a mass", "kg", ("15 t", "400 kg"), limit="10000 t")
SPEED = Kind("a speed", "m/s", ("20 kn", "10 m/s"), limit="200 kn")
ANGLE = Kind("an angle", "rad", ("120 deg", "0.5 rad"), angle=True, limit="360 deg")
TIME = Kind("a time", "s", ("10 s",), limit="24 h")
AREA = Kind("an area", "m^2", ("410 m^2",), limit="1e5 m^2")
DENSITY = Kind("a density", "kg/m^3", ("1025 kg/m^3",), limit="1e5 kg/m^3")
KINEMATIC_VISCOSITY = Kind("a kinematic viscosity", "m^2/s", ("1.19e-6 m^2/s",),
                           limit="1 m^2/s")
ACCELERATION = Kind("an acceleration", "m/s^2", ("9.81 m/s^2",), limit="1000 m/s^2")
INERTIA = Kind("a moment of inertia", "kg m^2", ("600 kg m^2",), limit="1e12 kg m^2")
MASS_LENGTH = Kind("a mass times length", "kg m", ("3.5 kg m",), limit="1e10 kg m")
FORCE = Kind("a force", "N", ("1e4 N",), limit="1e9 N")
MOMENT = Kind("a moment", "N m", ("1e4 N m",), limit="1e11 N m")
DAMPING_TRANSLATION = Kind("a translational damping", "N s/m", ("2e4 N s/m",),
                           limit="1e10 N s/m")
DAMPING_ROTATION = Kind("a rotational damping", "N m s", ("1e5 N m s",), limit="1e12 N m s")
DAMPING_COUPLING = Kind("a coupling damping", "N s", ("1e4 N s",), limit="1e11 N s")
CIRCULAR_FREQUENCY = Kind("a circular frequency", "rad/s", ("0.8 rad/s",), limit="100 rad/s")
SPECTRAL_DENSITY = Kind("a spectral density", "m^2 s", ("0.5 m^2 s",), limit="1e4 m^2 s")


def describe_input(value: Any) -> str:
    """Short, user-facing rendering of a raw YAML value for messages."""
    if value is None:
        return "nothing (empty value)"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value) if len(value) <= MAX_QUANTITY_CHARS else \
            f"{value[:MAX_QUANTITY_CHARS]!r}... ({len(value)} characters)"
    if isinstance(value, (int, float)):
        return f"{value:g}" if isinstance(value, float) else str(value)
    if isinstance(value, (list, tuple)):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return repr(value)


def _is_angle(units: Any) -> bool:
    _, root = ureg.get_root_units(units)
    return root == ureg.radian


@functools.lru_cache(maxsize=512)
def _units(text: str) -> Any:
    """pint units of a unit expression that matched :data:`_UNIT_RE` (cached)."""
    return ureg.parse_units(text)


@functools.lru_cache(maxsize=None)
def _limit_si(kind: Kind) -> float:
    return _parse_string(kind.limit, dataclasses.replace(kind, limit=None))


def parse_quantity(value: Any, kind: Kind) -> float:
    """Parse ``value`` (a string such as ``"20 kn"``) as ``kind``; return SI float.

    Raises :class:`UnitError` with a one-line message for bare numbers, wrong
    dimensions, unreadable or over-long strings, non-finite numbers and magnitudes
    beyond the kind's physical bound (:attr:`Kind.limit`).
    """
    if isinstance(value, bool) or value is None or not isinstance(value, (str, int, float)):
        raise UnitError(f"expected {kind.hint}, got {describe_input(value)}")
    if isinstance(value, (int, float)):
        raise UnitError(
            f"{kind.label} needs a unit, e.g. {kind.unit_suggestions(describe_input(value))}, "
            f"got {describe_input(value)}"
        )
    if len(value) > MAX_QUANTITY_CHARS:
        raise UnitError(f"expected {kind.hint}, got {describe_input(value)} (a quantity is "
                        f"at most {MAX_QUANTITY_CHARS} characters)")
    return _parse_string(value, kind)


@functools.lru_cache(maxsize=4096)
def _parse_string(value: str, kind: Kind) -> float:
    """SI value of the quantity string ``value`` as ``kind`` (pure; cached: a study validates
    the same strings for every case)."""
    text = value.strip()
    match = _NUMBER_RE.match(text)
    if not match:
        raise UnitError(f"expected {kind.hint}: a number followed by a unit, got {value!r}")
    unit_text = text[match.end():].strip()
    if not unit_text:
        raise UnitError(
            f"{kind.label} needs a unit, e.g. {kind.unit_suggestions(match.group(0).strip())}, "
            f"got {value!r}"
        )
    if not _UNIT_RE.match(unit_text):
        raise UnitError(f"expected {kind.hint}, got {value!r} (cannot read it as a quantity: "
                        f"a number followed by unit names, e.g. 'kg m^2', 'N s/m'; no "
                        f"arithmetic)")
    try:
        units = _units(unit_text)
    except pint.UndefinedUnitError as err:
        names = err.unit_names if isinstance(err.unit_names, (list, tuple)) else [err.unit_names]
        unknown = ", ".join(repr(str(n)) for n in names)
        raise UnitError(f"expected {kind.hint}, got {value!r} (unknown unit {unknown})") from None
    except Exception:  # pint raises many exception types for unreadable text
        raise UnitError(f"expected {kind.hint}, got {value!r} (cannot read it as a quantity)") from None
    magnitude = float(match.group(0))
    if not math.isfinite(magnitude):
        raise UnitError(f"expected a finite value for {kind.label}, got {value!r}")
    if kind.angle:
        if not _is_angle(units):
            raise UnitError(f"expected {kind.hint}, got {value!r}")
    elif units.dimensionless and not units._units:  # noqa: SLF001 (no unit at all)
        raise UnitError(f"{kind.label} needs a unit, e.g. {kind.unit_suggestions(text)}, got {value!r}")
    try:
        si = float(ureg.Quantity(magnitude, units).to(kind.si).magnitude)
    except pint.DimensionalityError:
        raise UnitError(f"expected {kind.hint}, got {value!r}") from None
    except (OverflowError, ZeroDivisionError, ValueError):
        si = math.nan
    if not math.isfinite(si):
        raise UnitError(f"expected a finite value for {kind.label}, got {value!r}")
    if kind.limit is not None and abs(si) > kind.limit_si:
        raise UnitError(f"{value!r} is beyond the physical bounds of {kind.label} (allowed "
                        f"-{kind.limit} to {kind.limit}; refused as a mistake)")
    return si


def _range_text(lo: str | None, lo_incl: bool, hi: str | None, hi_incl: bool) -> str:
    if lo is not None and hi is not None and lo_incl and hi_incl:
        return f"allowed {lo} to {hi}"
    parts = []
    if lo is not None:
        parts.append(f"{'>=' if lo_incl else '>'} {lo}")
    if hi is not None:
        parts.append(f"{'<=' if hi_incl else '<'} {hi}")
    return "allowed " + " and ".join(parts)


def _fmt_bound(b: float | int) -> str:
    return f"{b:g}"


def _bounds(ge, gt, le, lt):
    lo, lo_incl = (ge, True) if ge is not None else (gt, False)
    hi, hi_incl = (le, True) if le is not None else (lt, False)
    return lo, lo_incl, hi, hi_incl


def _in_range(v: float, lo, lo_incl, hi, hi_incl) -> bool:
    if lo is not None and (v < lo or (v == lo and not lo_incl)):
        return False
    if hi is not None and (v > hi or (v == hi and not hi_incl)):
        return False
    return True


def quantity(kind: Kind, *, ge: str | None = None, gt: str | None = None,
             le: str | None = None, lt: str | None = None) -> Any:
    """Pydantic type: a quantity string of ``kind`` -> SI float, range-checked.

    Bounds are quantity strings (``gt="0 deg", lt="45 deg"``); they are shown as
    written in the out-of-range message, e.g.
    ``'50 deg' is out of range (allowed > 0 deg and < 45 deg)``.
    """
    lo_s, lo_incl, hi_s, hi_incl = _bounds(ge, gt, le, lt)
    lo = parse_quantity(lo_s, kind) if lo_s is not None else None
    hi = parse_quantity(hi_s, kind) if hi_s is not None else None
    ref_unit = (lo_s or hi_s or "").split(None, 1)[1] if (lo_s or hi_s) else None

    def validate(value: Any) -> float:
        try:
            si = parse_quantity(value, kind)
        except UnitError as err:
            raise PydanticCustomError("dvpp_quantity", "{message}", {"message": str(err)}) from None
        if not _in_range(si, lo, lo_incl, hi, hi_incl):
            given = repr(value)
            shown = ureg.Quantity(si, kind.si).to(ref_unit)
            if ref_unit not in value and any(b for b in (lo, hi) if b is not None):
                given += f" (= {shown.magnitude:.4g} {ref_unit})"
            rng = _range_text(lo_s, lo_incl, hi_s, hi_incl)
            raise PydanticCustomError("dvpp_range", "{message}", {"message": f"{given} is out of range ({rng})"})
        return si

    return Annotated[float, BeforeValidator(validate)]


#: Largest magnitude of a plain (dimensionless) number without an explicit upper bound (a
#: coefficient, a factor): beyond it the value is refused as a mistake.
PLAIN_LIMIT = 1e6
#: Largest integer without an explicit upper bound (a seed, a count).
INTEGER_LIMIT = 2**31 - 1


def bounded(*, ge: float | None = None, gt: float | None = None,
            le: float | None = None, lt: float | None = None, integer: bool = False) -> Any:
    """Pydantic type: a plain (dimensionless) float or int with a range check.

    The message reads ``1.4 is out of range (allowed 0 to 1)``. Without an upper bound the
    magnitude is still bounded, by :data:`PLAIN_LIMIT` (:data:`INTEGER_LIMIT` for integers).
    """
    lo, lo_incl, hi, hi_incl = _bounds(ge, gt, le, lt)
    rng = _range_text(None if lo is None else _fmt_bound(lo), lo_incl,
                      None if hi is None else _fmt_bound(hi), hi_incl)
    cap = INTEGER_LIMIT if integer else PLAIN_LIMIT

    def validate(value: float) -> float:
        if not math.isfinite(value):
            raise PydanticCustomError("dvpp_range", "{message}", {"message": f"expected a finite number, got {value}"})
        if not _in_range(value, lo, lo_incl, hi, hi_incl):
            raise PydanticCustomError("dvpp_range", "{message}", {"message": f"{value:g} is out of range ({rng})"})
        if abs(value) > cap:
            raise PydanticCustomError("dvpp_range", "{message}", {
                "message": f"{value:g} is beyond the bounds of a plain number (allowed at most "
                           f"{cap:g} in magnitude; refused as a mistake)"})
        return value

    return Annotated[int if integer else float, AfterValidator(validate)]


def parse_sensed_angle(value: Any, positive: str, negative: str, meaning: str = "",
                       legacy: str = "", limit: float = 90.0) -> float:
    """``"20 deg <positive>"`` -> +0.349, ``"20 deg <negative>"`` -> -0.349 [rad].

    The sense word is mandatory for a non-zero angle (``"0 deg"`` may omit it). A bare angle
    or a plain number raises :class:`UnitError`; its message shows both senses, ``meaning``
    after the positive one and ``legacy`` (why a bare angle is refused) at the end. The
    magnitude must be below ``limit`` [deg].
    """
    def choices(n: str) -> str:
        return f"'{n} {positive}' {meaning} or '{n} {negative}'".replace("  ", " ")

    tail = f"; {legacy}" if legacy else ""
    if not isinstance(value, str):
        raise UnitError(f"write the angle with its unit and sense, {choices('20 deg')} (a plain "
                        f"number is refused: its unit and sense would be guesses), got "
                        f"{describe_input(value)}")
    words = value.split()
    sense = words[-1].lower() if len(words) > 1 else ""
    text = " ".join(words[:-1]) if sense in (positive, negative) else value
    magnitude = parse_quantity(text, ANGLE)
    if magnitude < 0.0:
        raise UnitError(f"give a non-negative angle and its sense, {choices('20 deg')}, got "
                        f"{value!r}")
    if sense not in (positive, negative) and magnitude != 0.0:
        raise UnitError(f"give the sense: {choices(text.strip())}{tail}")
    if math.degrees(magnitude) >= limit:
        raise UnitError(f"{value!r} is out of range (allowed below {limit:g} deg, {positive} "
                        f"or {negative})")
    return -magnitude if sense == negative else magnitude


def _format_sensed(value: float, positive: str, negative: str) -> str:
    deg = math.degrees(abs(value))
    return f"{deg:.15g} deg {positive if value >= 0.0 else negative}"


def sensed_angle(positive: str, negative: str, meaning: str = "", legacy: str = "",
                 limit: float = 90.0) -> Any:
    """Pydantic type: an angle with a sense word (see :func:`parse_sensed_angle`) -> [rad].

    Serialised back as ``"<deg> deg <sense>"`` so that a dumped config validates again.
    """
    def validate(value: Any) -> float:
        try:
            return parse_sensed_angle(value, positive, negative, meaning, legacy, limit)
        except UnitError as err:
            raise PydanticCustomError("dvpp_quantity", "{message}", {"message": str(err)}) from None

    return Annotated[float, BeforeValidator(validate),
                     PlainSerializer(lambda v: _format_sensed(v, positive, negative),
                                     return_type=str)]


#: Appendage cant Gamma [rad] (thesis Appendix A): "20 deg in" -> +20 deg (the first panel's
#: lower end inboard, its lift has an upward component), "20 deg out" -> -20 deg.
Cant = sensed_angle(
    "in", "out", "(thesis Gamma > 0, shaft's lower end inboard, its lift pushes up)",
    "files before this change used a bare angle with the opposite sign")

Length = quantity(LENGTH)
Mass = quantity(MASS)
Speed = quantity(SPEED)
Angle = quantity(ANGLE)
Time = quantity(TIME)
Area = quantity(AREA)
Density = quantity(DENSITY)
KinematicViscosity = quantity(KINEMATIC_VISCOSITY)
Acceleration = quantity(ACCELERATION)
Inertia = quantity(INERTIA)
MassLength = quantity(MASS_LENGTH)
Force = quantity(FORCE)
Moment = quantity(MOMENT)
DampingTranslation = quantity(DAMPING_TRANSLATION)
DampingRotation = quantity(DAMPING_ROTATION)
DampingCoupling = quantity(DAMPING_COUPLING)

PositiveLength = quantity(LENGTH, gt="0 m")
PositiveMass = quantity(MASS, gt="0 kg")
PositiveTime = quantity(TIME, gt="0 s")
NonNegativeSpeed = quantity(SPEED, ge="0 kn")
PositiveArea = quantity(AREA, gt="0 m^2")
Fraction = bounded(ge=0.0, le=1.0)
NonNegative = bounded(ge=0.0)

#: Kind of a value given with the dof it acts on (Dirac perturbation amounts).
DOF_KIND = {"surge": LENGTH, "sway": LENGTH, "heave": LENGTH,
            "roll": ANGLE, "pitch": ANGLE, "yaw": ANGLE}
