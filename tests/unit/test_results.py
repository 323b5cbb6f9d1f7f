"""Results of a run: the Dataset, its CSV and netCDF exports, the sign conventions of the
readable quantities on both tacks, determinism, and the convergence time.

References
----------
[Thomson] W.T. Thomson, M.D. Dahleh, *Theory of Vibration with Applications*, 5th ed., 1998,
          §2.6: the viscously damped free vibration from rest at x0,
          x(t) = x0 e^{-zeta w_n t} (cos w_d t + zeta / sqrt(1 - zeta^2) sin w_d t),
          w_d = w_n sqrt(1 - zeta^2), with extrema at w_d t = k pi of size
          x0 exp(-k pi zeta / sqrt(1 - zeta^2)).
[Thesis]  the dvpp source thesis, Part III §2.2-2.4 (convergence time after a perturbation).
"""

import math

import numpy as np
import pandas as pd
import pytest
import xarray as xr
from scipy.optimize import brentq

from dvpp.config.schema import ScenarioConfig
from dvpp.core.layout import DOF_NAMES
from dvpp.simulation.model import build_model
from dvpp.simulation.results import write_csv, write_netcdf
from dvpp.simulation.simulate import simulate

KN = 1852.0 / 3600.0
DEG = math.pi / 180.0
TRIM = {  # the demo's trim (scenarios/heave_dirac.yaml)
    "adjust": "flat_for_ride_height", "target_ride_height": "3.0 m", "branch": "flying"}


def _ultime_scenario(tack="port", duration=2.0, perturbations=()):
    return ScenarioConfig.model_validate({
        "name": f"results_{tack}", "wind": {"tws": "20 kn", "twa": "140 deg", "tack": tack},
        "dofs": {"locked": ["yaw"]}, "equilibrium": TRIM,
        "simulation": {"duration": f"{duration} s", "dt": "0.01 s", "record_every": "0.01 s"},
        "perturbations": list(perturbations)})


ROLL_DIRAC = {"type": "dirac", "at": "1 s", "dof": "roll", "amount": "1 deg"}


@pytest.fixture(scope="module")
def tack_runs(ultime32):
    """The example trimaran trimmed at 20 kn TWA 140 deg on each tack, 2 s with a +1 deg roll
    Dirac at 1 s: {'port': (built, result), 'starboard': (built, result)}."""
    out = {}
    for tack in ("port", "starboard"):
        built = build_model(ultime32, _ultime_scenario(tack, perturbations=[ROLL_DIRAC]))
        res = simulate(built)
        assert res.status == "completed"
        out[tack] = (built, res)
    return out


# --------------------------------------------------------------------------- CSV and netCDF

def test_csv_is_the_dataset_in_knots_and_degrees(tack_runs, tmp_path):
    """timeseries.csv: the documented columns (docs/cli.md), unit in each name, values equal
    to the Dataset's SI values converted to kn, deg, deg/s to the 6 significant digits the CSV
    is written with (relative 5e-6)."""
    built, res = tack_runs["starboard"]
    ds = res.dataset
    path = tmp_path / "t.csv"
    write_csv(ds, path)
    df = pd.read_csv(path)
    expected = (["time_s", "boat_speed_kn", "aws_kn"]
                + [f"{n}_deg" for n in ("heel", "trim", "leeway", "awa", "phi", "theta", "psi")]
                + [f"{n}_m" for n in ("x0", "y0", "z0", "ride_height")]
                + [f"{n}_m_s" for n in "uvw"] + [f"{n}_deg_s" for n in "pqr"])
    for ax in "xyz":
        expected += [f"total_force_{ax}_N", f"total_moment_{ax}_N_m"]
    for name in built.element_names:
        expected += [f"{name}_force_{ax}_N" for ax in "xyz"]
        expected += [f"{name}_moment_{ax}_N_m" for ax in "xyz"]
    assert sorted(df.columns) == sorted(expected)
    assert len(df) == ds.sizes["time"]

    def same(column, values):
        np.testing.assert_allclose(df[column].values, values, rtol=5e-6, atol=0,
                                   err_msg=column)

    same("time_s", ds["time"].values)
    same("boat_speed_kn", ds["boat_speed"].values / KN)
    same("aws_kn", ds["aws"].values / KN)
    for n in ("heel", "trim", "leeway", "awa", "phi", "theta", "psi"):
        same(f"{n}_deg", ds[n].values / DEG)
    for n in ("x0", "y0", "z0", "ride_height"):
        same(f"{n}_m", ds[n].values)
    for n in "uvw":
        same(f"{n}_m_s", ds[n].values)
    for n in "pqr":
        same(f"{n}_deg_s", ds[n].values / DEG)
    for i, ax in enumerate("xyz"):
        same(f"total_force_{ax}_N", ds["total_force"].values[:, i])
        same(f"total_moment_{ax}_N_m", ds["total_moment"].values[:, i])
        same(f"main_force_{ax}_N", ds["element_force"].sel(element="main").values[:, i])
        same(f"foil_port_moment_{ax}_N_m",
             ds["element_moment"].sel(element="foil_port").values[:, i])
    # sanity of the scale: 33 kn, a few degrees of heel, in the designer's units
    assert df["boat_speed_kn"].iloc[0] == pytest.approx(41.1, abs=0.5)  # the demo's trim
    assert 0.0 < df["heel_deg"].iloc[0] < 10.0


def test_netcdf_round_trip_is_exact_and_carries_the_units(tack_runs, tmp_path):
    """The netCDF file reopens to the same values (bit for bit), the same coordinates and
    attributes; the states are SI with their unit and frame."""
    _, res = tack_runs["port"]
    ds = res.dataset
    path = tmp_path / "t.nc"
    write_netcdf(ds, path)
    with xr.open_dataset(path) as back:
        assert set(back.data_vars) == set(ds.data_vars)
        for name in ds.data_vars:
            np.testing.assert_array_equal(back[name].values, ds[name].values, err_msg=name)
            assert back[name].attrs == ds[name].attrs, name
        for name in ("time", "element", "control", "hull", "appendage", "sail"):
            np.testing.assert_array_equal(back[name].values, ds[name].values)
        for key, value in ds.attrs.items():
            if isinstance(value, float) and math.isnan(value):
                assert math.isnan(back.attrs[key])
            else:
                assert back.attrs[key] == value, key
    units = {"z0": "m", "phi": "rad", "u": "m/s", "p": "rad/s", "boat_speed": "m/s",
             "heel": "rad", "leeway": "rad", "total_force": "N", "total_moment": "N m",
             "aws": "m/s", "awa": "rad"}
    for name, unit in units.items():
        assert ds[name].attrs["units"] == unit, name
    assert ds["time"].attrs["units"] == "s"


# --------------------------------------------------------------------------- sign conventions

def test_heel_and_leeway_are_positive_to_leeward_on_both_tacks(tack_runs):
    """docs/conventions.md: heel and leeway > 0 to leeward whatever the tack. On port tack
    (wind over port) leeward is starboard: phi > 0 (starboard down), the boat drifts to
    starboard (y0, positive West, decreases while heading North) and the wind comes over port
    (signed sail AWA > 0); on starboard tack all three flip while heel, leeway and boat speed
    keep their sign and, the boat being symmetric, their values (to 1e-6). A positive roll
    Dirac (+1 deg at 1 s) adds 1 deg of heel on both tacks."""
    values = {}
    for tack, sign in (("port", 1.0), ("starboard", -1.0)):
        _, res = tack_runs[tack]
        ds = res.dataset
        heel, leeway = ds["heel"].values, ds["leeway"].values
        assert np.all(heel > 0.0) and np.all(leeway > 0.0), tack
        assert np.all(ds["boat_speed"].values > 15.0) and np.all(ds["u"].values > 0.0)
        np.testing.assert_array_equal(np.sign(ds["phi"].values), sign)
        np.testing.assert_allclose(heel, sign * ds["phi"].values, rtol=0, atol=0)
        np.testing.assert_array_equal(np.sign(ds["sail_awa"].sel(sail="main").values), sign)
        y0 = ds["y0"].values
        assert np.sign(y0[-1] - y0[0]) == -sign
        assert np.all(ds["awa"].values > 0.0)
        t = ds["time"].values
        i = int(np.argmin(np.abs(t - 1.0)))
        # one step of roll dynamics after the Dirac is ~1e-3 of it
        assert heel[i + 1] - heel[i] == pytest.approx(1.0 * DEG, rel=1e-2), tack
        values[tack] = ds
    port, stbd = values["port"], values["starboard"]
    for name in ("heel", "leeway", "boat_speed", "trim", "z0", "awa", "aws", "ride_height"):
        np.testing.assert_allclose(stbd[name].values, port[name].values, rtol=1e-6,
                                   atol=1e-9, err_msg=name)
    np.testing.assert_allclose(stbd["y0"].values, -port["y0"].values, rtol=1e-6, atol=1e-9)


# --------------------------------------------------------------------------- determinism

def test_same_inputs_give_bit_identical_datasets(ultime32, tack_runs):
    """A fresh build of the same boat and scenario, and a second simulation of the same built
    model (whose schedule and lock arrays the first run rewrote), give exactly the same
    Dataset: every variable, every coordinate and the attributes (config hash included)."""
    built0, res0 = tack_runs["port"]
    ref = res0.dataset
    built1 = build_model(ultime32, _ultime_scenario("port", perturbations=[ROLL_DIRAC]))
    again = [simulate(built1).dataset, simulate(built0).dataset]
    for ds in again:
        assert list(ds.data_vars) == list(ref.data_vars)
        for name in ref.variables:
            np.testing.assert_array_equal(ds[name].values, ref[name].values, err_msg=name)
        assert ds.attrs == ref.attrs


# --------------------------------------------------------------------------- convergence time

BOX_MASS, BOX_A33, ZETA, DIRAC, T_DIRAC, DT = 6000.0, 1500.0, 0.1, 0.1, 0.5, 0.005


def _box(box_boat, damping):
    return box_boat(
        mass={"lightship": f"{BOX_MASS} kg", "cg": ["5 m", "0 m", "0.4 m"],
              "gyradius": ["0.8 m", "2.5 m", "2.6 m"], "added_mass": {"heave": f"{BOX_A33} kg"},
              "linear_damping": {"heave": f"{damping!r} N s/m"}},
        environment={"water_kinematic_viscosity": "1e-300 m^2/s"})


def _stiffness(boat):
    st = boat.hulls[0].stations
    length = max(s.x for s in st) - min(s.x for s in st)
    beam = 2.0 * float(np.max(st[0].half_breadth))
    return boat.environment.water_density * boat.environment.gravity * length * beam


def _box_heave(boat, duration, band=None, perturbations=None):
    data = {"name": "decay", "wind": {"tws": "0 kn", "twa": "90 deg"},
            "dofs": {"locked": [d for d in DOF_NAMES if d != "heave"]},
            "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                              "trim": "0 deg", "leeway": "0 deg"}},
            "simulation": {"duration": f"{duration} s", "dt": f"{DT} s",
                           "record_every": f"{DT} s"},
            "perturbations": perturbations or [
                {"type": "dirac", "at": f"{T_DIRAC} s", "dof": "heave", "amount": f"{DIRAC} m"}]}
    if band is not None:
        data["convergence"] = {"band": band}
    res = simulate(build_model(boat, ScenarioConfig.model_validate(data)))
    assert res.status == "completed"
    return res


def test_convergence_time_of_a_damped_heave_dirac_is_the_analytic_decay_time(box_boat):
    """Box in free heave with a linear damping c = 2 zeta sqrt(k (m + A33)), zeta = 0.1, given
    a 0.1 m Dirac at 0.5 s: the heave is the damped oscillator of [Thomson] from rest at 0.1 m
    (the other monitored states are locked at 0). Its extrema 0.1 x 0.729^k put the last one
    above the 1 cm band at k = 7 (1.10 cm, 10 % above) and the next at 0.80 cm (20 % below),
    so the last exit from the band, found by root finding on the analytic solution, is well
    conditioned. The convergence time is the time from the Dirac to the first sample after
    that exit: it must lie in (t_exit, t_exit + dt] - the sampling is the only error (RK4 at
    w_n dt = 0.026 and the 1e-300 viscosity friction move the crossing by << 1e-6 s)."""
    boat0 = _box(box_boat, 0.0)
    k = _stiffness(boat0)
    mass = BOX_MASS + BOX_A33
    c = 2.0 * ZETA * math.sqrt(k * mass)
    boat = _box(box_boat, c)
    wn = math.sqrt(k / mass)
    wd = wn * math.sqrt(1.0 - ZETA ** 2)
    band = 0.01

    def x(tau):
        return DIRAC * math.exp(-ZETA * wn * tau) * (
            math.cos(wd * tau) + ZETA / math.sqrt(1.0 - ZETA ** 2) * math.sin(wd * tau))

    peaks = DIRAC * np.exp(-np.arange(12) * math.pi * ZETA / math.sqrt(1.0 - ZETA ** 2))
    last = int(np.nonzero(peaks > band)[0][-1])
    assert last == 7 and peaks[last] > 1.05 * band and peaks[last + 1] < 0.85 * band
    tau_peak = last * math.pi / wd
    tau_exit = brentq(lambda s: abs(x(s)) - band, tau_peak, tau_peak + 0.5 * math.pi / wd)
    res = _box_heave(boat, T_DIRAC + tau_exit + 3.0)
    ds = res.dataset
    # the simulated heave is that oscillator
    t = ds["time"].values
    after = t > T_DIRAC + 1e-9
    z = ds["z0"].values[after] - res.equilibrium.state[2]
    exact = np.array([x(s) for s in t[after] - T_DIRAC])
    assert np.max(np.abs(z - exact)) < 1e-6
    print(f"convergence time {res.convergence_time:.4f} s, analytic exit {tau_exit:.4f} s")
    assert tau_exit < res.convergence_time <= tau_exit + DT + 1e-9
    assert ds.attrs["convergence_time_s"] == res.convergence_time


def test_no_convergence_time_when_the_run_ends_outside_the_band(box_boat):
    """The same damped Dirac with a heave band of 1e-9 m: 3 s after the Dirac the oscillation is
    still ~1e-2 m, so the run ends outside the band and the convergence time is None (NaN in
    the Dataset attributes)."""
    boat0 = _box(box_boat, 0.0)
    c = 2.0 * ZETA * math.sqrt(_stiffness(boat0) * (BOX_MASS + BOX_A33))
    res = _box_heave(_box(box_boat, c), T_DIRAC + 3.0, band={"heave": "1e-9 m"})
    assert abs(res.dataset["z0"].values[-1] - res.equilibrium.state[2]) > 1e-6
    assert res.convergence_time is None
    assert math.isnan(res.dataset.attrs["convergence_time_s"])


def test_no_convergence_time_for_an_undamped_oscillation_after_a_control_step(box_boat):
    """Undamped heave (no damping at all, see tests/validation/test_undamped.py) after a 0.1 m
    Dirac, with a step of the sail's flat at 0.2 s. The box's sail is inert (zero
    coefficients), so the step moves no equilibrium: the heave oscillates +-0.1 m until the end,
    10 times the band. The run ends outside the band: no convergence time."""
    res = _box_heave(_box(box_boat, 0.0), 3.0, perturbations=[
        {"type": "control", "at": "0.2 s", "target": "main.flat", "kind": "step", "value": 0.9},
        {"type": "dirac", "at": f"{T_DIRAC} s", "dof": "heave", "amount": f"{DIRAC} m"}])
    z = res.dataset["z0"].values - res.equilibrium.state[2]
    t = res.dataset["time"].values
    assert np.max(np.abs(z[t > 2.0])) > 0.09  # still oscillating at full amplitude
    assert res.convergence_time is None, res.convergence_time
