"""Study files (dvpp.studies.spec): key paths, sweeps, overrides, errors with key paths.

The tests write small study files next to copies of nothing: they point at the repository's
boats/ultime32.yaml and scenarios/heave_dirac.yaml, which are only read and validated here
(no model is built).
"""

from pathlib import Path

import pytest
import yaml

from dvpp.config import ConfigError
from dvpp.studies.spec import load_study, parse_path, scaled, validate_all, validate_case

REPO = Path(__file__).resolve().parents[2]
BOAT = str(REPO / "boats" / "ultime32.yaml")
SCENARIO = str(REPO / "scenarios" / "heave_dirac.yaml")


def write_study(tmp_path, sweep=None, **extra):
    data = {"name": "t", "boat": BOAT, "scenario": SCENARIO, "perturbations": ["heave"]}
    if sweep is not None:
        data["sweep"] = sweep
    data.update(extra)
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def errors_of(path):
    with pytest.raises(ConfigError) as exc:
        study = load_study(path)
        validate_all(study)
    return exc.value.lines


def test_parse_path_tokens():
    assert parse_path("appendages[foil_port].tip.angle") == [
        ("key", "appendages"), ("item", "foil_port"), ("key", "tip"), ("key", "angle")]
    assert parse_path("mass.cg[0]") == [("key", "mass"), ("key", "cg"), ("index", 0)]
    for bad in ("", "a..b", "[0]", "a.", "a b"):
        with pytest.raises(ValueError):
            parse_path(bad)


def test_scaled_keeps_the_unit_text():
    assert scaled("2.0 m", 1.5) == "3 m"
    assert scaled("25 deg in", 0.8) == "20 deg in"
    assert scaled(0.5, 2) == 1.0
    with pytest.raises(ValueError):
        scaled("full", 2.0)


def test_product_sweep_expands_every_combination_and_overrides(tmp_path):
    path = write_study(tmp_path, {"mode": "product", "parameters": [
        {"name": "cant", "path": ["appendages[foil_port].cant", "appendages[foil_starboard].cant"],
         "values": ["25 deg in", "30 deg in"]},
        {"path": "appendages[rudder_central].elevator.span", "scale": [0.5, 1.0, 1.5]}]})
    study = load_study(path)
    assert len(study.cases) == 6
    assert [c.case_id for c in study.cases] == [f"{n:04d}" for n in range(6)]
    last = study.cases[-1]
    assert last.inputs == {"cant": "30 deg in", "appendages_rudder_central_elevator_span": 1.5}
    boat, _ = validate_case(study, last)
    assert boat.appendage("foil_port").cant == pytest.approx(0.5235987755982988)
    assert boat.appendage("foil_starboard").cant == pytest.approx(0.5235987755982988)
    assert boat.appendage("rudder_central").elevator.span == pytest.approx(3.0)
    # the base file's other rudders are untouched
    assert boat.appendage("rudder_port").elevator.span == pytest.approx(1.6)


def test_zip_and_range_and_scenario_paths(tmp_path):
    path = write_study(tmp_path, {"mode": "zip", "parameters": [
        {"name": "cg_x", "path": "mass.cg[0]", "range": {"start": 11.4, "stop": 13.4, "num": 3,
                                                         "unit": "m"}},
        {"name": "ride", "path": "scenario.equilibrium.target_ride_height",
         "values": ["2.6 m", "2.8 m", "3.0 m"]}]})
    study = load_study(path)
    assert len(study.cases) == 3
    boat, scenario = validate_case(study, study.cases[2])
    assert boat.mass.cg[0] == pytest.approx(13.4)
    assert scenario.equilibrium.target_ride_height == pytest.approx(3.0)


def test_range_by_step_is_inclusive(tmp_path):
    path = write_study(tmp_path, {"parameters": [
        {"name": "cant", "path": "appendages[foil_starboard].cant",
         "range": {"start": 15, "stop": 35, "step": 5, "unit": "deg in"}}]})
    assert [c.inputs["cant"] for c in load_study(path).cases] == [
        "15 deg in", "20 deg in", "25 deg in", "30 deg in", "35 deg in"]


def test_a_key_of_the_schema_absent_from_the_file_can_be_set(tmp_path):
    # the rudders give no `extension` in ultime32.yaml; it is a key of the appendage schema
    path = write_study(tmp_path, {"parameters": [
        {"name": "ext", "path": "appendages[rudder_central].extension", "values": [0.5]}]})
    boat, _ = validate_case(load_study(path), load_study(path).cases[0])
    assert boat.appendage("rudder_central").extension == pytest.approx(0.5)


def test_unknown_paths_are_one_line_errors_naming_the_key_path(tmp_path):
    path = write_study(tmp_path, {"parameters": [
        {"path": "appendages[foil_nowhere].cant", "values": ["20 deg in"]},
        {"path": "appendages[foil_port].colour", "values": ["red"]},
        {"path": "mass.cg[7]", "values": ["1 m"]},
        {"path": "scenario.wind.speed", "values": ["20 kn"]},
        {"path": "appendages[board].extension", "scale": [0.5]}]})  # fine: given in the file
    lines = errors_of(path)
    assert len(lines) == 4, lines
    assert all(line.startswith(f"{path}: sweep.parameters[") for line in lines)
    assert "foil_nowhere" in lines[0] and "no item of that name" in lines[0]
    assert "colour" in lines[1] and "parameters[1].path" in lines[1]
    assert "[7]" in lines[2]
    assert "scenario.wind.speed" in lines[3]


def test_study_schema_errors_name_their_keys(tmp_path):
    path = write_study(tmp_path, {"mode": "grid", "parameters": []}, colour="red",
                       perturbations=["yaw"])
    lines = errors_of(path)
    text = "\n".join(lines)
    assert "sweep.mode" in text and "colour" in text and "perturbations[0]" in text
    assert all("\n" not in line for line in lines)


def test_a_bad_override_value_gives_the_config_error_prefixed_by_the_case(tmp_path):
    path = write_study(tmp_path, {"parameters": [
        {"name": "cant", "path": "appendages[foil_port].cant", "values": ["25 deg in", "25 deg"]}]})
    lines = errors_of(path)
    assert len(lines) == 1
    assert lines[0].startswith("case 0001 {'cant': '25 deg'}: ")
    assert "appendages[0].cant" in lines[0] and "ultime32.yaml" in lines[0]


def test_zip_needs_equal_lengths_and_one_source_of_levels(tmp_path):
    path = write_study(tmp_path, {"mode": "zip", "parameters": [
        {"name": "a", "path": "mass.cg[0]", "values": ["13 m", "14 m"]},
        {"name": "b", "path": "mass.cg[2]", "values": ["1 m"], "scale": [1.0]}]})
    text = "\n".join(errors_of(path))
    assert "sweep.parameters[1]" in text and "exactly one of values, range or scale" in text


def test_every_study_file_of_the_repository_parses_and_expands():
    files = sorted((REPO / "studies").glob("*.yaml"))
    names = {f.stem for f in files}
    assert {"pitch_elevator_area", "pitch_elevator_area_cg_aft", "rudder_split", "heave_cant",
            "shaft_length", "tip_angle", "radar_cant_board"} <= names
    for f in files:
        study = load_study(f)
        assert study.cases, f
        validate_all(study)


def test_perturbation_amounts_and_their_units(tmp_path):
    path = write_study(tmp_path, perturbations=[
        "heave", {"name": "heel_neg", "amount": "2 deg", "at": "3 s"}])
    specs = load_study(path).spec.perturbation_specs()
    assert [p.name for p in specs] == ["heave", "heel_neg"]
    assert specs[0].amount is None and specs[1].at == pytest.approx(3.0)
    from dvpp.studies.case import perturbation_triples

    triples = perturbation_triples(load_study(path))
    assert triples[0] == ("heave", None, 5.0)
    assert triples[1][1] == pytest.approx(0.03490658503988659)
    bad = write_study(tmp_path, perturbations=[{"name": "heave", "amount": "2 deg"},
                                               {"name": "pitch", "amount": "-1 deg"}])
    text = "\n".join(errors_of(bad))
    assert "perturbations[0]" in text and "length" in text
    assert "perturbations[1]" in text and "> 0" in text
