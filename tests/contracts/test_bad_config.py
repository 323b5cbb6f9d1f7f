"""Contract: every class of bad configuration gives ONE-line messages naming the key path.

Each test copies the valid fixtures of tests/data/config to a temporary folder,
breaks one thing and checks the exact error lines of ``check_files`` /
``run_check``.
"""

import shutil
from pathlib import Path

import pytest
import yaml

from dvpp.config import check_files, check_scenario_against_boat, load_boat, load_scenario, run_check
from dvpp.config.load import collect_issues

DATA = Path(__file__).resolve().parents[1] / "data" / "config"


@pytest.fixture
def folder(tmp_path, monkeypatch):
    """A copy of the fixtures; the cwd is the copy so that file labels are short."""
    shutil.copytree(DATA, tmp_path / "cfg")
    monkeypatch.chdir(tmp_path / "cfg")
    return tmp_path / "cfg"


def _edit(name: str, change, out: str = "bad.yaml") -> str:
    data = yaml.safe_load(Path(name).read_text())
    change(data)
    Path(out).write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def _boat_errors(change, base="minimal_boat.yaml") -> list[str]:
    return check_files(_edit(base, change))


def _scenario_errors(change, boat="full_boat.yaml", base="full_scenario.yaml") -> list[str]:
    return check_files(boat, _edit(base, change, "bad_scenario.yaml"))


# --------------------------------------------------------------------------- schema errors

def test_unknown_key_lists_allowed_keys(folder):
    assert _boat_errors(lambda d: d["mass"].update(cgx="3 m")) == [
        "bad.yaml: mass.cgx: unknown key (allowed: lightship, cg, gyradius, inertia, "
        "products_of_inertia, added_mass, linear_damping)"]


def test_unknown_added_mass_key(folder):
    errors = _boat_errors(lambda d: d["mass"].update(added_mass={"heave": "1 t", "heave_heave": "1 t"}))
    assert errors == ["bad.yaml: mass.added_mass.heave_heave: unknown key (allowed: surge, sway, heave, roll, "
                      "pitch, yaw, or a pair of two different dofs such as heave_pitch)"]


def test_missing_field(folder):
    assert _boat_errors(lambda d: d["sails"][0].pop("area")) == ["bad.yaml: sails[0].area: missing (required)"]
    assert _boat_errors(lambda d: d.pop("sail_sets")) == ["bad.yaml: sail_sets: missing (required)"]


def test_out_of_range_plain_number(folder):
    assert _boat_errors(lambda d: d["sails"][0].update(flat=1.4)) == [
        "bad.yaml: sails[0].flat: 1.4 is out of range (allowed 0 to 1)"]
    assert _boat_errors(lambda d: d["sails"][0].update(reef=0)) == [
        "bad.yaml: sails[0].reef: 0 is out of range (allowed > 0 and <= 1)"]


def test_out_of_range_quantity(folder):
    assert _boat_errors(lambda d: d["mass"].update(lightship="-2 t")) == [
        "bad.yaml: mass.lightship: '-2 t' is out of range (allowed > 0 kg)"]


def test_wrong_unit(folder):
    assert _boat_errors(lambda d: d["hulls"][0].update(lwl="12 kn")) == [
        "bad.yaml: hulls[0].lwl: expected a length (e.g. '12 m'), got '12 kn'"]


def test_bare_number_for_dimensional_value(folder):
    assert _boat_errors(lambda d: d["hulls"][0].update(lwl=10)) == [
        "bad.yaml: hulls[0].lwl: a length needs a unit, e.g. '10 m', got 10"]


def test_vector_with_wrong_length(folder):
    assert _boat_errors(lambda d: d["mass"].update(cg=["5 m", "0 m"])) == [
        "bad.yaml: mass.cg: expected a list of 3 values [x, y, z] such as ['12 m', '0 m', '1.2 m'], "
        "got a list of 2"]
    assert _boat_errors(lambda d: d["mass"]["cg"].__setitem__(1, "0 kg")) == [
        "bad.yaml: mass.cg[1]: expected a length (e.g. '12 m'), got '0 kg'"]


def test_bad_literal(folder):
    errors = _boat_errors(lambda d: d["appendages"][0].update(kind="keel"), base="full_boat.yaml")
    assert errors == ["bad.yaml: appendages[0].kind: must be one of 'l_foil', 't_rudder', 'board', got 'keel'"]


def test_several_errors_in_one_file_all_at_once(folder):
    Path("data/box_offsets.csv").write_text("x_m,z_m,half_breadth_m\n0,0,1\n0,1,1\n")  # 1 station

    def change(d):
        d["mass"]["cg"][0] = "5 kn"
        d["sails"][0]["flat"] = 2
        d["sails"][0].pop("effective_height")
        d["name_typo"] = 1
        d["hulls"][0]["name"] = "main"  # same name as the sail

    errors = _boat_errors(change)
    assert errors == [
        "bad.yaml: mass.cg[0]: expected a length (e.g. '12 m'), got '5 kn'",
        "bad.yaml: sails[0].effective_height: missing (required)",
        "bad.yaml: sails[0].flat: 2 is out of range (allowed 0 to 1)",
        "bad.yaml: name_typo: unknown key (allowed: name, description, environment, mass, point_masses, "
        "hulls, appendages, sails, windage, sail_sets, limits, sailing, actuators)",
        "bad.yaml: hulls[0].offsets: data/box_offsets.csv has 1 station(s); at least 2 stations "
        "(distinct x_m) are needed",
        "bad.yaml: sails[0].name: duplicate name 'main' (already used by hulls[0].name); "
        "element names must be unique",
    ]


# --------------------------------------------------------------------------- consistency errors

def test_exactly_one_of_gyradius_and_inertia(folder):
    assert _boat_errors(lambda d: d["mass"].pop("gyradius")) == [
        "bad.yaml: mass: give exactly one of gyradius, inertia (got neither)"]


def test_cg_outside_the_hulls(folder):
    assert _boat_errors(lambda d: d["mass"].update(cg=["12 m", "0 m", "0.5 m"])) == [
        "bad.yaml: mass.cg: lightship CG x = 12 m is outside the hulls (stations span x = 0 m to 10 m "
        "in the design frame)"]
    assert _boat_errors(lambda d: d["mass"].update(cg=["5 m", "-1.5 m", "0.5 m"])) == [
        "bad.yaml: mass.cg: lightship CG y = -1.5 m is beyond the outermost hull (|y| <= 1 m)"]


def test_duplicate_names(folder):
    errors = _boat_errors(lambda d: d["appendages"][1].update(name="foil_port"), base="full_boat.yaml")
    assert errors == ["bad.yaml: appendages[1].name: duplicate name 'foil_port' (already used by "
                      "appendages[0].name); element names must be unique"]


def test_unknown_sail_in_sail_set(folder):
    assert _boat_errors(lambda d: d["sail_sets"].update(upwind=["main", "genoa"])) == [
        "bad.yaml: sail_sets.upwind[1]: unknown sail 'genoa' (sails: main)"]


def test_panel_rules_and_rudder_angle(folder):
    def change(d):
        d["appendages"][0]["rudder_angle"] = "1 deg"
        d["appendages"][0]["blade"] = d["appendages"][2]["blade"]
        d["appendages"][1].pop("elevator")

    assert _boat_errors(change, base="full_boat.yaml") == [
        "bad.yaml: appendages[0].blade: not allowed (kind 'l_foil' uses shaft and tip)",
        "bad.yaml: appendages[0].rudder_angle: only allowed for kind 't_rudder', this is 'l_foil'",
        "bad.yaml: appendages[1].elevator: missing (required: kind 't_rudder' uses blade and elevator)",
    ]


@pytest.mark.parametrize(("csv", "message"), [
    (None, "file not found: data/box_offsets.csv"),
    ("x,z_m,half_breadth_m\n0,0,1\n",
     "data/box_offsets.csv line 1: wrong columns (missing x_m; unexpected 'x'); the header must be "
     "x_m,z_m,half_breadth_m"),
    ("x_m,z_m,half_breadth_m\n0,0,1\n0,1,1\n5,0,1\n5,1,1\n10,0,1\n",
     "data/box_offsets.csv line 6: station x_m = 10 has 1 point; at least 2 are needed"),
    ("x_m,z_m,half_breadth_m\n0,0,1\n0,1,-0.2\n10,0,1\n10,1,1\n",
     "data/box_offsets.csv line 3: half_breadth_m = -0.2 is negative (allowed >= 0)"),
    ("x_m,z_m,half_breadth_m\n0,1,1\n0,0,1\n10,0,1\n10,1,1\n",
     "data/box_offsets.csv line 3: station x_m = 0: z_m = 0 after 1; z must increase strictly within a station"),
    ("x_m,z_m,half_breadth_m\n0,0,1\n0,x,1\n10,0,1\n10,1,1\n",
     "data/box_offsets.csv line 3: z_m = 'x' is not a finite number"),
])
def test_bad_offsets_csv(folder, csv, message):
    if csv is None:
        Path("data/box_offsets.csv").unlink()
    else:
        Path("data/box_offsets.csv").write_text(csv)
    assert check_files("minimal_boat.yaml") == [f"minimal_boat.yaml: hulls[0].offsets: {message}"]


@pytest.mark.parametrize(("csv", "message"), [
    ("awa_deg,cl\n0,1\n90,1\n", "data/main_coefficients.csv line 1: wrong columns (missing cd); "
                                "the header must be awa_deg,cl,cd"),
    ("awa_deg,cl,cd\n0,1,0.1\n", "data/main_coefficients.csv has 1 data row(s); at least 2 are needed"),
    ("awa_deg,cl,cd\n0,1,0.1\n90,1,0.2\n90,1,0.3\n",
     "data/main_coefficients.csv line 4: awa_deg = 90 after 90; awa_deg must increase strictly"),
])
def test_bad_sail_csv(folder, csv, message):
    Path("data/main_coefficients.csv").write_text(csv)
    assert check_files("minimal_boat.yaml") == [f"minimal_boat.yaml: sails[0].coefficients: {message}"]


# --------------------------------------------------------------------------- file-level errors

def test_yaml_syntax_error_names_the_line(folder):
    Path("bad.yaml").write_text('name: x\nmass:\n  lightship: "2 t\n  cg: [1\n')
    errors = check_files("bad.yaml")
    assert len(errors) == 1
    assert errors[0].startswith("bad.yaml:5: YAML syntax error: ")
    assert "started on line 3" in errors[0]


def test_duplicate_yaml_key(folder):
    Path("bad.yaml").write_text("name: a\nname: b\n")
    assert check_files("bad.yaml") == [
        "bad.yaml:2: YAML syntax error: duplicate key 'name' (first given on line 1) (column 1)"]


def test_missing_file(folder):
    assert check_files("nope.yaml") == ["nope.yaml: file not found"]
    assert check_files("minimal_boat.yaml", "nope.yaml") == ["nope.yaml: file not found"]


# --------------------------------------------------------------------------- scenarios

def test_scenario_schema_errors(folder):
    def change(d):
        d["wind"]["tws"] = "20 m"
        d["simulation"]["dt"] = "0.1 s"
        d["dofs"]["locked"] = ["yaw", "yew"]
        d["perturbations"][0]["amount"] = "1 deg"
        d["perturbations"].append({"type": "kick", "at": "1 s"})

    assert _scenario_errors(change) == [
        "bad_scenario.yaml: wind.tws: expected a speed (e.g. '20 kn', '10 m/s'), got '20 m'",
        "bad_scenario.yaml: dofs.locked[1]: must be one of 'surge', 'sway', 'heave', 'roll', 'pitch', 'yaw', "
        "got 'yew'",
        "bad_scenario.yaml: simulation.dt: '0.1 s' is out of range (allowed > 0 s and <= 0.05 s)",
        "bad_scenario.yaml: perturbations[0].amount: expected a length (e.g. '12 m'), got '1 deg' "
        "(a heave amount is a length)",
        "bad_scenario.yaml: perturbations[5].type: must be one of 'dirac', 'impulse', 'control', got 'kick'",
    ]


def test_scenario_consistency_errors(folder):
    def change(d):
        d["wind"]["twd"] = "270 deg"
        d["simulation"]["record_every"] = "0.001 s"
        d["equilibrium"].pop("target_boat_speed")
        d["perturbations"][4].pop("duration")

    assert _scenario_errors(change) == [
        "bad_scenario.yaml: wind: give exactly one of twa, twd (got both)",
        "bad_scenario.yaml: equilibrium.target_boat_speed: missing (required when adjust is 'flat_for_boat_speed')",
        "bad_scenario.yaml: simulation.record_every: 0.001 s is shorter than dt = 0.01 s (allowed >= dt)",
        "bad_scenario.yaml: perturbations[4].duration: missing (required for kind 'ramp')",
    ]


def test_scenario_against_boat(folder):
    def change(d):
        d["sail_set"] = "downwind"
        d["settings"]["sails"]["genoa"] = {"flat": 0.5}
        d["perturbations"][3]["target"] = "main.rudder_angle"
        d["perturbations"][4]["target"] = "foil.flat"

    assert _scenario_errors(change) == [
        "bad_scenario.yaml: sail_set: unknown sail set 'downwind' (the boat has: upwind, main_only)",
        "bad_scenario.yaml: settings.sails.genoa: unknown sail 'genoa' (sails: main, jib)",
        "bad_scenario.yaml: perturbations[3].target: sail 'main' has no control 'rudder_angle' "
        "(allowed: flat, reef)",
        "bad_scenario.yaml: perturbations[4].target: unknown element 'foil' (sails: main, jib; "
        "appendages: foil_port, rudder, board)",
    ]
    boat, scenario = load_boat("full_boat.yaml"), load_scenario("bad_scenario.yaml")
    assert check_scenario_against_boat(boat, scenario)[0].startswith("bad_scenario.yaml: sail_set: ")


def test_rudder_angle_control_only_on_t_rudder(folder):
    errors = _scenario_errors(lambda d: d["perturbations"][3].update(target="foil_port.rudder_angle"))
    assert errors == ["bad_scenario.yaml: perturbations[3].target: l_foil 'foil_port' has no control "
                      "'rudder_angle' (allowed: rake, extension)"]


# --------------------------------------------------------------------------- run_check

def test_run_check_reports_errors_on_stderr_without_traceback(folder, capsys):
    bad = _edit("minimal_boat.yaml", lambda d: (d["hulls"][0].update(lwl="12 kn"), d["mass"].update(cgx=1)))
    assert run_check(bad) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.splitlines()
    assert lines == [
        "bad.yaml: mass.cgx: unknown key (allowed: lightship, cg, gyradius, inertia, products_of_inertia, "
        "added_mass, linear_damping)",
        "bad.yaml: hulls[0].lwl: expected a length (e.g. '12 m'), got '12 kn'",
    ]
    assert "Traceback" not in err and "pydantic" not in err and "http" not in err


def test_run_check_ok(folder, capsys):
    assert run_check("full_boat.yaml", "full_scenario.yaml") == 0
    out, err = capsys.readouterr()
    assert out.splitlines() == ["OK: full_boat.yaml is valid", "OK: full_scenario.yaml is valid"]
    assert err == ""


def test_warnings_do_not_fail_the_check(folder, capsys):
    def change(d):
        d["mass"]["lightship"] = "50 kg"  # (150 t would not float: an error, not a warning)
        d["sails"][0]["ce"] = ["5 m", "0 m", "-1 m"]

    bad = _edit("minimal_boat.yaml", change)
    errors, warnings = collect_issues(bad)
    assert errors == []
    assert warnings == [
        "bad.yaml: sails[0].ce: CE z = -1 m is below z = 0 m (the design waterline); a sail CE should be "
        "above the deck",
        "bad.yaml: mass.lightship: total mass 0.05 t (lightship + point masses) is outside the plausible "
        "range 0.1 t to 100 t",
    ]
    assert run_check(bad) == 0
    out, err = capsys.readouterr()
    assert out == "OK: bad.yaml is valid\n"
    assert err.splitlines() == [f"warning: {w}" for w in warnings]
    assert load_boat(bad).warnings == warnings
