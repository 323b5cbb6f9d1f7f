"""The trailing-edge flap of a tip or elevator: thin-aerofoil theory and AVL (issue 20 item 1).

dvpp models a plain flap of chord ratio E as a shift of the flapped strips' angle by tau delta
(dvpp.elements.appendage.flap_effectiveness), tau from Glauert's thin-aerofoil theory of the
flapped section (Katz & Plotkin, Low-Speed Aerodynamics, ch. 5; Abbott & von Doenhoff, Theory
of Wing Sections, ch. 8), the lattice of the lifting line spreading the flap's load over the
span. Checked here:

* the closed form against Glauert's integrals evaluated by quadrature for the flapped camber
  line (an independent evaluation of the same theory), and the textbook value 0.61 at E = 0.25;
* the flapped lifting line against AVL's control surface (optvl 2.5.0, its own lattice built
  from the boat's strips, tests/validation/avl_appendages.py), on a free rectangular wing, the
  ultime32 T-rudder (free and under the negative image of the surface) and the ultime32
  L-foil: the lift per radian of flap within 5 % (issue 20's tolerance for the flapped lifting
  line against AVL), and the flap's lift relative to the angle of attack's within 3 % (the
  flap model alone, the lifting line's own slope error against AVL, up to 3.4 % on these
  appendages, divided out).

AVL resolves the hinge with its chordwise vortices: with the 8 of the other comparisons its
flap lift is 5-8 % low (0.630 against 0.664 with 32 and 0.667 with 48 on the wing, E = 0.3),
so the flap cases use 32 (``N_CHORD_FLAP``), 0.5 % from 48.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

import avl_appendages as av
from dvpp.config.errors import ConfigError
from dvpp.elements.appendage import flap_effectiveness
from dvpp.probe import element_loads
from dvpp.simulation.model import build_model
from dvpp.surfaces.avl_geometry import AvlAppendage

N_CHORD_FLAP = 48
STEP = math.radians(2.0)


def glauert_effectiveness(chord_ratio):
    """tau from Glauert's integrals of the flapped camber line (small deflection delta):
    dz/dx = 0 ahead of the hinge, -delta behind it; x = c (1 - cos theta) / 2;
    C_l = pi (2 A0 + A1), A0 = alpha - (1/pi) int dz/dx dtheta,
    A1 = (2/pi) int dz/dx cos(theta) dtheta; tau = (dC_l / d delta) / (dC_l / d alpha)."""
    theta_h = math.acos(1.0 - 2.0 * (1.0 - chord_ratio))  # hinge at x / c = 1 - E
    slope = -1.0  # dz/dx per unit delta behind the hinge
    a0 = -quad(lambda th: slope, theta_h, math.pi)[0] / math.pi
    a1 = 2.0 * quad(lambda th: slope * math.cos(th), theta_h, math.pi)[0] / math.pi
    return math.pi * (2.0 * a0 + a1) / (2.0 * math.pi)


@pytest.mark.parametrize("chord_ratio", [0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 0.8, 0.95])
def test_flap_effectiveness_against_glauerts_integrals(chord_ratio):
    assert flap_effectiveness(chord_ratio) == pytest.approx(glauert_effectiveness(chord_ratio),
                                                            abs=1e-12)


def test_flap_effectiveness_textbook_values():
    # Katz & Plotkin ch. 5: a 25 % flap has about 61 % of the angle's effectiveness; the limits
    # are no flap (0) and the whole section turning (1)
    assert flap_effectiveness(0.25) == pytest.approx(0.609, abs=1e-3)
    assert flap_effectiveness(1e-9) < 1e-4
    assert flap_effectiveness(1.0 - 1e-9) > 1.0 - 1e-4


def _flapped(entry, free_surface, chord_ratio):
    model = entry.pop("model", None)
    entry = av.prepare_appendage(entry, free_surface)
    if model:
        entry["model"] = model
    entry["elevator" if entry["kind"] == "t_rudder" else "tip"]["flap_chord_ratio"] = chord_ratio
    return build_model(av.single_appendage_boat(entry), av.SCENARIO), entry["name"]


def _dvpp_slopes(built, name, root_depth):
    """d(force_b)/d(flap) and d(force_b)/d(alpha) [N/rad] of the single appendage."""
    channel = built.control_names.index(f"{name}.flap")

    def force(alpha, flap):
        ctrl = built.control_base.copy()
        ctrl[channel] = flap
        x = av.dvpp_state(built, 0, av.SPEED, alpha, 0.0, root_depth)
        return element_loads(built, 0, x, ctrl=ctrl)[0]

    return ((force(0.0, STEP) - force(0.0, -STEP)) / (2 * STEP),
            (force(STEP, 0.0) - force(-STEP, 0.0)) / (2 * STEP))


def _avl_slopes(built, free_surface, panels=None):
    avl = AvlAppendage(built, 0, free_surface, panels=panels, n_chord=N_CHORD_FLAP)
    deg = math.degrees(STEP)
    return ((avl.run(0.0, 0.0, deg)["force_b"] - avl.run(0.0, 0.0, -deg)["force_b"]) / (2 * STEP),
            (avl.run(deg, 0.0)["force_b"] - avl.run(-deg, 0.0)["force_b"]) / (2 * STEP))


CASES = {  # name: (appendage, free surface, root depth [m], AVL panels)
    "wing_ar8": (lambda: av.rectangular_wing(8.0), "none", 10.0, (1,)),
    "t_rudder_free": (av._t_rudder, "none", 10.0, None),
    "t_rudder_negative": (av._t_rudder, "negative", 0.0, None),
    "lfoil_free": (av._lfoil, "none", 0.0, None),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(CASES))
@pytest.mark.parametrize("chord_ratio", [0.25, 0.3, 0.4])
def test_flapped_lifting_line_against_avl(case, chord_ratio):
    entry, free_surface, depth, panels = CASES[case]
    built, name = _flapped(entry(), free_surface, chord_ratio)
    d_flap, d_alpha = _dvpp_slopes(built, name, depth)
    a_flap, a_alpha = _avl_slopes(built, free_surface, panels)
    lift = 2  # z_b: the lift of the horizontal surfaces
    assert d_flap[lift] > 0.0 and a_flap[lift] > 0.0  # a positive flap adds lift in both
    assert d_flap[lift] == pytest.approx(a_flap[lift], rel=0.05)
    assert d_flap[lift] / d_alpha[lift] == pytest.approx(a_flap[lift] / a_alpha[lift], rel=0.03)


@pytest.mark.parametrize("model", ["lifting_line", "strip"])
def test_a_flap_deflection_is_an_angle_shift(model):
    """On a free wing with a flap over its whole span, a flap deflection delta is an angle of
    attack tau delta (the lattice's input in the lifting line, the section angle in the strip
    model): the lift (the force normal to the flow) is the same (measured: to
    3e-9 relative)."""
    built, name = _flapped(dict(av.rectangular_wing(8.0), model=model), "none", 0.3)
    channel = built.control_names.index(f"{name}.flap")
    tau = flap_effectiveness(0.3)
    ctrl = built.control_base.copy()
    ctrl[channel] = STEP
    flapped = element_loads(built, 0, av.dvpp_state(built, 0, av.SPEED, 0.0, 0.0, 10.0),
                            ctrl=ctrl)[0]
    angled = element_loads(built, 0, av.dvpp_state(built, 0, av.SPEED, tau * STEP, 0.0, 10.0))[0]

    def lift(force, alpha):  # the water's flow relative to the wing, Rb (avl_appendages doc)
        flow = np.array([-math.cos(alpha), 0.0, math.sin(alpha)])
        return np.linalg.norm(force - (force @ flow) * flow)

    assert lift(flapped, 0.0) == pytest.approx(lift(angled, tau * STEP), rel=1e-7)


def test_no_deflection_no_change():
    """A flap at zero deflection leaves the loads bit for bit those of the unflapped foil."""
    plain = build_model(av.single_appendage_boat(av.prepare_appendage(av._t_rudder(), "negative")),
                        av.SCENARIO)
    flapped, _ = _flapped(av._t_rudder(), "negative", 0.3)
    x = av.dvpp_state(plain, 0, av.SPEED, STEP, 0.0, 0.0)
    assert np.array_equal(element_loads(plain, 0, x)[0], element_loads(flapped, 0, x)[0])


def test_a_flap_needs_a_flapped_panel(tmp_path):
    entry = av.prepare_appendage(av._t_rudder(), "negative")
    entry["flap"] = "2 deg"
    with pytest.raises(ConfigError, match=r"appendages\[0\].*flap_chord_ratio"):
        av.single_appendage_boat(entry, tmp_path)


def test_the_boat_file_example_of_docs_control_md(tmp_path):
    """docs/control.md's snippet: ultime32's central elevator flapped, its flap an actuator."""
    import shutil

    import yaml

    from dvpp.config import load_boat

    boat_dir = av.REPO / "boats"
    data = yaml.safe_load((boat_dir / "ultime32.yaml").read_text())
    rudder = next(a for a in data["appendages"] if a["name"] == "rudder_central")
    rudder["elevator"]["flap_chord_ratio"] = 0.3
    data.setdefault("actuators", []).append(
        {"name": "elevator_flap", "controls": ["rudder_central.flap"],
         "range": ["-10 deg", "10 deg"], "rate": "20 deg/s", "lag": "0.05 s"})
    shutil.copytree(boat_dir / "data", tmp_path / "data")
    (tmp_path / "boat.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    built = build_model(load_boat(tmp_path / "boat.yaml"), av.SCENARIO)
    assert "rudder_central.flap" in built.control_names
    assert "rudder_central.flap" in [c for act in built.boat.actuators for c in act.controls]
