"""The wall-sided box boat of the tests (tests/conftest.py's ``box_boat`` fixture and the helpers
that build it by hand): its offsets, an inert sail table and its boat-file mapping.

A module of its own, not the conftest, so that tests import it by a name no other folder's
conftest.py shadows (pytest imports every conftest.py as ``conftest``).
"""

from pathlib import Path

import numpy as np
import yaml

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
