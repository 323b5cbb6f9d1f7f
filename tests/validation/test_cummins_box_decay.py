"""Cummins' equation for a floating box's heave free decay against the frequency-domain solution.

Set-up: a wall-sided box L 10 m x B 4 m at draft T 2 m, freely floating (M = rho L B T,
C33 = rho g L B), BEM by capytaine (dvpp.preprocess.bem, 420 panels with the lid, 50 frequencies
0.1-5 rad/s), released from a heave offset x0 = 0.2 m at rest.

Time domain: (M + A_inf) x'' + int K(t - tau) x'(tau) dtau + C x = 0 with the kernel's
state-space fit (dvpp.preprocess.retardation, 8 states) integrated by RK4 through the numba
kernels of dvpp.core.radiation.
Frequency domain: the same problem in Laplace form, X(i w) = x0 [i w (M + A(w)) + B(w)] /
[C - w^2 (M + A(w)) + i w B(w)], whose real part is x0 C B / |.|^2, and x(t) = 2/pi
int Re X cos(wt) dw for t > 0 (a causal signal from its real part: Papoulis, *The Fourier
Integral and its Applications*, 1962, §10-2). This uses A(w) from the BEM, while the time domain
uses only B(w) and A_inf: their agreement checks Cummins/Ogilvie's relation on the BEM data, the
fit and the integration together (Cummins, *The impulse response function and ship motions*,
Schiffstechnik 9, 1962; Ogilvie, *Recent progress toward the understanding and prediction of
ship motions*, 5th Symp. Naval Hydrodynamics, 1964).

Tolerances: the fit (with the default 1/w^2 tail above the grid) reproduces K within 0.5 % of
its peak and the Ogilvie A(w) from K is within 2.8 % of capytaine's (the panel resolution above
2.4 rad/s); the two decays agree within 0.26 % of x0 over 30 s. Asserted: the fit within 1 %, Ogilvie within 5 %, the
decays within 1 % of x0 -- while leaving the memory out (A_inf and no K) misses by more than
30 % of x0, so the comparison can fail.
"""

import math

import numpy as np
import pytest

pytest.importorskip("capytaine")

from dvpp.core.radiation import radiation_derivative, radiation_memory_force  # noqa: E402
from dvpp.preprocess.bem import hull_radiation  # noqa: E402
from dvpp.preprocess.hull_geometry import box_stations  # noqa: E402
from dvpp.preprocess.retardation import (added_mass_from_k, constant_coefficients,  # noqa: E402
                                         fit_retardation, fitted_transfer)

pytestmark = pytest.mark.slow  # one BEM solve (~30 s on one core)

L, B, D, T = 10.0, 4.0, 3.0, 2.0
RHO, G = 1025.0, 9.81
M, C33 = RHO * L * B * T, RHO * G * L * B
X0 = 0.2


@pytest.fixture(scope="module")
def cache_root(tmp_path_factory):
    """A DVPP_CACHE_DIR for the module: the runs through ``simulate`` find the fixture's BEM
    solve of the same mesh in it (the same key) instead of solving again."""
    return tmp_path_factory.mktemp("dvpp-cache")


@pytest.fixture(scope="module")
def box(cache_root):
    omegas = np.linspace(0.1, 5.0, 50)
    ds = hull_radiation(box_stations(L, B, D), (L / 2, 0.0, T), omegas, z_waterline=T,
                        x_ref=L / 2, n_girth=10, dx_max=0.5, rho=RHO, g=G,
                        cache_dir=cache_root / "bem")
    fit = fit_retardation(ds, pairs=(("heave", "heave"),), order=8)
    return ds, fit


def time_domain(fit, t_end=30.0, dt=0.01, memory=True):
    rad_pair, a, b, c = fit.packed(first_state=2)  # the memory after (x, v) in the state
    m_tot = M + fit.a_inf[2, 2]
    nu = np.zeros((1, 6))
    force = np.zeros(6)
    ds = np.zeros(2 + fit.n_states)

    def rhs(s):
        nu[0, 2] = s[1]
        force[:] = 0.0
        ds[:] = 0.0
        if memory:
            radiation_memory_force(s, 0, rad_pair, c, 1.0, force)
            radiation_derivative(s, nu, rad_pair, a, b, ds)
        ds[0] = s[1]
        ds[1] = (force[2] - C33 * s[0]) / m_tot
        return ds.copy()

    s = np.zeros(2 + fit.n_states)
    s[0] = X0
    out = [X0]
    for _ in range(int(round(t_end / dt))):
        k1 = rhs(s)
        k2 = rhs(s + 0.5 * dt * k1)
        k3 = rhs(s + 0.5 * dt * k2)
        k4 = rhs(s + dt * k3)
        s = s + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(s[0])
    return np.arange(len(out)) * dt, np.array(out)


def frequency_domain(ds, times):
    om = ds.omega.values
    a33 = ds.added_mass.sel(dof_i="heave", dof_j="heave").values
    b33 = ds.radiation_damping.sel(dof_i="heave", dof_j="heave").values
    w = np.linspace(0.0, om[-1], 40001)
    bw = np.interp(w, np.r_[0.0, om], np.r_[0.0, b33])  # piecewise linear, as K's integral
    aw = np.interp(w, om, a33)
    re_x = X0 * C33 * bw / np.abs(C33 - w ** 2 * (M + aw) + 1j * w * bw) ** 2
    return np.array([2.0 / math.pi * np.trapezoid(re_x * np.cos(w * t), w) for t in times])


def test_fit_reproduces_the_kernel(box):
    ds, fit = box
    k, kf = fit.k_direct[0], fit.k_fit[0]
    assert abs(k - kf).max() <= 0.01 * abs(k).max()
    assert np.all(np.linalg.eigvals(fit.a[0]).real < 0.0)  # a stable memory
    # Ogilvie's relation on the BEM data
    om = ds.omega.values
    a33 = ds.added_mass.sel(dof_i="heave", dof_j="heave").values
    a_og = added_mass_from_k(k, fit.t, om, fit.a_inf[2, 2])
    assert abs(a_og - a33).max() <= 0.05 * a33.max()
    # the fit's transfer function: Re = B(w), Im / w = A(w) - A_inf
    h = fitted_transfer(fit.a[0], fit.b[0], fit.c[0], om)
    b33 = ds.radiation_damping.sel(dof_i="heave", dof_j="heave").values
    assert abs(h.real - b33).max() <= 0.05 * b33.max()


def test_heave_decay_time_vs_frequency_domain(box):
    ds, fit = box
    t, x_td = time_domain(fit)
    sel = slice(0, None, 25)
    x_fd = frequency_domain(ds, t[sel])
    assert x_fd[0] == pytest.approx(X0, rel=0.005)  # the inverse transform's own check
    assert abs(x_td[sel] - x_fd).max() <= 0.01 * X0
    # without the memory the decay is undamped: the comparison can fail
    _, x_nomem = time_domain(fit, memory=False)
    assert abs(x_nomem[sel] - x_fd).max() > 0.3 * X0


def test_constant_coefficients(box):
    ds, _ = box
    om = ds.omega.values
    a, b = constant_coefficients(ds, 0.5 * (om[3] + om[4]))
    assert a[2, 2] == pytest.approx(0.5 * (ds.added_mass.values[3, 2, 2] + ds.added_mass.values[4, 2, 2]))
    assert b[2, 2] == pytest.approx(0.5 * (ds.radiation_damping.values[3, 2, 2]
                                           + ds.radiation_damping.values[4, 2, 2]))
    a_hi, b_hi = constant_coefficients(ds, -100.0)  # |omega_e|, clamped at the grid's top
    assert np.array_equal(a_hi, ds.added_mass.values[-1])


# --- the same box as a boat, through dvpp.simulation.simulate (hydrodynamics.radiation)

DT = 0.01  # [s]
T_DIRAC = 0.5  # [s]


def _box_as_boat(box_boat, tmp_path):
    """The 10 x 4 x 3 m box at draft 2 m as a boat: hull keel 2 m below the DWL, CG on the DWL
    at mid-length (the BEM fixture's rotation centre), mass rho L B T; no friction (kinematic
    viscosity 1e-300 m^2/s, as tests/validation/test_undamped.py), no residuary resistance,
    no wind and an inert sail: the radiation is the only damping."""
    from box_boat import box_offsets_csv

    offsets = tmp_path / "box_10x4x3.csv"
    offsets.write_text(box_offsets_csv(L, B, D, n_stations=2, n_points=2))
    hull = {"name": "box", "position": ["0 m", "0 m", f"{-T} m"], "offsets": str(offsets),
            "lwl": f"{L} m", "form_factor": 0.0, "dynamic_lift": "none",
            "residuary": {"froude": [0.0, 1.0], "rr_over_weight": [0.0, 0.0]}}
    mass = {"lightship": f"{M} kg", "cg": [f"{L / 2} m", "0 m", "0 m"],
            "gyradius": ["1.5 m", "3 m", "3 m"]}
    env = {"water_density": f"{RHO} kg/m^3", "gravity": f"{G} m/s^2",
           "water_kinematic_viscosity": "1e-300 m^2/s"}
    return box_boat(hulls=[hull], mass=mass, environment=env)


def _radiation_scenario(radiation, duration=30.0 + T_DIRAC):
    from dvpp.config.schema import ScenarioConfig

    return ScenarioConfig.model_validate({
        "name": "box_radiation", "wind": {"tws": "0 kn", "twa": "90 deg"},
        "dofs": {"locked": ["surge", "sway", "roll", "pitch", "yaw"]},
        "equilibrium": {"initial_guess": {"boat_speed": "0 kn", "heel": "0 deg",
                                          "trim": "0 deg", "leeway": "0 deg"}},
        "simulation": {"duration": f"{duration} s", "dt": f"{DT} s", "record_every": f"{DT} s",
                       "start": "equilibrium"},
        "perturbations": [{"type": "dirac", "at": f"{T_DIRAC} s", "dof": "heave",
                           "amount": f"{X0} m"}],
        "hydrodynamics": {"radiation": {
            "dofs": ["heave"], "panel_size": "0.5 m", "girth_panels": 10,
            "frequencies": {"min": "0.1 rad/s", "max": "5 rad/s", "count": 50}, **radiation}},
    })


def _simulated_decay(box_boat, tmp_path, monkeypatch, cache_root, radiation):
    from dvpp.simulation.model import build_model
    from dvpp.simulation.simulate import simulate

    monkeypatch.setenv("DVPP_CACHE_DIR", str(cache_root))
    built = build_model(_box_as_boat(box_boat, tmp_path), _radiation_scenario(radiation))
    res = simulate(built)
    assert res.status == "completed"
    t = res.dataset["time"].values
    z = res.dataset["z0"].values - res.equilibrium.state[2]
    after = t >= T_DIRAC + 0.5 * DT
    return built, t[after] - T_DIRAC, z[after]


def test_simulated_box_heave_decay_vs_frequency_domain(box, box_boat, tmp_path, monkeypatch,
                                                       cache_root):
    """The box as a boat, with ``hydrodynamics.radiation: {model: memory, dofs: [heave]}``,
    released by a 0.2 m heave Dirac from its equilibrium, decays as the frequency-domain
    solution of the same BEM data: the build (BEM from the boat's offsets, the fit, A_inf in
    the generalised mass), the memory states in the state vector and their loads, all through
    ``simulate``. Tolerance 1 % of x0, as the stand-alone decay above (measured: 0.27 %, against
    0.26 % for the stand-alone integration of the same fit at the same step)."""
    ds, fit = box
    built, t, z = _simulated_decay(box_boat, tmp_path, monkeypatch, cache_root,
                                   {"model": "memory", "order": 8})
    assert built.radiation_hulls == ["box"]
    assert built.model.rad_b.shape[0] == 8  # one heave-heave pair, 8 states
    assert built.model.rad_mass[0, 2, 2] == pytest.approx(fit.a_inf[2, 2])
    sel = slice(0, None, 25)
    x_fd = frequency_domain(ds, t[sel])
    err = abs(z[sel] - x_fd).max()
    print(f"simulated box heave decay: max error {100 * err / X0:.3f} % of x0 over 30 s")
    assert err <= 0.01 * X0
    # the memory matters: a free oscillation with A_inf and no damping is far off
    omega = math.sqrt(C33 / (M + fit.a_inf[2, 2]))
    assert abs(X0 * np.cos(omega * t[sel]) - x_fd).max() > 0.3 * X0


def test_simulated_box_with_constant_coefficients_is_a_damped_oscillator(box, box_boat, tmp_path,
                                                                         monkeypatch, cache_root):
    """``model: constant`` at omega_e: heave obeys (M + A(omega_e)) x'' + B(omega_e) x' + C x = 0,
    whose free decay from x0 at rest is x0 e^(-zeta w t) (cos w_d t + zeta / sqrt(1 - zeta^2)
    sin w_d t), w = sqrt(C / (M + A)), zeta = B / (2 sqrt(C (M + A))) (Thomson & Dahleh,
    *Theory of Vibration with Applications*, 5th ed., 1998, §2.6). Tolerance 1e-4 x0 (measured
    6e-8 x0 at zeta = 0.074: the RK4 error at w dt ~ 0.02)."""
    ds, _ = box
    omega_e = 1.2
    a, b = constant_coefficients(ds, omega_e)
    built, t, z = _simulated_decay(box_boat, tmp_path, monkeypatch, cache_root,
                                   {"model": "constant", "encounter_frequency": f"{omega_e} rad/s"})
    assert built.model.rad_b.shape[0] == 0  # no memory states
    m_tot = M + a[2, 2]
    w = math.sqrt(C33 / m_tot)
    zeta = b[2, 2] / (2.0 * math.sqrt(C33 * m_tot))
    wd = w * math.sqrt(1.0 - zeta ** 2)
    x_ref = X0 * np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2)
                                          * np.sin(wd * t))
    print(f"constant coefficients: zeta {zeta:.4f}, max error "
          f"{abs(z - x_ref).max() / X0:.2e} x0")
    assert zeta > 0.05  # a visibly damped decay, so the check can fail
    assert abs(z - x_ref).max() <= 1e-4 * X0
