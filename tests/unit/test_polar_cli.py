"""`dvpp polar` end to end on boats/yd41.yaml: each format written (hrosailing 0.12.0 reading
the routing files), the JSON's keys (issue 19 item 4), the four PNGs beside the file, the store
removed once the polar is complete, and bad input as one line with exit code 2.

The grid is solved once (a subprocess: the real command); the other formats are written from a
copy of a store of that grid with ``--resume`` (every row done: nothing is solved again).
"""

import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from dvpp import polar
from dvpp.cli import app
from dvpp.polar.driver import compute

REPO = Path(__file__).resolve().parents[2]
YD41 = REPO / "boats" / "yd41.yaml"
GRID = ["--tws", "8,14", "--twa", "40,90,150"]


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """A complete store of the GRID (as the CLI computes it) to be resumed from."""
    d = tmp_path_factory.mktemp("store") / "x.store"
    compute(YD41, [8.0, 14.0], [40.0, 90.0, 150.0], store_dir=d)
    return d


def _run(tmp_path, store, fmt, name):
    out = tmp_path / name
    shutil.copytree(store, tmp_path / f"{name}.store")
    result = CliRunner().invoke(app, ["polar", str(YD41), *GRID, "--out", str(out), "--format",
                                      fmt, "--resume"])
    assert result.exit_code == 0, result.output
    assert "0 TWS rows computed, 2 resumed" in " ".join(result.output.split())
    assert not (tmp_path / f"{name}.store").exists()  # complete: the store is removed
    return out, result


@pytest.mark.slow
def test_cli_end_to_end_json_and_plots(tmp_path):
    """The real command in a fresh process: first line at once, JSON and PNGs, exit 0."""
    out = tmp_path / "yd41.json"
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "dvpp", "polar", str(YD41), "--tws", "10",
                             "--twa", "60,120", "--out", str(out)], cwd=tmp_path,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = proc.stderr.readline()
    t_first = time.perf_counter() - t0
    rest, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    assert first.startswith(f"dvpp polar {YD41}"), first
    assert t_first < 5.0  # < 1 s on an idle machine (bench first_output); loose under load
    d = json.loads(out.read_text())
    assert d["tws_kn"] == [10.0] and d["twa_deg"] == [60.0, 120.0] and all(d["valid"][0])
    for name in ("polar", "vmg", "sails", "branches"):
        assert (tmp_path / f"yd41_{name}.png").stat().st_size > 1000
    assert not (tmp_path / "yd41.json.store").exists()
    assert "best VMG upwind" in rest and "outputs:" in rest


def test_json_contents(tmp_path, store):
    out, _ = _run(tmp_path, store, "json", "p.json")
    d = json.loads(out.read_text())
    assert d["tws_kn"] == [8.0, 14.0] and d["twa_deg"] == [40.0, 90.0, 150.0]
    keys = ("boat_speed_kn", "vmg_kn", "heel_deg", "leeway_deg", "ride_height_m", "branch",
            "sail_set", "valid", "reason", "active_limits", "stable_fixed_controls")
    for k in keys:
        assert np.shape(d[k]) == (2, 3), k
    for side in ("upwind", "downwind"):
        assert set(d[f"best_vmg_{side}"]) == {"twa_deg", "vmg_kn"}
        assert len(d[f"best_vmg_{side}"]["vmg_kn"]) == 2
    assert d["best_vmg_upwind"]["vmg_kn"][1] > 0 > d["best_vmg_downwind"]["vmg_kn"][1]
    assert all(v in (True, False) for row in d["stable_fixed_controls"] for v in row)
    assert all(r == "" for row in d["reason"] for r in row)  # every point valid here
    for k in ("trim_deg", "awa_deg", "aws_kn", "heading_twa_deg", "flat", "reef",
              "hulls_in_water"):
        assert k in d
    assert d["attrs"]["rule"] == "fastest" and "course" in d["attrs"]["twa_convention"]


@pytest.mark.parametrize("fmt,hro_fmt", [("opencpn", "opencpn"), ("qtvlm", "array")])
def test_hrosailing_reads_the_routing_files(tmp_path, store, fmt, hro_fmt):
    hro = pytest.importorskip("hrosailing.polardiagram")
    out, _ = _run(tmp_path, store, fmt, f"p_{fmt}.pol")
    pd = hro.from_csv(out, fmt=hro_fmt)
    np.testing.assert_array_equal(pd.wind_speeds, [8.0, 14.0])
    np.testing.assert_array_equal(pd.wind_angles, [40.0, 90.0, 150.0])
    mine = polar.read(out, fmt)
    np.testing.assert_allclose(pd.boat_speeds, mine["boat_speed_kn"].values.T, rtol=1e-5)
    assert (pd.boat_speeds > 3.0).all()


@pytest.mark.parametrize("fmt,name", [("netcdf", "p.nc"), ("csv", "p.csv"),
                                      ("expedition", "p.txt")])
def test_other_formats_read_back(tmp_path, store, fmt, name):
    out, _ = _run(tmp_path, store, fmt, name)
    back = polar.read(out, fmt)
    ref = polar.read(_run(tmp_path, store, "json", "ref.json")[0], "json")
    np.testing.assert_allclose(back["boat_speed_kn"].values, ref["boat_speed_kn"].values,
                               rtol=1e-5)
    assert back["valid"].values.all()


BAD = [
    (["--tws", "10:6"], "<command line>: --tws: empty range"),
    (["--twa", "30:200:10"], "<command line>: --twa: 190 deg is out of range"),
    (["--twa", "-10,30"], "<command line>: --twa: -10 deg is out of range"),
    (["--tws", "0,10"], "<command line>: --tws: 0 kn is out of range"),
    (["--tws", "10kg"], "<command line>: --tws:"),
    (["--sail-sets", "spinnaker"], "<command line>: --sail-sets: the boat has no sail set "
                                   "'spinnaker'; allowed: all, upwind, downwind"),
    (["--format", "xls"], "<command line>: --format: unknown polar format 'xls'"),
    (["--rule", "slowest"], "<command line>: --rule: expected one of fastest, fastest_stable"),
    (["--scheduler", "not an address"], "<command line>: --scheduler: expected the address"),
    (["--out", "/nonexistent/dir/p.json"], "<command line>: --out: its folder"),
]


@pytest.mark.parametrize("args,message", BAD)
def test_bad_input_is_one_line(tmp_path, args, message):
    result = CliRunner().invoke(app, ["polar", str(YD41), "--tws", "10", "--twa", "90",
                                      "--out", str(tmp_path / "p.json"), *args])
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert lines[-1].startswith(message), lines
    assert len(lines) == 2  # the first line ("dvpp polar BOAT: ... (loading)"), then the error
    assert "Traceback" not in result.output
    assert not list(tmp_path.iterdir())  # nothing written


def test_unreachable_scheduler_is_one_line(tmp_path):
    result = CliRunner().invoke(app, ["polar", str(YD41), "--tws", "10", "--twa", "90", "--out",
                                      str(tmp_path / "p.json"), "--scheduler",
                                      "tcp://127.0.0.1:9"])
    assert result.exit_code == 2, result.output
    last = result.output.strip().splitlines()[-1]
    assert last.startswith("<command line>: --scheduler: no dask scheduler answered"), last
    assert "Traceback" not in result.output


def test_missing_boat_is_a_config_error(tmp_path):
    result = CliRunner().invoke(app, ["polar", str(tmp_path / "none.yaml"), "--tws", "10",
                                      "--twa", "90"])
    assert result.exit_code == 2 and "Traceback" not in result.output
