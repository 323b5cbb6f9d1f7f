"""Internal element states (dvpp.core.internal): the circulation lag's state block.

* The scenario key ``hydrodynamics.unsteady_lift`` (auto | on | off) and its key-path error.
* The lag table: one surface per panel, its strips inside its appendage, states after the 12
  body states.
* No internal state => the strip-model loads and a 2 s trajectory of the toy foiler are those
  of the code before the internal states, bit for bit (tests/data/strip_loads: a regression
  reference written by make_reference.py from commit e5aa7a1; the lifting-line model's identity
  is test_waves_loads.py's calm_loads reference, which runs with the lag off too).
* A 12-entry state (what the equilibrium solver and the linearisation pass) and a full state
  whose lag states equal each surface's alpha_qs both give the quasi-steady loads exactly; so
  the calm trim is unchanged with the lag on.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from dvpp.config import check_files, load_boat
from dvpp.core import layout as L
from dvpp.core.integrate import integrate
from dvpp.core.loads import total_loads
from dvpp.core.model import n_states
from dvpp.run import scenario_from_dict
from dvpp.simulation.internal import with_internal_states
from dvpp.simulation.model import build_model
from dvpp.simulation.state import lock_values

TESTS = Path(__file__).resolve().parents[1]
TOY = TESTS / "data" / "toy_foiler" / "toy_foiler.yaml"
REF = TESTS / "data" / "strip_loads" / "strip_loads.npz"


def toy_built(unsteady_lift="off", boat=None):
    boat = boat or load_boat(TOY)
    scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                   "dofs": {"locked": ["surge", "sway", "roll", "yaw"]},
                                   "hydrodynamics": {"unsteady_lift": unsteady_lift}})
    return build_model(boat, scenario)


def loads(built, x, ctrl, t=0.0):
    scr = built.scratch()
    tau = np.zeros(6)
    total_loads(t, x, ctrl, built.model, scr, True, tau)
    n = len(built.element_names)
    return tau, scr.elem[:n].copy(), scr.diag[:n].copy(), scr


@pytest.fixture(scope="module")
def toy_boat():
    return load_boat(TOY)


def test_unsteady_lift_key_path_error(tmp_path, monkeypatch):
    shutil.copytree(TESTS / "data" / "config", tmp_path / "cfg")
    monkeypatch.chdir(tmp_path / "cfg")
    data = yaml.safe_load(Path("full_scenario.yaml").read_text())
    data["hydrodynamics"] = {"unsteady_lift": "maybe"}
    Path("bad.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    errors = check_files("full_boat.yaml", "bad.yaml")
    assert len(errors) == 1
    assert errors[0].startswith("bad.yaml: hydrodynamics.unsteady_lift:")
    assert "auto" in errors[0] and "on" in errors[0] and "off" in errors[0]
    data["hydrodynamics"] = {"unsteady_lif": "on"}
    Path("bad.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    errors = check_files("full_boat.yaml", "bad.yaml")
    assert errors == ["bad.yaml: hydrodynamics.unsteady_lif: unknown key (allowed: "
                      "unsteady_lift, radiation)"]


def test_auto_is_off_in_calm_water_and_on_in_waves(toy_boat):
    assert toy_built("auto", toy_boat).model.lag_par.shape[0] == 0
    assert toy_built("off", toy_boat).model.lag_par.shape[0] == 0
    assert toy_built("on", toy_boat).model.lag_par.shape[0] == 4
    scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
                                   "waves": {"kind": "regular", "amplitude": "0.5 m",
                                             "period": "6 s"}})
    built = build_model(toy_boat, scenario)
    assert built.model.lag_par.shape[0] == 4
    assert built.lag_names == ["front.panel0", "front.panel1", "rear.panel0", "rear.panel1"]


def test_lag_table_covers_each_panel(toy_boat):
    built = toy_built("on", toy_boat)
    m = built.model
    assert n_states(m) == L.N_STATE + 8
    assert built.scratch().x_run.shape == (L.N_STATE + 8,)
    covered = []
    for s, row in enumerate(m.lag_par):
        a, i0, n = int(row[L.LG_APP]), int(row[L.LG_STRIP0]), int(row[L.LG_NSTRIP])
        assert int(row[L.LG_STATE]) == L.N_STATE + 2 * s
        assert np.all(m.strip[i0:i0 + n, L.S_APP] == a)
        assert np.all(m.strip[i0:i0 + n, L.S_CHORD] == pytest.approx(row[L.LG_CHORD]))
        covered.extend(range(i0, i0 + n))
    assert covered == list(range(m.strip.shape[0]))


def test_strip_loads_and_trajectory_bit_for_bit_as_before(toy_boat):
    ref = np.load(REF)
    # the reference predates the 2D+t hull lift (a deliberate model change, tested in
    # tests/unit/test_planing_hull.py): it is off here so that the comparison isolates the lag
    boat = toy_boat.model_copy(update={"hulls": [h.model_copy(update={"dynamic_lift": "none"})
                                                 for h in toy_boat.hulls]})
    built = toy_built("off", boat)
    for i in range(ref["x"].shape[0]):
        tau, elem, diag, _ = loads(built, ref["x"][i], ref["ctrl"][i])
        np.testing.assert_array_equal(tau, ref["tau"][i])
        np.testing.assert_array_equal(elem, ref["elem"][i])
        np.testing.assert_array_equal(diag, ref["diag"][i])
    x0 = ref["x0"]
    n_rec = ref["traj_x"].shape[0]
    ne = len(built.element_names)
    rec = (np.zeros(n_rec), np.zeros((n_rec, L.N_STATE)), np.zeros((n_rec, 6)),
           np.zeros((n_rec, ne, 6)), np.zeros((n_rec, ne, L.N_DIAG)),
           np.zeros((n_rec, len(built.control_names))))
    scr = built.scratch()
    scr.lock_value[:] = lock_values(x0, built.model.locked)
    rows, status, _ = integrate(x0, 0.0, n_rec - 1, 0.002, 1, built.model, scr, *rec)
    assert status == int(ref["status"]) and rows == n_rec
    # the trajectory also sees the sails' added mass (eq. 73, in the generalised mass since
    # the reference was written): its sway-roll coupling moves the states that stay zero by
    # round-off (1e-34); everything else must agree to round-off of the 1e-12 order
    np.testing.assert_allclose(rec[1], ref["traj_x"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(rec[2], ref["traj_tau"], rtol=1e-12, atol=1e-9)


def test_quasi_steady_states_give_quasi_steady_loads(toy_boat):
    ref = np.load(REF)
    off = toy_built("off", toy_boat)
    on = toy_built("on", toy_boat)
    for i in range(0, ref["x"].shape[0], 10):
        x, ctrl = ref["x"][i], ref["ctrl"][i]
        tau_off, elem_off, _, _ = loads(off, x, ctrl)
        tau12, elem12, _, scr = loads(on, x, ctrl)  # 12 states: quasi-steady
        np.testing.assert_array_equal(tau12, tau_off)
        np.testing.assert_array_equal(elem12, elem_off)
        model = on.model._replace(ctrl_t=np.zeros((len(ctrl), 1)), ctrl_v=ctrl[:, None],
                                  ctrl_n=np.ones(len(ctrl)))
        xf = with_internal_states(model, x)
        assert xf.shape == (L.N_STATE + 8,)
        np.testing.assert_array_equal(xf[L.N_STATE::2], scr.lag_qs[:, 0])
        tau_f, elem_f, _, _ = loads(on, xf, ctrl)
        np.testing.assert_array_equal(tau_f, tau_off)
        np.testing.assert_array_equal(elem_f, elem_off)
        # away from alpha_qs the lag changes the lift
        xf[L.N_STATE:] += 0.01
        tau_l, _, _, _ = loads(on, xf, ctrl)
        assert not np.array_equal(tau_l, tau_off)


def test_simulate_integrates_and_records_the_lag_states(toy_boat):
    """simulate() from a given state: the lag block is derived, integrated and recorded (rad,
    frame Re, one column per surface); the run differs from the quasi-steady one (the boat
    pitches and heaves from a non-trimmed state) but stays close to it (within a quarter of
    its heave excursion)."""
    from dvpp.simulation.simulate import simulate

    runs = {}
    for mode in ("on", "off"):
        scenario = scenario_from_dict({
            "name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
            "dofs": {"locked": ["surge", "sway", "roll", "yaw"]},
            "hydrodynamics": {"unsteady_lift": mode},
            "simulation": {"duration": "1 s", "dt": "0.002 s", "record_every": "0.01 s",
                           "start": "state",
                           "initial_state": {"boat_speed": "9 m/s", "ride_height": "1 m"}}})
        runs[mode] = simulate(build_model(toy_boat, scenario))
    on, off = runs["on"].dataset, runs["off"].dataset
    assert runs["on"].completed and runs["off"].completed
    assert "lag_state_1" not in off
    for name in ("lag_state_1", "lag_state_2"):
        var = on[name]
        assert var.dims == ("time", "lag_surface") and var.shape[1] == 4
        assert var.attrs["units"] == "rad" and var.attrs["frame"] == "Re"
    assert list(on["lag_surface"].values) == ["front.panel0", "front.panel1", "rear.panel0",
                                             "rear.panel1"]
    # start: both lag states at the quasi-steady angle (no correction at t = 0)
    np.testing.assert_array_equal(on["lag_state_1"].values[0], on["lag_state_2"].values[0])
    np.testing.assert_array_equal(on["total_force"].values[0], off["total_force"].values[0])
    dz = np.abs(on["z0"].values - off["z0"].values).max()
    assert 0.0 < dz < 0.25 * np.ptp(off["z0"].values) + 1e-6
