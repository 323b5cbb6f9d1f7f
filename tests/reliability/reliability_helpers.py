"""Shared helpers of the reliability tests (issue 9): small boat files, scenario files, the CLI
in a subprocess under a watchdog, and the check that an output directory holds one complete,
valid output set."""

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr
import yaml
from box_boat import BOX_BOAT, ZERO_SAIL_CSV, box_offsets_csv  # the box boat of the tests

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
DEMO = REPO / "scenarios" / "heave_dirac.yaml"
OUTPUTS = ("timeseries.nc", "timeseries.csv", "summary.json", "motions.png",
           "element_loads.png")
STATUSES = ("completed", "stopped_by_event", "interrupted")
PNG = b"\x89PNG\r\n\x1a\n"
WATCHDOG_S = 240.0  # a hung process fails the test after this long (numba cache warm)
# The first run of a clean clone compiles every numba kernel into the on-disk cache: 3-6 min on
# a quiet 2-core machine, much longer while the other test worker compiles too. That run is the
# set-up of the signal tests, not one of them, so it gets this limit instead of the watchdog.
COLD_START_S = 1800.0


def write_box_boat(folder, offsets_csv=None, **sections):
    """The one-hull box boat of tests/conftest.py as files in ``folder``; returns boat.yaml."""
    (folder / "data").mkdir(parents=True, exist_ok=True)
    (folder / "data" / "box.csv").write_text(offsets_csv or box_offsets_csv())
    (folder / "data" / "zero_sail.csv").write_text(ZERO_SAIL_CSV)
    data = copy.deepcopy(BOX_BOAT)
    data.update(copy.deepcopy(sections))
    path = folder / "boat.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def demo_scenario(path, duration="4 s", record_every="0.05 s", **changes):
    """scenarios/heave_dirac.yaml with another duration / record interval (and changes)."""
    data = yaml.safe_load(DEMO.read_text())
    data["simulation"]["duration"] = duration
    data["simulation"]["record_every"] = record_every
    data["perturbations"][0]["at"] = "1 s"
    data.update(changes)
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def cli_env():
    env = dict(os.environ, PYTHONPATH=str(REPO / "src"))
    env.pop("COLUMNS", None)
    return env


def start_cli(*args):
    """``python -m dvpp ARGS`` as a subprocess (stdout and stderr captured)."""
    return subprocess.Popen([sys.executable, "-m", "dvpp", *map(str, args)], cwd=REPO,
                            env=cli_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def finish(proc, timeout=WATCHDOG_S):
    """(exit code, stdout, stderr); a process still alive after ``timeout`` fails the test."""
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"dvpp hung: still running after {timeout:.0f} s (watchdog)")
    return proc.returncode, out, err


def run_cli(*args, timeout=WATCHDOG_S):
    return finish(start_cli(*args), timeout)


def strict_json(text):
    def refuse(name):
        raise ValueError(f"non-finite number {name} in JSON")
    return json.loads(text, parse_constant=refuse)


def leftovers(out):
    """Temporary directories of dvpp output sets left beside ``out``."""
    return sorted(p.name for p in Path(out).parent.iterdir()
                  if p.name.startswith(f".{Path(out).name}.tmp-"))


def assert_complete_set(out, variables=None):
    """``out`` holds exactly one complete, valid output set; returns its summary.

    Every file present and non-empty; summary.json strict JSON with a known status and the
    time reached; timeseries.nc opens, has every variable of ``variables`` (if given), each with
    units and frame, and ends at the time reached; the CSV has one row per sample.
    """
    out = Path(out)
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUTS), list(out.iterdir())
    for name in OUTPUTS:
        assert (out / name).stat().st_size > 0, name
    for name in ("motions.png", "element_loads.png"):
        assert (out / name).read_bytes()[:8] == PNG, name
    s = strict_json((out / "summary.json").read_text())
    assert s["status"] in STATUSES
    with xr.open_dataset(out / "timeseries.nc") as ds:
        if variables is not None:
            assert set(ds.data_vars) == set(variables)
        for name in ds.data_vars:
            assert "units" in ds[name].attrs and "frame" in ds[name].attrs, name
        t = ds["time"].values
        assert abs(float(t[-1]) - s["simulated_time_s"]) < 1e-6
        n = ds.sizes["time"]
        assert ds.attrs["status"] in ("completed", "interrupted", "nan", "capsize", "pitchpole")
    with open(out / "timeseries.csv") as f:
        assert sum(1 for _ in f) == n + 1
    return s


def key_paths(node, prefix=()):
    """Every key path of a YAML-like structure (mappings and list items), leaves and branches,
    the empty path first."""
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from key_paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from key_paths(v, prefix + (i,))
