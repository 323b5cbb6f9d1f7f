"""Write strip_loads.npz: loads of the toy foiler (strip model, tests/data/toy_foiler) on random
states and a 2 s RK4 trajectory from a perturbed level state, from the code *before* the
internal element states (run with PYTHONPATH pointing at that code's src, commit e5aa7a1).
A regression reference: with no internal state (unsteady_lift off) the strip-model loads and
the trajectory must be reproduced bit for bit (tests/unit/test_internal_states.py)."""

import sys
from pathlib import Path

import numpy as np

from dvpp.config import load_boat
from dvpp.core import layout as L
from dvpp.core.integrate import integrate
from dvpp.core.loads import total_loads
from dvpp.run import scenario_from_dict
from dvpp.simulation.model import build_model
from dvpp.simulation.state import lock_values

REPO = Path(sys.argv[1])
boat = load_boat(REPO / "tests" / "data" / "toy_foiler" / "toy_foiler.yaml")
scenario = scenario_from_dict({"name": "toy", "wind": {"tws": "10 kn", "twa": "90 deg"},
                               "dofs": {"locked": ["surge", "sway", "roll", "yaw"]}})
built = build_model(boat, scenario)
rng = np.random.default_rng(20261217)
n = 200
xs = np.zeros((n, L.N_STATE))
xs[:, L.Z0] = rng.uniform(-3.5, -0.5, n)
xs[:, L.PHI] = rng.uniform(-0.2, 0.2, n)
xs[:, L.THETA] = rng.uniform(-0.1, 0.1, n)
xs[:, L.PSI] = rng.uniform(-0.5, 0.5, n)
xs[:, L.U] = rng.uniform(3.0, 15.0, n)
xs[:, L.V] = rng.uniform(-1.0, 1.0, n)
xs[:, L.W] = rng.uniform(-1.0, 1.0, n)
xs[:, L.P:] = rng.uniform(-0.2, 0.2, (n, 3))
ctrls = built.control_base[None, :] + rng.uniform(-0.05, 0.05, (n, built.control_base.size))
taus = np.zeros((n, 6))
elems = np.zeros((n, len(built.element_names), 6))
diags = np.zeros((n, len(built.element_names), L.N_DIAG))
scr = built.scratch()
for i in range(n):
    total_loads(0.0, xs[i], ctrls[i], built.model, scr, True, taus[i])
    elems[i] = scr.elem[:len(built.element_names)]
    diags[i] = scr.diag[:len(built.element_names)]
# trajectory: level at 9 m/s, CG 1.5 m deep, heave and pitch free, 2 s at dt = 2 ms
x0 = np.zeros(L.N_STATE)
x0[L.Z0], x0[L.U], x0[L.W], x0[L.THETA] = -1.5, 9.0, 0.1, 0.01
n_steps, n_rec = 1000, 1002
ne = len(built.element_names)
rec = (np.zeros(n_rec), np.zeros((n_rec, L.N_STATE)), np.zeros((n_rec, 6)),
       np.zeros((n_rec, ne, 6)), np.zeros((n_rec, ne, L.N_DIAG)),
       np.zeros((n_rec, len(built.control_names))))
scr = built.scratch()
scr.lock_value[:] = lock_values(x0, built.model.locked)
rows, status, _ = integrate(x0, 0.0, n_steps, 0.002, 1, built.model, scr, *rec)
np.savez(Path(__file__).with_name("strip_loads.npz"), x=xs, ctrl=ctrls, tau=taus, elem=elems,
         diag=diags, x0=x0, traj_x=rec[1][:rows], traj_tau=rec[2][:rows], status=status)
print("wrote", n, "states and", rows, "trajectory rows, status", status)
