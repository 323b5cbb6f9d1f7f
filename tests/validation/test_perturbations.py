"""Perturbations in the time domain: Dirac displacements, impulses, control steps and ramps,
wind steps, gust tables, direction changes and the wind gradient laws.

Most checks use the wall-sided box of tests/conftest.py (10 m x 2 m, flat bottom, vertical
sides) because its heave response is known in closed form: the hydrostatic force is exactly
rho g A_wp per metre over the whole motion, so a free heave is the linear oscillator
(m + A33) z'' + c z' + k z = F(t), k = rho g L B ([Faltinsen] ch. 7). Friction is made
negligible by a kinematic viscosity of 1e-300 m^2/s (see tests/validation/test_undamped.py for
the argument) and the box's sail has an all-zero coefficient table, so a wind acts on nothing:
the apparent wind it records is then a pure probe of the wind model. The control checks use
the example trimaran (its rudder and board names).

References
----------
[Faltinsen] O.M. Faltinsen, *Sea Loads on Ships and Offshore Structures*, CUP 1990, ch. 7.
[DNV-C205]  DNV-RP-C205, *Environmental conditions and environmental loads*, §2.3.2 (wind
            speed profiles): power law U(z) = U(H) (z / H)^alpha and logarithmic law
            U(z) = U(H) ln(z / z0) / ln(H / z0), H the reference height (10 m), z0 the
            roughness length (~1e-4 .. 1e-3 m over open sea), alpha ~ 0.11-0.14 over the sea.
[Thesis]    the dvpp source thesis, Part III §2 (Dirac perturbations, convergence time).
"""

import math

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.core.layout import DOF_NAMES
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate

KN = 1852.0 / 3600.0
DEG = math.pi / 180.0
MASS = 6000.0  # [kg] box lightship
A33 = 1500.0  # [kg] box heave added mass
CG_Z = 0.4  # [m] box CG above its keel (design frame)
CE_Z = 3.0  # [m] box sail CE above its keel (design frame, tests/conftest.py)


def _box(box_boat, damping=None):
    mass = {"lightship": f"{MASS} kg", "cg": ["5 m", "0 m", f"{CG_Z} m"],
            "gyradius": ["0.8 m", "2.5 m", "2.6 m"], "added_mass": {"heave": f"{A33} kg"}}
    if damping is not None:
        mass["linear_damping"] = {"heave": f"{damping} N s/m"}
    return box_boat(mass=mass, environment={"water_kinematic_viscosity": "1e-300 m^2/s"})


def _box_scenario(free=("heave",), duration=2.0, dt=0.01, record_every=None, perturbations=(),
                  wind=None, tack="port", **extra):
    """Scenario for the box at rest: every DOF not in ``free`` locked, zero speed guess."""
    data = {
        "name": "box", "wind": dict({"tws": "0 kn", "twa": "90 deg", "tack": tack}, **(wind or {})),
        "dofs": {"locked": [d for d in DOF_NAMES if d not in free]},
        "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                          "trim": "0 deg", "leeway": "0 deg"}},
        "simulation": {"duration": f"{duration!r} s", "dt": f"{dt!r} s",
                       "record_every": f"{(record_every or dt)!r} s"},
        "perturbations": list(perturbations),
    }
    data.update(extra)
    return ScenarioConfig.model_validate(data)


def _run(boat, scenario):
    built = build_model(boat, scenario)
    res = simulate(built)
    assert res.status == "completed", res.status
    return built, res, res.dataset


def _stiffness(boat):
    """rho g A_wp of the box from its offsets (L x B), independent of the hydrostatic kernel."""
    st = boat.hulls[0].stations
    length = max(s.x for s in st) - min(s.x for s in st)
    beam = 2.0 * float(np.max(st[0].half_breadth))
    return boat.environment.water_density * boat.environment.gravity * length * beam


def _index(t, value):
    """Index of the sample at time ``value`` (asserting that there is one)."""
    i = int(np.argmin(np.abs(t - value)))
    assert abs(t[i] - value) < 1e-9, (t[i], value)
    return i


# --------------------------------------------------------------------------- Dirac displacements

@pytest.mark.parametrize("at", [1.0, 1.017], ids=["on_chunk_boundary", "mid_chunk"])
def test_heave_dirac_displaces_z0_by_its_amount_at_its_time(box_boat, at):
    """A 0.1 m heave Dirac at ``at`` moves z0 between the sample at ``at`` (still the
    equilibrium) and the next one by the amount. Over that one step the box also starts to fall
    back: from rest at z = A the linear oscillator gives z(dt) = A cos(omega_n dt), so the jump
    is A cos(omega_n dt) (to 1e-9 m: RK4's error is ~(omega_n dt)^5 A) and differs from A by
    A (omega_n dt)^2 / 2 ~ 1.3e-6 m only. The simulation runs in 50 chunks of 40 steps: 1.0 s is
    a chunk boundary (the Dirac must be applied once, not zero or two times), 1.017 s is not."""
    amount = 0.1
    dt = 0.001
    boat = _box(box_boat)
    _, res, ds = _run(boat, _box_scenario(duration=2.0, dt=dt, perturbations=[
        {"type": "dirac", "at": f"{at} s", "dof": "heave", "amount": f"{amount} m"}]))
    t, z = ds["time"].values, ds["z0"].values
    z_eq = res.equilibrium.state[2]
    i = _index(t, at)
    assert np.max(np.abs(z[:i + 1] - z_eq)) < 1e-12  # nothing moves before the Dirac
    omega = math.sqrt(_stiffness(boat) / (MASS + A33))
    jump = z[i + 1] - z[i]
    assert abs(jump - amount) <= amount * (omega * dt) ** 2 / 2 * 1.01
    assert jump == pytest.approx(amount * math.cos(omega * dt), abs=1e-9)
    # and it is applied only once: the motion afterwards is the free oscillation from z = A
    tau = t[i + 1:] - at
    assert np.max(np.abs(z[i + 1:] - z_eq - amount * np.cos(omega * tau))) < 1e-6


@pytest.mark.parametrize("tack", ["port", "starboard"])
def test_roll_and_sway_diracs_go_to_leeward_on_both_tacks(box_boat, tack):
    """Positive roll and sway Dirac amounts are to leeward, like heel and leeway (the scenario
    schema): on port tack (wind over port) leeward is starboard, phi > 0 (starboard down) and
    the CG moves towards -y (R0 y is West, the heading North); on starboard tack the other way.
    The readable heel rises by the amount on both tacks. Roll: 3 deg at 0.5 s; sway: 0.25 m at
    1.0 s (the box has no sway stiffness, so the sway jump is exact but for one step of the roll-coupled
    sway velocity)."""
    tack_sign = 1.0 if tack == "port" else -1.0
    dt = 0.001
    _, res, ds = _run(_box(box_boat), _box_scenario(
        free=("sway", "roll"), duration=1.2, dt=dt, tack=tack, perturbations=[
            {"type": "dirac", "at": "0.5 s", "dof": "roll", "amount": "3 deg"},
            {"type": "dirac", "at": "1.0 s", "dof": "sway", "amount": "0.25 m"}]))
    t = ds["time"].values
    i = _index(t, 0.5)
    assert ds["heel"].values[i] == pytest.approx(0.0, abs=1e-12)
    # one step of roll dynamics after the Dirac: |d heel| < (omega_roll dt)^2 / 2 ~ 1e-4 rel.
    assert ds["heel"].values[i + 1] == pytest.approx(3.0 * DEG, rel=1e-3)
    assert ds["phi"].values[i + 1] == pytest.approx(tack_sign * 3.0 * DEG, rel=1e-3)
    k = _index(t, 1.0)
    dy = ds["y0"].values[k + 1] - ds["y0"].values[k]
    # the jump itself is exact; within the same 1 ms step the box also moves with the sway
    # velocity that the rolling (3 deg Dirac at 0.5 s) induces through the sails' sway-roll
    # added mass (eq. 73 generalised): O(1e-5 m/s) x 1 ms
    assert dy == pytest.approx(-tack_sign * 0.25, abs=1e-6)
    assert ds["x0"].values[k + 1] == pytest.approx(ds["x0"].values[k], abs=1e-9)


def test_dirac_on_a_locked_dof_has_no_effect(box_boat):
    """Diracs on locked DOFs (roll, surge, yaw while only heave is free) change nothing: the
    recorded time series are bit-identical to the same run without them (dvpp drops them)."""
    boat = _box(box_boat)
    heave = {"type": "dirac", "at": "0.5 s", "dof": "heave", "amount": "0.05 m"}
    locked = [{"type": "dirac", "at": "0.3 s", "dof": "roll", "amount": "5 deg"},
              {"type": "dirac", "at": "0.7 s", "dof": "surge", "amount": "1 m"},
              {"type": "dirac", "at": "0.9 s", "dof": "yaw", "amount": "10 deg"}]
    _, _, ref = _run(boat, _box_scenario(duration=1.5, perturbations=[heave]))
    _, _, ds = _run(boat, _box_scenario(duration=1.5, perturbations=[heave] + locked))
    assert list(ds.data_vars) == list(ref.data_vars)
    for name in ref.data_vars:
        np.testing.assert_array_equal(ds[name].values, ref[name].values, err_msg=name)
    assert np.max(np.abs(ds["phi"].values)) == 0.0
    assert np.max(np.abs(ds["psi"].values)) == 0.0


# --------------------------------------------------------------------------- impulses

def test_heave_impulse_changes_the_vertical_momentum_by_force_times_duration(box_boat):
    """An impulse F = 20 kN up during 1/32 s on the box at rest (heave free, no wind) changes
    the heave momentum (m + A33) w by F dt_imp = 625 N s (the added mass moves with the hull:
    the generalised mass is what the impulse accelerates).

    Times are binary fractions (dt = 2^-11 s, start 1 s, duration 2^-5 s = 64 steps) so that
    the impulse window [start, end) falls exactly on step boundaries: RK4 sees the discontinuity
    only through the k4 stage of the step ending at the start (+F dt / 6, already in the sample
    at the start) and of the step ending at the end (-F dt / 6), which cancel. The momentum is
    therefore taken between the sample one step before the start and the sample at the end.

    Tolerance: the hydrostatic force -k z acts meanwhile. With z ~ F t^2 / (2 M) during the
    impulse, its impulse is -k F T^3 / (6 M), i.e. a relative (omega_n T)^2 / 6 = 0.44 %, and it
    can only reduce the momentum. Accounting for it from the recorded heave
    (momentum + k integral z dt = F T) closes the balance to 1e-5 (trapezoidal rule over 64
    samples of a smooth z: error ~ (1/64)^2 / 12 of the 0.44 % correction)."""
    dt = 2.0 ** -11
    start, length, force = 1.0, 2.0 ** -5, 2.0e4
    boat = _box(box_boat)
    _, res, ds = _run(boat, _box_scenario(duration=1.25, dt=dt, perturbations=[
        {"type": "impulse", "at": f"{start!r} s", "duration": f"{length!r} s",
         "force": ["0 N", "0 N", f"{force!r} N"]}]))
    t, w = ds["time"].values, ds["w"].values
    z = ds["z0"].values - res.equilibrium.state[2]
    i0, i1 = _index(t, start - dt), _index(t, start + length)
    momentum = (MASS + A33) * (w[i1] - w[i0])
    k = _stiffness(boat)
    omega = math.sqrt(k / (MASS + A33))
    bound = (omega * length) ** 2 / 6.0
    assert w[i0] == pytest.approx(0.0, abs=1e-12) and z[i0] == pytest.approx(0.0, abs=1e-12)
    # the k4 stage of the step ending at the start already sees the impulse: + F dt / 6
    assert (MASS + A33) * w[i0 + 1] == pytest.approx(force * dt / 6.0, rel=1e-6)
    assert momentum < force * length
    assert momentum == pytest.approx(force * length, rel=1.05 * bound)
    hydro = -k * np.trapezoid(z[i0:i1 + 1], t[i0:i1 + 1])
    assert momentum == pytest.approx(force * length + hydro, rel=1e-5)
    # and the force is recorded in the total load while it acts (at rest: weight = buoyancy)
    assert ds["total_force"].values[i0 + 2, 2] == pytest.approx(force - k * z[i0 + 2], rel=1e-6)


# --------------------------------------------------------------------------- control steps, ramps

ULTIME_TRIM = {
    "adjust": "flat_for_ride_height", "target_ride_height": "-0.15 m",
    "initial_guess": {"boat_speed": "33 kn", "heel": "3 deg", "trim": "0.6 deg",
                      "leeway": "0.8 deg", "ride_height": "-0.15 m"}}


@pytest.fixture(scope="module")
def control_run(ultime32):
    """The example trimaran (scenarios/heave_dirac.yaml's trim) with a step of the central
    rudder angle to 2 deg at 1 s and a ramp of the board extension from 1 to 0.5 between 1.5 s
    and 2.5 s, recorded every step (0.01 s)."""
    sc = ScenarioConfig.model_validate({
        "name": "controls", "wind": {"tws": "20 kn", "twa": "120 deg", "tack": "port"},
        "dofs": {"locked": ["yaw"]}, "equilibrium": ULTIME_TRIM,
        "simulation": {"duration": "3 s", "dt": "0.01 s", "record_every": "0.01 s"},
        "perturbations": [
            {"type": "control", "at": "1 s", "target": "rudder_central.rudder_angle",
             "kind": "step", "value": "2 deg"},
            {"type": "control", "at": "1.5 s", "target": "board.extension", "kind": "ramp",
             "duration": "1 s", "value": 0.5}]})
    return _run(ultime32, sc)


def test_control_step_and_ramp_drive_the_recorded_control_values(control_run):
    """The rudder angle is its base value up to 1 s and 2 deg from the next sample on (a step
    is a 1 microsecond ramp); the board extension is 1 - 0.5 (t - 1.5) / 1 inside the ramp
    (linear interpolation, to 1e-12) and 0.5 after. Every other channel stays at its base
    value. The loads respond: the rudder's side force changes across the step (a 2 deg step at
    33 kn: tens of kN), and the board is less wetted at the end of the ramp."""
    built, res, ds = control_run
    t = ds["time"].values
    ctrl = ds["control_value"]
    rudder = ctrl.sel(control="rudder_central.rudder_angle").values
    board = ctrl.sel(control="board.extension").values
    base = res.equilibrium.controls
    c_r = built.control_index("rudder_central.rudder_angle")
    c_b = built.control_index("board.extension")
    assert base[c_r] == 0.0 and base[c_b] == 1.0
    before, after = t <= 1.0 + 1e-9, t >= 1.0 + 2e-6
    np.testing.assert_array_equal(rudder[before], base[c_r])
    np.testing.assert_array_equal(rudder[after], 2.0 * DEG)
    ramp = (t >= 1.5 - 1e-9) & (t <= 2.5 + 1e-9)
    assert ramp.sum() == 101
    np.testing.assert_allclose(board[ramp], 1.0 - 0.5 * (t[ramp] - 1.5), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(board[t < 1.5 - 1e-9], 1.0)
    np.testing.assert_array_equal(board[t > 2.5 + 1e-9], 0.5)
    others = [c for c in range(len(built.control_names)) if c not in (c_r, c_b)]
    np.testing.assert_array_equal(ctrl.values[:, others], np.broadcast_to(
        base[others], (len(t), len(others))))
    i = _index(t, 1.0)
    fy = ds["element_force"].sel(element="rudder_central").values[:, 1]
    assert abs(fy[i + 1] - fy[i]) > 1e3  # [N]
    wet = ds["appendage_wetted_area"].sel(appendage="board").values
    j0, j1 = _index(t, 1.5), _index(t, 2.5)
    assert wet[j1] < 0.7 * wet[j0]


def test_board_wetted_area_follows_the_extension_ramp_continuously(control_run):
    """Retracting the board slides it up through its slot: the wetted area below the slot
    shrinks by (span x mean chord) per unit extension, ~4.4 m^2 here, i.e. ~0.022 m^2 per
    recorded step of the ramp (extension -0.005). Allowing a factor 2 for the boat's own
    heave and heel response (a few mm per step), no step may change it by more than
    0.045 m^2, and it must keep decreasing through the ramp (no flat stretch of more than
    2 samples) as the extension does."""
    built, res, ds = control_run
    t = ds["time"].values
    wet = ds["appendage_wetted_area"].sel(appendage="board").values
    j0, j1 = _index(t, 1.5), _index(t, 2.5)
    steps = np.diff(wet[j0:j1 + 1])
    assert np.max(np.abs(steps)) < 0.045, np.max(np.abs(steps))
    flat = np.abs(steps) < 1e-3
    longest = max((len(run) for run in "".join("1" if f else "0" for f in flat).split("0")),
                  default=0)
    assert longest <= 2, longest


# --------------------------------------------------------------------------- wind

def _ce_height(built, ds):
    """Earth height [m] of the box's sail CE (upright): z0 + (CE z - CG z), design frame."""
    return ds["z0"].values + CE_Z - built.mass.cg_design[2]


def test_tws_step_changes_the_apparent_wind_at_the_ce(box_boat):
    """At zero boat speed the apparent wind is the true wind: a step of TWS from 20 kn to
    12 kn at 1 s makes the AWS at the CE go from 20 kn to 12 kn (no gradient); the AWA stays the
    TWA (90 deg)."""
    built, _, ds = _run(_box(box_boat), _box_scenario(duration=2.0, wind={
        "tws": "20 kn", "changes": [{"at": "1 s", "kind": "step", "tws": "12 kn"}]}))
    t, aws = ds["time"].values, ds["aws"].values
    np.testing.assert_allclose(aws[t <= 1.0 + 1e-9], 20.0 * KN, rtol=1e-12)
    np.testing.assert_allclose(aws[t >= 1.0 + 2e-6], 12.0 * KN, rtol=1e-12)
    np.testing.assert_allclose(ds["awa"].values, 90.0 * DEG, rtol=1e-12)


def test_tws_step_to_calm_gives_zero_apparent_wind(box_boat):
    """At rest, a step of TWS from 10 kn to 0 kn at 1 s: the apparent wind at the CE is zero
    from the next sample on."""
    _, _, ds = _run(_box(box_boat), _box_scenario(duration=1.5, wind={
        "tws": "10 kn", "changes": [{"at": "1 s", "kind": "step", "tws": "0 kn"}]}))
    t, aws = ds["time"].values, ds["aws"].values
    np.testing.assert_allclose(aws[t <= 1.0 + 1e-9], 10.0 * KN, rtol=1e-12)
    np.testing.assert_array_equal(aws[t >= 1.0 + 2e-6], 0.0)


def test_gust_table_multiplies_the_tws(box_boat):
    """The gust table's factor multiplies the TWS of the base series (itself stepped from 20 to
    10 kn at 0.5 s): factor 1 at 1 s, 1.5 at 2 s, 1 at 3 s, piecewise linear, so that the AWS
    at the CE is 10 kn x (1 + 0.5 (t - 1)) on [1, 2] s and 15 kn at 2 s."""
    built, _, ds = _run(_box(box_boat), _box_scenario(duration=3.0, wind={
        "tws": "20 kn", "changes": [{"at": "0.5 s", "kind": "step", "tws": "10 kn"}],
        "table": {"time": ["0 s", "1 s", "2 s", "3 s"], "tws_factor": [1.0, 1.0, 1.5, 1.0]}}))
    t, aws = ds["time"].values, ds["aws"].values
    np.testing.assert_allclose(aws[t <= 0.5 + 1e-9], 20.0 * KN, rtol=1e-12)
    rise = (t >= 1.0) & (t <= 2.0 + 1e-9)
    np.testing.assert_allclose(aws[rise], 10.0 * KN * (1.0 + 0.5 * (t[rise] - 1.0)), rtol=1e-9)
    assert aws[_index(t, 2.0)] == pytest.approx(15.0 * KN, rel=1e-12)
    assert aws[-1] == pytest.approx(10.0 * KN, rel=1e-12)


@pytest.mark.parametrize("tack, awa_after", [("port", 80.0), ("starboard", 100.0)])
def test_positive_direction_change_is_a_veer(box_boat, tack, awa_after):
    """A positive direction change is a veer: the direction the wind comes from turns clockwise
    seen from above (the meteorological TWD grows). Heading North at rest with TWA 90 deg:
    on port tack the wind comes from the West (TWD 270 deg) and veers to 280 deg, i.e. more from
    ahead: AWA 80 deg; on starboard tack it comes from the East (TWD 90 deg) and veers to
    100 deg, from further aft: AWA 100 deg. The signed sail AWA keeps the side the wind comes
    over (> 0 from port). A gust-table direction change of +10 deg more is a veer too."""
    built, _, ds = _run(_box(box_boat), _box_scenario(duration=3.0, tack=tack, wind={
        "tws": "15 kn", "changes": [{"at": "1 s", "kind": "step", "direction_change": "10 deg"}],
        "table": {"time": ["0 s", "2 s", "2.5 s"], "tws_factor": [1.0, 1.0, 1.0],
                  "direction_change": ["0 deg", "0 deg", "10 deg"]}}))
    t, awa = ds["time"].values, ds["awa"].values
    side = 1.0 if tack == "port" else -1.0
    np.testing.assert_allclose(awa[t <= 1.0 + 1e-9], 90.0 * DEG, rtol=1e-12)
    np.testing.assert_allclose(awa[(t >= 1.0 + 2e-6) & (t <= 2.0)], awa_after * DEG, rtol=1e-12)
    veer2 = 90.0 + 2.0 * (awa_after - 90.0)
    assert awa[-1] == pytest.approx(veer2 * DEG, rel=1e-12)
    signed = ds["sail_awa"].sel(sail="main").values
    assert np.all(np.sign(signed) == side)
    np.testing.assert_allclose(ds["aws"].values, 15.0 * KN, rtol=1e-12)


@pytest.mark.parametrize("gradient, law", [
    ({"law": "power", "exponent": 0.11, "reference_height": "10 m"},
     lambda z: (z / 10.0) ** 0.11),
    ({"law": "log", "roughness": "0.0002 m", "reference_height": "10 m"},
     lambda z: math.log(z / 2e-4) / math.log(10.0 / 2e-4)),
], ids=["power", "log"])
def test_wind_gradient_gives_the_expected_ratio_at_the_ce_height(box_boat, gradient, law):
    """The TWS is given at the reference height (10 m); the sail feels it at its CE height
    z_CE = z0 + (CE z - CG z) ~ 2.9 m above the calm water. AWS / TWS must be
    (z_CE / 10)^0.11 for the power law and ln(z_CE / z0) / ln(10 / z0) with z0 = 2e-4 m for the
    log law ([DNV-C205] §2.3.2), to 1e-12: about 0.87 and 0.89 here, so a missing or
    misapplied gradient (ratio 1, or taken at the CG) would show."""
    built, _, ds = _run(_box(box_boat), _box_scenario(duration=0.5, wind={
        "tws": "20 kn", "gradient": gradient}))
    z_ce = _ce_height(built, ds)
    assert np.all((z_ce > 2.5) & (z_ce < 3.0))
    ratio = ds["aws"].values / (20.0 * KN)
    expected = np.array([law(z) for z in z_ce])
    np.testing.assert_allclose(ratio, expected, rtol=1e-12)
    assert np.all(expected < 0.9)
