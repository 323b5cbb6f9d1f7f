"""`dvpp study` refusals that need no case to run: configuration errors (exit 2, one line
each with its key path, no traceback), a non-empty store without --resume, and a resume whose
boat or scenario changed since the store was written (config hashes differ)."""

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from dvpp.cli import app
from dvpp.run import run_study
from dvpp.studies.store import Store, StoreMismatch

REPO = Path(__file__).resolve().parents[2]


def write_study(tmp_path, **sweep):
    data = {"name": "t", "boat": str(REPO / "boats" / "ultime32.yaml"),
            "scenario": str(REPO / "scenarios" / "heave_dirac.yaml"), "perturbations": ["heave"],
            "duration": "10 s", "sweep": sweep or {"parameters": [
                {"name": "cant", "path": "appendages[foil_starboard].cant",
                 "values": ["25 deg in"]}]}}
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_config_errors_exit_2_with_key_paths(tmp_path):
    path = write_study(tmp_path, mode="zip", parameters=[
        {"path": "appendages[foil_port].cant", "values": ["25 deg"]},
        {"path": "appendages[foil_nowhere].cant", "values": ["25 deg in"]}])
    result = CliRunner().invoke(app, ["study", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    text = result.output
    assert "sweep.parameters[1].path" in text and "foil_nowhere" in text
    assert "Traceback" not in text
    assert not (tmp_path / "o" / "study.sqlite").exists()  # nothing ran


def test_bad_override_value_exits_2_before_anything_runs(tmp_path):
    path = write_study(tmp_path, parameters=[
        {"name": "cant", "path": "appendages[foil_port].cant", "values": ["25 deg"]}])
    result = CliRunner().invoke(app, ["study", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "case 0000 {'cant': '25 deg'}: " in result.output
    assert "appendages[0].cant" in result.output


def _store_with_one_done_case(path, out, config_hash):
    with Store(out) as s:
        s.init_study("t", path.read_text(), resume=False)
        s.write({"case_id": "0000", "status": "done", "inputs": {"cant": "25 deg in"},
                 "config_hash": config_hash, "outputs": {"x": 1.0}})


def test_a_non_empty_store_needs_resume(tmp_path):
    path = write_study(tmp_path)
    _store_with_one_done_case(path, tmp_path / "o", "h")
    result = CliRunner().invoke(app, ["study", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and "--resume" in result.output


def test_resume_refuses_cases_computed_from_other_files(tmp_path):
    path = write_study(tmp_path)
    _store_with_one_done_case(path, tmp_path / "o", "a hash of another boat")
    with pytest.raises(StoreMismatch, match="config hash differs"):
        run_study(path, tmp_path / "o", workers=1, resume=True)
