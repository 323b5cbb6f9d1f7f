"""Trim like a crew (dvpp.equilibrium.trim; issue 19 item 1).

What is checked, and against what:

* the optimiser against an independent brute-force search: a grid over the crew's settings
  (flat x reef of the YD-41, every node solved as an ordinary equilibrium at fixed settings by
  the least squares of SteadyProblem) may not beat the optimiser's speed by more than 0.5 %
  (issue 19's test; the grid's step, 0.05, is finer than the speed's sensitivity resolves);
* every state returned is a converged equilibrium (scaled residual below RESIDUAL_TOL, the
  tolerance of every dvpp state) inside the boat's declared sailing limits, and names the
  limits that are active;
* with yaw free the rudders balance the yaw moment (its residual vanishes); with yaw locked the
  lock's moment is reported, not hidden;
* the boat file's limits need units, and a setting names controls the boat has.
"""

import math

import numpy as np
import pytest

from box_boat import REPO
from dvpp.config import ConfigError, load_boat
from dvpp.core import layout as L
from dvpp.equilibrium.problem import KN, RESIDUAL_TOL, SteadyProblem
from dvpp.equilibrium.trim import LIMIT_TOL, CrewTrim, _skimming, trim_like_a_crew
from dvpp.run import equilibrium_case, scenario_from_dict
from dvpp.simulation.model import build_model

DEG = math.pi / 180.0
YD41 = REPO / "boats" / "yd41.yaml"


#: The heel limit of these tests (the YD-41 file's own is python-vpp's 35 deg): at 25 deg the
#: limit is active upwind from about 12 kn, which is what the tests exercise.
MAX_HEEL = 25.0 * DEG


def _built(boat_path, tws, twa, **eq):
    boat = load_boat(boat_path)
    boat.sailing = boat.sailing.model_copy(update={"max_heel": MAX_HEEL})
    data = {"name": "trim", "wind": {"tws": tws, "twa": twa},
            "equilibrium": {"adjust": "crew", **eq}}
    return build_model(boat, scenario_from_dict(data))


@pytest.fixture(scope="module")
def yd41_upwind():
    built = _built(YD41, "16 kn", "45 deg")
    return built, trim_like_a_crew(built)


def test_the_crew_trim_is_a_converged_equilibrium_within_the_limits(yd41_upwind):
    built, result = yd41_upwind
    eq = result.chosen
    problem = SteadyProblem(built, eq.controls)
    x = eq.state
    vals = {"boat_speed": eq.quantities["boat_speed"], "leeway": eq.quantities["leeway"],
            "z0": float(x[L.Z0]), "heel": eq.quantities["heel"], "trim": eq.quantities["trim"]}
    problem.fixed = vals
    r = problem.residual(np.array([vals[n] for n in problem.names]))
    assert np.max(np.abs(r)) < RESIDUAL_TOL
    sailing = built.boat.sailing
    assert eq.quantities["heel"] <= sailing.max_heel + LIMIT_TOL["angle"]
    for name, value in eq.settings.items():
        setting = next(s for s in sailing.trim if s.name == name)
        assert setting.min - 1e-9 <= value <= setting.max + 1e-9
        for target in setting.controls:
            if target in built.control_names:
                assert eq.controls[built.control_names.index(target)] == pytest.approx(value)


def test_upwind_in_16_knots_the_yd41_is_held_at_its_heel_limit(yd41_upwind):
    """In 16 kn at TWA 45 the YD-41 at full sail heels past 25 deg: the crew depowers and the
    limit is active (named), the state at the limit."""
    _, result = yd41_upwind
    eq = result.chosen
    assert "max_heel" in eq.active_limits
    assert eq.quantities["heel"] == pytest.approx(25.0 * DEG, abs=0.1 * DEG)
    assert eq.settings["reef"] < 1.0 or eq.settings["flat"] < 1.0


def _grid_best(built, flats, reefs, start):
    """Brute force: the fastest equilibrium over the grid within the heel limit."""
    crew = CrewTrim(built)
    names = built.control_names
    best = None
    for flat in flats:
        for reef in reefs:
            base = built.control_base.copy()
            for target in ("main.flat", "jib.flat"):
                base[names.index(target)] = flat
            base[names.index("main.reef")] = reef
            problem = SteadyProblem(built, base)
            err, u, fixed, _ = problem.solve(start)
            if err >= RESIDUAL_TOL:
                continue
            vals = dict(fixed)
            vals.update(zip(problem.names, u))
            if vals["heel"] > built.boat.sailing.max_heel + LIMIT_TOL["angle"]:
                continue
            if best is None or vals["boat_speed"] > best[0]:
                best = (vals["boat_speed"], flat, reef)
    assert crew.settings  # the grid spans the boat's own settings
    return best


def test_no_brute_force_grid_over_the_settings_beats_the_optimiser(yd41_upwind):
    """Issue 19: 'no brute-force grid over the settings beats the optimiser by more than
    0.5 %'. Grid flat 0.30-1.00 x reef 0.60-1.00, step 0.05, each node solved from the
    optimiser's own state (a neighbouring start reaches the same branch)."""
    built, result = yd41_upwind
    eq = result.chosen
    start = {"boat_speed": eq.quantities["boat_speed"], "leeway": eq.quantities["leeway"],
             "heel": eq.quantities["heel"], "trim": eq.quantities["trim"],
             "z0": float(eq.state[L.Z0]), "flat": 0.7, "rudder": 0.0}
    best = _grid_best(built, np.arange(0.30, 1.0001, 0.05), np.arange(0.60, 1.0001, 0.05), start)
    assert best is not None
    assert eq.quantities["boat_speed"] >= best[0] * (1.0 - 0.005), (
        f"grid {best[0] / KN:.3f} kn at flat {best[1]:.2f} reef {best[2]:.2f} against the "
        f"optimiser's {eq.quantities['boat_speed'] / KN:.3f} kn")


def test_in_light_air_nothing_is_depowered():
    """8 kn at TWA 60: the YD-41 is under-powered, heels far less than 25 deg, and the crew
    sails full sail (the settings at the top of their ranges, named as active)."""
    result = trim_like_a_crew(_built(YD41, "8 kn", "60 deg"))
    eq = result.chosen
    assert eq.quantities["heel"] < 20.0 * DEG
    assert eq.settings["flat"] == pytest.approx(1.0, abs=1e-3)
    assert eq.settings["reef"] == pytest.approx(1.0, abs=1e-3)
    assert {"flat:max", "reef:max"} <= set(eq.active_limits)


@pytest.fixture(scope="module")
def ultime32_reaching():
    """ultime32 at 20 kn TWA 110 trimmed with yaw free and with yaw locked."""
    boat = load_boat(REPO / "boats" / "ultime32.yaml")
    out = {}
    for locked in ((), ("yaw",)):
        data = {"name": "trim", "wind": {"tws": "20 kn", "twa": "110 deg"},
                "dofs": {"locked": list(locked)}, "equilibrium": {"adjust": "crew"}}
        built = build_model(boat, scenario_from_dict(data))
        out[locked] = (built, trim_like_a_crew(built).chosen)
    return out


def test_with_yaw_free_the_rudders_balance_the_yaw_moment(ultime32_reaching):
    """The yaw moment's residual vanishes (round-off of the generalised loads, the weight
    times a metre times RESIDUAL_TOL) with the rudder angle among the unknowns; no lock."""
    built, eq = ultime32_reaching[()]
    assert np.isfinite(eq.rudder_angle) and abs(eq.rudder_angle) < 15 * DEG
    weight = built.model.body[L.B_MASS] * built.model.body[L.B_G]
    assert eq.residual_moment < 10.0 * RESIDUAL_TOL * weight
    assert eq.lock_loads == {}


def test_with_yaw_locked_the_lock_moment_is_reported(ultime32_reaching):
    """Locked yaw: no rudder unknown, and the moment the lock supplies is the state's own
    yaw moment (all accelerations vanish in a steady state: lambda = -tau_yaw)."""
    built, eq = ultime32_reaching[("yaw",)]
    assert set(eq.lock_loads) == {"yaw"}
    from dvpp.core.loads import accelerations
    scr = built.scratch()
    scr.lock_value[:] = 0.0
    accelerations(-1.0, eq.state, eq.controls, built.model, scr, False)
    assert eq.lock_loads["yaw"] == pytest.approx(-scr.tau[5], rel=1e-9, abs=1e-6)


def test_the_reaching_trimaran_flies_within_its_limits(ultime32_reaching):
    """The crew trim of ultime32 at 20 kn TWA 110 flies (no hull in the water) at most 12 deg
    heeled, every wet elevator and the leeward tip at least a chord deep (its sailing block)."""
    for built, eq in ultime32_reaching.values():
        assert eq.branch == "flying"
        assert eq.quantities["heel"] <= 12 * DEG + LIMIT_TOL["angle"]
        margins = {name: m for name, _, m in CrewTrim(built).limit_margins(eq)}
        assert "min_tip_depth:foil_starboard" in margins or "min_tip_depth:foil_port" in margins
        assert any(name.startswith("min_elevator_depth") for name in margins)
        for name, kind, margin in CrewTrim(built).limit_margins(eq):
            assert margin >= -LIMIT_TOL[kind], name


def test_the_command_line_path_reports_settings_and_limits():
    """The boat file's own limits (35 deg, python-vpp's) through dvpp.run.equilibrium_case."""
    _, eq = equilibrium_case(YD41, "20 kn", "45 deg", adjust="crew")
    assert set(eq.settings) == {"flat", "reef"}
    assert eq.quantities["heel"] <= 35.0 * DEG + LIMIT_TOL["angle"]
    assert eq.stable is not None and eq.eigenvalues is not None


def _boat_text(sailing):
    text = YD41.read_text()
    head = text[:text.index("\nsailing:")]
    return head.replace("data/", str(YD41.parent / "data") + "/") + "\n" + sailing


@pytest.mark.parametrize("sailing, message", [
    ("sailing:\n  max_heel: 25\n", "sailing.max_heel"),
    ("sailing:\n  min_ride_height: 0.5\n", "sailing.min_ride_height"),
    ("sailing:\n  min_cavitation_margin: \"0.1 m\"\n", "sailing.min_cavitation_margin"),
    ("sailing:\n  trim:\n    - {name: f, controls: [main.flat], min: 0.3, max: 1.3}\n",
     "sailing.trim[0]: max"),
    ("sailing:\n  trim:\n    - {name: r, controls: [keel.rake], min: 1, max: 3}\n",
     "needs a unit"),
    ("sailing:\n  trim:\n    - {name: f, controls: [genoa.flat], min: 0.3, max: 1.0}\n",
     "unknown element 'genoa'"),
    ("sailing:\n  trim:\n    - {name: f, controls: [main.flat, keel.rake], min: 0.3, "
     "max: 1.0}\n", "all angles"),
])
def test_sailing_limits_are_checked_with_their_key_path(tmp_path, sailing, message):
    path = tmp_path / "boat.yaml"
    path.write_text(_boat_text(sailing))
    with pytest.raises(ConfigError) as err:
        load_boat(path)
    assert message in str(err.value)
    assert len(str(err.value).strip().splitlines()) <= 3


def test_dvpp_equilibrium_adjust_crew_prints_the_settings_and_active_limits():
    import json

    from typer.testing import CliRunner

    from dvpp.cli import app

    result = CliRunner().invoke(app, ["equilibrium", str(YD41), "--tws", "20kn", "--twa", "45deg",
                                      "--adjust", "crew", "--json"])
    assert result.exit_code == 0, result.output
    out = json.loads(result.output)
    assert set(out["settings"]) == {"flat", "reef"}
    # in 20 kn the crew reefs to the deepest reef and eases the sheets, below 35 deg of heel
    assert "reef:min" in out["active_limits"] and out["settings"]["flat"] < 1.0
    assert out["heel_deg"] <= 35.0 + 0.02
    assert out["lock_loads"] and set(out["lock_loads"]) == {"yaw_N_m"}


def test_the_best_sail_set_is_the_fastest_of_every_set_solved_alone():
    """``--sail-set best`` (dvpp.run.best_sail_set): the crew chooses the sails. At 12 kn TWA
    150 the YD-41's kite beats main and jib; the state returned is the kite's own trim (the
    same speed as that set solved alone) and the JSON lists each set's speed."""
    import json

    from typer.testing import CliRunner

    from dvpp.cli import app

    args = ["equilibrium", str(YD41), "--tws", "12kn", "--twa", "150deg", "--adjust", "crew",
            "--json"]
    best = json.loads(CliRunner().invoke(app, args + ["--sail-set", "best"]).output)
    alone = {s: json.loads(CliRunner().invoke(app, args + ["--sail-set", s]).output)
             for s in ("upwind", "downwind")}
    assert set(best["sail_set_speeds_kn"]) == {"upwind", "downwind"}
    for s in ("upwind", "downwind"):
        assert best["sail_set_speeds_kn"][s] == pytest.approx(alone[s]["boat_speed_kn"], rel=1e-9)
        assert alone[s]["sail_set"] == s
    assert best["sail_set"] == "downwind"
    assert best["boat_speed_kn"] == pytest.approx(alone["downwind"]["boat_speed_kn"], rel=1e-9)
    assert best["boat_speed_kn"] > alone["upwind"]["boat_speed_kn"]


def test_continuation_from_a_neighbouring_trim_reaches_the_same_optimum(yd41_upwind):
    """Started only from its own trimmed state (with its settings, dvpp.equilibrium.trim.
    trim_start), the optimiser returns that optimum again: the continuation a polar uses."""
    from dvpp.equilibrium.trim import trim_start

    built, result = yd41_upwind
    eq = result.chosen
    again = trim_like_a_crew(built, extra_starts=[trim_start(eq)]).chosen
    assert again.quantities["boat_speed"] == pytest.approx(eq.quantities["boat_speed"],
                                                           rel=1e-4)
    for name, value in eq.settings.items():
        assert again.settings[name] == pytest.approx(value, abs=2e-3)


def test_a_hull_skimming_at_the_surface_is_flight_below_the_ride_height_limit():
    """The ride-height limit max(h - h_min, -h) >= 0 lets a hull in the water through (h <= 0);
    at h = 0 the hull touches but carries nothing, and the state is classified flying: that
    edge (where the foils are deepest, which the optimiser finds: 48 kn at 20 kn TWA 110 on
    ultime32 before this check) is flight below the limit and is dropped
    (dvpp.equilibrium.trim._skimming); a hybrid state at h = 0 and a flying one at the limit
    are kept."""
    from types import SimpleNamespace


    def state(branch, h):
        return SimpleNamespace(branch=branch, quantities={"ride_height": h})

    sailing = SimpleNamespace(min_ride_height=0.5)
    assert _skimming(sailing, state("flying", 1e-8))
    assert not _skimming(sailing, state("hybrid", 1e-8))
    assert not _skimming(sailing, state("flying", 0.5 - 1e-4))
    assert not _skimming(SimpleNamespace(min_ride_height=None), state("flying", 0.0))


@pytest.mark.slow
def test_a_run_starts_from_the_crews_trim_of_its_scenario():
    """``equilibrium.adjust: crew`` in a scenario: ``dvpp simulate`` starts from the state that
    ``dvpp modes`` and ``dvpp tune`` solve (dvpp.equilibrium.solve_case_equilibrium), the
    crew's trim, and not from a branch search at the boat's own settings (which it did before:
    with yaw locked at 20 kn TWA 140, 35.9 kn at 10.9 deg of leeway instead of the crew's
    46.9 kn)."""
    from dvpp.run import load_case, scenario_equilibrium_case
    from dvpp.simulation.simulate import simulate

    path = REPO / "scenarios" / "twa_hold.yaml"
    boat, scenario = load_case(REPO / "boats" / "ultime32.yaml", path)
    short = scenario.model_copy(update={"simulation": scenario.simulation.model_copy(
        update={"duration": 0.1}), "perturbations": []})
    res = simulate(build_model(boat, short))
    _, eq = scenario_equilibrium_case(REPO / "boats" / "ultime32.yaml", path)
    np.testing.assert_array_equal(res.equilibrium.state, eq.state)
    assert res.equilibrium.settings == eq.settings and eq.settings


def test_a_scenario_ride_height_limit_only_with_the_crew_trim():
    """``equilibrium.min_ride_height`` replaces the boat file's ``sailing.min_ride_height`` for
    a crew trim (a sea state's limit); with another ``adjust`` it is a one-line error naming
    the key."""
    data = {"name": "x", "wind": {"tws": "20 kn", "twa": "140 deg"},
            "equilibrium": {"adjust": "flat_for_ride_height", "target_ride_height": "3 m",
                            "min_ride_height": "1.5 m"}}
    with pytest.raises(ConfigError) as err:
        scenario_from_dict(data)
    (line,) = str(err.value).strip().splitlines()
    assert "equilibrium.min_ride_height" in line and "only allowed when adjust is 'crew'" in line
