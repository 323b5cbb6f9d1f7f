"""Loads of one appendage in a prescribed steady state: ``probe_element`` (and ``dvpp loads``).

The probe builds the boat's model in calm water without wind, puts the boat in the state below,
calls the one loads function (dvpp.core.loads.total_loads) once and reads back only the row of
the chosen element in ``scr.elem`` and its strips in ``scr.strip_load``. Nothing is integrated
and no other element contributes.

State (SI: m/s, rad, m), ``tack`` = "port" (wind over port, leeward = starboard) or
"starboard", tack sign s = +1 on port tack and -1 on starboard tack (docs/conventions.md):

* attitude: heel to leeward (phi = s heel), trim theta = ``trim`` (bow down), heading 0;
* velocity of the CG in Rb, no rotation: the water meets the boat at ``speed`` with the angle of
  attack ``aoa`` (positive = flow from below) and the leeway ``leeway`` (drift to leeward),
  both measured in body axes as an aircraft's alpha and beta:
  u = speed cos(aoa) cos(leeway), v = -s speed cos(aoa) sin(leeway), w = -speed sin(aoa).
  With heel or trim they are not the earth-frame leeway of dvpp.simulation.state;
* height: by default the design waterline at the calm surface (z0 = the CG's height above the
  DWL); with ``ride_height`` the main hull's lowest point at that height above the surface
  (dvpp.simulation.state.z0_for_ride_height);
* controls: the boat file's values, overridden by ``controls`` {name: SI value}, a name being
  a control of the element ('rake', 'extension', 'rudder_angle') or any 'element.control'.

Windward appendages that retract (``retract_when_windward``) are inactive, as in a
simulation on that tack: their loads are zero.
"""

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dvpp.core import layout as L
from dvpp.core.loads import loads

#: Wind over port (leeward starboard) -> +1, over starboard -> -1.
TACK_SIGN = {"port": 1.0, "starboard": -1.0}


class ProbeError(ValueError):
    """A bad probe request (unknown element or tack); ``str(err)`` is one line."""


@dataclass
class ElementProbe:
    """Loads of one appendage: totals in Rb (about the CG) and in its own axes (about its root),
    and per-strip arrays (root to tip, in the packing order of dvpp.elements.appendage).

    Element axes: at the root of the first panel after implantation and controls (rake, rudder
    angle), x_e along its chord (aft), z_e its section normal (lift-positive side), y_e = z_e x
    x_e. ``axes_b`` holds (x_e, y_e, z_e) as rows, in Rb.
    """

    element: str
    state: dict  # speed [m/s], aoa, leeway, heel, trim [rad], z0 [m], tack
    force_b: np.ndarray  # (3,) [N], Rb
    moment_b: np.ndarray  # (3,) [N m], Rb, about the CG
    force_e: np.ndarray  # (3,) [N], element axes
    moment_e: np.ndarray  # (3,) [N m], element axes, about the root
    root_b: np.ndarray  # (3,) root position in Rb [m]
    axes_b: np.ndarray  # (3, 3) rows x_e, y_e, z_e in Rb
    along: np.ndarray  # (n,) strip centre's distance from the root along the span [m]
    panel: np.ndarray  # (n,) panel index (0: shaft / blade, 1: tip / elevator)
    chord: np.ndarray  # (n,) [m]
    c_cn: np.ndarray  # (n,) chord times the section force coefficient normal to the flow [m]
    alpha_eff: np.ndarray  # (n,) effective angle of attack [rad]
    wet_fraction: np.ndarray  # (n,) [-]
    gamma: np.ndarray  # (n,) circulation [m^2/s]

    def to_dict(self):
        """JSON-ready mapping; every key names its unit."""
        s = self.state
        return {
            "element": self.element,
            "state": {"speed_m_s": s["speed"], "aoa_rad": s["aoa"], "leeway_rad": s["leeway"],
                      "heel_rad": s["heel"], "trim_rad": s["trim"], "z0_m": s["z0"],
                      "tack": s["tack"]},
            "force_b_N": self.force_b.tolist(),
            "moment_b_N_m": self.moment_b.tolist(),
            "force_e_N": self.force_e.tolist(),
            "moment_e_N_m": self.moment_e.tolist(),
            "root_b_m": self.root_b.tolist(),
            "axes_b": self.axes_b.tolist(),
            "strips": {
                "along_m": self.along.tolist(), "panel": self.panel.tolist(),
                "chord_m": self.chord.tolist(), "c_cn_m": self.c_cn.tolist(),
                "alpha_eff_rad": self.alpha_eff.tolist(),
                "wet_fraction": self.wet_fraction.tolist(), "gamma_m2_s": self.gamma.tolist(),
            },
        }


def probe_scenario(tack):
    """Calm water, no wind, nothing locked, on ``tack``."""
    from dvpp.config.schema import ScenarioConfig

    if tack not in TACK_SIGN:
        raise ProbeError(f"tack: expected 'port' or 'starboard', got {tack!r}")
    return ScenarioConfig.model_validate({
        "name": "probe", "wind": {"tws": "0 kn", "twa": "90 deg", "tack": tack},
        "dofs": {"locked": []}})


def appendage_index(built, element):
    """Index of appendage ``element`` in the model's appendage block (ProbeError if none)."""
    names = built.elements.names_with_role("lifting")
    if element not in names:
        listed = f"the appendages of {built.boat.name} are: {', '.join(names) or '(none)'}"
        if element in built.elements.names:
            kind = built.elements.kind_of(element)
            raise ProbeError(f"{element!r} is a {kind}, the probe takes an appendage; {listed}")
        raise ProbeError(f"unknown element {element!r}; {listed}")
    return names.index(element)


def probe_state(built, speed, aoa=0.0, leeway=0.0, heel=0.0, trim=0.0, ride_height=None):
    """State vector (12) of the module docstring for a built model."""
    from dvpp.simulation.state import z0_for_ride_height

    s = built.tack_sign
    x = np.zeros(L.N_STATE)
    x[L.PHI], x[L.THETA] = s * heel, trim
    if ride_height is None:
        x[L.Z0] = built.mass.cg_design[2]
    else:
        x[L.Z0] = z0_for_ride_height(ride_height, heel, trim, s, built.main_hull_points_b)
    x[L.U] = speed * math.cos(aoa) * math.cos(leeway)
    x[L.V] = -s * speed * math.cos(aoa) * math.sin(leeway)
    x[L.W] = -speed * math.sin(aoa)
    return x


def element_loads(built, a, x, scr=None, ctrl=None):
    """(force_b (3) [N], moment_b (3) [N m] about the CG, strip_load rows (n, 4), scratch) of
    appendage number ``a`` at state ``x`` and controls ``ctrl`` (default: the boat's), from
    one call of the loads function."""
    scr = built.scratch() if scr is None else scr
    ctrl = built.control_base if ctrl is None else np.asarray(ctrl, dtype=float)
    tau = np.zeros(6)
    loads(0.0, np.asarray(x, dtype=float), ctrl, built.model, scr, True, tau)
    row = scr.elem[built.n_hull + a]
    par = built.model.app_par[a]
    s0, n = int(par[L.A_STRIP0]), int(par[L.A_NSTRIP])
    return row[:3].copy(), row[3:6].copy(), scr.strip_load[s0:s0 + n].copy(), scr


def _controls(built, element, controls):
    """The control vector: the boat's values, with ``controls`` (name -> SI value) applied."""
    values = built.control_base.copy()
    for name, value in (controls or {}).items():
        target = name if "." in name else f"{element}.{name}"
        if target not in built.control_names:
            raise ProbeError(f"unknown control {name!r}; controls: "
                             f"{', '.join(built.control_names)}")
        values[built.control_index(target)] = float(value)
    return values


def probe_element(boat, element, speed, aoa=0.0, leeway=0.0, heel=0.0, trim=0.0,
                  ride_height=None, tack="port", controls=None):
    """Loads of appendage ``element`` of ``boat`` (a path or a validated BoatConfig) in the
    steady state of the module docstring; SI arguments. Returns an :class:`ElementProbe`."""
    from dvpp.config import load_boat
    from dvpp.elements.appendage import panels
    from dvpp.simulation.model import build_model

    if isinstance(boat, (str, Path)):
        boat = load_boat(boat)
    built = build_model(boat, probe_scenario(tack))
    a = appendage_index(built, element)
    ctrl = _controls(built, element, controls)
    x = probe_state(built, speed, aoa, leeway, heel, trim, ride_height)
    force_b, moment_b, sl, scr = element_loads(built, a, x, ctrl=ctrl)
    par = built.model.app_par[a]
    s0, n = int(par[L.A_STRIP0]), int(par[L.A_NSTRIP])
    root = par[L.A_PX:L.A_PX + 3].copy()
    geo = scr.strip_geo[s0]  # first strip of the first panel, after the controls
    x_e, z_e = geo[3:6], geo[6:9]
    axes = np.array([x_e, np.cross(z_e, x_e), z_e])
    strips = built.model.strip[s0:s0 + n]
    cfg = boat.appendage(element)
    panel = np.repeat(np.arange(len(panels(cfg))), [p.n_strips for p in panels(cfg)])
    return ElementProbe(
        element=element,
        state={"speed": speed, "aoa": aoa, "leeway": leeway, "heel": heel, "trim": trim,
               "z0": float(x[L.Z0]), "tack": tack},
        force_b=force_b, moment_b=moment_b,
        force_e=axes @ force_b, moment_e=axes @ (moment_b - np.cross(root, force_b)),
        root_b=root, axes_b=axes,
        along=strips[:, L.S_ALONG].copy(), panel=panel, chord=strips[:, L.S_CHORD].copy(),
        c_cn=sl[:, L.LD_CCN], alpha_eff=sl[:, L.LD_ALPHA], wet_fraction=sl[:, L.LD_WET],
        gamma=sl[:, L.LD_GAMMA],
    )
