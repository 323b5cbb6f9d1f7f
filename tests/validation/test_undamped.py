"""Free heave of a wall-sided box: undamped oscillation, its period, and linear damping.

References
----------
[Faltinsen] O.M. Faltinsen, *Sea Loads on Ships and Offshore Structures*, CUP 1990, ch. 7
            (free-surface-piercing bodies: uncoupled heave natural period
            T_n = 2 pi sqrt((M + A33) / (rho g A_wp)), restoring C33 = rho g A_wp).
[Thomson]   W.T. Thomson, M.D. Dahleh, *Theory of Vibration with Applications*, 5th ed., 1998,
            §2.6 (viscously damped free vibration: zeta = c / (2 sqrt(k m)), logarithmic
            decrement delta = 2 pi zeta / sqrt(1 - zeta^2), damped period T_n / sqrt(1 - zeta^2)).
[Thesis]    the dvpp source thesis, Part III §2.3 (heave Dirac test).

Set-up: a 10 m x 2 m wall-sided box (tests/conftest.py) of 6 t with a 1.5 t heave added mass,
in calm water with no wind, every DOF but heave locked, started from its equilibrium and given
a 0.1 m heave Dirac. The box is wall-sided over the whole motion (draught 0.29 m +- 0.1 m,
depth 1.5 m), so the hydrostatic force is exactly linear in heave: rho g A_wp per metre, and
the trilinear table interpolation of a linear V(z) is exact.

What damps heave in the model, and how it is removed here (dvpp.core.hull):
* the residuary resistance is rho g V (R_r/W)(Fn): zero with an all-zero residuary table;
* the friction resistance 1/2 rho U^2 S (1 + k) C_f(Re) acts along the *total* relative flow,
  vertical velocity included, so a heaving hull feels a quadratic drag ~ w|w|; form_factor = 0
  does not remove it (1 + k = 1) and the schema forbids k < 0. It is made negligible by a
  kinematic viscosity of 1e-300 m^2/s: Re ~ 1e300, C_f = 0.075 / (log10 Re - 2)^2 ~ 8e-7 instead
  of ~3e-3 (the ITTC line never reaches zero). With the real viscosity this drag alone decays
  the amplitude by ~0.17 % per period (test_friction_line_damps_heave_with_real_viscosity);
* the Jones side force and the Munk moment vanish (no sway, no surge);
* the sail sees no wind (zero wind, zero horizontal speed) and has zero coefficients.
"""

import math

import numpy as np
import pytest

from dvpp.config.schema import ScenarioConfig
from dvpp.equilibrium import solve_equilibrium
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate

MASS = 6000.0  # [kg]
A33 = 1500.0  # heave added mass [kg]
DIRAC = 0.1  # [m]
DT = 0.005  # [s]


def _boat(box_boat, viscosity="1e-300 m^2/s", damping=None):
    mass = {"lightship": f"{MASS} kg", "cg": ["5 m", "0 m", "0.4 m"],
            "gyradius": ["0.8 m", "2.5 m", "2.6 m"], "added_mass": {"heave": f"{A33} kg"}}
    if damping is not None:
        mass["linear_damping"] = {"heave": f"{damping} N s/m"}
    return box_boat(mass=mass, environment={"water_kinematic_viscosity": viscosity})


def _scenario(duration):
    return ScenarioConfig.model_validate({
        "name": "free_heave", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
        "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                          "trim": "0 deg", "leeway": "0 deg"}},
        "simulation": {"duration": f"{duration} s", "dt": f"{DT} s",
                       "record_every": f"{DT} s", "start": "equilibrium"},
        "perturbations": [{"type": "dirac", "at": "0.5 s", "dof": "heave",
                           "amount": f"{DIRAC} m"}],
    })


def _stiffness(boat):
    """rho g A_wp of the box from its offsets (L x B), independent of the hydrostatic kernel."""
    st = boat.hulls[0].stations
    length = max(s.x for s in st) - min(s.x for s in st)
    beam = 2.0 * float(np.max(st[0].half_breadth))
    env = boat.environment
    return env.water_density * env.gravity * length * beam


def _run(boat, duration):
    built = build_model(boat, _scenario(duration))
    res = simulate(built)
    assert res.status == "completed"
    ds = res.dataset
    t = ds["time"].values
    z = ds["z0"].values - res.equilibrium.state[2]
    after = t > 0.5 + DT
    return built, res, t[after], z[after]


def _crossings(t, z):
    """Times of the zero crossings of z (linear interpolation between samples)."""
    i = np.nonzero(np.sign(z[:-1]) * np.sign(z[1:]) < 0)[0]
    return t[i] - z[i] * (t[i + 1] - t[i]) / (z[i + 1] - z[i])


def _half_cycle_peaks(t, z):
    """max |z| over each half cycle between successive zero crossings."""
    idx = np.nonzero(np.sign(z[:-1]) * np.sign(z[1:]) < 0)[0]
    return np.array([np.max(np.abs(z[a + 1:b + 1])) for a, b in zip(idx[:-1], idx[1:])])


def test_equilibrium_draught_of_the_box(box_boat):
    """Archimedes: the equilibrium draught of the box is m / (rho L B). Tolerance 1e-6 m: the
    solver stops at a scaled residual of 1e-7 (acceleration / g), i.e. a heave error of
    1e-7 g (m + A33) / k ~ 3e-8 m."""
    boat = _boat(box_boat)
    built = build_model(boat, _scenario(1.0))
    eq = solve_equilibrium(built)
    draught = MASS * boat.environment.gravity / _stiffness(boat)
    # hull keel at z = 0 of the design frame, CG 0.4 m above it: z0 = 0.4 - draught
    assert eq.state[2] == pytest.approx(0.4 - draught, abs=1e-6)
    assert eq.quantities["boat_speed"] == 0.0


def test_undamped_heave_does_not_decay_and_has_the_natural_period(box_boat):
    """With every damping mechanism removed (module docstring), the 0.1 m heave Dirac gives an
    undamped oscillation: over 20 periods every half-cycle amplitude stays within 1 % of the
    Dirac (the brief's criterion; the residual quadratic friction, C_f ~ 8e-7, and the RK4
    amplitude error, (omega dt)^6 / 144 per step ~ 1e-14, would show as << 1e-4) and the period
    from zero crossings equals T_n = 2 pi sqrt((m + A33) / (rho g A_wp)) ([Faltinsen] ch. 7)
    within 0.1 % (zero crossings interpolated linearly at omega dt = 0.03: error ~1e-6 of the
    period; 0.1 % is the margin for the table's z-grid being exact only for wall sides)."""
    boat = _boat(box_boat)
    k = _stiffness(boat)
    t_n = 2.0 * math.pi * math.sqrt((MASS + A33) / k)
    built, res, t, z = _run(boat, 0.5 + 20.5 * t_n)
    peaks = _half_cycle_peaks(t, z)
    assert len(peaks) >= 39
    assert np.max(np.abs(peaks / DIRAC - 1.0)) < 0.01
    cross = _crossings(t, z)
    period = 2.0 * np.mean(np.diff(cross))
    print(f"free heave: T = {period:.5f} s vs T_n = {t_n:.5f} s ({100 * (period / t_n - 1):+.4f} %),"
          f" amplitude {peaks.min():.5f}..{peaks.max():.5f} m over {len(peaks)} half cycles")
    assert period == pytest.approx(t_n, rel=1e-3)
    # the other DOFs stayed locked
    ds = res.dataset
    for name in ("phi", "theta", "psi", "u", "v", "p", "q", "r"):
        assert np.max(np.abs(ds[name].values)) < 1e-9, name


def test_friction_line_damps_heave_with_real_viscosity(box_boat):
    """Contrast documenting the model: with water's viscosity (1.19e-6 m^2/s) the ITTC friction
    drag, applied along the total relative flow, acts on the heave velocity as a quadratic
    damping F = c2 w|w|, c2 = 1/2 rho S C_f. Energy balance over one period (the standard
    equivalent-viscous-damping argument, [Thomson]): the loss (8/3) c2 omega^2 A^3 against
    E = k A^2 / 2 gives dA / A = 8 c2 A / (3 (m + A33)) per period, ~0.16 % here: well above
    the undamped case's < 1e-4. Tolerance 30 % on that estimate, which freezes S at its
    rest value and C_f at the peak speed while both vary along the cycle."""
    boat = _boat(box_boat, viscosity="1.19e-6 m^2/s")
    k = _stiffness(boat)
    t_n = 2.0 * math.pi * math.sqrt((MASS + A33) / k)
    _, res, t, z = _run(boat, 0.5 + 10.5 * t_n)
    peaks = _half_cycle_peaks(t, z)
    loss_per_period = 1.0 - (peaks[-1] / peaks[0]) ** (2.0 / (len(peaks) - 1))
    # estimate: S = wetted area at rest, C_f at the peak speed omega A
    wet = float(res.dataset["hull_wetted_area"].values[0, 0])
    omega = 2.0 * math.pi / t_n
    rho, nu = boat.environment.water_density, 1.19e-6
    cf = 0.075 / (math.log10(omega * np.mean(peaks) * 10.0 / nu) - 2.0) ** 2
    c2 = 0.5 * rho * wet * cf
    estimate = 8.0 * c2 * np.mean(peaks) / (3.0 * (MASS + A33))
    print(f"friction on heave: {100 * loss_per_period:.3f} % per period, "
          f"estimate {100 * estimate:.3f} %")
    assert loss_per_period > 1e-3
    assert loss_per_period == pytest.approx(estimate, rel=0.3)


@pytest.mark.parametrize("zeta", [0.02, 0.05])
def test_linear_heave_damping_gives_the_logarithmic_decrement(box_boat, zeta):
    """Contrast: a linear heave damping c = 2 zeta sqrt(k (m + A33)) (mass.linear_damping.heave)
    makes the oscillation decay with the logarithmic decrement
    delta = 2 pi zeta / sqrt(1 - zeta^2) per period and lengthens the period by
    1 / sqrt(1 - zeta^2) ([Thomson] §2.6). Tolerances: 0.5 % on delta and 0.1 % on the period
    (the friction left with nu = 1e-300 is 1e-4 of the linear damping; peaks sampled at
    omega dt = 0.03 are low by < 1e-4)."""
    boat0 = _boat(box_boat)
    k = _stiffness(boat0)
    c = 2.0 * zeta * math.sqrt(k * (MASS + A33))
    boat = _boat(box_boat, damping=c)
    t_n = 2.0 * math.pi * math.sqrt((MASS + A33) / k)
    _, _, t, z = _run(boat, 0.5 + 6.5 * t_n)
    peaks = _half_cycle_peaks(t, z)
    assert peaks[-1] < 0.7 * peaks[0]  # it decays
    delta = 2.0 * np.mean(np.log(peaks[:-1] / peaks[1:]))  # per period = 2 half cycles
    expected = 2.0 * math.pi * zeta / math.sqrt(1.0 - zeta ** 2)
    print(f"zeta={zeta}: log decrement {delta:.5f} vs {expected:.5f} "
          f"({100 * (delta / expected - 1):+.3f} %)")
    assert delta == pytest.approx(expected, rel=0.005)
    period = 2.0 * np.mean(np.diff(_crossings(t, z)))
    assert period == pytest.approx(t_n / math.sqrt(1.0 - zeta ** 2), rel=1e-3)
