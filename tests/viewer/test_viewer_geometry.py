"""The geometry the viewers draw (dvpp.viz.scene) against the boat file, within 1 mm.

Expected values are computed here from the boat file's own numbers (offsets CSV, root, cant,
tip angle, spans) and the frame conventions of dvpp.elements.appendage's docstring (thesis
Appendix A), not from the code under test.
"""

import csv
import math

import numpy as np
import pytest

from dvpp.config import load_boat
from dvpp.elements.mass import mass_properties
from dvpp.viz.scene import boat_scene, place_appendage, scene_json

from pathlib import Path

BOAT = Path(__file__).resolve().parents[2] / "boats" / "ultime32.yaml"

MM = 1e-3  # [m] tolerance of the issue


@pytest.fixture(scope="module")
def boat():
    return load_boat(BOAT)


@pytest.fixture(scope="module")
def scene(boat):
    return boat_scene(boat)


def _offsets(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            rows.setdefault(float(r["x_m"]), []).append((float(r["z_m"]),
                                                         float(r["half_breadth_m"])))
    return rows


def test_hull_sections_pass_through_every_offsets_point(boat, scene):
    """Each station ring of each hull holds the offsets CSV's points of that station, on both
    sides, placed at the hull's position relative to the CG (within 1 mm, also after the
    page's rounding)."""
    cg = mass_properties(boat).cg_design
    page = scene_json(scene)
    for h, cfg, jh in zip(scene["hulls"], boat.hulls, page["hulls"]):
        table = _offsets(cfg.offsets)
        assert len(h["rings"]) == len(table)
        for ring, x in zip(h["rings"], sorted(table)):
            pts = h["verts"][ring]
            jpts = np.asarray(jh["verts"])[ring]
            for z, b in table[x]:
                for y in (b, -b):
                    want = np.array([x, y, z]) + np.asarray(cfg.position) - cg
                    d = np.min(np.linalg.norm(pts - want, axis=1))
                    dj = np.min(np.linalg.norm(jpts - want, axis=1))
                    assert d < MM and dj < MM, (cfg.name, x, z, y, d, dj)
            # nothing else on the ring: every vertex is an offsets point of that station
            assert np.allclose(pts[:, 0], x + cfg.position[0] - cg[0], atol=MM)


def _foil_expected(app, cg):
    """Elbow and tip (quarter-chord line) of an L-foil from the boat file (Appendix A)."""
    y_in = -1.0 if app.side == "port" else 1.0
    g, beta = app.cant, app.tip.angle
    root = np.asarray(app.root) - cg
    elbow = root + app.shaft.span * np.array([0.0, y_in * math.sin(g), -math.cos(g)])
    y_t = y_in if app.tip.direction == "inboard" else -y_in
    a = beta - g if app.tip.direction == "inboard" else beta + g
    tip = elbow + app.tip.span * np.array([0.0, y_t * math.sin(a), math.cos(a)])
    return elbow, tip


def test_foil_tips_at_cant_and_tip_angle(boat, scene):
    """The L-foils' elbow and tip at the boat file's cant (25 deg in) and tip angle (115 deg):
    the tip level (beta - Gamma = 90 deg), pointing inboard, within 1 mm."""
    cg = mass_properties(boat).cg_design
    n = 0
    for app, geo in zip(boat.appendages, scene["appendages"]):
        if app.kind != "l_foil":
            continue
        elbow, tip = _foil_expected(app, cg)
        got_elbow = geo["root"] + geo["qc_ends"][0]
        got_tip = geo["root"] + geo["qc_ends"][1]
        assert np.linalg.norm(got_elbow - elbow) < MM
        assert np.linalg.norm(got_tip - tip) < MM
        assert abs(tip[2] - elbow[2]) < MM  # level tip: beta - Gamma = 90 deg
        assert abs(tip[1]) < abs(elbow[1])  # inboard
        # the drawn planform: leading edge a quarter chord ahead of the tip's quarter chord
        le_tip = geo["root"] + geo["verts"][5]
        assert np.linalg.norm(le_tip - (tip + np.array([0.25 * app.tip.chord_tip, 0, 0]))) < MM
        n += 1
    assert n == 2


def test_t_rudder_elevators_span_the_blade_tip(boat, scene):
    """Each elevator's tips are +-span/2 along yb at the blade's tip, leading edges a quarter
    of the tip chord ahead (incidence 1 deg: within 1 mm of level at 0.07 m chord offsets)."""
    cg = mass_properties(boat).cg_design
    for app, geo in zip(boat.appendages, scene["appendages"]):
        if app.kind != "t_rudder":
            continue
        blade_tip = np.asarray(app.root) - cg + np.array([0.0, 0.0, -app.blade.span])
        assert np.linalg.norm(geo["root"] + geo["qc_ends"][0] - blade_tip) < MM
        ys = geo["root"][1] + geo["verts"][4:, 1]
        assert np.isclose(np.max(np.abs(ys - blade_tip[1])), 0.5 * app.elevator.span,
                          atol=MM)


def test_controls_move_the_drawn_appendage_as_the_model_does(boat, scene):
    """Rake turns the foil about yb at its root (tip forward for a positive rake, the drawn
    tip at the rotated position within 1 mm); a retraction slides it up its shaft by
    (1 - extension) L1; a rudder angle turns the blade's trailing edge to port."""
    geo = next(g for g in scene["appendages"] if g["name"] == "foil_starboard")
    tip_rel = geo["qc_ends"][1]
    rake = math.radians(3.0)
    placed = place_appendage(geo, [tip_rel], rake=rake)[0]
    c, s = math.cos(rake), math.sin(rake)
    want = geo["root"] + np.array([c * tip_rel[0] - s * tip_rel[2], tip_rel[1],
                                   s * tip_rel[0] + c * tip_rel[2]])
    assert np.linalg.norm(placed - want) < MM
    assert placed[0] > geo["root"][0] + tip_rel[0]  # tip forward
    up = place_appendage(geo, [tip_rel], extension=0.25)[0]
    np.testing.assert_allclose(up - (geo["root"] + tip_rel), -0.75 * geo["l1"] * geo["axis"],
                               atol=MM)
    rud = next(g for g in scene["appendages"] if g["name"] == "rudder_central")
    te = rud["verts"][3]  # trailing edge at the root
    moved = place_appendage(rud, [te], rudder=math.radians(5.0))[0]
    assert moved[1] > rud["root"][1] + te[1] + 0.01  # trailing edge to port


def test_sails_of_area_and_height_centred_on_the_ce(boat, scene):
    """Each sail triangle has the sail's area and effective height, centroid at its CE."""
    cg = mass_properties(boat).cg_design
    for sail, geo in zip(boat.sails, scene["sails"]):
        v = geo["verts"]
        area = 0.5 * np.linalg.norm(np.cross(v[1] - v[0], v[2] - v[0]))
        assert area == pytest.approx(sail.area, rel=1e-9)
        assert v[1, 2] - v[0, 2] == pytest.approx(sail.effective_height)
        np.testing.assert_allclose(v.mean(axis=0), np.asarray(sail.ce) - cg, atol=MM)
