"""Hot-path and cold-start figures of one dvpp tree, for bench/run_bench.py and bench/compare.py.

Run with the tree's ``src`` on ``PYTHONPATH`` (bench/compare.py does) so that it times that
tree: ``python bench/hot_path.py [--cold] [--repeat N]`` prints one JSON object:

* ``loads_eval_us``: one ``total_loads`` evaluation at the demo trim (median over repeats of a
  compiled loop of 20 000 calls) [us];
* ``sim_300s_wall_s``: the demo's 300 s run, integration only (median over repeats) [s];
* with ``--cold``: ``compile_cold_s``, the CPU time [s] (user + system) of the demo path
  (``dvpp.run.run_simulation`` of the demo boat and scenario: imports, build, trim, the 300 s
  run; no output files, as the figure was measured before) in a fresh process with an empty
  numba cache and an empty table cache, and ``compile_cold_wall_s`` its wall time.
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BOAT = ROOT / "boats" / "ultime32.yaml"
SCENARIO = ROOT / "scenarios" / "heave_dirac.yaml"


def use_tree(root):
    """Time the demo files of the tree at ``root`` (bench/compare.py, for a tree without this
    script: its own boat and scenario, which its schema knows)."""
    global BOAT, SCENARIO
    BOAT = Path(root) / "boats" / "ultime32.yaml"
    SCENARIO = Path(root) / "scenarios" / "heave_dirac.yaml"


def cold_start(python=sys.executable, env=None):
    """(CPU seconds, wall seconds) of the demo run from empty caches in a fresh process."""
    with tempfile.TemporaryDirectory() as tmp:
        run_env = dict(env or os.environ, DVPP_NUMBA_CACHE=str(Path(tmp) / "numba"),
                       DVPP_TABLE_CACHE=str(Path(tmp) / "tables"))
        run_env.pop("NUMBA_CACHE_DIR", None)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        code = ("from dvpp.run import run_simulation; "
                f"run_simulation(r'{BOAT}', r'{SCENARIO}')")
        subprocess.run([python, "-c", code], env=run_env, check=True, capture_output=True)
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall


def hot_figures(repeat):
    """loads_eval_us and sim_300s_wall_s of the tree on sys.path (module docstring)."""
    import numpy as np
    from numba import njit

    from dvpp.core.jit import HOT_KERNEL_OPTIONS
    from dvpp.core.loads import total_loads
    from dvpp.run import load_case
    from dvpp.simulation.model import build_model
    from dvpp.simulation.simulate import simulate
    from dvpp.simulation.state import lock_values

    boat, scenario = load_case(BOAT, SCENARIO)
    built = build_model(boat, scenario)
    first = simulate(built)
    eq = first.equilibrium

    @njit(**dict(HOT_KERNEL_OPTIONS, cache=False))
    def loop_loads(n, x, u, m, scr, want_diag):
        for _ in range(n):
            total_loads(0.0, x, u, m, scr, want_diag, scr.tau)

    scr = built.scratch()
    scr.lock_value[:] = lock_values(eq.state, built.model.locked)
    u = np.asarray(eq.controls, dtype=float)
    x = eq.state.copy()
    flag = bool(np.zeros(1)[0])  # a run-time False: no literal specialisation
    loop_loads(1, x, u, built.model, scr, flag)
    n = 20000
    loads = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        loop_loads(n, x, u, built.model, scr, flag)
        loads.append(1e6 * (time.perf_counter() - t0) / n)
    walls = [simulate(built, equilibrium=eq).wall_time for _ in range(repeat)]
    return {"loads_eval_us": statistics.median(loads), "loads_eval_runs_us": loads,
            "sim_300s_wall_s": statistics.median(walls), "sim_300s_wall_runs_s": walls}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--cold", action="store_true", help="also the cold start (slow)")
    parser.add_argument("--no-hot", action="store_true", help="only the cold start")
    parser.add_argument("--root", default=None, help="tree whose boats/ and scenarios/ are "
                        "timed (default this script's)")
    args = parser.parse_args()
    if args.root:
        use_tree(args.root)
    out = {}
    if args.cold:
        out["compile_cold_s"], out["compile_cold_wall_s"] = cold_start()
    if not args.no_hot:
        out.update(hot_figures(args.repeat))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
