"""Appendage geometry -> strip table (parameters -> packed arrays for dvpp.core.appendage).

Geometry before implantation, at the root (where the surface leaves the hull), with
``y_in`` = +1 for a starboard or centre appendage (inboard = port, +yb) and -1 for a port one:

* first panel (L-foil shaft, rudder or board blade): straight down, span s = (0, 0, -1),
  chord x_e = (-1, 0, 0) (aft), normal z_e = (0, y_in, 0) (lift towards inboard);
* L-foil tip, from the elbow: direction (0, y_t sin(beta), cos(beta)) with beta the tip-shaft
  angle (the angle at the elbow between the shaft going up and the tip; beta = 90 deg:
  perpendicular) and y_t = y_in (inboard tip) or -y_in (outboard), normal the perpendicular
  with an upward component;
* T-rudder elevator, centred on the blade tip: span along yb, normal up, chord tilted by the
  incidence (leading edge up for a positive incidence).

Implantation: R = Rz(yaw) Rx(y_in Gamma) about the root, with Gamma the cant of the thesis
(Appendix A, Figure 38). In the (inboard, up) plane of the appendage:

* Gamma > 0 (config ``"20 deg in"``) puts the first panel's lower end inboard of its root:
  the shaft goes down along (sin Gamma, -cos Gamma), its lift normal is (cos Gamma, sin Gamma),
  so the shaft's lift (towards inboard) pushes up: F_z = L_shaft sin(Gamma) + L_tip
  sin(beta - Gamma) (Appendix A); ``"20 deg out"`` is Gamma = -20 deg;
* an inboard tip points along (sin(beta - Gamma), cos(beta - Gamma)) from the elbow, normal
  (-cos(beta - Gamma), sin(beta - Gamma)): level when beta - Gamma = 90 deg;
* an outboard tip points, in the (outboard, up) plane, along (sin(beta + Gamma),
  cos(beta + Gamma)), normal (-cos(beta + Gamma), sin(beta + Gamma)) towards inboard and up:
  level when beta + Gamma = 90 deg;
* a centre appendage (y_in = +1) leans its lower end to port for Gamma > 0.

Port and starboard twins with the same cant and tip angle are mirror images. The rake and
rudder angle are controls applied at run time (dvpp.core.appendage.control_rotation).

Lift slope per panel from the 2-D slope a0 and the effective aspect ratio A with Helmbold's
equation a = a0 A / (a0/pi + sqrt(A^2 + (a0/pi)^2)) (Helmbold 1942; Anderson, Fundamentals of
Aerodynamics, sec. 5.3), induced drag factor 1 / (pi e A) with e = 0.9. A panel with one end on
the hull, the free surface or another panel (shaft, blade, board, L-foil tip) has
A = 2 span^2 / area (mirror image); the elevator, free at both tips, A = span^2 / area.
"""

import math
from dataclasses import dataclass

import numpy as np

from dvpp.core.layout import (A_ACTIVE, A_CD0, A_CD2, A_CEXT, A_CFLAP, A_CRAKE, A_CRUD, A_DSX,
                              A_L1, A_NSTRIP, A_PX, A_RAX, A_REF, A_SPRAY, A_STALL, A_STALL_W,
                              A_STRIP0, N_APP_PAR, N_STRIP_PAR, S_ALONG, S_APP, S_AREA, S_CHORD,
                              S_CX, S_DS, S_FLAP, S_KI, S_NX, S_SLOPE, S_SX, S_THICK, S_X)

OSWALD_EFFICIENCY = 0.9
STALL_WIDTH = math.radians(2.0)  # half-width of the stall blend around the stall angle [rad]


def flap_effectiveness(chord_ratio):
    """Thin-aerofoil effectiveness tau [-] of a plain trailing-edge flap of chord ratio
    E = c_f / c: a deflection delta adds tau * delta to the section's angle of attack (shifts
    its zero-lift angle by -tau delta at the same lift slope). With the hinge at
    x_h / c = 1 - E, cos(theta_h) = 2 E - 1 and tau = 1 - (theta_h - sin theta_h) / pi
    (Glauert's thin-aerofoil theory of the flapped section, dC_l / d delta = 2 (pi - theta_h +
    sin theta_h); e.g. Katz & Plotkin, Low-Speed Aerodynamics, ch. 5; Abbott & von Doenhoff,
    Theory of Wing Sections, ch. 8); 0.609 for E = 0.25. Ideal flow: no gap and no separation
    at the hinge, so the effectiveness does not fall at large deflections as real flaps' does
    (Abbott & von Doenhoff, ch. 8), and the flap's section pitching moment is not modelled
    (the strip loads act at the quarter chord)."""
    theta_h = math.acos(2.0 * chord_ratio - 1.0)
    return 1.0 - (theta_h - math.sin(theta_h)) / math.pi


def helmbold_slope(a0, aspect_ratio):
    """Finite-span lift slope [1/rad] from the 2-D slope ``a0`` [1/rad] (Helmbold 1942)."""
    k = a0 / math.pi
    return a0 * aspect_ratio / (k + math.sqrt(aspect_ratio ** 2 + k ** 2))


@dataclass
class Panel:
    """A straight tapered panel in the root frame: start point, span/chord/normal directions."""

    start: np.ndarray
    span_dir: np.ndarray
    chord_dir: np.ndarray
    normal: np.ndarray
    span: float
    chord_root: float
    chord_tip: float
    thickness_ratio: float
    n_strips: int
    aspect_ratio: float
    along0: float  # distance from the appendage root to the panel start [m]
    symmetric: bool = False  # elevator: strips from -span/2 to +span/2 about start
    flap_chord_ratio: float = 0.0  # trailing-edge flap over the whole panel (0: none) [-]


def _rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def inboard_sign(side):
    """+1 if inboard is towards port (starboard or centre appendage), -1 for a port one."""
    return -1.0 if side == "port" else 1.0


def implantation(app):
    """Implantation rotation Rz(yaw) Rx(y_in Gamma) (3x3, root frame -> Rb axes)."""
    return _rot_z(app.yaw) @ _rot_x(inboard_sign(app.side) * app.cant)


def panels(app):
    """The panels of an appendage config, in its root frame before implantation."""
    y_in = inboard_sign(app.side)
    down = np.array([0.0, 0.0, -1.0])
    aft = np.array([-1.0, 0.0, 0.0])
    first = app.shaft if app.kind == "l_foil" else app.blade
    area1 = 0.5 * (first.chord_root + first.chord_tip) * first.span
    out = [Panel(np.zeros(3), down, aft, np.array([0.0, y_in, 0.0]), first.span,
                 first.chord_root, first.chord_tip, first.thickness_ratio, first.n_strips,
                 2.0 * first.span ** 2 / area1, 0.0)]
    elbow = first.span * down
    if app.kind == "l_foil":
        tip = app.tip
        y_t = y_in if tip.direction == "inboard" else -y_in
        beta = tip.angle
        span_dir = np.array([0.0, y_t * math.sin(beta), math.cos(beta)])
        normal = np.array([0.0, -y_t * math.cos(beta), math.sin(beta)])
        area = 0.5 * (tip.chord_root + tip.chord_tip) * tip.span
        out.append(Panel(elbow, span_dir, aft, normal, tip.span, tip.chord_root, tip.chord_tip,
                         tip.thickness_ratio, tip.n_strips, 2.0 * tip.span ** 2 / area,
                         first.span, flap_chord_ratio=tip.flap_chord_ratio or 0.0))
    elif app.kind == "t_rudder":
        ele = app.elevator
        inc = _rot_y(-ele.incidence)
        area = 0.5 * (ele.chord_root + ele.chord_tip) * ele.span
        out.append(Panel(elbow, np.array([0.0, 1.0, 0.0]), inc @ aft,
                         inc @ np.array([0.0, 0.0, 1.0]), ele.span, ele.chord_root,
                         ele.chord_tip, ele.thickness_ratio, ele.n_strips,
                         ele.span ** 2 / area, first.span, symmetric=True,
                         flap_chord_ratio=ele.flap_chord_ratio or 0.0))
    return out


def _panel_strips(panel):
    """(centre offset along span [m], strip span [m], chord [m]) of each strip of a panel."""
    n = panel.n_strips
    if panel.symmetric:
        edges = np.linspace(-0.5 * panel.span, 0.5 * panel.span, n + 1)
        centres = 0.5 * (edges[1:] + edges[:-1])
        frac = np.abs(centres) / (0.5 * panel.span)
    else:
        edges = np.linspace(0.0, panel.span, n + 1)
        centres = 0.5 * (edges[1:] + edges[:-1])
        frac = centres / panel.span
    chords = panel.chord_root + (panel.chord_tip - panel.chord_root) * frac
    return centres, np.diff(edges), chords


@dataclass
class PackedAppendage:
    """One appendage row (N_APP_PAR) and its strip rows (n, N_STRIP_PAR)."""

    row: np.ndarray
    strips: np.ndarray


def pack_appendage(app, index, strip0, cg_design, controls, active):
    """Pack a validated appendage into its parameter row and strip table.

    ``cg_design`` is the CG in the design frame [m]; ``controls`` maps the control names of
    this appendage ('rake', 'extension', 'rudder_angle', 'flap') to channel indices.
    """
    impl = implantation(app)
    root_b = np.asarray(app.root, dtype=float) - cg_design
    sec = app.section
    rows = []
    for panel in panels(app):
        slope = helmbold_slope(sec.lift_slope, panel.aspect_ratio)
        k_ind = 1.0 / (math.pi * OSWALD_EFFICIENCY * panel.aspect_ratio)
        s_dir = impl @ panel.span_dir
        c_dir = impl @ panel.chord_dir
        n_dir = impl @ panel.normal
        start = root_b + impl @ panel.start
        tau_flap = flap_effectiveness(panel.flap_chord_ratio) if panel.flap_chord_ratio else 0.0
        # quarter-chord line: the strip centres sit on it; chord_dir points aft
        for centre, ds, chord in zip(*_panel_strips(panel)):
            row = np.zeros(N_STRIP_PAR)
            row[S_X:S_X + 3] = start + centre * s_dir
            row[S_CX:S_CX + 3] = c_dir
            row[S_NX:S_NX + 3] = n_dir
            row[S_SX:S_SX + 3] = s_dir
            row[S_DS] = ds
            row[S_CHORD] = chord
            row[S_AREA] = chord * ds
            row[S_ALONG] = panel.along0 + abs(centre)
            row[S_SLOPE] = slope
            row[S_KI] = k_ind
            row[S_THICK] = panel.thickness_ratio * chord
            row[S_APP] = index
            row[S_FLAP] = tau_flap
            rows.append(row)
    strips = np.array(rows)
    first = panels(app)[0]
    par = np.zeros(N_APP_PAR)
    par[A_PX:A_PX + 3] = root_b
    axis = impl @ first.span_dir
    par[A_RAX:A_RAX + 3] = axis
    par[A_DSX:A_DSX + 3] = axis
    par[A_L1] = first.span
    par[A_CRAKE] = controls.get("rake", -1)
    par[A_CEXT] = controls.get("extension", -1)
    par[A_CRUD] = controls.get("rudder_angle", -1)
    par[A_CFLAP] = controls.get("flap", -1)
    par[A_ACTIVE] = 1.0 if active else 0.0
    par[A_SPRAY] = app.spray_drag_coefficient
    par[A_STRIP0] = strip0
    par[A_NSTRIP] = len(rows)
    par[A_STALL] = sec.stall_angle
    par[A_STALL_W] = STALL_WIDTH
    par[A_CD0] = sec.cd0
    par[A_CD2] = sec.cd2
    n_first = first.n_strips
    n_last = len(rows) - n_first
    par[A_REF] = strip0 + (n_first + n_last // 2 if n_last > 0 else n_first // 2)
    return PackedAppendage(row=par, strips=strips)


def appendage_controls(app):
    """Names of the run-time controls of an appendage and their default values [rad or -]."""
    out = {"rake": app.rake, "extension": app.extension}
    if app.kind == "t_rudder":
        out["rudder_angle"] = app.rudder_angle
    if app.flap_chord_ratio is not None:
        out["flap"] = app.flap
    return out
