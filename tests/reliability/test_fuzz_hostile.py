"""Property-based fuzzers of issue 23 (item 6): quantity strings and YAML structures.

* Any text handed to the quantity parser returns a finite SI value within its kind's bound or
  raises UnitError with a one-line message, at once (no expression is evaluated: power towers,
  long digit strings and operator soup included); a well-formed '<number> <unit>' string gives
  pint's own conversion of that number.
* Any structure (deep nesting, huge integers, long strings, aliases, random text) put at any key
  of the example boat file makes ``dvpp check`` exit 0 or 2 with one line per error, each
  naming the file, without a traceback, within a few seconds.
"""

import copy
import math
import time

import pytest
import yaml
from hostile_cases import BOAT_DATA, REPO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.config import units as u
from reliability_helpers import key_paths

runner = CliRunner()
KINDS = [u.LENGTH, u.MASS, u.SPEED, u.ANGLE, u.TIME, u.AREA, u.DENSITY, u.FORCE, u.MOMENT,
         u.INERTIA, u.DAMPING_TRANSLATION, u.KINEMATIC_VISCOSITY, u.CIRCULAR_FREQUENCY]
UNITS = ["m", "km", "ft", "kn", "m/s", "deg", "rad", "s", "min", "h", "t", "kg", "N", "kN",
         "N m", "m^2", "kg m^2", "kg/m^3", "N s/m", "m^2/s", "rad/s", "m**2", "kg*m^2", "%",
         "furlong", "parsec", "ly", "eV", "1/s", "m^9", "(m)", "m^-3"]
TOKENS = ["9", "**", "*", "/", "^", "e", "E", "400", "-", "+", ".", " ", "(", ")", "kn", "m",
          "deg", "inf", "nan", "1e308", "0x1f", "_", "9**9**9", "10**400", "e999"]
PARSE_S = 0.5  # one string [s]


def _check(text, kind):
    t = time.perf_counter()
    try:
        value = u.parse_quantity(text, kind)
    except u.UnitError as exc:
        message = str(exc)
        assert message and "\n" not in message and len(message) < 400, message
        value = None
    assert time.perf_counter() - t < PARSE_S, text
    if value is not None:
        assert math.isfinite(value) and abs(value) <= kind.limit_si, (text, value)
    return value


@settings(max_examples=400, deadline=None, derandomize=True)
@given(text=st.one_of(st.text(max_size=80),
                      st.lists(st.sampled_from(TOKENS), max_size=20).map("".join),
                      st.text(alphabet="0123456789eE.+-*/^() mkgsNdegrad%", max_size=120)),
       kind=st.sampled_from(KINDS))
def test_any_text_is_a_bounded_value_or_one_line_at_once(text, kind):
    _check(text, kind)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(number=st.floats(allow_nan=False, allow_infinity=False, width=64),
       unit=st.sampled_from(UNITS), kind=st.sampled_from(KINDS), blank=st.booleans())
def test_a_number_and_a_unit_give_pints_conversion_of_that_number(number, unit, kind, blank):
    text = f"{number!r}{' ' if blank else ''}{unit}"
    value = _check(text, kind)
    if value is None or len(text) > u.MAX_QUANTITY_CHARS:
        return
    expected = u.ureg.Quantity(number, u.ureg.parse_units(unit)).to(kind.si).magnitude
    assert value == expected or math.isclose(value, expected, rel_tol=1e-12), (text, value)


PATHS = [p for p in key_paths(BOAT_DATA) if p]
leaves = st.one_of(
    st.integers(-10**30, 10**30), st.floats(), st.booleans(), st.none(),
    st.text(max_size=40), st.sampled_from(["9**9**9 t", "10**400 m", "1e300 m", "1e6 deg",
                                           "x" * 500, "11 km", "-0 m", "nan m", "inf kn"]))
structures = st.recursive(leaves, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=4)),
    max_leaves=12)


@st.composite
def boat_texts(draw):
    kind = draw(st.integers(0, 9))
    if kind == 0:  # raw text: brackets, anchors, aliases, tags
        return draw(st.text(alphabet="[]{}&*!:,- \nab01'\"|>#%@", max_size=300))
    if kind == 1:  # deep nesting at some key
        depth = draw(st.integers(20, 3000))
        return "name: x\nmass: " + "[" * depth + "]" * depth + "\n"
    if kind == 2:  # a "billion laughs" of aliases
        n = draw(st.integers(3, 9))
        lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
        lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, n)]
        return "\n".join(lines) + "\n"
    data = copy.deepcopy(BOAT_DATA)
    path = draw(st.sampled_from(PATHS))
    node = data
    for key in path[:-1]:
        node = node[key]
    value = draw(structures)
    if draw(st.integers(0, 4)) == 0:
        value = int("9" * draw(st.integers(16, 5000)))  # beyond MAX_INT_DIGITS
        node[path[-1]] = "__BIG__VALUE__"
        text = yaml.safe_dump(data, sort_keys=False, width=10**6)
        return text.replace("__BIG__VALUE__", "9" * len(str(value)[:4300]))
    node[path[-1]] = value
    return yaml.safe_dump(data, sort_keys=False, width=10**6)


@pytest.fixture(scope="module")
def warm():
    """One check first: the first validation in a process builds pydantic's validators."""
    runner.invoke(app, ["check", str(REPO / "boats" / "ultime32.yaml")])


ANSWER_S = 10.0  # one check of a fuzzed file [s], on a loaded 2-core machine


@settings(max_examples=80, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(text=boat_texts())
def test_any_yaml_structure_is_exit_0_or_2_with_one_line_per_error(warm, tmp_path, text):
    folder = tmp_path / "fuzz"
    folder.mkdir(exist_ok=True)
    if not (folder / "data").exists():
        (folder / "data").symlink_to(REPO / "boats" / "data")
    path = folder / "boat.yaml"
    path.write_text(text, encoding="utf-8")
    t = time.perf_counter()
    res = runner.invoke(app, ["check", str(path)])
    assert time.perf_counter() - t < ANSWER_S
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert res.exit_code in (0, 2), (res.exit_code, res.stderr)
    assert "Traceback" not in res.stdout + res.stderr
    assert "internal error" not in res.stderr, res.stderr
    if res.exit_code == 2:
        errors = [ln for ln in res.stderr.splitlines() if ln and not ln.startswith("warning:")]
        assert errors and all(ln.startswith(str(path)) for ln in errors), errors
        assert all(len(ln) < 1000 for ln in errors)
