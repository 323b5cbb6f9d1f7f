"""A study case's trim: the dogbox fallback of one start and the fast path from the base trim.

The cases are those of the 100-case benchmark study (bench/run_bench.py ``STUDY_100``):
ultime32 in scenarios/heave_dirac.yaml (flying, flat adjusted for a 3.0 m ride height) with
the L-foils' cant and the three elevators' span changed.
"""

from pathlib import Path

import numpy as np
import pytest

from dvpp.equilibrium import RESIDUAL_TOL, solve_case_equilibrium
from dvpp.equilibrium import problem as P
from dvpp.equilibrium.search import SAME_STATE, quick_equilibrium, state_start
from dvpp.simulation.model import build_model
from dvpp.studies.spec import load_study, validate_case

REPO = Path(__file__).resolve().parents[2]

STUDY = """
name: trim_cases
boat: {boat}
scenario: {scenario}
perturbations: [heave]
sweep:
  mode: zip
  parameters:
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["25 deg in", "25 deg in", "25 deg in"]
    - name: elevator_area_scale
      path:
        - "appendages[rudder_central].elevator.span"
        - "appendages[rudder_port].elevator.span"
        - "appendages[rudder_starboard].elevator.span"
      scale: [1.0, 0.9, 0.8]
"""


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    path = tmp_path_factory.mktemp("study") / "trim_cases.yaml"
    path.write_text(STUDY.format(boat=REPO / "boats" / "ultime32.yaml",
                                 scenario=REPO / "scenarios" / "heave_dirac.yaml"))
    study = load_study(path)
    return [build_model(*validate_case(study, c)) for c in study.cases]


def _assert_same(a, b):
    for key in ("boat_speed", "heel", "trim", "leeway", "ride_height"):
        assert abs(a.quantities[key] - b.quantities[key]) <= SAME_STATE[key], key
    assert abs(a.flat - b.flat) <= SAME_STATE["flat"]


def test_a_trf_stall_on_a_load_step_is_solved_by_the_dogbox_fallback(cases):
    """Elevators at 0.9 x span: trust-region reflective stalls from every standard start at a
    scaled residual of about 2e-3, on a step of the leeward float rudder's loads (measured on
    branch trim: z0 moved by 1e-7 m changes that rudder's Fz by 0.5 kN); the dogbox method
    from the same starts reaches a flying state to round-off. The trf-only search failed
    this case before the fallback; with it the case trims at the target ride height."""
    built = cases[1]
    problem = P.SteadyProblem(built)
    assert [m for m, _ in P.SOLVER_METHODS] == ["trf", "dogbox"]
    eq = solve_case_equilibrium(built)
    assert eq.branch == "flying"
    assert abs(eq.quantities["ride_height"] - 3.0) < 1e-3
    err = np.max(np.abs(problem.residual(np.array(
        [eq.quantities["boat_speed"], eq.quantities["leeway"], eq.state[2],
         eq.quantities["heel"], eq.quantities["trim"], eq.flat]))))
    assert problem.names == ["boat_speed", "leeway", "z0", "heel", "trim", "flat"]
    assert err < RESIDUAL_TOL


def test_the_fast_path_from_the_base_trim_is_the_full_search_choice(cases):
    """A neighbouring design (elevators 0.8 x span) started from the base design's trim: the
    fast path returns the state the full search selects, with far fewer evaluations."""
    base = solve_case_equilibrium(cases[0])
    full = solve_case_equilibrium(cases[2])
    fast = solve_case_equilibrium(cases[2], first_starts=[state_start(base)])
    assert fast.stable and fast.branch == "flying"
    _assert_same(fast, full)
    assert fast.evaluations < full.evaluations / 5


def test_the_fast_path_declines_a_start_that_reaches_no_stable_state(cases):
    """A start far from any equilibrium (dead slow, 20 deg heel) reaches no accepted state:
    quick_equilibrium returns None and solve_case_equilibrium falls back to the full search."""
    bad = {"boat_speed": 0.5, "leeway": 0.2, "heel": 0.35, "trim": 0.1, "ride_height": -3.0,
           "z0": -1.0, "flat": 1.0, "rudder": 0.0}
    assert quick_equilibrium(cases[0], [bad], "flying") is None
    eq = solve_case_equilibrium(cases[0], first_starts=[bad])
    _assert_same(eq, solve_case_equilibrium(cases[0]))
