"""The command line starts fast (issue 18 item 5): ``dvpp --help`` imports neither numba, scipy,
pint, pydantic nor xarray (a command's ``--help`` imports pydantic only, through typer);
``dvpp check`` and ``dvpp seakeeping`` import neither numba, scipy,
dask nor xarray. Each runs in a fresh interpreter (the modules a process imported are in
``sys.modules``); timings are bench figures (bench/run_bench.py cli_help_wall_s, check_wall_s),
never asserted here."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"
HEAVY = ("numba", "scipy", "xarray", "dask", "matplotlib", "pint", "pydantic")

# runs the CLI in-process and prints the top-level packages of HEAVY that it imported
PROBE = """
import json, sys
args, watched = json.loads(sys.argv[1]), set(json.loads(sys.argv[2]))
sys.argv = ["dvpp"] + args
from dvpp.cli import main
try:
    main()
except SystemExit:
    pass
heavy = sorted({m.split(".")[0] for m in sys.modules} & watched)
print("IMPORTED=" + json.dumps(heavy))
"""


def _imported(*args):
    proc = subprocess.run([sys.executable, "-c", PROBE, json.dumps([str(a) for a in args]),
                           json.dumps(HEAVY)], cwd=REPO, capture_output=True, text=True,
                          timeout=120, env={"PYTHONPATH": str(REPO / "src"), "PATH": "/usr/bin"})
    line = [x for x in proc.stdout.splitlines() if x.startswith("IMPORTED=")]
    assert line, (proc.stdout, proc.stderr)
    return set(json.loads(line[-1].split("=", 1)[1])), proc


def test_help_imports_nothing_heavy():
    imported, proc = _imported("--help")
    assert "Usage" in proc.stdout
    assert imported == set(), imported


@pytest.mark.parametrize("command", ["simulate", "study", "polar", "loads", "seakeeping"])
def test_command_help_imports_nothing_heavy(command):
    imported, proc = _imported(command, "--help")
    assert "Usage" in proc.stdout
    assert imported <= {"pydantic"}, imported  # typer's own option adapters import pydantic


def test_check_imports_neither_numba_nor_scipy():
    imported, proc = _imported("check", BOAT)
    assert f"OK: {BOAT} is valid" in proc.stdout, proc.stderr
    assert not imported & {"numba", "scipy", "xarray", "dask", "matplotlib"}, imported
    assert {"pint", "pydantic"} <= imported  # the check does validate with them


def test_seakeeping_imports_neither_numba_nor_scipy():
    imported, proc = _imported("seakeeping", "--speed", "30kn", "--period", "8s", "--json")
    assert json.loads(proc.stdout.split("IMPORTED=")[0])["wavelength_m"] > 0.0
    assert not imported & {"numba", "scipy", "xarray", "dask", "matplotlib"}, imported


def test_core_layout_is_cheap_and_the_cache_dir_still_set():
    """``import dvpp.core.layout`` does not import numba; numba imported afterwards uses the
    source-keyed cache directory of dvpp.core (its docstring)."""
    code = ("import sys, os; import dvpp.core.layout; print('numba' in sys.modules); "
            "import numba; print(numba.config.CACHE_DIR)")
    env = {"PYTHONPATH": str(REPO / "src"), "PATH": "/usr/bin", "HOME": "/tmp/dvpp-home",
           "DVPP_NUMBA_CACHE": "/tmp/dvpp-numba-root"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=env, timeout=120, check=True).stdout.split()
    assert out[0] == "False"
    assert out[1].startswith("/tmp/dvpp-numba-root/") and len(Path(out[1]).name) == 16
