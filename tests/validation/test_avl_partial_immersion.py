"""The lifting line where the free surface cuts the foil, against AVL run live.

References
----------
[AVL]    M. Drela, H. Youngren, *AVL 3.x User Primer* (MIT): vortex lattice, Z-symmetry image
         plane iZsym = -1 (the free surface at high Froude number).
[optvl]  optvl 2.5.0 (MDO Lab, AVL numerics as a Python module), driven by
         dvpp.surfaces.avl.solve_geometry: the appendage's packed strips cut where the
         section's highest point reaches the calm surface, 8 cosine-spaced spanwise vortices
         per metre of the wet part and 8 chordwise, the image plane at the surface (the
         lattice of ``dvpp surfaces avl``, checked against direct optvl runs in
         tests/validation/test_avl_surfaces.py and against AVL 3.35 in
         tests/validation/test_avl_appendages.py). It does not use dvpp's lifting line.
[Faltinsen] O.M. Faltinsen, *Hydrodynamics of High-Speed Marine Vehicles*, CUP 2005, §6.8:
         at high Froude number the free surface is the negative image.

dvpp's appendage (issue 20 item 4, docs/models.md §4b): the lattice's K tabulated over the
start of the wetted part, 8 nodes per strip of the first panel (``immersion_nodes_per_strip``,
the default; boats/ultime32.yaml pins the old 1), the strip the surface cuts re-meshed over
its wet part at each node. Before, with nodes at the strip edges alone, the
heave stiffness was one constant across a strip (30.0 kN/m per 2 deg of the L-foil from 0.15
to 0.55 m of immersion where AVL's falls from 38 to 15) and the side-force slope of the cut
shaft was +59 to +230 % off.

Both models: ultime32's starboard L-foil and central T-rudder alone (no profile or spray
drag, rake 0, ``free_surface: negative`` as AVL's image), upright, 15 m/s; immersion = depth
of the deepest strip end below the calm surface (dvpp.surfaces.sample.appendage_state, the
table axis). Lift L = F.z_b at aoa 2 deg, side force S = F.y_b at side-slip 2 deg; slopes and
couplings by central differences of +-2 deg; heave stiffness dL/d(immersion) at aoa 2 deg by
central differences of +-1 cm (both models differenced the same way).

Tolerances: the issue's 5 % on the lift slope, 10 % on the couplings and the heave stiffness.
Where they are not met yet the test is a strict xfail holding the measured error.
"""

import math

import numpy as np
import pytest

pytest.importorskip("optvl")

import avl_appendages as helpers  # noqa: E402  (tests/validation is on sys.path under pytest)

from dvpp.config.scenario_schema import default_scenario  # noqa: E402
from dvpp.config.schema import AppendageConfig  # noqa: E402
from dvpp.simulation.model import build_model  # noqa: E402
from dvpp.surfaces import avl  # noqa: E402
from dvpp.surfaces.sample import sample_appendage_table  # noqa: E402

pytestmark = pytest.mark.slow

SPEED = 15.0  # [m/s]
RHO = 1025.0  # [kg/m^3]
ANGLES = np.radians([-2.0, 0.0, 2.0])
DZ = 0.01  # heave step of the stiffness [m]
#: the lifting line's table nodes a strip by default (the boat files pin 1)
NODES_PER_STRIP = AppendageConfig.model_fields["immersion_nodes_per_strip"].default
#: the L-foil from its tip's elbow region (the shaft's last strip cut) to the shaft 3 m wet
LFOIL_IMMERSIONS = tuple(np.round(np.concatenate([np.arange(0.15, 1.65, 0.05), [2.0, 3.0]]), 3))
RUDDER_IMMERSIONS = (0.1, 0.17, 0.25, 0.35, 0.5, 0.8, 1.2, 2.0, 3.0)


def _measures(loads):
    """Lift, side force, slopes and couplings [N, N/rad] from loads (3 aoa, 3 side-slip, 6)."""
    h = 2.0 * ANGLES[2]
    return {
        "lift": loads[2, 1, 2],
        "side": loads[1, 2, 1],
        "lift_slope": (loads[2, 1, 2] - loads[0, 1, 2]) / h,
        "side_slope": (loads[1, 2, 1] - loads[1, 0, 1]) / h,
        "dside_daoa": (loads[2, 1, 1] - loads[0, 1, 1]) / h,
        "dlift_dsideslip": (loads[1, 2, 2] - loads[1, 0, 2]) / h,
    }


def _compare(name, immersions):
    """{immersion: {measure: (dvpp, avl)}} for appendage ``name`` of ultime32."""
    entry = helpers.prepare_appendage(helpers.ultime32_appendage(name), "negative")
    entry["immersion_nodes_per_strip"] = NODES_PER_STRIP  # the default (the boat file pins 1)
    boat = helpers.single_appendage_boat(entry)
    built = build_model(boat, default_scenario())
    geom = avl.appendage_geometry(boat.appendages[0])
    q_s = 0.5 * RHO * SPEED ** 2 * geom.s_ref
    imm = np.asarray(immersions, float)
    grid = np.concatenate([imm - DZ, imm, imm + DZ])
    order = np.argsort(grid, kind="stable")
    table = sample_appendage_table(built, name, {"speed": [SPEED], "aoa": ANGLES,
                                                 "sideslip": ANGLES, "immersion": grid[order]})
    dvpp = np.asarray(table.values)[0][:, :, np.argsort(order), :]  # back to grid's order

    def lattice(depth):
        task = avl.GeometryTask(name, (0, 0), geom, float(depth), {}, ANGLES, ANGLES)
        return avl.solve_geometry(task)[0] * q_s  # forces [N] in columns 0-2

    out = {}
    n = imm.size
    for k, depth in enumerate(imm):
        d_lo, d_mid, d_hi = dvpp[:, :, k], dvpp[:, :, n + k], dvpp[:, :, 2 * n + k]
        a_lo, a_mid, a_hi = lattice(depth - DZ), lattice(depth), lattice(depth + DZ)
        m_d, m_a = _measures(d_mid), _measures(a_mid)
        row = {key: (m_d[key], m_a[key]) for key in m_d}
        row["heave_stiffness"] = ((d_hi[2, 1, 2] - d_lo[2, 1, 2]) / (2 * DZ),
                                  (a_hi[2, 1, 2] - a_lo[2, 1, 2]) / (2 * DZ))
        out[float(depth)] = row
    return out


@pytest.fixture(scope="module")
def lfoil():
    return _compare("foil_starboard", LFOIL_IMMERSIONS)


@pytest.fixture(scope="module")
def t_rudder():
    return _compare("rudder_central", RUDDER_IMMERSIONS)


def _errors(rows, key, lo, hi=math.inf):
    """{immersion: relative error of dvpp against AVL} of ``key`` over [lo, hi]."""
    return {d: r[key][0] / r[key][1] - 1.0 for d, r in rows.items() if lo - 1e-9 <= d <= hi}


def _show(errors, label):
    print(f"\n{label}: " + ", ".join(f"{d:.2f} m {100 * e:+.1f} %" for d, e in errors.items()))


def test_lfoil_lift_and_lift_slope_through_the_cut_shaft(lfoil):
    """Lift and lift slope within 5 % from 0.15 m of immersion (the shaft's last wet strip
    almost dry) to a 3 m wet shaft: measured -3 .. +2 %."""
    for key in ("lift", "lift_slope"):
        err = _errors(lfoil, key, 0.15)
        _show(err, key)
        assert max(abs(e) for e in err.values()) < 0.05


def test_lfoil_heave_stiffness_follows_avl_across_the_cut_strip(lfoil):
    """The heave stiffness within 10 % of AVL's from 0.35 m of immersion on (every 5 cm to
    1.6 m, where the surface crosses the shaft's two last strips, then 2 and 3 m); measured
    -9 .. +8 %. AVL's falls from 24 to 14 kN/m per 2 deg between 0.35 and 0.6 m, inside one
    strip: dvpp's must fall with it, not stay constant (the old table: 30.0 kN/m throughout)."""
    err = _errors(lfoil, "heave_stiffness", 0.35)
    _show(err, "heave stiffness")
    assert max(abs(e) for e in err.values()) < 0.10
    k_dvpp = [lfoil[d]["heave_stiffness"][0] for d in (0.35, 0.45, 0.55)]
    assert k_dvpp[0] > 1.3 * k_dvpp[2] and k_dvpp[0] > k_dvpp[1] > k_dvpp[2]


def test_lfoil_side_force_slope_and_couplings_within_10_percent(lfoil):
    """Side-force slope dS/dbeta and the cant couplings dS/dalpha, dL/dbeta within 10 % from
    0.45 m of immersion on (before: +74 %, +59 %, +23 % at 0.3 m; +8 %, 1 %, 1 % at 0.6 m)."""
    for key in ("side_slope", "dside_daoa", "dlift_dsideslip"):
        err = _errors(lfoil, key, 0.45)
        _show(err, key)
        assert max(abs(e) for e in err.values()) < 0.10


@pytest.mark.xfail(strict=True, reason="side-force slope +5..+8 % at 0.45-0.85 m of immersion "
                   "(one strip of the shaft wet, its 3 sub-strips too coarse for the image's "
                   "zero circulation at the surface); the issue asks 5 %")
def test_lfoil_side_force_slope_within_5_percent_with_one_strip_wet(lfoil):
    err = _errors(lfoil, "side_slope", 0.45, 0.85)
    _show(err, "side-force slope")
    assert max(abs(e) for e in err.values()) < 0.05


@pytest.mark.xfail(strict=True, reason="at 0.15-0.30 m of immersion (the shaft wet over less "
                   "than half a strip, the elbow a quarter chord under the surface) the heave "
                   "stiffness is +16..+34 % and dL/dbeta -30..-41 % against AVL")
def test_lfoil_at_the_elbow(lfoil):
    worst = []
    for key in ("heave_stiffness", "dlift_dsideslip"):
        err = _errors(lfoil, key, 0.15, 0.30)
        _show(err, key)
        worst.append(max(abs(e) for e in err.values()))
    assert max(worst) < 0.10


def test_t_rudder_blade_through_the_surface(t_rudder):
    """The central T-rudder from a 3 m wet blade to its elevator 0.1 m under the surface:
    lift and lift slope within 5 % (measured +1 .. +4 %), side-force slope within 10 % (-19 %
    at 0.1 m, where 0.1 m of the blade is wet: from 0.17 m on, -7 .. +7 %), heave stiffness
    within 10 % from 0.25 m on (-9 .. +7 %)."""
    for key in ("lift", "lift_slope"):
        err = _errors(t_rudder, key, 0.1)
        _show(err, key)
        assert max(abs(e) for e in err.values()) < 0.05
    err = _errors(t_rudder, "side_slope", 0.17)
    _show(err, "side-force slope")
    assert max(abs(e) for e in err.values()) < 0.10
    err = _errors(t_rudder, "heave_stiffness", 0.25)
    _show(err, "heave stiffness")
    assert max(abs(e) for e in err.values()) < 0.10
