"""The second example boat (boats/ultime30.yaml, Macif 100 particulars): Table 1 and equilibria.

References
----------
[Thesis]   the dvpp source thesis, Table 1 (particulars of the Ultime trimarans: Macif 100, VPLP /
           CDK Technologies 2015: length 30 m, beam 21 m, displacement 14.5 t, draught 4.5 m,
           air draught 35 m, sail area 430 m2 upwind and 650 m2 downwind); Part III §2.1
           (trimmed flying equilibrium: sail flat adjusted for a target ride height) and §II.1
           (locked DOFs held by constraint forces).
[Larsson]  L. Larsson, R.E. Eliasson, M. Orych, *Principles of Yacht Design*, 4th ed., 2014,
           ch. 14 (a VPP solves the steady force and moment balance of the free DOFs).
[Udwadia]  F.E. Udwadia, R.E. Kalaba, Proc. R. Soc. A 439 (1992): in a constrained steady state
           the applied generalised force is balanced by the constraint force A^T lambda, i.e.
           it does no virtual work on any admissible velocity (A delta_nu = 0).

The particulars are computed from the validated configuration (point masses, sail sets, offsets,
appendage panels placed as dvpp.elements.appendage places them), not read from comments. The
equilibrium checks are independent of the solver's bookkeeping, as for ultime32
(tests/validation/test_equilibrium.py): the loads are re-evaluated with ``total_loads`` at the
returned state and controls and their balance is tested in the free DOFs.
"""

import math
from pathlib import Path

import numpy as np
import pytest
from equilibrium_checks import check_balance

from dvpp.config import load_boat
from dvpp.config.schema import ScenarioConfig
from dvpp.core.layout import B_G, B_MASS, PHI, THETA
from dvpp.elements.appendage import inboard_sign, panels
from dvpp.elements.mass import mass_properties
from dvpp.equilibrium import solve_equilibrium
from dvpp.simulation.model import build_model

REPO = Path(__file__).resolve().parents[2]
KN = 1852.0 / 3600.0

# Table 1, Macif 100
LENGTH, BEAM, DISPLACEMENT, DRAUGHT, AIR_DRAUGHT = 30.0, 21.0, 14.5e3, 4.5, 35.0  # m, m, kg, m, m
SAIL_AREA = {"upwind": 430.0, "downwind": 650.0}  # m^2


@pytest.fixture(scope="module")
def ultime30():
    return load_boat(REPO / "boats" / "ultime30.yaml")


# --------------------------------------------------------------------------- particulars

def test_mass_is_table_1_displacement(ultime30):
    """Lightship + point masses = 14.5 t ([Thesis] Table 1), as built for the dynamics."""
    assert ultime30.total_mass() == pytest.approx(DISPLACEMENT, rel=1e-12)
    assert mass_properties(ultime30).mass == pytest.approx(DISPLACEMENT, rel=1e-12)


@pytest.mark.parametrize("sail_set", ["upwind", "downwind"])
def test_sail_set_areas_are_table_1(ultime30, sail_set):
    """Sum of the sail areas of each set within 1 % of Table 1 (430 m2 upwind, 650 m2 down)."""
    area = sum(s.area for s in ultime30.sails_in_set(sail_set))
    assert area == pytest.approx(SAIL_AREA[sail_set], rel=0.01)


def _rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _panel_ends(app):
    """Design-frame end points of every panel of a fully deployed appendage (extension 1,
    no rake or rudder angle): root + R_impl (start, start + span * span_dir), with
    R_impl = Rz(yaw) Rx(y_in Gamma) (docs/conventions.md; the elevator spans +-span/2)."""
    impl = _rot_z(app.yaw) @ _rot_x(inboard_sign(app.side) * app.cant)
    root = np.asarray(app.root, dtype=float)
    ends = []
    for p in panels(app):
        if p.symmetric:
            a, b = p.start - 0.5 * p.span * p.span_dir, p.start + 0.5 * p.span * p.span_dir
        else:
            a, b = p.start, p.start + p.span * p.span_dir
        ends += [root + impl @ a, root + impl @ b]
    return np.array(ends)


def test_draught_with_board_down_is_within_table_1(ultime30):
    """Deepest point of the boat upright at its design waterline, board fully down: within the
    4.5 m draught of Table 1 and within 0.2 m of it (the board sets it). The DWL is
    conservative: at 14.5 t the boat floats slightly above it (8 kn equilibrium below)."""
    board = ultime30.appendage("board")
    assert board.extension == 1.0
    z_app = {a.name: _panel_ends(a)[:, 2].min() for a in ultime30.appendages}
    z_hull = min(h.position[2] + float(st.z.min()) for h in ultime30.hulls for st in h.stations)
    draught = -min(min(z_app.values()), z_hull)
    print(f"draught {draught:.3f} m; appendage lowest z {z_app}; hulls {z_hull:.3f} m")
    assert DRAUGHT - 0.2 <= draught <= DRAUGHT
    assert -z_app["board"] == pytest.approx(draught)
    # the L-foil tips point inboard and are level upright (beta - Gamma = 90 deg with
    # Gamma = 25 deg, '25 deg in')
    for side in ("port", "starboard"):
        foil = ultime30.appendage(f"foil_{side}")
        elbow, tip = _panel_ends(foil)[2:]
        direction = (tip - elbow) / np.linalg.norm(tip - elbow)
        assert math.degrees(math.asin(-direction[2])) == pytest.approx(0.0, abs=1e-9)
        assert direction[1] * inboard_sign(side) > 0.0


def test_beam_and_length_from_offsets(ultime30):
    """Beam over the floats 21 m and length overall 30 m ([Thesis] Table 1) from the offsets
    placed at the hulls' positions; the rig stays under the 35 m air draught."""
    y_out = max(abs(h.position[1]) + float(st.half_breadth.max())
                for h in ultime30.hulls for st in h.stations)
    xs = [h.position[0] + st.x for h in ultime30.hulls for st in h.stations]
    assert 2.0 * y_out == pytest.approx(BEAM, abs=0.05)
    assert max(xs) - min(xs) == pytest.approx(LENGTH, abs=1e-6)
    for s in ultime30.sails:
        assert 0.0 < s.ce[2] < 0.5 * AIR_DRAUGHT and s.effective_height < AIR_DRAUGHT
    for w in ultime30.windage:
        assert w.position[2] < 0.5 * AIR_DRAUGHT + 1.0


# --------------------------------------------------------------------------- equilibria

def _scenario(tws, **equilibrium):
    data = {"name": f"eq_{tws}", "wind": {"tws": tws, "twa": "120 deg", "tack": "port"},
            "dofs": {"locked": ["yaw"]}}
    if equilibrium:
        data["equilibrium"] = equilibrium
    return ScenarioConfig.model_validate(data)


def _earth_vertical(x):
    """z-row of R_0b: the earth-vertical component of a body-frame force."""
    return np.array([-math.sin(x[THETA]), math.cos(x[THETA]) * math.sin(x[PHI]),
                     math.cos(x[THETA]) * math.cos(x[PHI])])


@pytest.fixture(scope="module")
def hull_borne(ultime30):
    built = build_model(ultime30, _scenario("8 kn"))
    return built, solve_equilibrium(built)


@pytest.fixture(scope="module")
def flying(ultime30):
    built = build_model(ultime30, _scenario("20 kn", adjust="flat_for_ride_height",
                                            target_ride_height="2.8 m"))
    return built, solve_equilibrium(built)


def test_hull_borne_equilibrium_at_8_kn(hull_borne):
    """8 kn TWA 120, port tack, yaw locked, full-power sails: the steady state exists, its
    re-evaluated loads balance in every free DOF to the solver's tolerance (RESIDUAL_TOL = 1e-7 g
    on the accelerations), and the boat sails on its central hull: immersed, carrying most of
    the weight, ride height negative. Plausibility ([Larsson] ch. 14): small heel and leeway, a
    light multihull reaching in light air at 0.5 to 2 x TWS."""
    built, eq = hull_borne
    _, elem, diag = check_balance(built, eq, "ultime30 hull-borne 8 kn", 30.0)
    names = built.element_names
    i_central = names.index("central")
    assert diag[i_central, 0] > 1.0  # immersed volume [m^3]
    weight = built.model.body[B_MASS] * built.model.body[B_G]
    assert elem[i_central, :3] @ _earth_vertical(eq.state) > 0.5 * weight
    q = eq.quantities
    assert 4.0 * KN < q["boat_speed"] < 16.0 * KN
    assert abs(q["heel"]) < math.radians(10.0) and abs(q["leeway"]) < math.radians(10.0)
    assert q["ride_height"] < 0.0


def test_flying_equilibrium_at_20_kn(flying):
    """20 kn TWA 120 with equilibrium.adjust = flat_for_ride_height, target 2.8 m ([Thesis]
    Part III §2.1): the steady state flies with the central hull clear of the water (zero
    immersed volume, ride height 2.8 m to 1e-6 m), at 30-50 kn (Ultimes reach at 1.5-2.5 x TWS; the fastest of the states found), heeled to leeward, on the
    leeward (starboard, on port tack) L-foil, which carries more than half the weight, and
    rudders, while the windward foil and float rudder are raised; its loads balance in the free
    DOFs to the solver's tolerance (see the hull-borne case)."""
    built, eq = flying
    tau, elem, diag = check_balance(built, eq, "ultime30 flying 20 kn", 30.0)
    names = built.element_names
    assert diag[names.index("central"), 0] == 0.0
    q = eq.quantities
    assert q["ride_height"] == pytest.approx(2.8, abs=1e-6)
    assert 30.0 * KN < q["boat_speed"] < 50.0 * KN
    assert eq.branch == "flying" and not eq.hulls_in_water
    assert q["boat_speed"] >= max(s.quantities["boat_speed"] for s in eq.branches
                                  if s.stable == eq.stable) - 1e-9
    assert 0.0 < q["heel"] < math.radians(20.0)
    assert 0.0 <= eq.flat <= 1.0
    ez = _earth_vertical(eq.state)
    weight = built.model.body[B_MASS] * built.model.body[B_G]
    assert elem[names.index("foil_port"), :3] @ ez == 0.0
    assert np.all(elem[names.index("rudder_port")] == 0.0)
    assert elem[names.index("foil_starboard"), :3] @ ez > 0.5 * weight
    # wetted area [m^2]: the central rudder is in the water; since issue 19's redesign
    # (elevators at 2 deg, faired windage) the trim is 0.5 deg bow down at this ride height and
    # the leeward float's rudder, 3 m further up with the float, runs clear of it
    assert diag[names.index("rudder_central"), 0] > 0.0
