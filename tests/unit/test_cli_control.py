"""``dvpp modes --scenario`` and ``dvpp tune`` as subprocesses (docs/cli.md): the JSON keys,
the closed loop of the demo's LQR law, the snippet that tune writes, the usage errors."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.run import scenario_from_dict

REPO = Path(__file__).resolve().parents[2]
BOAT = REPO / "boats" / "ultime32.yaml"


def _dvpp(*args):
    return subprocess.run([sys.executable, "-m", "dvpp", *map(str, args)], capture_output=True,
                          text=True, cwd=REPO, timeout=900)


@pytest.mark.slow
def test_modes_with_a_scenario_prints_closed_loop_beside_open_loop():
    proc = _dvpp("modes", BOAT, "--scenario", REPO / "scenarios" / "heave_dirac_lqr.yaml",
                 "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    for key in ("modes", "stable", "open_loop_eigenvalues", "closed_loop_eigenvalues",
                "closed_loop_stable", "closed_loop_states", "closed_loop_modes"):
        assert key in out
    lam = np.array([complex(*p) for p in out["closed_loop_eigenvalues"]])
    assert out["closed_loop_stable"] is True and np.all(lam.real < 0)
    assert len(out["open_loop_eigenvalues"]) == len(lam)  # the LQR adds no state
    # the law moves the eigenvalues: the closed loop is not the open loop
    lam_open = np.array([complex(*p) for p in out["open_loop_eigenvalues"]])
    assert np.max(np.abs(np.sort_complex(lam) - np.sort_complex(lam_open))) > 0.1
    text = _dvpp("modes", BOAT, "--scenario", REPO / "scenarios" / "heave_dirac_lqr.yaml")
    assert "stable in closed loop: yes" in text.stdout


@pytest.mark.slow
def test_tune_writes_a_scenario_snippet_that_validates(tmp_path):
    out_file = tmp_path / "law.yaml"
    proc = _dvpp("tune", BOAT, "--scenario", REPO / "scenarios" / "heave_dirac.yaml",
                 "--out", out_file, "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    (design,) = out["designs"]
    assert all(re < 0 for re, _ in design["design_eigenvalues"])
    snippet = yaml.safe_load(out_file.read_text())
    assert snippet == out["snippet"]
    data = yaml.safe_load((REPO / "scenarios" / "heave_dirac.yaml").read_text()) | snippet
    law = scenario_from_dict(data).control[0]
    assert law.law == "lqr" and law.channels == design["channels"]
    np.testing.assert_allclose([[law.gains[c][k] for k in design["coordinates"]]
                                for c in design["channels"]], design["gain_si"], rtol=1e-9)


def test_modes_and_tune_need_a_wind_or_a_scenario():
    for cmd in ("modes", "tune"):
        proc = _dvpp(cmd, BOAT, "--tws", "20kn")
        assert proc.returncode == 2
        assert proc.stderr.strip().splitlines() == [
            "<command line>: --tws and --twa: required without --scenario"]


def test_tune_excursion_and_without_usage_errors():
    """``--excursion`` and ``--without`` refuse a bad item in one line naming the option (the
    --without check needs the trim's reduced coordinates: a yaw-locked scenario has no
    heading)."""
    heave_dirac = REPO / "scenarios" / "heave_dirac.yaml"
    cases = [
        (["--excursion", "heading=2"], "<command line>: --excursion: heading: "),
        (["--excursion", "drift=1deg"], "<command line>: --excursion: expected coordinate=value"),
        (["--excursion", "heave=0m"], "<command line>: --excursion: heave: must be above zero"),
        (["--without", "heading"], "<command line>: --without: coordinate(s) heading not among"),
    ]
    for args, start in cases:
        proc = _dvpp("tune", BOAT, "--scenario", heave_dirac, *args)
        assert proc.returncode == 2, (args, proc.stderr)
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(start), (args, lines)


def test_parse_excursions_reads_each_coordinate_in_its_unit():
    from dvpp.run import parse_excursions

    got = parse_excursions("heading=180deg, heave=0.2 m,sway_velocity=1kn,roll_rate=5deg/s")
    assert got == pytest.approx({"heading": np.pi, "heave": 0.2, "sway_velocity": 1852 / 3600,
                                 "roll_rate": np.radians(5.0)}, rel=1e-12)
    assert parse_excursions(None) is None
