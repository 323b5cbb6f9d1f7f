"""SIGINT / SIGTERM at random points of a run in a subprocess (issue 9, items 1, 2 and 7).

Each case starts ``python -m dvpp simulate`` into a directory that already holds a complete
output set (from a short run), sends signals at a point of the run and checks the outcome:

* exit code 130 (SIGINT) or 143 (SIGTERM), no traceback, at most two lines on stderr;
* no hang: a watchdog fails the test if the process outlives WATCHDOG_S;
* the directory holds one complete, valid set (every file, strict JSON, netCDF with every
  variable and their units and frames, as many CSV rows as samples): either the previous set,
  untouched, or the new one; no temporary directory is left beside it.

Points: start-up (random delay after the process starts: imports, loading, trimming),
integration (a random delay after the output directory was prepared, in a run long enough
that it is still integrating), and each file write (the signal is sent as soon as that file
appears in the temporary directory). A second signal exits at once and leaves the previous set.
The random delays come from DVPP_SIGNAL_SEED (default: the time), printed on failure.
"""

import os
import random
import shutil
import signal
import time
from pathlib import Path

import pytest
import xarray as xr
from reliability_helpers import (BOAT, COLD_START_S, assert_complete_set, demo_scenario, finish,
                                 leftovers, run_cli, start_cli)

pytestmark = pytest.mark.slow

SEED = int(os.environ.get("DVPP_SIGNAL_SEED", int(time.time())))
RNG = random.Random(SEED)
CODES = {signal.SIGINT: 130, signal.SIGTERM: 143}
POLL_S = 0.005


@pytest.fixture(scope="module")
def previous(tmp_path_factory):
    """A complete output set of a 4 s run, its summary.json text and its variable names.

    This first subprocess run also fills the numba cache, so it runs under COLD_START_S; the
    tests proper run warm under the watchdog.
    """
    folder = tmp_path_factory.mktemp("signals")
    out = folder / "previous"
    code, _, err = run_cli("simulate", BOAT, "--scenario", demo_scenario(folder / "short.yaml"),
                           "--out", out, timeout=COLD_START_S)
    assert code == 0, err
    with xr.open_dataset(out / "timeseries.nc") as ds:
        variables = sorted(ds.data_vars)
    return {"dir": out, "summary": (out / "summary.json").read_text(), "vars": variables,
            "folder": folder}


@pytest.fixture(scope="module")
def scenarios(previous):
    f = previous["folder"]
    return {
        # 300 s recorded every 0.05 s, as the demo: files of a few MB
        "demo": demo_scenario(f / "demo.yaml", duration="300 s"),
        # long enough to be integrating many seconds after the trim
        "long": demo_scenario(f / "long.yaml", duration="40000 s", record_every="2 s"),
    }


def _fresh_out(previous, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(previous["dir"], out)
    return out


def _wait_for(predicate, proc, limit=120.0):
    t0 = time.monotonic()
    while not predicate():
        if proc.poll() is not None:
            return False
        if time.monotonic() - t0 > limit:
            proc.kill()
            pytest.fail(f"waited {limit:.0f} s for a point of the run (seed {SEED})")
        time.sleep(POLL_S)
    return True


def _temp_dirs(out):
    return [out.parent / n for n in leftovers(out)]


def _outcome(proc, out, previous, sig, how):
    """Check the common contract; return 'previous' or the new set's status."""
    code, _, err = finish(proc)
    context = f"{how}, seed {SEED}: exit {code}, stderr {err!r}"
    assert code == CODES[sig], context
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, context
    assert len([ln for ln in err.splitlines() if ln.strip()]) <= 2, context
    assert leftovers(out) == [], context
    s = assert_complete_set(out, previous["vars"])
    if (out / "summary.json").read_text() == previous["summary"]:
        return "previous"
    assert s["status"] in ("completed", "interrupted"), context
    return s["status"]


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["INT", "TERM"])
def test_signal_during_start_up(previous, scenarios, tmp_path, sig):
    out = _fresh_out(previous, tmp_path)
    delay = RNG.uniform(0.25, 1.5)  # after the interpreter itself has started
    proc = start_cli("simulate", BOAT, "--scenario", scenarios["demo"], "--out", out)
    time.sleep(delay)
    proc.send_signal(sig)
    result = _outcome(proc, out, previous, sig, f"start-up +{delay:.2f} s")
    assert result == "previous"


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["INT", "TERM"])
def test_signal_during_integration_keeps_the_states(previous, scenarios, tmp_path, sig):
    """Signal 10 to 14 s after the output directory was prepared, well into a 40000 s run
    (about 50 s of integration): the run stops, what was computed is written with status
    'interrupted', and the process ends soon after (the chunk in progress, then the files).
    The directory is prepared before the trim and the loading of the compiled kernels, which
    took more than 6 s on a loaded two-core machine (a signal then finds no integration)."""
    out = _fresh_out(previous, tmp_path)
    proc = start_cli("simulate", BOAT, "--scenario", scenarios["long"], "--out", out)
    assert _wait_for(lambda: _temp_dirs(out), proc)
    delay = RNG.uniform(10.0, 14.0)
    time.sleep(delay)
    proc.send_signal(sig)
    t_signal = time.monotonic()
    result = _outcome(proc, out, previous, sig, f"integration +{delay:.2f} s")
    assert time.monotonic() - t_signal < 15.0
    assert result == "interrupted"
    summary = assert_complete_set(out)
    assert 0.0 < summary["simulated_time_s"] < 40000.0
    assert summary["interrupted_by"] == {signal.SIGINT: "SIGINT", signal.SIGTERM: "SIGTERM"}[sig]


@pytest.mark.parametrize("name", ["timeseries.nc", "timeseries.csv", "motions.png",
                                  "summary.json"])
def test_signal_during_each_file_write(previous, scenarios, tmp_path, name):
    """The signal arrives as the file appears: the writing is finished (nothing is raised in
    the netCDF writer, so it cannot deadlock) and the complete new set is moved into place."""
    sig = RNG.choice([signal.SIGINT, signal.SIGTERM])
    out = _fresh_out(previous, tmp_path)
    proc = start_cli("simulate", BOAT, "--scenario", scenarios["demo"], "--out", out)

    def appeared():
        return any((d / name).exists() for d in _temp_dirs(out))

    if _wait_for(appeared, proc):
        proc.send_signal(sig)
    result = _outcome(proc, out, previous, sig, f"writing {name}")
    assert result == "completed"


@pytest.mark.parametrize("phase", ["start-up", "integration", "timeseries.nc"])
def test_second_signal_exits_at_once_leaving_the_previous_set(previous, scenarios, tmp_path,
                                                              phase):
    """Two SIGINTs: while the trim is being prepared (the first one ends the start-up, the
    second may find the process exiting), during the integration, and while a file is
    written."""
    out = _fresh_out(previous, tmp_path)
    scenario = scenarios["long"] if phase == "integration" else scenarios["demo"]
    proc = start_cli("simulate", BOAT, "--scenario", scenario, "--out", out)
    if phase == "start-up":
        assert _wait_for(lambda: _temp_dirs(out), proc)
    elif phase == "integration":
        assert _wait_for(lambda: _temp_dirs(out), proc)
        # into the integration, as in test_signal_during_integration_keeps_the_states
        time.sleep(RNG.uniform(10.0, 14.0))
    else:
        assert _wait_for(lambda: any((d / phase).exists() for d in _temp_dirs(out)), proc)
    proc.send_signal(signal.SIGINT)
    # apart by more than a chunk (CHUNK_WALL_S): two signals that arrive while the numba
    # kernel runs reach Python's handler as one, as a human's double Ctrl-C would not
    time.sleep({"start-up": 0.2, "integration": 0.5}.get(phase, 0.05))
    proc.send_signal(signal.SIGINT)
    t_signal = time.monotonic()
    result = _outcome(proc, out, previous, signal.SIGINT, f"double SIGINT, {phase}")
    # at once: no set is finished after the second; at start-up Python runs the handler only
    # when the C call in progress returns (numba loading a cached kernel: seconds when loaded)
    assert time.monotonic() - t_signal < (10.0 if phase == "start-up" else 3.0)
    assert result in ("previous", "interrupted", "completed")


def test_fresh_target_interrupted_at_start_up_is_not_created(scenarios, tmp_path):
    out = tmp_path / "new"
    proc = start_cli("simulate", BOAT, "--scenario", scenarios["demo"], "--out", out)
    assert _wait_for(lambda: _temp_dirs(out), proc)
    proc.send_signal(signal.SIGTERM)
    code, _, err = finish(proc)
    assert code == 143 and "Traceback" not in err, err
    assert not Path(out).exists() and leftovers(out) == []
