"""Write calm_loads.npz: total and per-element loads of the demo boat on random states, from the
code *before* the waves (run with PYTHONPATH pointing at that code's src). A regression
reference: the waves branch must reproduce these loads in calm water (bit for bit)."""

import sys
from pathlib import Path

import numpy as np

from dvpp.config import load_boat, load_scenario
from dvpp.core import layout as L
from dvpp.core.loads import total_loads
from dvpp.simulation.model import build_model

REPO = Path(sys.argv[1])
built = build_model(load_boat(REPO / "boats" / "ultime32.yaml"),
                    load_scenario(REPO / "scenarios" / "heave_dirac.yaml"))
rng = np.random.default_rng(20261216)
n = 300
xs = np.zeros((n, L.N_STATE))
xs[:, L.X0] = rng.uniform(-50, 50, n)
xs[:, L.Y0] = rng.uniform(-50, 50, n)
xs[:, L.Z0] = rng.uniform(-0.5, 3.5, n)
xs[:, L.PHI] = rng.uniform(-0.2, 0.2, n)
xs[:, L.THETA] = rng.uniform(-0.1, 0.1, n)
xs[:, L.PSI] = rng.uniform(-0.5, 0.5, n)
xs[:, L.U] = rng.uniform(3.0, 22.0, n)
xs[:, L.V] = rng.uniform(-1.5, 1.5, n)
xs[:, L.W] = rng.uniform(-1.0, 1.0, n)
xs[:, L.P:] = rng.uniform(-0.1, 0.1, (n, 3))
ctrls = built.control_base[None, :] + rng.uniform(-0.05, 0.05, (n, built.control_base.size))
ctrls = np.clip(ctrls, -1.0, 1.0)
ext = [i for i, c in enumerate(built.control_names) if c.endswith((".extension", ".flat", ".reef"))]
ctrls[:, ext] = np.clip(built.control_base[ext] + rng.uniform(-0.2, 0.0, (n, len(ext))), 0.05, 1)
times = rng.uniform(0.0, 300.0, n)
taus = np.zeros((n, 6))
elems = np.zeros((n, len(built.element_names), 6))
scr = built.scratch()
for i in range(n):
    total_loads(times[i], xs[i], ctrls[i], built.model, scr, True, taus[i])
    elems[i] = scr.elem[:len(built.element_names)]
np.savez(Path(__file__).with_name("calm_loads.npz"), t=times, x=xs, ctrl=ctrls, tau=taus,
         elem=elems)
print("wrote", n, "states")
