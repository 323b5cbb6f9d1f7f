"""Shared fixtures: small boats written to tmp_path as YAML + CSV and loaded with load_boat.

``box_boat(**sections)`` builds a one-hull boat on a wall-sided box (L x B x D, flat bottom,
vertical sides: its waterplane area is exactly L B at every draught below D) and a sail whose
coefficient table is all zeros, so that it is inert; any top-level section of the boat file
can be given to replace the default one (a dict, in the YAML's own unit strings). Its hull has
``dynamic_lift: none``.
"""

import copy

import pytest

from dvpp.config import load_boat

from box_boat import (BOX_B, BOX_BOAT, BOX_D, BOX_L, REPO, ZERO_SAIL_CSV,  # noqa: F401
                      box_offsets_csv, write_yaml)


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
