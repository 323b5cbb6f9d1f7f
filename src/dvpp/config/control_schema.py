"""Pydantic models of the scenario's ``control:`` section: feedback laws on the controls.

Each law drives one control channel ``"<element>.<control>"`` (as a control perturbation's
``target``) from one measured state of the boat (:data:`SENSORS`) about a reference, on top
of the control's schedule (the trimmed setting and any scripted steps)::

    control:
      - name: ride_height
        law: pi                      # proportional | pi
        control: rudder_port.rake
        sensor: heave                # z0 of the CG [m]
        reference: "2.9 m"           # default: the sensed value at the starting state
        gain: "2 deg/m"              # control unit per sensor unit
        integral_gain: "0.5 deg/(m s)"

The core law is dvpp.core.controllers; this is only its configuration (SI after validation:
gains in rad or 1 per m, rad or m/s of the sensor, integral gains per second more).
"""

import math
import re
from typing import Any, Literal, Optional

from pydantic import ValidationInfo, field_validator
from pydantic_core import PydanticCustomError

from . import units as u
from .base import Name, StrictModel

_RATE = u.Kind("an angular rate", "rad/s", ("2 deg/s",), limit="3600 deg/s")
#: sensor -> (kind of the measured quantity, the DOF it measures); the state each one reads is
#: dvpp.elements.controllers.SENSOR_STATE
SENSORS: dict[str, tuple[u.Kind, str]] = {
    "heave": (u.LENGTH, "heave"),
    "heel": (u.ANGLE, "roll"),
    "trim": (u.ANGLE, "pitch"),
    "heading": (u.ANGLE, "yaw"),
    "surge_velocity": (u.SPEED, "surge"),
    "heave_velocity": (u.SPEED, "heave"),
    "roll_rate": (_RATE, "roll"),
    "pitch_rate": (_RATE, "pitch"),
    "yaw_rate": (_RATE, "yaw"),
}
#: a sensor's SI unit as it enters a gain's unit
_SENSOR_SI = {"m": "m", "rad": "rad", "m/s": "(m/s)", "rad/s": "(rad/s)"}


#: largest |gain| accepted [SI]: 1e6 rad per m (a full turn of rake per micrometre) is no
#: tuning, only a mistake (issue 23: every input within physical bounds)
MAX_GAIN = 1e6


def _err(message: str) -> PydanticCustomError:
    return PydanticCustomError("dvpp_value", "{message}", {"message": message})


#: Control name -> (kind, allowed range) of its value; kind None = plain number (the one table
#: of the controls a scenario may name: control perturbations and control laws)
CONTROLS: dict[str, tuple[Optional[u.Kind], tuple]] = {
    "rake": (u.ANGLE, ()), "rudder_angle": (u.ANGLE, ()),
    "extension": (None, (0.0, True, 1.0, True)), "flat": (None, (0.0, True, 1.0, True)),
    "reef": (None, (0.0, False, 1.0, True)),
}
#: control -> SI unit of its value (rad for angles, 1 for fractions)
CONTROL_UNITS = {c: ("rad" if kind is not None else "1") for c, (kind, _) in CONTROLS.items()}


def check_control_target(value: str) -> str:
    """``value`` if it is ``"<element>.<control>"`` with a known control, else a one-line
    error naming the allowed controls."""
    element, dot, control = value.partition(".")
    if not dot or not element or control not in CONTROLS:
        raise _err(f"must be '<element>.<control>' with control one of "
                   f"{', '.join(repr(c) for c in CONTROLS)}, got {value!r}")
    return value


def _gain_kind(control: str, sensor: str, per_second: bool) -> u.Kind:
    c_si = CONTROL_UNITS[control]
    s_si = _SENSOR_SI[SENSORS[sensor][0].si]
    si = f"{c_si} / {s_si}" + (" / s" if per_second else "")
    label = f"a gain in {c_si} per {SENSORS[sensor][0].si}" + (" per second" if per_second else "")
    example = {"rad": "2 deg", "1": "0.1"}[c_si] + " / " + {"m": "m", "rad": "deg", "m/s": "(m/s)",
                                                         "rad/s": "(deg/s)"}[SENSORS[sensor][0].si]
    return u.Kind(label, si, (example + (" / s" if per_second else ""),))


_RATIO_RE = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*([A-Za-z][A-Za-z ]*"
                       r"\s*/\s*[A-Za-z][A-Za-z ]*)?\s*$")


def _ratio_gain(value: Any, kind: u.Kind) -> float:
    """A gain of the same unit over itself (an angle per angle, a fraction per fraction): a
    plain number, or a number with such a ratio ('0.5 deg/deg', '2 deg/rad'), which pint
    reduces to a pure number."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise _err(f"expected {kind.hint} or a plain number, got {u.describe_input(value)}")
    if not isinstance(value, str):
        number = float(value)
    else:
        match = _RATIO_RE.match(value)
        if not match:
            raise _err(f"expected {kind.hint} or a plain number, got {value!r}")
        try:
            number = float(u.ureg.Quantity(value.strip()).to("dimensionless").magnitude)
        except Exception:  # pint raises many types for an unknown or mismatched unit
            raise _err(f"expected {kind.hint} or a plain number, got {value!r}") from None
    if not math.isfinite(number):
        raise _err(f"expected a finite gain, got {u.describe_input(value)}")
    return number


class ControlLawConfig(StrictModel):
    """A proportional or PI law on one control channel (module docstring)."""

    name: Name
    law: Literal["proportional", "pi"]
    control: str
    sensor: Literal["heave", "heel", "trim", "heading", "surge_velocity", "heave_velocity",
                    "roll_rate", "pitch_rate", "yaw_rate"]
    reference: Optional[Any] = None
    gain: Any
    integral_gain: Optional[Any] = None

    @field_validator("control")
    @classmethod
    def _control(cls, value: str) -> str:
        return check_control_target(value)

    @field_validator("reference", mode="before")
    @classmethod
    def _reference(cls, value: Any, info: ValidationInfo) -> Optional[float]:
        sensor = info.data.get("sensor")
        if value is None or sensor is None:
            return None
        try:
            return u.parse_quantity(value, SENSORS[sensor][0])
        except u.UnitError as err:
            raise _err(f"{err} (the unit of sensor {sensor!r})") from None

    @field_validator("gain", "integral_gain", mode="before")
    @classmethod
    def _gain(cls, value: Any, info: ValidationInfo) -> Optional[float]:
        sensor, control = info.data.get("sensor"), info.data.get("control")
        if value is None or sensor is None or control is None:
            return None
        kind = _gain_kind(control.partition(".")[2], sensor, info.field_name == "integral_gain")
        if kind.si in ("rad / rad", "1 / 1"):
            gain = _ratio_gain(value, kind)
        else:
            try:
                gain = u.parse_quantity(value, kind)
            except u.UnitError as err:
                raise _err(str(err)) from None
        if abs(gain) > MAX_GAIN:
            raise _err(f"{u.describe_input(value)} is beyond the bounds of a gain (at most "
                       f"{MAX_GAIN:g} in SI, {kind.si}; refused as a mistake)")
        return gain

    @property
    def element(self) -> str:
        """Name of the controlled element."""
        return self.control.partition(".")[0]

    @property
    def control_name(self) -> str:
        """Name of the controlled control ('rake', 'flat', ...)."""
        return self.control.partition(".")[2]
