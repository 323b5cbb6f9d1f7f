"""Contract (issue 23, item 2): ``dvpp check`` sees what ``dvpp simulate`` would fail on.

For every hostile file input of the suite (tests/reliability/hostile_cases.py) and for fuzzed
scenarios (one value of the short demo scenario replaced by a random unit string, number or
structure): when ``check`` refuses the files (exit 2), ``simulate`` refuses them too, before
computing anything, with error lines that ``check`` printed; when ``check`` accepts them,
``simulate`` runs (exit 0, or 1 for an equilibrium that does not exist) and never fails with
a traceback or a crash in the numba core."""

import copy
import shutil
import sys
import tempfile
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "reliability"))
from hostile_cases import CASES, write_case  # noqa: E402 (tests/reliability's shared data)
from reliability_helpers import BOAT, demo_scenario  # noqa: E402

from dvpp.cli import app  # noqa: E402

runner = CliRunner()


def _errors(res):
    return [x for x in res.stderr.splitlines() if x.strip() and not x.startswith("warning:")]


def _agree(boat, scenario, out):
    checked = runner.invoke(app, ["check", str(boat), str(scenario)])
    run = runner.invoke(app, ["simulate", str(boat), "--scenario", str(scenario), "--out",
                              str(out)])
    for res in (checked, run):
        assert res.exception is None or isinstance(res.exception, SystemExit), \
            repr(res.exception)
        assert "Traceback" not in res.stdout + res.stderr
    assert checked.exit_code in (0, 2), checked.stderr
    if checked.exit_code == 2:
        assert run.exit_code == 2, (run.exit_code, run.stdout, run.stderr)
        assert _errors(run) and set(_errors(run)) <= set(_errors(checked)), \
            (_errors(run), _errors(checked))
        assert not Path(out).exists()  # refused before anything was computed or written
    else:
        assert run.exit_code in (0, 1), (run.exit_code, run.stdout, run.stderr)
    return checked.exit_code


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_check_and_simulate_agree_on_every_hostile_input(tmp_path, case):
    boat, scenario = write_case(tmp_path / "case", case)
    assert _agree(boat, scenario, tmp_path / "out") == 2


with tempfile.TemporaryDirectory() as _folder:  # the short demo scenario, as a mapping
    BASE = yaml.safe_load(demo_scenario(Path(_folder) / "demo.yaml").read_text())
SCALAR_PATHS = [("wind", "tws"), ("wind", "twa"), ("simulation", "dt"),
                ("simulation", "duration"), ("simulation", "record_every"),
                ("perturbations", 0, "amount"), ("perturbations", 0, "at"),
                ("equilibrium", "target_ride_height"), ("convergence", "band", "heave")]
UNITS = ["m", "km", "kn", "m/s", "deg", "rad", "s", "h", "t", "N", "", "**9", "^2"]
numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                    st.sampled_from([0, -1, 1e-300, 1e300, 1e6, 1e12, 9**9, 0.001, 250]))
values = st.one_of(st.builds(lambda x, unit: f"{x} {unit}".strip(), numbers,
                             st.sampled_from(UNITS)),
                   numbers, st.text(max_size=10), st.none(), st.lists(numbers, max_size=3))


@settings(max_examples=25, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(path=st.sampled_from(SCALAR_PATHS), value=values)
def test_check_and_simulate_agree_on_fuzzed_scenarios(tmp_path, path, value):
    data = copy.deepcopy(BASE)
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    scenario = tmp_path / "fuzz.yaml"
    scenario.write_text(yaml.safe_dump(data, sort_keys=False))
    out = tmp_path / "out"
    if out.exists():  # hypothesis reuses the test's tmp_path
        shutil.rmtree(out)
    _agree(BOAT, scenario, out)
