"""Shared fixtures: small boats written to tmp_path as YAML + CSV and loaded with load_boat.

``box_boat(**sections)`` builds a one-hull boat on a wall-sided box (L x B x D, flat bottom,
vertical sides: its waterplane area is exactly L B at every draught below D) and a sail whose
coefficient table is all zeros, so that it is inert; any top-level section of the boat file
can be given to replace the default one (a dict, in the YAML's own unit strings). Its hull has
``dynamic_lift: none``.
"""

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.config import load_boat

REPO = Path(__file__).resolve().parents[1]
BOX_L, BOX_B, BOX_D = 10.0, 2.0, 1.5  # [m]


def box_offsets_csv(length=BOX_L, beam=BOX_B, depth=BOX_D, n_stations=5, n_points=4):
    """Offsets of a wall-sided box, keel (flat bottom) at z = 0, x from 0 to ``length``."""
    lines = ["x_m,z_m,half_breadth_m"]
    for x in np.linspace(0.0, length, n_stations):
        for z in np.linspace(0.0, depth, n_points):
            lines.append(f"{x:.6g},{z:.6g},{0.5 * beam:.6g}")
    return "\n".join(lines) + "\n"


ZERO_SAIL_CSV = "awa_deg,cl,cd\n0,0,0\n90,0,0\n180,0,0\n"

BOX_BOAT = {
    "name": "box",
    "mass": {"lightship": "2 t", "cg": ["5 m", "0 m", "0.3 m"],
             "gyradius": ["0.8 m", "2.5 m", "2.6 m"]},
    "hulls": [{
        "name": "hull", "position": ["0 m", "0 m", "0 m"], "offsets": "data/box.csv",
        "lwl": "10 m", "form_factor": 0.0,
        "residuary": {"froude": [0.0, 1.0], "rr_over_weight": [0.0, 0.0]},
        # the box's tests compare with closed forms built on the boat file's own added mass;
        # the 2D+t planing model (a high-speed theory whose sectional added mass would add to
        # it, docs/models.md §12.3) is off here and tested on its own
        "dynamic_lift": "none",
    }],
    "sails": [{"name": "main", "kind": "main", "area": "1 m^2", "ce": ["5 m", "0 m", "3 m"],
               "coefficients": "data/zero_sail.csv", "effective_height": "3 m"}],
    "sail_sets": {"upwind": ["main"]},
}


def write_yaml(path, data):
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture
def box_boat(tmp_path):
    """Factory: ``box_boat(**sections) -> BoatConfig`` (see module docstring)."""
    counter = [0]

    def make(**sections):
        counter[0] += 1
        folder = tmp_path / f"boat{counter[0]}"
        (folder / "data").mkdir(parents=True)
        (folder / "data" / "box.csv").write_text(box_offsets_csv())
        (folder / "data" / "zero_sail.csv").write_text(ZERO_SAIL_CSV)
        data = copy.deepcopy(BOX_BOAT)
        data.update(copy.deepcopy(sections))
        return load_boat(write_yaml(folder / "boat.yaml", data))

    return make


@pytest.fixture(scope="session")
def ultime32():
    """The example boat of the repository (boats/ultime32.yaml)."""
    return load_boat(REPO / "boats" / "ultime32.yaml")
