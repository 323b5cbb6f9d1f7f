"""Contract: an event (capsize, pitch-pole, non-finite state) stops the run cleanly and keeps
everything computed up to it.

For each event: ``result.status`` names it, ``result.events`` holds it once with its time, the
Dataset has every sample up to the event (regular times, strictly increasing, the last one at
the event time and holding the offending state), every earlier sample is finite and within
the limits, and there is no convergence time. Where the run can be compared with the same
run without the perturbation, the samples before the perturbation are bit-identical (nothing
computed before the event is lost or altered).

The runs start from the example trimaran's hybrid trim of scenarios/heave_dirac.yaml (33 kn,
heel 3 deg, ride height -0.15 m) and last at most 3 s.
"""

import json
import math

import numpy as np
import pytest
import xarray as xr

from dvpp.config.schema import ScenarioConfig
from dvpp.core.integrate import integrate
from dvpp.core.layout import (B_CAPSIZE, B_PITCHPOLE, DOF_NAMES, N_DIAG, N_STATE, ST_NAN,
                              STATUS_NAMES)
from dvpp.equilibrium import solve_equilibrium
from dvpp.run import summary, write_outputs
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate
from dvpp.simulation.state import lock_values

DEG = math.pi / 180.0
DT = 0.01
TRIM = {"adjust": "flat_for_ride_height", "target_ride_height": "2.8 m", "branch": "flying"}
STATE_VARS = ["x0", "y0", "z0", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
              "boat_speed", "leeway", "heel", "trim", "ride_height"]


def _scenario(perturbations=(), events=None, duration=3.0):
    data = {"name": "events", "wind": {"tws": "20 kn", "twa": "120 deg", "tack": "port"},
            "dofs": {"locked": ["yaw"]}, "equilibrium": TRIM,
            "simulation": {"duration": f"{duration} s", "dt": f"{DT} s",
                           "record_every": f"{DT} s"},
            "perturbations": list(perturbations)}
    if events:
        data["events"] = events
    return ScenarioConfig.model_validate(data)


def _run(boat, scenario):
    built = build_model(boat, scenario)
    return built, simulate(built)


@pytest.fixture(scope="module")
def unperturbed(ultime32):
    """The same trim and numerics without any perturbation: 3 s, completed."""
    built, res = _run(ultime32, _scenario())
    assert res.status == "completed"
    return res.dataset


def _assert_stopped_cleanly(res, kind, t_from, t_to, record_every=DT, loads_finite_before=None):
    """The common contract of a run stopped by event ``kind`` between t_from and t_to [s].

    Every earlier sample has a finite state; its loads and diagnostics are finite too, except
    after ``loads_finite_before`` [s] if given (a finite but absurd state can have
    non-finite loads: the event is on the state)."""
    ds = res.dataset
    assert res.status == kind and not res.completed
    assert ds.attrs["status"] == kind
    assert [e["type"] for e in res.events] == [kind]
    t_event = res.events[0]["time_s"]
    assert t_from - 1e-9 <= t_event <= t_to + 1e-9, t_event
    t = ds["time"].values
    assert np.all(np.diff(t) > 0.0)
    assert t[-1] == t_event
    assert res.simulated_time == t_event
    # every sample up to the event: 0, record_every, 2 record_every, ..., then the event row
    n = len(t)
    np.testing.assert_allclose(t[:-1], np.arange(n - 1) * record_every, rtol=0, atol=1e-9)
    assert 0.0 < t[-1] - t[-2] <= record_every + 1e-9
    # all earlier samples finite: states, loads, diagnostics, controls
    for name in STATE_VARS + ["control_value"]:
        assert np.all(np.isfinite(ds[name].values[:-1])), name
    k = n - 1 if loads_finite_before is None else int(np.sum(t < loads_finite_before))
    assert k > 10
    for name in ds.data_vars:
        assert np.all(np.isfinite(ds[name].values[:k])), name
    assert res.convergence_time is None
    assert math.isnan(ds.attrs["convergence_time_s"])
    s = json.loads(json.dumps(summary(res), allow_nan=False, default=float))
    assert s["status"] == "stopped_by_event" and s["convergence_time_s"] is None  # docs/cli.md
    assert [e["type"] for e in s["events"]] == [kind]
    assert s["events"] == [{"type": kind, "time_s": t_event}]
    return ds, t_event


def _assert_same_prefix(ds, ref, t_until):
    """Samples of ``ds`` with time <= t_until are bit-identical to those of ``ref``."""
    k = int(np.sum(ref["time"].values <= t_until + 1e-9))
    assert k > 10
    np.testing.assert_array_equal(ds["time"].values[:k], ref["time"].values[:k])
    for name in ref.data_vars:
        np.testing.assert_array_equal(ds[name].values[:k], ref[name].values[:k], err_msg=name)


# --------------------------------------------------------------------------- capsize

def test_roll_dirac_past_the_capsize_limit_stops_at_the_next_step(ultime32, unperturbed):
    """A 45 deg roll Dirac at 1 s (roll free) on a boat heeled a little to leeward puts the heel
    beyond the boat's 45 deg capsize limit: the run stops after the step that carries the
    Dirac, at 1.01 s, the last sample holding the trimmed heel + 45 deg (within 0.1 deg), every
    sample before 1 s identical to the unperturbed run."""
    built, res = _run(ultime32, _scenario([
        {"type": "dirac", "at": "1 s", "dof": "roll", "amount": "45 deg"}]))
    limit = ultime32.limits.capsize_heel
    assert built.model.body[B_CAPSIZE] == limit
    ds, t_event = _assert_stopped_cleanly(res, "capsize", 1.0 + DT, 1.0 + DT)
    heel = ds["heel"].values
    assert heel[-1] > limit and heel[-1] == pytest.approx(
        res.equilibrium.quantities["heel"] + 45 * DEG, abs=0.1 * DEG)
    assert np.all(np.abs(heel[:-1]) <= limit)
    _assert_same_prefix(ds, unperturbed, 1.0)


def test_roll_impulse_capsizes_at_a_lowered_scenario_limit(ultime32):
    """``events.capsize_heel`` = 12 deg overrides the boat's 45 deg; a leeward roll moment of
    3 MN m from 1 s heels the boat past 12 deg within the impulse: the run stops at the first
    step beyond 12 deg (heel of the last sample > 12 deg, all earlier ones <= 12 deg, positive:
    to leeward)."""
    built, res = _run(ultime32, _scenario(
        [{"type": "impulse", "at": "1 s", "duration": "2 s",
          "moment": ["3e6 N m", "0 N m", "0 N m"]}], events={"capsize_heel": "12 deg"}))
    assert built.model.body[B_CAPSIZE] == pytest.approx(12.0 * DEG)
    ds, t_event = _assert_stopped_cleanly(res, "capsize", 1.0 + DT, 3.0)
    heel = ds["heel"].values
    assert heel[-1] > 12.0 * DEG
    assert np.all(np.abs(heel[:-1]) <= 12.0 * DEG)
    assert heel[-2] > 10.0 * DEG  # it got there progressively: the event is the first crossing


# --------------------------------------------------------------------------- pitch-pole

def test_bow_down_pitch_impulse_pitchpoles_at_a_lowered_scenario_limit(ultime32):
    """``events.pitchpole_trim`` = 5 deg; a bow-down pitch moment of 3 MN m from 1 s (positive
    about yb, which points to port: it turns the bow down, trim > 0) trims the boat past 5 deg:
    status 'pitchpole' at the first sample beyond 5 deg."""
    built, res = _run(ultime32, _scenario(
        [{"type": "impulse", "at": "1 s", "duration": "2 s",
          "moment": ["0 N m", "3e6 N m", "0 N m"]}], events={"pitchpole_trim": "5 deg"}))
    assert built.model.body[B_PITCHPOLE] == pytest.approx(5.0 * DEG)
    ds, t_event = _assert_stopped_cleanly(res, "pitchpole", 1.0 + DT, 3.0)
    trim = ds["trim"].values
    assert trim[-1] > 5.0 * DEG
    assert np.all(np.abs(trim[:-1]) <= 5.0 * DEG)
    assert np.all(np.abs(ds["heel"].values) < ultime32.limits.capsize_heel)


# --------------------------------------------------------------------------- non-finite state

@pytest.fixture(scope="module")
def nan_run(ultime32):
    """A 1e308 N heave impulse from 1 s: the state overflows to inf / NaN within a step or
    two. Since issue 23 such a force is refused in a scenario file (beyond the 1e9 N bound of a
    force), so the validated impulse gets it afterwards: the model and the core are not
    patched, the event is still the core's own detection."""
    scenario = _scenario([{"type": "impulse", "at": "1 s", "duration": "0.5 s",
                           "force": ["0 N", "0 N", "1e4 N"]}])
    scenario.perturbations[0].force = (0.0, 0.0, 1e308)
    return _run(ultime32, scenario)


def test_non_finite_state_stops_the_run(nan_run, unperturbed):
    """Status 'nan' within one step of the impulse; the last sample holds the non-finite state;
    the samples before the impulse are those of the unperturbed run. (The impulse starts on a
    step boundary, so the k4 stage of the step ending at 1 s already sees it: the sample at 1 s
    has a finite state, w ~ 1e301 m/s, whose loads overflow; the state is non-finite one step
    later and that is the event.)"""
    built, res = nan_run
    ds, t_event = _assert_stopped_cleanly(res, "nan", 1.0, 1.0 + DT,
                                          loads_finite_before=1.0 - DT / 2)
    last = np.array([ds[n].values[-1] for n in STATE_VARS[:12]])
    assert not np.all(np.isfinite(last))
    _assert_same_prefix(ds, unperturbed, 1.0 - DT)


def test_outputs_of_a_stopped_run_are_written(nan_run, tmp_path):
    """write_outputs does not choke on the non-finite last sample: the netCDF reopens with
    every sample, the summary names the event, the plots are written."""
    _, res = nan_run
    paths = write_outputs(res, tmp_path)
    assert {p.name for p in paths} >= {"timeseries.nc", "timeseries.csv", "summary.json",
                                       "motions.png", "element_loads.png"}
    with xr.open_dataset(tmp_path / "timeseries.nc") as back:
        assert back.sizes["time"] == res.dataset.sizes["time"]
        np.testing.assert_array_equal(back["z0"].values, res.dataset["z0"].values)
    s = json.loads((tmp_path / "summary.json").read_text())
    assert s["status"] == "stopped_by_event" and [e["type"] for e in s["events"]] == ["nan"]
    assert s["convergence_time_s"] is None
    assert (tmp_path / "motions.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_integrate_kernel_records_up_to_a_poisoned_load_and_no_further(box_boat):
    """The RK4 kernel itself (dvpp.core.integrate.integrate), with a Model poisoned after
    build: a 1 N heave impulse from 0.5 s whose force is overwritten with NaN. It returns
    status ST_NAN at the step where the NaN enters (within one step of 0.5 s), as many rows as
    it wrote (row 0 = initial state, one per step, the last one the non-finite state) and writes
    nothing after them (the sentinel stays)."""
    boat = box_boat()
    sc = ScenarioConfig.model_validate({
        "name": "poison", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": [d for d in DOF_NAMES if d != "heave"]},
        "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                          "trim": "0 deg", "leeway": "0 deg"}},
        "simulation": {"duration": "1 s", "dt": "0.01 s", "record_every": "0.01 s"},
        "perturbations": [{"type": "impulse", "at": "0.5 s", "duration": "0.2 s",
                           "force": ["0 N", "0 N", "1 N"]}]})
    built = build_model(boat, sc)
    eq = solve_equilibrium(built)
    model = built.model
    model.impulse[0, 4] = np.nan  # force z of the impulse
    x0 = eq.state.copy()
    n_steps, n_rec, sentinel = 100, 110, -7.0
    n_elem = len(built.element_names)
    rec_t = np.full(n_rec, sentinel)
    rec_x = np.full((n_rec, N_STATE), sentinel)
    rec_tau = np.full((n_rec, 6), sentinel)
    rec_elem = np.full((n_rec, n_elem, 6), sentinel)
    rec_diag = np.full((n_rec, n_elem, N_DIAG), sentinel)
    rec_ctrl = np.full((n_rec, len(built.control_names)), sentinel)
    scr = built.scratch()
    scr.lock_value[:] = lock_values(x0, model.locked)
    rows, status, t = integrate(x0, 0.0, n_steps, 0.01, 1, model, scr, rec_t, rec_x,
                                rec_tau, rec_elem, rec_diag, rec_ctrl)
    assert STATUS_NAMES[status] == "nan" and status == ST_NAN
    assert 0.5 - 1e-9 <= t <= 0.51 + 1e-9
    assert rows == int(round(t / 0.01)) + 1
    assert rec_t[rows - 1] == t
    assert np.all(np.diff(rec_t[:rows]) > 0.0)
    assert np.all(np.isfinite(rec_x[:rows - 1]))
    assert not np.all(np.isfinite(rec_x[rows - 1]))
    assert np.all(np.isfinite(rec_ctrl[:rows]))
    assert np.all(rec_t[rows:] == sentinel) and np.all(rec_x[rows:] == sentinel)
    # the input state is not modified by the kernel
    np.testing.assert_array_equal(x0, eq.state)


def test_element_loads_plot_of_a_nan_run_keeps_the_loaded_elements(nan_run, tmp_path,
                                                                   monkeypatch):
    """The element-loads plot of the stopped run shows the same elements as the plot of its
    finite samples (everything computed before the event is kept, in the plots too)."""
    from dvpp.viz import plots

    _, res = nan_run
    close = plots.plt.close
    figs = []
    monkeypatch.setattr(plots.plt, "close", figs.append)
    try:
        plots.plot_element_loads(res.dataset.isel(time=slice(0, -2)), tmp_path / "finite.png")
        plots.plot_element_loads(res.dataset, tmp_path / "all.png")
    finally:
        for fig in figs:
            close(fig)
    n_finite = len(figs[0].axes[0].get_lines())
    assert n_finite >= 5  # hulls, foil, rudders, board, sails carry loads
    assert len(figs[1].axes[0].get_lines()) == n_finite
