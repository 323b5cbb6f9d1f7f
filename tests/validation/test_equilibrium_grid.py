"""Equilibria of the default boat over the true-wind grid TWS 6-30 kn x TWA 40-165 deg.

What a designer needs from a VPP over its whole envelope (the issue's acceptance grid):

* no returned state beyond the boat's own limits: |heel| below the capsize heel and |trim|
  below the pitch-pole trim of boats/ultime32.yaml (a state the simulation would stop at once
  is not an equilibrium a designer can use), and none heeled to windward (rejected unless asked);
* the chosen (fastest stable) state is continuous in TWA: between neighbouring TWAs 10 deg apart
  the boat speed changes by less than ``MAX_JUMP`` unless a change is reported: the branch,
  the hulls in the water, or the sail setting (flat, reef) of the chosen state changes, or it
  stops being stable. A larger change without a reported one must be a steep stretch, not a
  step: solved again at the middle TWA, neither half may carry more than ``STEP_SHARE`` of it
  (a step stays whole in one half; a continuous curve splits it about evenly). 5 kn over 10 deg
  is steeper than a published multihull polar away from a change of mode.

The grid is solved by dvpp.equilibrium.sweep with continuation along TWA, as a polar is, one
TWS row per test; at least 80 % of each row's points must be solved (ultime32 today: all 14
at 6, 12 and 18 kn, 12 at 24 and 30 kn, 66 of the 70).
"""

import math

import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.equilibrium.search import WINDWARD_HEEL
from dvpp.equilibrium.sweep import sweep_true_wind
from dvpp.simulation.model import build_model

KN = 1852.0 / 3600.0
TWS_KN = (6, 12, 18, 24, 30)
TWA_DEG = tuple(range(40, 161, 10)) + (165,)
MAX_JUMP = 5.0 * KN
STEP_SHARE = 0.8


def solve_row(boat, tws_kn):
    """The SweepPoints of one TWS row (continuation along TWA) and the built model."""
    sc = ScenarioConfig.model_validate({"name": "grid", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                       "dofs": {"locked": ["yaw"]}})
    built = build_model(boat, sc)
    return sweep_true_wind(built, [tws_kn * KN], [math.radians(a) for a in TWA_DEG]), built


# one test per TWS row (the rows are independent sweeps), so that the two test workers share
# the grid's 70 trims instead of one worker solving them all at the end of the suite
@pytest.mark.slow
@pytest.mark.parametrize("tws", TWS_KN)
def test_grid_row_within_the_limits_and_continuous_in_twa(ultime32, tws):
    points, built = solve_row(ultime32, tws)
    check_no_state_beyond_the_limits(ultime32, points)
    check_chosen_state_is_continuous_in_twa_but_at_reported_changes(points, built, tws)


def check_no_state_beyond_the_limits(boat, points):
    solved = [p for p in points if p.equilibrium is not None]
    assert len(solved) >= 0.8 * len(points), [(p.tws, p.twa, p.error) for p in points
                                              if p.equilibrium is None]
    for p in solved:
        q = p.equilibrium.quantities
        assert abs(q["heel"]) < boat.limits.capsize_heel, (p.tws, p.twa)
        assert abs(q["trim"]) < boat.limits.pitchpole_trim, (p.tws, p.twa)
        assert q["heel"] >= -WINDWARD_HEEL, (p.tws, p.twa)


def check_chosen_state_is_continuous_in_twa_but_at_reported_changes(points, built, tws):
    for a, b in zip(points, points[1:]):
        ea, eb = a.equilibrium, b.equilibrium
        if ea is None or eb is None:
            continue
        reported = (ea.branch != eb.branch or set(ea.hulls_in_water) != set(eb.hulls_in_water)
                    or ea.flat != eb.flat or ea.reef != eb.reef or ea.stable != eb.stable)
        jump = abs(eb.quantities["boat_speed"] - ea.quantities["boat_speed"])
        if reported or jump < MAX_JUMP:
            continue
        trio = sweep_true_wind(built, [a.tws], [a.twa, 0.5 * (a.twa + b.twa), b.twa])
        v = [p.equilibrium.quantities["boat_speed"] for p in trio]
        halves = (abs(v[1] - v[0]), abs(v[2] - v[1]))
        assert max(halves) < STEP_SHARE * abs(v[2] - v[0]), (
            f"TWS {tws} kn, TWA {math.degrees(a.twa):.0f}->{math.degrees(b.twa):.0f} deg: "
            f"a {jump / KN:.1f} kn step on the {ea.branch} branch (halves "
            f"{halves[0] / KN:.1f}, {halves[1] / KN:.1f} kn)")
