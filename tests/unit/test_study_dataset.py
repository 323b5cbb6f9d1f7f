"""Study Dataset and CSV (dvpp.studies.dataset) from store rows: sweep dimensions, SI
coordinates with units, NaN and flags for missing values, failed and missing cases."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.studies.dataset import study_dataset, study_table, units_of
from dvpp.studies.spec import load_study

REPO = Path(__file__).resolve().parents[2]


def study(tmp_path, mode):
    data = {"name": "t", "boat": str(REPO / "boats" / "ultime32.yaml"),
            "scenario": str(REPO / "scenarios" / "heave_dirac.yaml"),
            "sweep": {"mode": mode, "parameters": [
                {"name": "cant", "path": "appendages[foil_starboard].cant",
                 "values": ["20 deg in", "25 deg in", "30 deg in"]},
                {"name": "span", "path": "appendages[rudder_central].elevator.span",
                 "scale": [1.0, 1.5, 2.0] if mode == "zip" else [1.0, 1.5]}]}}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return load_study(path)


def row(case, t=None, converged=None, status="done"):
    outputs = None if status == "failed" else {
        "heave_convergence_time_s": t, "heave_converged": converged,
        "heave_emergence_elements": "foil_starboard", "eigenvalues": [[-1.0, 2.0], [-0.5, 0.0]],
        "trim_boat_speed": 20.0}
    return {"case_id": case.case_id, "status": status, "inputs": case.inputs,
            "inputs_si": {"cant": np.radians(20 + 5 * case.index[0]),
                          "span": 2.0 * [1.0, 1.5, 2.0][case.index[1]]},
            "outputs": outputs, "error": "EquilibriumNotFound: x" if status == "failed" else None}


def test_product_sweep_gives_one_dimension_per_parameter(tmp_path):
    st = study(tmp_path, "product")
    rows = [row(st.cases[0], 9.4, True), row(st.cases[1], None, False),
            row(st.cases[2], status="failed")]  # cases 3-5 missing
    ds = study_dataset(st, rows)
    assert ds["heave_convergence_time_s"].dims == ("cant", "span")
    assert ds["heave_convergence_time_s"].shape == (3, 2)
    assert list(ds["cant"].values) == ["20 deg in", "25 deg in", "30 deg in"]
    assert ds["cant_si"].attrs["units"] == "rad"
    assert ds["cant_si"].values[0] == pytest.approx(np.radians(20))
    assert np.isnan(ds["cant_si"].values[2])  # only a missing case has that level
    assert ds["span_si"].attrs["units"] == "m" and ds["span_si"].values[1] == pytest.approx(3.0)
    assert ds["heave_convergence_time_s"].attrs["units"] == "s"
    t = ds["heave_convergence_time_s"].values
    assert t[0, 0] == pytest.approx(9.4) and np.isnan(t[0, 1]) and np.isnan(t[1, 0])
    assert ds["heave_converged"].values[0, 0] == 1 and ds["heave_converged"].values[0, 1] == 0
    assert ds["status"].values.tolist() == [["done", "done"], ["failed", "missing"],
                                            ["missing", "missing"]]
    assert ds["eigenvalue_real"].shape == (3, 2, 2)
    assert str(ds["heave_emergence_elements"].values[0, 0]) == "foil_starboard"
    ds.to_netcdf(tmp_path / "s.nc")  # writable as netCDF


def test_zip_sweep_gives_a_case_dimension_and_the_csv_one_row_per_case(tmp_path):
    st = study(tmp_path, "zip")
    ds = study_dataset(st, [row(c, 5.0 + n, True) for n, c in enumerate(st.cases)])
    assert ds["heave_convergence_time_s"].dims == ("case",)
    assert list(ds["span"].values) == [1.0, 1.5, 2.0]
    table = study_table(st, [row(st.cases[0], 5.0, True)])
    assert list(table["case_id"]) == ["0000", "0001", "0002"]
    assert list(table["status"]) == ["done", "missing", "missing"]
    assert "eigenvalues" not in table.columns


def test_units_from_key_names():
    assert units_of("heave_peak_speed_m_s") == "m/s"
    assert units_of("least_damped_real_1_s") == "1/s"
    assert units_of("heel_pos_leeway_amplitude_rad") == "rad"
    assert units_of("heave_peak_heave_m") == "m"
    assert units_of("heave_touchdown_count") == "1"
    assert units_of("istab_heave", {"istab_heave": "N/m"}) == "N/m"
