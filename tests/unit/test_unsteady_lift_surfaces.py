"""Lifting surfaces that carry the circulation lag (dvpp.elements.unsteady_lift)."""

from pathlib import Path

import pytest

from dvpp.config import load_boat
from dvpp.elements.appendage import panels
from dvpp.elements.unsteady_lift import lag_chords, lag_surfaces, mean_aerodynamic_chord

REPO = Path(__file__).resolve().parents[2]


def test_mac_of_a_trapezoid():
    boat = load_boat(REPO / "boats" / "ultime32.yaml")
    for app in boat.appendages:
        for p in panels(app):
            cr, ct = p.chord_root, p.chord_tip
            lam = ct / cr
            # textbook MAC 2/3 cr (1 + lam + lam^2) / (1 + lam)
            assert mean_aerodynamic_chord(p) == pytest.approx(
                2.0 / 3.0 * cr * (1 + lam + lam * lam) / (1 + lam), rel=1e-14)
            assert min(cr, ct) <= mean_aerodynamic_chord(p) <= max(cr, ct)


def test_every_panel_is_one_surface_with_two_states():
    boat = load_boat(REPO / "boats" / "ultime32.yaml")
    surf = lag_surfaces(boat.appendages)
    n_panels = sum(len(panels(a)) for a in boat.appendages)
    assert len(surf) == n_panels == len(lag_chords(boat.appendages))
    assert [s.state0 for s in surf] == list(range(0, 2 * n_panels, 2))
    for app in boat.appendages:
        mine = [s for s in surf if s.appendage == app.name]
        assert sum(s.n_strips for s in mine) == sum(p.n_strips for p in panels(app))
        assert mine[0].strip0 == 0 and (len(mine) == 1 or mine[1].strip0 == mine[0].n_strips)
