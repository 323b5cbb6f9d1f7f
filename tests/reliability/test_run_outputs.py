"""What a run writes and says (issue 9, items 1, 2, 4, 6), in-process on short runs of the demo:

* every data variable of timeseries.nc has ``units`` and ``frame`` (or ``frame: none``);
* summary.json: strict JSON, ``status`` completed / stopped_by_event / interrupted, the time
  reached, numbers rounded to at most 6 significant digits (times to the microsecond);
* a run stopped by an event says so and never "did not settle before the end of the run";
* a stop request between chunks keeps every state computed, status 'interrupted';
* a record too large for memory is refused before the trim with one line naming
  simulation.duration and the estimated size.
"""

import math

import numpy as np
import pytest
from reliability_helpers import BOAT, assert_complete_set, demo_scenario, strict_json
from typer.testing import CliRunner

from dvpp.core.layout import N_DIAG
from dvpp.core.model import n_states
from dvpp.cli import app
from dvpp.run import load_case, write_outputs
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import RecordTooLarge, check_record_memory, record_size, simulate

runner = CliRunner()


def _invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture(scope="module")
def completed(tmp_path_factory):
    folder = tmp_path_factory.mktemp("completed")
    scenario = demo_scenario(folder / "short.yaml")
    res = _invoke("simulate", BOAT, "--scenario", scenario, "--out", folder / "out")
    assert res.exit_code == 0, res.stdout + res.stderr
    return res, folder / "out"


def _significant_digits(x):
    text = f"{abs(x):.15g}".replace(".", "").lstrip("0")
    return len(text.rstrip("0").split("e")[0])


def _numbers(obj):
    if isinstance(obj, bool) or obj is None or isinstance(obj, str):
        return
    if isinstance(obj, (int, float)):
        yield obj
    elif isinstance(obj, dict):
        for v in obj.values():
            yield from _numbers(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from _numbers(v)


def test_completed_set_every_variable_has_units_and_frame(completed):
    _, out = completed
    s = assert_complete_set(out)  # checks units and frame on every data variable
    assert s["status"] == "completed"
    assert s["simulated_time_s"] == pytest.approx(4.0) and s["duration_s"] == pytest.approx(4.0)


def test_summary_numbers_are_rounded(completed):
    _, out = completed
    s = strict_json((out / "summary.json").read_text())
    for x in _numbers(s["equilibrium"]):
        assert _significant_digits(x) <= 6, x
    assert _significant_digits(s["wall_time_s"] * 1000) <= 6
    for x in _numbers({k: s[k] for k in ("convergence_time_s", "convergence_time_by_state_s",
                                         "simulated_time_s")}):
        assert x == round(x, 6)


def test_event_stop_says_so(tmp_path):
    """A 45 deg roll Dirac past the 45 deg capsize limit with roll free (as in
    tests/contracts/test_events.py): status stopped_by_event, the event in summary.json, and
    no claim that the states failed to settle before the end of the run."""
    scenario = demo_scenario(tmp_path / "capsize.yaml",
                             perturbations=[{"type": "dirac", "at": "1 s", "dof": "roll",
                                             "amount": "45 deg"}],
                             events={"capsize_heel": "20 deg"})
    res = _invoke("simulate", BOAT, "--scenario", scenario, "--out", tmp_path / "out")
    assert res.exit_code == 0, res.stdout + res.stderr
    s = assert_complete_set(tmp_path / "out")
    assert s["status"] == "stopped_by_event"
    assert [e["type"] for e in s["events"]] == ["capsize"]
    assert "status: stopped_by_event" in res.stdout
    assert "stopped by an event" in res.stdout
    assert "did not settle" not in res.stdout


def test_stop_request_keeps_the_states_computed(tmp_path):
    boat, scenario = load_case(BOAT, demo_scenario(tmp_path / "s.yaml", duration="60 s"))
    built = build_model(boat, scenario)
    asked = []

    def should_stop():
        asked.append(1)
        return len(asked) > 3  # three chunks run, then a stop request

    res = simulate(built, should_stop=should_stop)
    assert res.status == "interrupted" and res.run_status == "interrupted" and res.interrupted
    assert res.events == [] and res.convergence_time is None
    t = res.dataset["time"].values
    assert 0.0 < res.simulated_time < 60.0 and t[-1] == res.simulated_time
    assert np.allclose(np.diff(t), 0.05)  # every record row up to the stop, none lost
    assert np.all(np.isfinite(res.dataset["z0"].values))
    write_outputs(res, tmp_path / "out", extra={"interrupted_by": "test"})
    s = assert_complete_set(tmp_path / "out")
    assert s["status"] == "interrupted" and s["interrupted_by"] == "test"
    assert s["simulated_time_s"] == pytest.approx(res.simulated_time)


def test_stop_before_the_first_chunk_keeps_the_initial_state(tmp_path):
    """A stop request before anything is integrated: one row, the initial state, t = 0."""
    boat, scenario = load_case(BOAT, demo_scenario(tmp_path / "s.yaml"))
    res = simulate(build_model(boat, scenario), should_stop=lambda: True)
    assert res.status == "interrupted" and res.simulated_time == 0.0
    assert res.dataset.sizes["time"] == 1 and np.all(np.isfinite(res.dataset["z0"].values))
    write_outputs(res, tmp_path / "out")
    assert assert_complete_set(tmp_path / "out")["simulated_time_s"] == 0.0


def test_too_long_a_run_is_refused_at_once(tmp_path, monkeypatch):
    """duration 24 h recorded every 0.01 s: about 8.6e6 rows x 150 columns x 8 B = 10 GB, times
    PEAK_FACTOR. (Was 1e7 s every 0.05 s; since issue 23 a time beyond 24 h is refused as a
    mistake by the quantity parser, before the memory check.)"""
    import dvpp.simulation.simulate as sim_module

    # at most 64 GiB available, so that a machine with more memory refuses it too
    real = sim_module.available_memory
    monkeypatch.setattr(sim_module, "available_memory",
                        lambda: min(real() or 2**36, 2**36))
    scenario = demo_scenario(tmp_path / "long.yaml", duration="24 h", record_every="0.01 s")
    res = _invoke("simulate", BOAT, "--scenario", scenario, "--out", tmp_path / "out")
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()
             and not ln.startswith("warning: ")]  # the long-run warning (dt) comes first
    assert len(lines) == 1 and "Traceback" not in res.stderr
    assert lines[0].startswith(f"{scenario}: simulation.duration: ")
    assert "GiB" in lines[0] and "record_every" in lines[0]
    assert not (tmp_path / "out").exists() and list(tmp_path.iterdir()) == [scenario]


def test_outputs_that_would_not_fit_on_the_disk_are_refused(tmp_path, monkeypatch):
    """shutil.disk_usage reports 1 MB free: refused before the trim, one line, exit 2."""
    import collections
    import shutil

    usage = collections.namedtuple("usage", "total used free")
    monkeypatch.setattr(shutil, "disk_usage", lambda path: usage(10**9, 10**9 - 10**6, 10**6))
    scenario = demo_scenario(tmp_path / "s.yaml")
    res = _invoke("simulate", BOAT, "--scenario", scenario, "--out", tmp_path / "out")
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"{scenario}: simulation.duration: ")
    assert "free on the disk" in lines[0]
    assert not (tmp_path / "out").exists() and list(tmp_path.iterdir()) == [scenario]


def test_record_size_estimate_and_memory_check(tmp_path):
    boat, scenario = load_case(BOAT, demo_scenario(tmp_path / "s.yaml", duration="100 s"))
    built = build_model(boat, scenario)
    n_elem, n_ctrl = len(built.element_names), len(built.control_names)
    rows = 100 / 0.05 + 2
    # columns: time, the state (12 body states + the internal ones: none in calm water), the
    # generalised load, per element its 6 loads and N_DIAG diagnostics, the controls
    assert n_states(built.model) == 12
    assert record_size(built) == 8 * rows * (1 + 12 + 6 + (6 + N_DIAG) * n_elem + n_ctrl)
    check_record_memory(built, available=10 * record_size(built))  # fits
    with pytest.raises(RecordTooLarge) as info:
        check_record_memory(built, available=record_size(built))
    assert info.value.nbytes > info.value.available
    assert math.isfinite(info.value.nbytes)
