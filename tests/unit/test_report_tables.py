"""studies/report_tables.py (the report's tables from a study.csv): not-converged times print
as the thesis's infinity, failed cases carry their message, angles are in degrees."""

import math
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "studies"))
import report_tables  # noqa: E402


def write_study(tmp_path):
    d = tmp_path / "heave_cant"
    d.mkdir()
    rows = [
        {"case_id": "0000", "status": "done", "cant": "22.5 deg in", "cant_si": math.radians(22.5),
         "trim_boat_speed": 22.0, "trim_leeway": math.radians(3.62), "trim_heel": math.radians(-0.09),
         "trim_flat": 0.308, "istab_heave": 1.54e5, "least_damped_real_1_s": 0.02,
         "least_damped_imag_1_s": 0.1, "least_damped_decay_time_s": None,
         "least_damped_name": "sway-surge", "heave_convergence_time_s": None,
         "heave_converged": False, "heave_status": "completed",
         "heave_leeway_amplitude_rad": math.radians(3.71), "heave_touchdown_count": 3,
         "heave_touchdown_elements": "central,float_port,float_starboard",
         "heave_touchdown_first_s": 32.2, "heave_emergence_count": 0},
        {"case_id": "0001", "status": "done", "cant": "27.5 deg in", "cant_si": math.radians(27.5),
         "trim_boat_speed": 21.7, "trim_leeway": math.radians(4.12), "trim_heel": math.radians(2.16),
         "trim_flat": 0.333, "istab_heave": 1.49e5, "least_damped_real_1_s": -0.119,
         "least_damped_imag_1_s": 0.0, "least_damped_decay_time_s": 8.4,
         "least_damped_name": "sway", "heave_convergence_time_s": 31.8,
         "heave_converged": True, "heave_status": "completed",
         "heave_leeway_amplitude_rad": math.radians(0.57), "heave_touchdown_count": 0,
         "heave_emergence_count": 0},
        {"case_id": "0002", "status": "failed", "cant": "17.5 deg in", "cant_si": math.radians(17.5),
         "error": "EquilibriumNotFound: no equilibrium found on the flying branch"},
    ]
    pd.DataFrame(rows).to_csv(d / "study.csv", index=False)
    return tmp_path


def test_tables_from_a_study_csv(tmp_path):
    text = report_tables.report("heave_cant", write_study(tmp_path))
    lines = text.splitlines()
    row0 = next(ln for ln in lines if ln.startswith("| 0000 | 22.5 deg in | inf"))
    assert "3.71" in row0 and "3: central,float_port,float_starboard (first 32.2 s)" in row0
    row1 = next(ln for ln in lines if ln.startswith("| 0001 | 27.5 deg in | 31.8"))
    assert "0.57" in row1
    trim0 = next(ln for ln in lines if ln.startswith("| 0000 | 22.5 deg in | 42.8"))  # 22 m/s in kn
    assert "| -0.09 |" in trim0 and "| 154 |" in trim0 and "+0.020 ± 0.10i" in trim0
    assert "∞ (growing)" in trim0
    assert "- case 0002 (cant=17.5 deg in): EquilibriumNotFound: no equilibrium found" in text
    assert "2 of 3 cases done" in text


def test_a_missing_study_says_how_to_make_it(tmp_path):
    assert "run `make studies`" in report_tables.report("tip_angle", tmp_path)
