"""The added-volume Froude-Krylov kernel's phase steps (dvpp.core.hull_waves.hull_wave_loads).

The kernel walks a hull's offset stations advancing the wave phases by complex multiplication,
with two step phasors, because offsets rounded to the millimetre space stations unevenly
(ultime32's central hull: 1.3333 and 1.3334 m). Checked against the same slices summed with
each station's elevation evaluated directly (dvpp.core.waves.elevation, a cos/sin pair per
component), over 200 states of ultime32 in the JONSWAP sea of scenarios/jonswap.yaml: the same
load to round-off (within 1e-9 of the weight of a cubic metre of water, 20 times that for the
moments; the steps are exact up to a few 1e-16 each). A step phasor used from the wrong slot
would put whole stations out of phase, far beyond that.
"""

import math
from pathlib import Path

import numpy as np

from dvpp.core.frames import rotation_zyx
from dvpp.core.hull_waves import hull_wave_loads, section_area_below
from dvpp.core.layout import (H_NST, HS_DX, HS_X, HS_Y, HS_Z, HS_ZLO, N_STATE, PHI, THETA,
                              X0, Y0, Z0)
from dvpp.core.waves import N_PROBE_COL, WP_AMAX, elevation, phase_scratch
from dvpp.run import load_case
from dvpp.simulation.model import build_model

REPO = Path(__file__).resolve().parents[2]
RHO, G = 1025.0, 9.81


def direct_loads(h, x, r, t, model):
    """The kernel's sum with every station's elevation from its own cos/sin pairs."""
    st = model.hull_st
    wave, wave_par = model.wave, model.wave_par
    cs = phase_scratch(wave)
    c = r[2, 2]
    e = r[2]
    f_tot = np.zeros(3)
    m_tot = np.zeros(3)
    for j in range(int(model.hull_par[h, H_NST])):
        rb = np.array([st[h, j, HS_X], st[h, j, HS_Y], st[h, j, HS_Z]])
        z_s = x[Z0] + e @ rb
        if z_s + st[h, j, HS_ZLO] * c >= wave_par[WP_AMAX]:
            continue
        p0 = x[:3] + r @ rb
        eta = elevation(wave, wave_par, p0[0], p0[1], t, cs)
        dv = st[h, j, HS_DX] * (section_area_below(st, h, j, (eta - z_s) / c)
                                - section_area_below(st, h, j, -z_s / c))
        f = RHO * G * dv * e
        f_tot += f
        m_tot += np.cross(rb, f)
    return np.concatenate([f_tot, m_tot])



def test_stepped_phases_give_the_directly_evaluated_froude_krylov_load(ultime32):
    _, sc = load_case(REPO / "boats" / "ultime32.yaml", REPO / "scenarios" / "jonswap.yaml")
    model = build_model(ultime32, sc).model
    cs = phase_scratch(model.wave)
    rng = np.random.default_rng(3)
    r = np.zeros((3, 3))
    n_loaded = 0
    for _ in range(200):
        x = np.zeros(N_STATE)
        x[PHI] = math.radians(rng.uniform(-10.0, 10.0))
        x[THETA] = math.radians(rng.uniform(-5.0, 5.0))
        x[X0], x[Y0] = rng.uniform(-300.0, 300.0, 2)
        x[Z0] = rng.uniform(0.0, 3.0)
        t = rng.uniform(20.0, 300.0)
        rotation_zyx(x[PHI], x[THETA], 0.0, r)
        for h in range(model.hull_par.shape[0]):
            probe = np.full((model.hull_st.shape[1], N_PROBE_COL), np.nan)  # empty: no proof
            got = np.array(hull_wave_loads(h, x, r, model.hull_par, model.hull_st, RHO, G, t,
                                           model.wave, model.wave_par, cs, probe, 0))
            want = direct_loads(h, x, r, t, model)
            scale = RHO * G * 1.0  # a cubic metre of displaced water
            np.testing.assert_allclose(got[:3], want[:3], rtol=0.0, atol=1e-9 * scale)
            np.testing.assert_allclose(got[3:], want[3:], rtol=0.0, atol=1e-9 * scale * 20.0)
            n_loaded += np.abs(want[2]) > 0.01 * scale
    assert n_loaded > 50  # the states do reach the water
