"""The boat's 3D geometry for the viewers (``dvpp view``, ``dvpp play``), from its own files.

Everything here is in the body frame Rb (origin at the CG, xb forward, yb to port, zb up)
[m], the frame the packed model uses, so that a pose (x0, y0, z0, phi, theta, psi) from a
result places it in R0 with r_0 = x_cg + R_0b r_b, R_0b = Rz(psi) Ry(theta) Rx(phi)
(docs/conventions.md; dvpp.core.frames.rotation_matrix).

* **Hulls**: one ring per offsets station (dvpp.config.schema.Station), from the starboard
  sheer down to the keel and up to the port sheer (y = -b, then +b), every offsets point kept
  as a vertex, so the mesh passes through the boat file's sections exactly; consecutive rings
  are joined by triangles, and the first and last rings closed by a fan.
* **Appendages**: every panel of dvpp.elements.appendage.panels() as a flat trapezoid
  (leading edge a quarter chord ahead of the quarter-chord line, trailing edge three quarters
  aft), implanted by dvpp.elements.appendage.implantation() (yaw, cant) at its root. The
  vertices are exported *relative to the root*, before the run-time controls: the page turns
  them by the rudder angle about the first panel's axis, then by Ry(-rake), and slides them
  up that axis by (1 - extension) * L1, the operations of dvpp.core.appendage.place_strips,
  with the values the run recorded. :func:`place_appendage` does the same in numpy (tests).
* **Sails**: a flat triangle per sail of the set, of the sail's area and effective height,
  its luff vertical and its centroid at the CE (a triangle's centroid is a third of the way
  up and a third of the foot aft of the luff); the page sheets it about the luff by half the
  apparent wind angle (a picture, not a model: the loads use the coefficient tables).
"""

import math

import numpy as np

from dvpp.elements.appendage import implantation, inboard_sign, panels
from dvpp.elements.mass import mass_properties


def hull_mesh(hull, cg_design):
    """(vertices (n, 3) Rb [m], faces (m, 3) int, rings (n_station, n_ring) vertex indices).

    Ring k holds station k's offsets points, starboard side from the top to the keel, then
    port side from the keel to the top (the keel point once when its half breadth is 0).
    """
    offset = np.asarray(hull.position, dtype=float) - np.asarray(cg_design, dtype=float)
    raw = []
    for st in hull.stations:
        z = np.asarray(st.z, float)
        b = np.asarray(st.half_breadth, float)
        stbd = [(st.x, -bi, zi) for zi, bi in zip(z[::-1], b[::-1])]
        port = [(st.x, bi, zi) for zi, bi in zip(z, b)]
        if b[0] == 0.0:
            port = port[1:]  # the keel point is on the centreline: once
        raw.append(stbd + port)
    n_ring = max(len(r) for r in raw)
    rings_pts = []
    for r in raw:
        r = np.asarray(r, float)
        if len(r) < n_ring:  # stations of unequal size: resample along the ring's index
            s = np.linspace(0.0, 1.0, len(r))
            s_new = np.linspace(0.0, 1.0, n_ring)
            r = np.column_stack([np.interp(s_new, s, r[:, k]) for k in range(3)])
        rings_pts.append(r)
    verts = np.concatenate(rings_pts) + offset
    rings = np.arange(len(rings_pts) * n_ring).reshape(len(rings_pts), n_ring)
    faces = []
    for a, b in zip(rings[:-1], rings[1:]):
        for j in range(n_ring - 1):
            faces.append((a[j], a[j + 1], b[j]))
            faces.append((a[j + 1], b[j + 1], b[j]))
        faces.append((a[-1], a[0], b[-1]))  # the deck between the two sheer points
        faces.append((a[0], b[0], b[-1]))
    for ring in (rings[0], rings[-1]):  # transom and bow closed by a fan
        for j in range(1, n_ring - 1):
            faces.append((ring[0], ring[j], ring[j + 1]))
    return verts, np.asarray(faces, dtype=int), rings


def panel_corners(panel):
    """Leading/trailing edge corners of a panel in its root frame [m]: (4, 3) as
    (LE start, LE end, TE end, TE start); a symmetric panel (elevator) spans -span/2..+span/2."""
    s, c = np.asarray(panel.span_dir, float), np.asarray(panel.chord_dir, float)
    p0 = np.asarray(panel.start, float)
    if panel.symmetric:
        a, b = p0 - 0.5 * panel.span * s, p0 + 0.5 * panel.span * s
        ca, cb = panel.chord_tip, panel.chord_tip
    else:
        a, b = p0, p0 + panel.span * s
        ca, cb = panel.chord_root, panel.chord_tip
    return np.array([a - 0.25 * ca * c, b - 0.25 * cb * c, b + 0.75 * cb * c, a + 0.75 * ca * c])


def appendage_geometry(app, cg_design):
    """The page's description of an appendage: root [m, Rb], rudder axis, L1 [m], vertices
    relative to the root after implantation (Rb axes) and faces; the elevator's centre chord
    (its root) is added as two mid vertices."""
    impl = implantation(app)
    root_b = np.asarray(app.root, float) - np.asarray(cg_design, float)
    verts, faces, tips = [], [], {}
    pans = panels(app)
    for k, p in enumerate(pans):
        c = panel_corners(p)
        if p.symmetric:  # two trapezoids meeting at the centre chord
            centre = np.asarray(p.start, float)
            cd = np.asarray(p.chord_dir, float)
            le_c, te_c = centre - 0.25 * p.chord_root * cd, centre + 0.75 * p.chord_root * cd
            quad_pts = [c[0], le_c, te_c, c[3], c[1], c[2]]
            i0 = len(verts)
            verts += [impl @ q for q in quad_pts]
            faces += [(i0, i0 + 1, i0 + 2), (i0, i0 + 2, i0 + 3),
                      (i0 + 1, i0 + 4, i0 + 5), (i0 + 1, i0 + 5, i0 + 2)]
        else:
            i0 = len(verts)
            verts += [impl @ q for q in c]
            faces += [(i0, i0 + 1, i0 + 2), (i0, i0 + 2, i0 + 3)]
        # quarter-chord end of the panel (the tip of an L-foil is the end of its last panel)
        tips[k] = impl @ (np.asarray(p.start, float) + (0.0 if p.symmetric else p.span)
                          * np.asarray(p.span_dir, float))
    first = pans[0]
    return {
        "name": app.name, "kind": app.kind, "side": app.side,
        "root": root_b, "axis": impl @ np.asarray(first.span_dir, float), "l1": first.span,
        "verts": np.asarray(verts), "faces": np.asarray(faces, dtype=int),
        "qc_ends": [tips[k] for k in range(len(pans))],
        "y_in": inboard_sign(app.side),
    }


def control_rotation(axis, rudder, rake):
    """3x3 rotation of dvpp.core.appendage.control_rotation: the rudder angle [rad] about the
    unit ``axis`` (Rodrigues), then Ry(-rake) [rad]."""
    ax, ay, az = axis
    c, s, t = math.cos(rudder), math.sin(rudder), 1.0 - math.cos(rudder)
    r = np.array([[ax * ax * t + c, ax * ay * t - az * s, ax * az * t + ay * s],
                  [ax * ay * t + az * s, ay * ay * t + c, ay * az * t - ax * s],
                  [ax * az * t - ay * s, ay * az * t + ax * s, az * az * t + c]])
    cr, sr = math.cos(rake), math.sin(rake)
    ry = np.array([[cr, 0.0, -sr], [0.0, 1.0, 0.0], [sr, 0.0, cr]])
    return ry @ r


def place_appendage(geo, points_rel, rudder=0.0, rake=0.0, extension=1.0):
    """Points (n, 3) relative to the root placed in Rb [m] at the given controls (the page's
    placement, as dvpp.core.appendage.place_strips)."""
    rot = control_rotation(geo["axis"], rudder, rake)
    slide = -(1.0 - extension) * geo["l1"] * (rot @ geo["axis"])
    return geo["root"] + np.asarray(points_rel) @ rot.T + slide


def sail_geometry(sail, cg_design):
    """A sail as a flat triangle in Rb [m]: tack, head, clew; luff vertical, centroid at CE."""
    h = sail.effective_height
    foot = 2.0 * sail.area / h
    ce = np.asarray(sail.ce, float) - np.asarray(cg_design, float)
    x_luff = ce[0] + foot / 3.0
    z_foot = ce[2] - h / 3.0
    tack = np.array([x_luff, ce[1], z_foot])
    head = np.array([x_luff, ce[1], z_foot + h])
    clew = np.array([x_luff - foot, ce[1], z_foot])
    return {"name": sail.name, "kind": sail.kind, "verts": np.array([tack, head, clew]),
            "faces": np.array([[0, 1, 2]]), "ce": ce}


def boat_scene(boat, sail_names=None):
    """The boat's geometry in Rb (see the module docstring) as plain arrays.

    ``sail_names``: the sails to draw (the run's sail set); all the boat's sails by default.
    """
    cg = mass_properties(boat).cg_design
    hulls = []
    for h in boat.hulls:
        v, f, rings = hull_mesh(h, cg)
        hulls.append({"name": h.name, "verts": v, "faces": f, "rings": rings,
                      "position": np.asarray(h.position, float) - cg})
    apps = [appendage_geometry(a, cg) for a in boat.appendages]
    names = [s.name for s in boat.sails] if sail_names is None else list(sail_names)
    sails = [sail_geometry(boat.sail(n), cg) for n in names]
    return {"boat": boat.name, "cg_design": np.asarray(cg, float), "hulls": hulls,
            "appendages": apps, "sails": sails}


def scene_json(scene, digits=4):
    """JSON-able copy of :func:`boat_scene` (coordinates rounded to 10^-digits m)."""
    def conv(v):
        if isinstance(v, np.ndarray):
            return np.round(v, digits).tolist() if v.dtype.kind == "f" else v.tolist()
        if isinstance(v, dict):
            return {k: conv(x) for k, x in v.items()}
        if isinstance(v, (list, tuple)):
            return [conv(x) for x in v]
        if isinstance(v, float):
            return round(v, digits)
        return v
    return conv(scene)
