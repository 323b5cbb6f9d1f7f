"""Resources (issue 23, item 5): the memory check reserves what a run really allocates
(measured here with tracemalloc, which numpy's allocations report to), a time step that makes a
run absurdly long is refused, one that makes it long is flagged, a record interval longer than
the run is refused, a coarse one flagged in ``check``, and a convergence time coarser than its
record is flagged in ``simulate``'s report."""

import tracemalloc

import pytest
from reliability_helpers import BOAT, demo_scenario
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.equilibrium import solve_equilibrium
from dvpp.run import load_case, write_outputs
from dvpp.simulation.model import build_model, calm_copy
from dvpp.simulation.simulate import PEAK_FACTOR, record_size, simulate

runner = CliRunner()


def test_memory_estimate_covers_the_measured_peak_of_a_run_and_its_outputs(tmp_path):
    """60 s recorded at every step (6000 rows): the peak traced allocation of simulate and
    write_outputs together lies below PEAK_FACTOR x the record and above half of it (so the
    estimate is neither short, as the former factor 3 was, nor wildly generous)."""
    boat, scenario = load_case(BOAT, demo_scenario(tmp_path / "s.yaml", duration="60 s",
                                                   record_every="0.01 s"))
    built = build_model(boat, scenario)
    eq = solve_equilibrium(calm_copy(built), branch=scenario.equilibrium.branch,
                           allow_windward=scenario.equilibrium.allow_windward)
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        result = simulate(built, equilibrium=eq)
        write_outputs(result, tmp_path / "out")
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    estimate = PEAK_FACTOR * record_size(built)
    assert result.completed
    assert peak <= estimate, (peak / record_size(built), PEAK_FACTOR)
    assert estimate <= 2.0 * peak, (peak / record_size(built), PEAK_FACTOR)


def _check(tmp_path, **simulation):
    scenario = demo_scenario(tmp_path / "s.yaml", **simulation)
    return runner.invoke(app, ["check", str(BOAT), str(scenario)]), scenario


def test_a_step_making_the_run_hours_long_is_refused(tmp_path):
    """dt 1e-6 s over 300 s: 3e8 steps, about an hour on main, accepted without a word."""
    import yaml

    res, scenario = _check(tmp_path, duration="300 s")
    data = yaml.safe_load(scenario.read_text())
    data["simulation"]["dt"] = "1e-6 s"
    scenario.write_text(yaml.safe_dump(data))
    res = runner.invoke(app, ["check", str(BOAT), str(scenario)])
    assert res.exit_code == 2
    lines = [x for x in res.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"{scenario}: simulation.dt: ")
    assert "3e+08 time steps" in lines[0] and "allowed at most" in lines[0]


def test_a_long_run_is_flagged(tmp_path):
    res, scenario = _check(tmp_path, duration="24 h")
    assert res.exit_code == 0
    assert f"warning: {scenario}: simulation.dt: " in res.stderr and "8.64e+06" in res.stderr


@pytest.mark.parametrize(("record_every", "code", "text"), [
    ("20 h", 2, "is longer than the run"),
    ("50 s", 0, "gives only 6 records"),
])
def test_a_coarse_record_is_refused_or_flagged(tmp_path, record_every, code, text):
    res, scenario = _check(tmp_path, duration="300 s", record_every=record_every)
    assert res.exit_code == code, res.stderr
    assert f"{scenario}: simulation.record_every: " in res.stderr and text in res.stderr
    assert "Traceback" not in res.stdout + res.stderr


def test_a_convergence_time_coarser_than_its_record_is_flagged(tmp_path):
    """A record every 5 s of a response that settles in about 11 s (main printed 295 s for a
    record every 1e6 s, without a word)."""
    scenario = demo_scenario(tmp_path / "s.yaml", duration="60 s", record_every="5 s")
    res = runner.invoke(app, ["simulate", str(BOAT), "--scenario", str(scenario), "--out",
                              str(tmp_path / "out")])
    assert res.exit_code == 0, res.stdout + res.stderr
    line = next(x for x in res.stdout.splitlines() if x.startswith("convergence time:"))
    assert "coarse: measured on the record, every 5 s" in line, line
