"""Quantity strings -> SI floats (dvpp.config.units)."""

import math

import pytest
from pydantic import BaseModel, ValidationError

from dvpp.config import units as u


class _Holder(BaseModel):
    length: u.Length = 0.0
    mass: u.Mass = 0.0
    speed: u.Speed = 0.0
    angle: u.Angle = 0.0
    time: u.Time = 0.0
    area: u.Area = 0.0
    density: u.Density = 0.0
    nu: u.KinematicViscosity = 0.0
    g: u.Acceleration = 0.0
    inertia: u.Inertia = 0.0
    mass_length: u.MassLength = 0.0
    force: u.Force = 0.0
    moment: u.Moment = 0.0
    damping_t: u.DampingTranslation = 0.0
    damping_r: u.DampingRotation = 0.0
    damping_c: u.DampingCoupling = 0.0
    positive: u.quantity(u.ANGLE, gt="0 deg", lt="45 deg") = 0.1
    fraction: u.Fraction = 0.5


@pytest.mark.parametrize(("field", "text", "si"), [
    ("length", "32 m", 32.0),
    ("length", "100 ft", 30.48),
    ("length", "-0.3 m", -0.3),
    ("mass", "15 t", 15000.0),
    ("mass", "400 kg", 400.0),
    ("speed", "20 kn", 10.288888),
    ("speed", "10 m/s", 10.0),
    ("angle", "120 deg", 2.0943951),
    ("angle", "0.5 rad", 0.5),
    ("time", "2 min", 120.0),
    ("area", "410 m^2", 410.0),
    ("density", "1025 kg/m^3", 1025.0),
    ("nu", "1.19e-6 m^2/s", 1.19e-6),
    ("g", "9.81 m/s^2", 9.81),
    ("inertia", "600 kg m^2", 600.0),
    ("inertia", "4e5 kg m^2", 4e5),
    ("mass_length", "3.5 kg m", 3.5),
    ("force", "2 kN", 2000.0),
    ("moment", "1e4 N m", 1e4),
    ("damping_t", "2e4 N s/m", 2e4),
    ("damping_r", "1e5 N m s", 1e5),
    ("damping_c", "1e4 N s", 1e4),
])
def test_quantity_types_return_si_floats(field, text, si):
    value = getattr(_Holder.model_validate({field: text}), field)
    assert isinstance(value, float)
    assert value == pytest.approx(si, rel=1e-6)


def test_reference_values():
    assert u.parse_quantity("20 kn", u.SPEED) == pytest.approx(10.2889, abs=1e-4)
    assert u.parse_quantity("15 t", u.MASS) == 15000.0
    assert u.parse_quantity("120 deg", u.ANGLE) == pytest.approx(2.0944, abs=1e-4)
    assert u.parse_quantity("120 deg", u.ANGLE) == pytest.approx(math.radians(120))


def _error(field, value) -> str:
    with pytest.raises(ValidationError) as info:
        _Holder.model_validate({field: value})
    errors = info.value.errors()
    assert len(errors) == 1
    return errors[0]["msg"]


def test_bare_number_needs_a_unit():
    assert _error("speed", 20) == "a speed needs a unit, e.g. '20 kn' or '20 m/s', got 20"
    assert "needs a unit, e.g. '20 kn'" in _error("speed", "20")
    assert _error("length", 12.5) == "a length needs a unit, e.g. '12.5 m', got 12.5"
    assert "an angle needs a unit" in _error("angle", 120)


def test_wrong_dimension_names_expected_and_given():
    assert _error("speed", "20 m") == "expected a speed (e.g. '20 kn', '10 m/s'), got '20 m'"
    assert _error("length", "12 kn") == "expected a length (e.g. '12 m'), got '12 kn'"
    assert _error("mass", "3 m") == "expected a mass (e.g. '15 t', '400 kg'), got '3 m'"
    # pint treats angles as dimensionless: other dimensionless units are refused
    assert _error("angle", "5 percent").startswith("expected an angle")
    assert _error("inertia", "3.5 kg m").startswith("expected a moment of inertia")


def test_unreadable_values():
    assert "unknown unit 'foo'" in _error("length", "12 foo")
    assert "a number followed by a unit" in _error("length", "abc")
    assert _error("length", None) == "expected a length (e.g. '12 m'), got nothing (empty value)"
    assert _error("length", ["1 m"]) == "expected a length (e.g. '12 m'), got a list"
    assert _error("length", True).endswith("got true")
    assert "finite" in _error("length", "1e999 m")


def test_quantity_range_message_quotes_bounds():
    assert _error("positive", "50 deg") == "'50 deg' is out of range (allowed > 0 deg and < 45 deg)"
    assert _error("positive", "1 rad") == "'1 rad' (= 57.3 deg) is out of range (allowed > 0 deg and < 45 deg)"
    assert _Holder.model_validate({"positive": "12 deg"}).positive == pytest.approx(math.radians(12))


def test_plain_fraction_stays_a_float_and_is_range_checked():
    assert _Holder.model_validate({"fraction": 0.8}).fraction == 0.8
    assert _error("fraction", 1.4) == "1.4 is out of range (allowed 0 to 1)"
    with pytest.raises(ValidationError):
        _Holder.model_validate({"fraction": "0.8 m"})


def test_one_shared_registry():
    from dvpp.config import units
    assert units.ureg is u.ureg
    assert u.ureg.Quantity("1 kn").to("m/s").magnitude == pytest.approx(1852 / 3600)
