"""The hostile file inputs of issue 23 as data, shared by the hostile-input suite
(tests/reliability/test_hostile_inputs.py) and the contract that ``check`` and ``simulate``
agree on them (tests/contracts/test_check_agrees_with_simulate.py).

Each case is ``(id, file, key path, value or raw text, expected key in the error line)``:
``file`` is 'boat' (boats/ultime32.yaml) or 'scenario' (the short demo scenario); the value
replaces the one at the key path (a tuple of keys and list indices); a value of
:class:`Raw` replaces the whole file's text.
"""

import copy
from pathlib import Path

import yaml
from reliability_helpers import BOAT, demo_scenario

REPO = Path(__file__).resolve().parents[2]
BOAT_DATA = yaml.safe_load(BOAT.read_text())


class Raw(str):
    """The whole text of the file (not a value at a key path)."""


class Literal(str):
    """A value written into the YAML text as it is (e.g. an integer of 5000 digits, which
    Python itself will not convert to text)."""


class Csv(str):
    """The text of a CSV table written beside the file as bad.csv; the key gets its name."""


PLACEHOLDER = "LITERAL-VALUE-HERE"
OFFSETS_1E300 = Csv("x_m,z_m,half_breadth_m\n0,0,0\n0,1,1e300\n10,0,0\n10,1,1\n")


def _nested(depth):
    return Raw("name: x\nmass: " + "[" * depth + "]" * depth + "\n")


# 'foil_port' is appendages[0] of ultime32 (its first L-foil)
CASES = [
    ("power_tower_mass", "boat", ("mass", "lightship"), "9**9**9 t", "mass.lightship"),
    ("power_of_ten_cg", "boat", ("mass", "cg", 0), "10**400 m", "mass.cg[0]"),
    ("huge_integer_strips", "boat", ("appendages", 0, "shaft", "n_strips"), Literal("9" * 5000),
     "appendages[0].shaft.n_strips"),
    ("span_1e300", "boat", ("appendages", 0, "shaft", "span"), "1e300 m",
     "appendages[0].shaft.span"),
    ("root_offset_1e300", "boat", ("appendages", 0, "root", 0), "1e300 m",
     "appendages[0].root[0]"),
    ("offsets_csv_1e300_m", "boat", ("hulls", 0, "offsets"), OFFSETS_1E300,
     "bad.csv line 3: half_breadth_m = '1e300' is beyond the physical bounds of a length"),
    ("length_beyond_10_km", "boat", ("hulls", 0, "lwl"), "11 km", "hulls[0].lwl"),
    ("long_quantity", "boat", ("mass", "lightship"), "1" * 200 + " t", "mass.lightship"),
    ("file_name_305_chars", "boat", ("hulls", 0, "offsets"), "d" * 305 + ".csv",
     "hulls[0].offsets"),
    ("nested_10000", "boat", (), _nested(10000), "boat.yaml:2: YAML syntax error: lists and mappings nested deeper"),
    ("tws_1e300_kn", "scenario", ("wind", "tws"), "1e300 kn", "wind.tws"),
    ("speed_beyond_200_kn", "scenario", ("wind", "tws"), "250 kn", "wind.tws"),
    ("dirac_1e6_m", "scenario", ("perturbations", 0, "amount"), "1e6 m",
     "perturbations[0].amount"),
    ("impulse_1e300_N", "scenario", ("perturbations", 0),
     {"type": "impulse", "at": "1 s", "duration": "0.1 s", "force": ["1e300 N", "0 N", "0 N"]},
     "perturbations[0].force[0]"),
    ("rake_step_1e6_deg", "scenario", ("perturbations", 0),
     {"type": "control", "at": "1 s", "target": "foil_port.rake", "value": "1e6 deg"},
     "perturbations[0].value"),
    ("dt_1e-6_s", "scenario", ("simulation",),
     {"duration": "300 s", "dt": "1e-6 s", "record_every": "0.05 s"}, "simulation.dt"),
    ("record_longer_than_run", "scenario", ("simulation", "record_every"), "1 h",
     "simulation.record_every"),
    ("duration_power", "scenario", ("simulation", "duration"), "9**9 s",
     "simulation.duration"),
]


def _dump(data, literal):
    text = yaml.safe_dump(data, sort_keys=False, width=10**6)
    return text.replace(PLACEHOLDER, literal) if literal is not None else text


def _set(data, path, value):
    if isinstance(value, Literal):
        value, literal = PLACEHOLDER, str(value)
    else:
        literal = None
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return literal


def write_case(folder, case):
    """(boat path, scenario path) of ``case`` in ``folder`` (the boat's CSV folder linked)."""
    _, target, path, value, _ = case
    folder.mkdir(parents=True, exist_ok=True)
    scenario = demo_scenario(folder / "scenario.yaml")
    boat = BOAT
    if isinstance(value, Csv):
        (folder / "bad.csv").write_text(str(value))
        value = "bad.csv"
    if target == "boat":
        (folder / "data").symlink_to(REPO / "boats" / "data")
        boat = folder / "boat.yaml"
        if isinstance(value, Raw):
            boat.write_text(str(value))
        else:
            data = copy.deepcopy(BOAT_DATA)
            boat.write_text(_dump(data, _set(data, path, value)))
    elif isinstance(value, Raw):
        scenario.write_text(str(value))
    else:
        data = yaml.safe_load(scenario.read_text())
        scenario.write_text(_dump(data, _set(data, path, value)))
    return boat, scenario
