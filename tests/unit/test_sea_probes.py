"""The probes of the sea (dvpp.core.waves, "Probes"): a bound that proves points dry without
evaluating the sea, and elements skipped on it.

A probe keeps the elevation eta1 (without the ramp) of one point (x1, y1) at time t1. Each
component's phase theta = k (x cos a + y sin a) - omega t + eps moves by at most
k |d| + omega |tau| for a horizontal move d and a time step tau, and |cos(theta + dtheta) -
cos theta| <= |dtheta|, so that eta(x1 + d, t1 + tau) <= S(t) (eta1 + sum(A k) |d| +
sum(A omega) |tau|) with S the ramp factor (>= 0). The first test checks that inequality
against the elevation summed directly with numpy, for 20 000 random pairs of points and times
in the 100-component sea of scenarios/jonswap.yaml (ramp included); an error in either rate
or in the ramp's place would break it by metres. The last test checks that skipping the
elements the probes prove dry changes no load, bit for bit, along a simulated trajectory.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from dvpp.core.layout import LG_STATE, N_STATE
from dvpp.core.loads import total_loads
from dvpp.core.model import make_scratch, n_states
from dvpp.core.waves import (N_PROBE_COL, PR_T, WC_A, WC_CX, WC_CY, WC_EPS, WC_K, WC_OMEGA,
                             WP_SEA, probe_store, ramp_factor, surface_upper_bound)
from dvpp.run import load_case
from dvpp.simulation.model import build_model
from dvpp.simulation.simulate import simulate

REPO = Path(__file__).resolve().parents[2]
BODY_STATES = ["x0", "y0", "z0", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"]


def jonswap_case(ultime32, **waves):
    _, sc = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "jonswap.yaml")
    return sc.model_copy(update={"waves": sc.waves.model_copy(update=waves)})


def numpy_elevation(wave, wave_par, x0, y0, t):
    """eta [m] summed component by component with numpy's cos (independent of the kernels)."""
    theta = (wave[WC_K] * (x0 * wave[WC_CX] + y0 * wave[WC_CY])
             - wave[WC_OMEGA] * t + wave[WC_EPS])
    return ramp_factor(t, wave_par) * float(np.sum(wave[WC_A] * np.cos(theta)))


def test_the_probe_bound_holds_for_any_move_and_time_step(ultime32):
    model = build_model(ultime32, jonswap_case(ultime32)).model
    wave, wave_par = model.wave, model.wave_par
    probe = np.full((1, N_PROBE_COL), np.nan)
    rng = np.random.default_rng(11)
    slack = []
    for _ in range(20000):
        x1, y1 = rng.uniform(-500.0, 500.0, 2)
        t1 = rng.uniform(0.5, 300.0)  # the ramp (20 s) included
        probe_store(probe, 0, wave_par, x1, y1, t1, numpy_elevation(wave, wave_par, x1, y1, t1))
        move = rng.uniform(0.0, 3.0) * rng.normal(size=2) / math.sqrt(2.0)
        t2 = t1 + rng.uniform(-0.1, 0.3)
        x2, y2 = x1 + move[0], y1 + move[1]
        bound = surface_upper_bound(probe, 0, wave_par, x2, y2, t2)
        eta = numpy_elevation(wave, wave_par, x2, y2, t2)
        assert eta <= bound + 1e-12, (x1, y1, t1, x2, y2, t2)
        slack.append(bound - eta)
    # not vacuous: for moves of a step or so the bound is within a metre or two of the surface
    assert np.median(slack) < 2.0


def test_a_probe_is_read_only_in_its_own_sea(ultime32):
    sea_a = build_model(ultime32, jonswap_case(ultime32, seed=1)).model.wave_par
    sea_b = build_model(ultime32, jonswap_case(ultime32, seed=2)).model.wave_par
    assert sea_a[WP_SEA] != sea_b[WP_SEA]
    probe = np.full((1, N_PROBE_COL), np.nan)
    assert surface_upper_bound(probe, 0, sea_a, 0.0, 0.0, 30.0) == math.inf  # empty
    probe_store(probe, 0, sea_a, 0.0, 0.0, 30.0, 0.1)
    assert surface_upper_bound(probe, 0, sea_a, 0.0, 0.0, 30.0) == pytest.approx(0.1)
    assert surface_upper_bound(probe, 0, sea_b, 0.0, 0.0, 30.0) == math.inf
    probe_store(probe, 0, sea_a, 0.0, 0.0, 0.0, 0.0)  # ramp 0: eta says nothing of the sea
    assert surface_upper_bound(probe, 0, sea_a, 0.0, 0.0, 0.0) == math.inf


def trajectory_states(built, equilibrium, t_from, t_to):
    """(t, x) of every recorded step of a simulation from the trim, body and lag states."""
    ds = simulate(built, equilibrium=equilibrium).dataset
    model = built.model
    keep = np.flatnonzero((ds.time.values >= t_from) & (ds.time.values <= t_to))
    out = []
    for i in keep:
        x = np.zeros(n_states(model))
        x[:N_STATE] = [ds[name].values[i] for name in BODY_STATES]
        for s in range(model.lag_par.shape[0]):
            j = int(model.lag_par[s, LG_STATE])
            x[j] = ds.lag_state_1.values[i, s]
            x[j + 1] = ds.lag_state_2.values[i, s]
        out.append((float(ds.time.values[i]), x))
    return out


@pytest.mark.slow
def test_elements_skipped_on_their_probes_give_the_loads_of_the_full_evaluation(ultime32):
    """Along 10 s of flight in Hs 1 m and 10 s of a touch-down in Hs 2 m (the same sea
    otherwise), the loads of one scratch kept from step to step (probes skip the elements they
    prove dry) equal, bit for bit, those of a fresh scratch at every step (no probe: every
    element evaluated); and the probes did skip most of the hulls' evaluations."""
    n_refreshed = n_calls = 0
    for height, t_from, t_to in ((1.0, 30.0, 40.0), (2.0, 42.0, 52.0)):
        sc = jonswap_case(ultime32, height=height)
        sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(
            update={"duration": t_to, "record_every": 0.01})})
        built = build_model(ultime32, sc)
        eq = simulate(built).equilibrium
        model = built.model
        u = np.asarray(eq.controls, dtype=float)
        kept = make_scratch(model)
        for t, x in trajectory_states(built, eq, t_from, t_to):
            fresh = make_scratch(model)
            for scr in (kept, fresh):
                total_loads(t, x, u, model, scr, True, scr.tau)
            np.testing.assert_array_equal(kept.tau, fresh.tau)
            np.testing.assert_array_equal(kept.elem, fresh.elem)
            np.testing.assert_array_equal(kept.diag, fresh.diag)
            n_calls += 1
            n_refreshed += np.count_nonzero(kept.fk_probe[:, PR_T] == t)
    n_stations = model.hull_st.shape[0] * model.hull_st.shape[1]
    assert n_refreshed < 0.5 * n_stations * n_calls
