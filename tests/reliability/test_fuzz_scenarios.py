"""Fuzzed scenario files never give a traceback (issue 9, item 7): ``dvpp check BOAT SCENARIO``
exits 0 or 2, with one-line errors; when the scenario is valid, building the model and the
record-size check (what ``dvpp simulate`` does before it trims) raise nothing but a
configuration error either.

The scenarios are the demo's with one value replaced (any key, nested or new) by a random
value: unit strings with random numbers and units, bare numbers (NaN, infinities, huge,
negative), text, lists, mappings, booleans, null; or a file of random text. In-process
(typer's CliRunner), which runs the same code as the command without a process start; few
examples, so that it stays cheap (about a second each)."""

import copy

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from reliability_helpers import BOAT, DEMO, key_paths
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.config import ConfigError
from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import RecordTooLarge, check_record_memory

runner = CliRunner()
BASE = yaml.safe_load(DEMO.read_text())
UNITS = ["s", "m", "kn", "deg", "rad", "m/s", "t", "kg", "N", "", "%", "furlong", "deg/s"]


PATHS = [p for p in key_paths(BASE) if p]
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                    st.integers(-10**12, 10**12),
                    st.sampled_from([0, -1, 1e-300, 1e300, 1e7, 1e12, 0.001]))
unit_strings = st.builds(lambda x, u: f"{x} {u}".strip(), numbers, st.sampled_from(UNITS))
leaves = st.one_of(unit_strings, numbers, st.text(max_size=12), st.booleans(), st.none())
values = st.recursive(leaves, lambda inner: st.one_of(
    st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=6)


def _replace(data, path, value):
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


@st.composite
def scenario_texts(draw):
    if draw(st.integers(0, 9)) == 0:
        return draw(st.text(max_size=80))  # not even a mapping, or not YAML
    data = copy.deepcopy(BASE)
    for _ in range(draw(st.integers(1, 2))):
        if draw(st.booleans()):
            _replace(data, draw(st.sampled_from(PATHS)), draw(values))
        else:  # a new key somewhere
            path = draw(st.sampled_from([p for p in PATHS if isinstance(
                _get(data, p), dict)] or [()]))
            node = _get(data, path) if path else data
            if isinstance(node, dict):
                node[draw(st.text(min_size=1, max_size=8))] = draw(values)
    return yaml.safe_dump(data, sort_keys=False)


def _get(data, path):
    node = data
    for key in path:
        try:
            node = node[key]
        except (KeyError, IndexError, TypeError):
            return None
    return node


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(text=scenario_texts())
def test_fuzzed_scenario_exits_0_or_2_without_traceback(tmp_path, text):
    path = tmp_path / "fuzz.yaml"
    path.write_text(text, encoding="utf-8")
    res = runner.invoke(app, ["check", str(BOAT), str(path)])
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert res.exit_code in (0, 2), (res.exit_code, res.stderr)
    assert "Traceback" not in res.stdout + res.stderr
    if res.exit_code == 2:
        errors = [ln for ln in res.stderr.splitlines() if ln and not ln.startswith("warning:")]
        assert errors and all(ln.startswith((str(path), str(BOAT))) for ln in errors), errors
        return
    try:
        boat, scenario = load_case(BOAT, path)
        check_record_memory(build_model(boat, scenario))
    except (ConfigError, RecordTooLarge):
        pass
