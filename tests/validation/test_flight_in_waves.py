"""Flight in waves with the ride-height law (issue 20 item 7; docs/control.md, "Flight in waves").

scenarios/jonswap.yaml (JONSWAP Hs 2 m, Tp 8 s, 30 deg off the port bow) with fixed controls
comes down onto its hulls (docs/models.md §11.6: a loss of mean ride height, then the
fixed-control instability of the lower flight); scenarios/jonswap_lqr.yaml flies the same sea
with the LQR ride-height law that `dvpp tune` designs at that trim. What is checked is what
the docs state, measured by docs/tools/flight_in_waves.py:

* the law is stable in closed loop at the trim it was designed at (its eigenvalues, the
  linearisation of dvpp.stability.closed_loop), where the fixed-control trim is stable too
  (the law is not there to stabilise the calm trim but to hold the ride height in the sea);
* with fixed controls the boat touches down in the 300 s; with the law through rake actuators
  limited to the crew's trim range of the boat file (as docs/tools/flight_in_waves.py runs it:
  L-foils -1..9 deg, rudders -2..4 deg, an assumed 10 deg/s and 0.1 s servo) it does not, and
  the ride height's standard deviation after the ramp falls (1.65 -> 0.32 m measured,
  2026-12-22); the same law on unlimited rakes asks for 32 deg of foil rake, past the
  section's stall, and touches down too, later (217 s against 53 s);
* the leeward L-foil breaches with the law too (its deepest point at the surface for several
  seconds in all): the run is a statement about the rigid-body flight, not a design result,
  since a breaching foil ventilates (not modelled yet, issue 20 item 3) -- the docs say so,
  and this test fails if that stops being true, so that the docs are revisited.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate
from dvpp.stability.closed_loop import linearize_closed_loop

REPO = Path(__file__).resolve().parents[2]
AFTER_RAMP_S = 30.0


#: the crew's trim ranges of boats/ultime32.yaml ``sailing.trim`` as rake actuators; the rate
#: and lag are assumed (no published figure), as in docs/tools/flight_in_waves.py
RAKE_ACTUATORS = [
    {"name": "foil_rams", "controls": ["foil_port.rake", "foil_starboard.rake"],
     "range": ["-1 deg", "9 deg"], "rate": "10 deg/s", "lag": "0.1 s"},
    {"name": "rudder_rams", "controls": ["rudder_central.rake", "rudder_port.rake",
                                         "rudder_starboard.rake"],
     "range": ["-2 deg", "4 deg"], "rate": "10 deg/s", "lag": "0.1 s"},
]


def _run(scenario_file, boat_file=REPO / "boats" / "ultime32.yaml"):
    boat, scenario = load_case(boat_file, REPO / "scenarios" / scenario_file)
    built = build_model(boat, scenario)
    return built, simulate(built)


def _boat_with_rake_actuators(folder):
    data = yaml.safe_load((REPO / "boats" / "ultime32.yaml").read_text())
    data["actuators"] = RAKE_ACTUATORS
    shutil.copytree(REPO / "boats" / "data", folder / "data")
    path = folder / "ultime32_rake_actuators.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _first_touchdown(ds):
    wet = ds["hull_volume"].values.sum(axis=1) > 1e-6
    return float(ds["time"].values[wet][0]) if wet.any() else None


@pytest.mark.slow
def test_the_law_flies_hs_2m_where_fixed_controls_touch_down(tmp_path):
    _, fixed = _run("jonswap.yaml")
    built, flown = _run("jonswap_lqr.yaml", _boat_with_rake_actuators(tmp_path))
    eq = flown.equilibrium
    assert np.max(eq.eigenvalues.real) < 0.0  # the calm trim is stable with fixed controls
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    assert np.max(lin.eigenvalues.real) < 0.0  # and in closed loop, actuators included

    ds0, ds1 = fixed.dataset, flown.dataset
    assert _first_touchdown(ds0) is not None  # fixed controls: onto the hulls (53 s measured)
    t = ds1["time"].values
    assert flown.status == "completed" and t[-1] == pytest.approx(300.0)
    assert _first_touchdown(ds1) is None  # the law in the trim range: no touchdown in 300 s
    after0, after1 = ds0["time"].values >= AFTER_RAMP_S, t >= AFTER_RAMP_S
    std0 = ds0["ride_height"].values[after0].std()
    std1 = ds1["ride_height"].values[after1].std()
    assert std1 < 0.6 * std0
    apps = [str(a) for a in ds1["appendage"].values]
    leeward = ds1["appendage_immersion"].values[after1, apps.index("foil_starboard")]
    dry_s = (t[1] - t[0]) * np.count_nonzero(leeward <= 0.0)
    assert dry_s > 1.0  # the leeward foil breaches: docs/control.md says what that means
    _, unlimited = _run("jonswap_lqr.yaml")  # the same law on ideal, unlimited rakes
    rake = unlimited.dataset["control_value"].sel(control="foil_starboard.rake").values
    assert np.degrees(rake.max()) > 12.0  # past the section's stall angle
    assert _first_touchdown(unlimited.dataset) > _first_touchdown(ds0)


@pytest.mark.slow
def test_the_crews_trim_flown_in_hs_2m_stays_off_its_hulls():
    """scenarios/jonswap_flown.yaml: the crew's trim of the demo's wind at a 1.5 m ride-height
    limit (the scenario's ``equilibrium.min_ride_height``), every DOF free, flown by the TWA
    law and the ride-height LQR designed at it, in the same Hs 2 m sea: it flies the 300 s
    without touching down (no litre immersed), the L-foil never breaching (its deepest point
    0.87 m under the local surface at least, measured 2026-12-22; the tip is a chord deep at
    the trim), the ride height's standard deviation 0.07 m. The crew's flat-water trim of
    scenarios/twa_hold.yaml (the boat file's 0.5 m limit) with its own laws touches down in
    the same sea within seconds of the ramp (12 s measured): the ride-height limit is the
    sea's, not the boat's."""
    built, flown = _run("jonswap_flown.yaml")
    eq = flown.equilibrium
    assert eq.quantities["ride_height"] >= 1.5 - 0.005  # the scenario's limit, not the file's
    lin = linearize_closed_loop(built, eq.state, eq.controls)
    assert np.max(lin.eigenvalues.real) < 0.0
    ds = flown.dataset
    t = ds["time"].values
    assert flown.status == "completed" and t[-1] == pytest.approx(300.0)
    assert _first_touchdown(ds) is None
    after = t >= AFTER_RAMP_S
    apps = [str(a) for a in ds["appendage"].values]
    leeward = ds["appendage_immersion"].values[after, apps.index("foil_starboard")]
    assert leeward.min() > 0.5
    assert ds["ride_height"].values[after].std() < 0.15
    boat, twa_hold = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "twa_hold.yaml")
    in_sea = twa_hold.model_copy(update={"waves": built.scenario.waves, "perturbations": []})
    low = simulate(build_model(boat, in_sea))
    assert _first_touchdown(low.dataset) is not None
