"""AVL (vortex-lattice) geometry of a dvpp appendage, built from its packed strip table.

AVL runs through optvl (the Python/Fortran AVL of the MDO Lab, ``optvl==2.5.0``, AVL 3.5x
numerics; M. Drela & H. Youngren, *AVL 3.x User Primer*, MIT). This module turns the strips
of one appendage (columns of dvpp.core.layout) into an optvl input dict; dvpp.surfaces.avl
sweeps it into a response table, tests/validation/avl_appendages.py compares it with dvpp's
lifting line.

Geometry (independent of how dvpp implants the appendage)
----------------------------------------------------------
The strips are split into panels (runs of consecutive strips with the same span direction
S_SX..S_SZ); each panel is one AVL SURFACE whose SECTIONs sit at the panel ends and at the
chord breaks (e.g. the centre of a tapered T-rudder elevator). The strip centre S_X.. is the
quarter-chord point, so a section's leading edge is ``r_c/4 - c/4 * x_e`` with x_e the chord
direction S_CX.. (aft); the chord at a section is the linear fit of the strip chords on that
side of the section; the incidence Ainc is the angle of x_e out of the AVL x axis about the
section's spanwise axis (AVL rotates the camber line about it, leading edge up for Ainc > 0).
All panels of an appendage are one AVL COMPONENT (no finite vortex core between the shaft and
the tip, or the blade and the elevator, AVL 3.x User Primer, "COMPONENT"). Sections are flat
plates (AVL's default camber line: thin-aerofoil slope 2 pi); CLAF = a0 / (2 pi) scales the
section slope to dvpp's a0. Lattice: ``SPAN_DENSITY`` = 8 spanwise vortices per metre of panel,
cosine-spaced on every interval between sections (Sspace = 1 per section: dense at the panel
ends, at the elbow, at the T junction and at a cut by the free surface; uniform on an interval
of fewer than 4 vortices), and ``N_CHORD`` = 8
cosine-spaced chordwise vortices (Cspace = 1); doubling either changes the ultime32 slopes and
induced drag by < 0.5 % (tests/validation/test_avl_appendages.py).

Axes (read this before touching a sign)
---------------------------------------
AVL geometry axes: x aft, y right (starboard), z up. dvpp body axes Rb: x forward, y port, z up.
The two differ by a rotation of 180 deg about z (both right-handed):
``(x, y, z)_AVL = (-x_b, -y_b, z_b)`` for points, vectors, forces and moments alike.
AVL's freestream is V (cos a cos b, -sin b, sin a cos b) in its geometry axes (alpha: flow from
below, beta: flow from the right, i.e. from starboard), hence in Rb the water moves relative to
the boat along (-cos a cos b, +sin b, sin a cos b). Forces are read from AVL's geometry-axis
totals CFTOT and CMTOT (CASE_R; moments about XYZref, CMTOT normalised by Bref, Cref, Bref),
not from the printed "body axes" CX, CY, CZ (X forward, Z down).

Free surface
------------
AVL's Z-symmetry plane z = Zsym (iZsym): 0 none, -1 negative image (antisymmetric: the free
surface at high Froude number, where the disturbance potential vanishes), +1 positive image
(a wall).
"""

import math
from dataclasses import dataclass, field

import numpy as np

from dvpp.core.layout import (A_NSTRIP, A_PX, A_PY, A_PZ, A_STRIP0, S_AREA, S_CHORD, S_CX,
                              S_DS, S_FLAP, S_NX, S_SX, S_THICK, S_X)

SPAN_DENSITY = 8.0  # spanwise vortices per metre of panel
N_CHORD = 8  # chordwise vortices
IZSYM = {"none": 0, "negative": -1, "wall": 1}
FLAP_CONTROL = "flap"  # the AVL control of a flapped tip or elevator


def b_to_avl(v):
    """Rb (x fwd, y port, z up) -> AVL geometry axes (x aft, y starboard, z up)."""
    v = np.asarray(v, dtype=float)
    return v * np.array([-1.0, -1.0, 1.0])


avl_to_b = b_to_avl  # the rotation by pi about z is its own inverse


def flow_dir_b(alpha, beta):
    """Unit direction [Rb] in which the water moves past the boat for AVL angles [rad]."""
    return np.array([-math.cos(alpha) * math.cos(beta), math.sin(beta),
                     math.sin(alpha) * math.cos(beta)])


def avl_angles(water_b):
    """AVL (alpha, beta) [deg] of the water velocity past the boat ``water_b`` (Rb)."""
    w = np.asarray(water_b, float) / np.linalg.norm(water_b)
    return math.degrees(math.atan2(w[2], -w[0])), math.degrees(math.asin(np.clip(w[1], -1, 1)))


@dataclass
class Panel:
    """A straight run of strips of one appendage (Rb)."""

    start: np.ndarray  # quarter-chord point at the first strip's outer edge [m]
    span_dir: np.ndarray  # unit, from start along the panel
    chord_dir: np.ndarray  # unit, aft
    normal: np.ndarray  # dvpp section normal (lift-positive side)
    length: float  # [m]
    t: np.ndarray  # strip centres, distance from start along span_dir [m]
    ds: np.ndarray  # strip spans [m]
    chord: np.ndarray  # strip chords [m]
    rows: np.ndarray  # strip row indices in the packed table
    sections: list = field(default_factory=list)  # (t, chord) of the AVL sections
    thick: np.ndarray = None  # strip thicknesses [m]
    cut_interval: int = None  # the section interval that the free surface cuts (None: none)


def appendage_strips(built, app):
    """Rows of the packed strip table belonging to appendage index ``app``."""
    par = built.model.app_par[app]
    s0 = int(par[A_STRIP0])
    return np.arange(s0, s0 + int(par[A_NSTRIP]))


def _line_at(t0, c0, t1, c1, t):
    return c0 + (c1 - c0) * (t - t0) / (t1 - t0)


def split_panels(strip, rows):
    """Split the strips ``rows`` of the packed table into straight panels with their sections."""
    groups, cur = [], [rows[0]]
    for i in rows[1:]:
        same = np.allclose(strip[i, S_SX:S_SX + 3], strip[cur[-1], S_SX:S_SX + 3], atol=1e-9)
        if same:
            cur.append(i)
        else:
            groups.append(cur)
            cur = [i]
    groups.append(cur)
    panels = []
    for g in groups:
        g = np.asarray(g)
        s = strip[g[0], S_SX:S_SX + 3]
        first = strip[g[0], S_X:S_X + 3] - 0.5 * strip[g[0], S_DS] * s
        t = (strip[g, S_X:S_X + 3] - first) @ s
        ds = strip[g, S_DS]
        chord = strip[g, S_CHORD]
        length = float(t[-1] + 0.5 * ds[-1])
        # the strips must tile the panel: centre spacing = half sum of neighbouring spans
        if not np.allclose(np.diff(t), 0.5 * (ds[1:] + ds[:-1]), atol=1e-9):
            raise ValueError("the strips of a panel are not contiguous")
        p = Panel(first, s, strip[g[0], S_CX:S_CX + 3], strip[g[0], S_NX:S_NX + 3], length, t, ds,
                  chord, g, thick=strip[g, S_THICK].copy())
        n = len(g)
        if n == 1:
            p.sections = [(0.0, chord[0]), (length, chord[0])]
        else:
            secs = [(0.0, _line_at(t[0], chord[0], t[1], chord[1], 0.0))]
            scale = max(chord)
            for j in range(1, n):  # edge between strips j-1 and j
                if j >= 2 and j + 1 < n:
                    te = t[j - 1] + 0.5 * ds[j - 1]
                    left = _line_at(t[j - 2], chord[j - 2], t[j - 1], chord[j - 1], te)
                    right = _line_at(t[j], chord[j], t[j + 1], chord[j + 1], te)
                    if abs(left - right) < 1e-6 * scale:
                        # a break only where the slope changes; otherwise a straight taper
                        slope_l = (chord[j - 1] - chord[j - 2]) / (t[j - 1] - t[j - 2])
                        slope_r = (chord[j + 1] - chord[j]) / (t[j + 1] - t[j])
                        if abs(slope_l - slope_r) > 1e-9:
                            secs.append((te, left))
            secs.append((length, _line_at(t[-2], chord[-2], t[-1], chord[-1], length)))
            p.sections = secs
        panels.append(p)
    return panels


def surfaces_input(panels, keep, a0, span_density=SPAN_DENSITY, n_chord=N_CHORD, counts=None,
                   flaps=None):
    """optvl SURFACE dicts of ``panels`` (one each, named ``panel<keep[k]>``), section lift
    slope ``a0`` [1/rad]; ``counts`` {(k, interval): spanwise vortices} overrides the
    density; ``flaps`` {k: flap chord ratio} gives panel k a trailing-edge flap over its whole
    span, AVL control ``FLAP_CONTROL`` (hinge at x/c = 1 - ratio along the hinge line, its gain
    signed so that a positive deflection adds lift along dvpp's section normal, as dvpp's
    ``flap``); returns (surfaces, names)."""
    claf = a0 / (2.0 * math.pi)
    surfaces, names = {}, []
    for k, p in enumerate(panels):
        s_a = b_to_avl(p.span_dir)
        c_a = b_to_avl(p.chord_dir)
        # AVL's section normal for a leading-edge line along s_a: (0, -s_z, s_y) normalised
        ens = np.array([0.0, -s_a[2], s_a[1]])
        ens /= np.linalg.norm(ens)
        ainc = math.degrees(math.atan2(-(c_a @ ens), c_a[0]))
        le = np.array([b_to_avl(p.start + t * p.span_dir - 0.25 * c * p.chord_dir)
                       for t, c in p.sections])
        n_sec = len(p.sections)
        # cosine spacing on every interval between sections: dense at the panel ends and at a
        # break, which for a T-rudder is where the blade meets the elevator (AVL 3.x User
        # Primer: spacing refined and matched at junctions)
        t_sec = np.array([t for t, _ in p.sections])
        n_int = [max(2, int(round(span_density * dt))) for dt in np.diff(t_sec)]
        for (kk, j), n in (counts or {}).items():
            if kk == k:
                n_int[j] = int(n)
        # uniform spacing on an interval of fewer than 4 vortices (a shaft or blade just
        # piercing the surface): two cosine-spaced vortices sit at its ends, against the
        # junction and the image, and the lift of the T-rudder's elevator 4 cm deep doubles
        # for 2 mm of immersion there
        sspaces = np.array([1.0 if n >= 4 else 0.0 for n in n_int] + [1.0])
        name = f"panel{keep[k]}"
        names.append(name)
        surfaces[name] = {
            "num_sections": n_sec, "num_design_vars": [0] * n_sec,
            "xles": le[:, 0].copy(), "yles": le[:, 1].copy(), "zles": le[:, 2].copy(),
            "chords": np.array([c for _, c in p.sections]), "aincs": np.full(n_sec, ainc),
            "claf": np.full(n_sec, claf),
            "nchordwise": int(n_chord), "cspace": 1.0,
            "nspans": np.array(n_int + [0], dtype=np.int32), "sspaces": sspaces,
            "use surface spacing": False, "component": 1,
        }
        ratio = (flaps or {}).get(k)
        if ratio:
            # AVL deflects the surface aft of the hinge trailing edge towards -ens (more lift
            # along ens) for a positive deflection and gain (right-hand rule about the hinge
            # line, which runs along the sections' order); dvpp's positive flap adds lift
            # along its section normal, so the gain carries the sign between the two normals
            gain = 1.0 if ens @ b_to_avl(p.normal) > 0.0 else -1.0
            surfaces[name]["control_assignments"] = {FLAP_CONTROL: {
                "assignment": np.arange(n_sec), "xhinged": 1.0 - float(ratio),
                "vhinged": np.zeros(3), "gaind": gain, "refld": 1.0}}
        else:
            surfaces[name]["num_controls"] = [0] * n_sec
    snap_junctions(surfaces)
    return surfaces, names


#: an end of a surface's leading-edge line this close to another surface's vortex sheet (as a
#: fraction of that surface's largest chord) is a junction, moved onto the sheet
JUNCTION_SNAP = 0.05


def snap_junctions(surfaces, tol=JUNCTION_SNAP):
    """Move onto the other's vortex sheet each end of a surface's leading-edge line that lies
    within ``tol`` of its chord of another surface's sheet, along its own leading-edge line
    (in place, AVL axes). AVL puts a section's vortices in the plane of its leading-edge line
    and the x axis (the incidence tilts only the normals), so a T-rudder's blade, whose
    quarter chord meets the elevator's, ends 2-4 mm below the elevator's sheet (a quarter
    chord times the incidence's sine), and the trailing legs of its lowest vortices pass that
    close to the elevator's control points next to the junction: AVL's loads then jump with
    the blade's vortex count (with the blade cut 1.0 m above its foot, a lift coefficient of
    9.7 at 25 deg of blade incidence, 0.045 with the blade on the sheet). Ends already on a
    sheet (1e-9 m), surfaces meeting at an angle of less than 30 deg, an end farther from
    the sheet than its surface's next section and a move of more than half the segment to
    it are left alone."""
    les = {n: np.column_stack([v["xles"], v["yles"], v["zles"]]) for n, v in surfaces.items()}
    x_hat = np.array([1.0, 0.0, 0.0])
    for name, le in les.items():
        for end, inner in ((0, 1), (-1, -2)):
            p = le[end].copy()
            d = p - le[inner]
            d /= np.linalg.norm(d)
            for other, q in les.items():
                if other == name:
                    continue
                reach = tol * float(np.max(surfaces[other]["chords"]))
                for i in range(len(q) - 1):
                    e = q[i + 1] - q[i]
                    n = np.cross(e, x_hat)
                    if np.linalg.norm(n) < 1e-12:
                        continue
                    n /= np.linalg.norm(n)
                    if abs(n @ d) < 0.5:
                        continue
                    dist = float(n @ (p - q[i]))
                    if abs(dist) < 1e-9 or abs(dist) > reach:
                        continue
                    # the end nearer the sheet only, moved by less than half its segment (a
                    # blade's stub 1 cm wet above a heeled elevator keeps its top at the surface)
                    if (abs(float(n @ (le[inner] - q[i]))) <= abs(dist)
                            or abs(dist / float(n @ d)) > 0.5 * np.linalg.norm(p - le[inner])):
                        continue
                    moved = p - dist / float(n @ d) * d
                    e_yz, r_yz = e[1:], (moved - q[i])[1:]
                    t = float(r_yz @ e_yz) / float(e_yz @ e_yz)
                    if -1e-9 <= t <= 1.0 + 1e-9:
                        k = end if end >= 0 else len(le) - 1
                        for j, key in enumerate(("xles", "yles", "zles")):
                            surfaces[name][key][k] = moved[j]
                        p = moved


def lattice_input(title, surfaces, izsym, zsym_b, root_b, s_ref, b_ref):
    """optvl input dict: the ``surfaces``, a Z-symmetry plane of kind ``izsym`` at body height
    ``zsym_b`` [m], reference point ``root_b`` (Rb), areas and lengths; the control
    ``FLAP_CONTROL`` declared when a surface has a flap."""
    root_a = b_to_avl(root_b)
    d = {"title": title, "mach": 0.0, "iysym": 0, "izsym": int(izsym), "zsym": float(zsym_b),
         "Sref": float(s_ref), "Cref": float(s_ref / b_ref), "Bref": float(b_ref),
         "XYZref": root_a, "surfaces": surfaces, "bodies": {}}
    if any("control_assignments" in srf for srf in surfaces.values()):
        d["dname"] = [FLAP_CONTROL]
    return d


def avl_input(built, app, free_surface="none", span_density=SPAN_DENSITY, n_chord=N_CHORD,
              a0=None, panels=None):
    """optvl input dict of appendage ``app`` (index) of a built dvpp model, at zero controls.

    ``free_surface``: 'none', 'negative' (high-Froude free surface) or 'wall', a Z-symmetry
    plane through the root; ``panels``: indices of the panels to include (default all);
    ``a0``: section lift slope [1/rad] (default: the appendage's, from the boat config).
    Returns (input_dict, panels, info) with ``info`` = dict(Sref, root_b, surface names).
    """
    strip = built.model.strip
    par = built.model.app_par[app]
    root_b = np.array([par[A_PX], par[A_PY], par[A_PZ]])
    all_panels = split_panels(strip, appendage_strips(built, app))
    keep = list(range(len(all_panels))) if panels is None else list(panels)
    chosen = [all_panels[k] for k in keep]
    if a0 is None:
        a0 = built.boat.appendages[app].section.lift_slope
    s_ref = float(sum(strip[p.rows, S_AREA].sum() for p in chosen))
    b_ref = float(sum(p.length for p in chosen))
    ratio = built.boat.appendages[app].flap_chord_ratio
    flaps = {k: ratio for k, p in enumerate(chosen) if ratio and np.all(strip[p.rows, S_FLAP] > 0)}
    surfaces, names = surfaces_input(chosen, keep, a0, span_density, n_chord, flaps=flaps)
    title = f"{built.element_names[built.n_hull + app]} ({free_surface})"
    d = lattice_input(title, surfaces, IZSYM[free_surface], root_b[2], root_b, s_ref, b_ref)
    return d, chosen, {"Sref": s_ref, "root_b": root_b, "names": names}


def new_solver(input_dict):
    """An optvl OVLSolver of ``input_dict`` (imported here: optvl loads a private copy of its
    Fortran library per solver)."""
    from optvl import OVLSolver

    return OVLSolver(input_dict=input_dict)


class AvlAppendage:
    """A live optvl solver of one appendage, with dimensional results in Rb."""

    def __init__(self, built, app, free_surface="none", speed=15.0, rho=1025.0, **kw):
        self.input, self.panels, info = avl_input(built, app, free_surface, **kw)
        self.sref = info["Sref"]
        self.names = info["names"]
        self.q = 0.5 * rho * speed ** 2
        self.solver = new_solver(self.input)
        self.n_strip = self.solver.get_num_strips()
        self.n_vortex = int(self.solver.get_avl_fort_arr("CASE_I", "NVOR"))

    def run(self, alpha_deg, beta_deg, flap_deg=0.0):
        """Solve at AVL angles [deg] (and the flap's deflection [deg], dvpp's sign, when the
        appendage has one); returns dict(force_b [N], di [N], lift [N], strips)."""
        s = self.solver
        s.set_variable("alpha", float(alpha_deg))
        s.set_variable("beta", float(beta_deg))
        if FLAP_CONTROL in self.input.get("dname", ()):
            s.set_control_deflection(FLAP_CONTROL, float(flap_deg))
        elif flap_deg != 0.0:
            raise ValueError("this appendage has no flap")
        s.execute_run()
        cf = np.array(s.get_avl_fort_arr("CASE_R", "CFTOT"), dtype=float)
        force_b = self.q * self.sref * avl_to_b(cf)
        tot = s.get_total_forces()
        d = flow_dir_b(math.radians(alpha_deg), math.radians(beta_deg))
        lift = float(np.linalg.norm(force_b - (force_b @ d) * d))
        with np.errstate(all="ignore"):
            sd = s.get_strip_forces()
        ensy = np.array(s.get_avl_fort_arr("STRP_R", "ENSY"))[:self.n_strip]
        ensz = np.array(s.get_avl_fort_arr("STRP_R", "ENSZ"))[:self.n_strip]
        strips = []
        j0 = 0
        for name, p in zip(self.names, self.panels):
            st = sd[name]
            n = len(st["chord"])
            le_b = avl_to_b(np.column_stack([st["X LE"], st["Y LE"], st["Z LE"]]))
            qc = le_b + 0.25 * st["chord"][:, None] * p.chord_dir
            t = (qc - p.start) @ p.span_dir
            ens_b = avl_to_b(np.column_stack([np.zeros(n), ensy[j0:j0 + n], ensz[j0:j0 + n]]))
            # c c_n along dvpp's section normal (its y-z part, as AVL's strip normal has none)
            n_b = p.normal * np.array([0.0, 1.0, 1.0])
            n_b = n_b / np.linalg.norm(n_b)
            sign = np.sign(ens_b @ n_b)
            strips.append({"t": t, "c_cn": sign * np.asarray(st["spanloading"]),
                           "chord": st["chord"]})
            j0 += n
        return {"force_b": force_b, "di": self.q * self.sref * float(tot["CDff"]), "lift": lift,
                "CDff": float(tot["CDff"]), "strips": strips}
