"""dvpp benchmarks: writes bench/results.json (never asserted in tests).

Figures (medians of repeated runs on one core, warm JIT cache unless named cold):
  sim_300s_wall_s     300 s of the demo scenario (ultime32, heave Dirac, RK4 dt 0.01 s)
  realtime_factor     simulated time / wall time of that run
  loads_eval_us       one evaluation of the total loads (all elements) at the equilibrium
  loads_eval_us_strip, loads_eval_us_lifting_line
                      the same with every appendage on the strip / lifting-line model (each at
                      its own equilibrium), measured in one run so that their ratio is fair
  rhs_eval_us         one state-derivative evaluation (loads + constrained dynamics)
  rk4_step_us         one RK4 step (4 derivative evaluations)
  equilibrium_wall_s  trimming the demo scenario (flat for ride height)
  build_model_s       validating and packing the boat (hydrostatic tables included)
  compile_cold_s      first simulation in a fresh process with an empty numba cache
  sim_300s_regular_wave_wall_s, sim_300s_irregular_100_components_wall_s
                      300 s of the demo boat from the same trim in scenarios/head_seas.yaml
                      (one component) and scenarios/jonswap.yaml (100 components, directional)
  loads_eval_us_irregular_100, wave_cost_ns_per_component_point
                      one loads evaluation in that sea (after the ramp-in) and its extra cost
                      per wave component per evaluated point (wet strips and hull stations)
Shared machines are noisy: compare ratios measured in one run.
"""

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BOAT = ROOT / "boats" / "ultime32.yaml"
SCENARIO = ROOT / "scenarios" / "heave_dirac.yaml"


def _median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def kernel_figures(built, eq, repeat):
    from numba import njit

    from dvpp.core.integrate import rk4_step
    from dvpp.core.jit import HOT_KERNEL_OPTIONS
    from dvpp.core.loads import state_derivative, total_loads

    # the loops are compiled like the integrator (no reference counting), so that the inlined
    # kernels cost what they cost inside it
    loop_options = dict(HOT_KERNEL_OPTIONS, cache=False)

    @njit(**loop_options)
    def loop_loads(n, x, u, m, scr):
        for _ in range(n):
            total_loads(0.0, x, u, m, scr, False, scr.tau)

    @njit(**loop_options)
    def loop_rhs(n, x, u, m, scr, dx):
        for _ in range(n):
            state_derivative(0.0, x, u, m, scr, dx)

    @njit(**loop_options)
    def loop_rk4(n, x, m, scr, xx, k, k_sum, xt):
        for _ in range(n):
            for i in range(x.shape[0]):  # every step from the equilibrium state
                xx[i] = x[i]
            rk4_step(0.0, 0.01, xx, m, scr, k, k_sum, xt)

    model = built.model
    model = model._replace(ctrl_v=np.repeat(np.asarray(eq.controls)[:, None],
                                            model.ctrl_v.shape[1], axis=1))
    scr = built.scratch()
    u = np.asarray(eq.controls, dtype=float)
    from dvpp.simulation.state import lock_values
    scr.lock_value[:] = lock_values(eq.state, model.locked)
    x = eq.state.copy()
    bufs = [np.zeros(12) for _ in range(4)]
    n = 20000
    loop_loads(1, x, u, model, scr)
    loop_rhs(1, x, u, model, scr, bufs[0])
    loop_rk4(1, x, model, scr, *bufs)
    return {
        "loads_eval_us": 1e6 * _median_time(lambda: loop_loads(n, x, u, model, scr), repeat) / n,
        "rhs_eval_us": 1e6 * _median_time(lambda: loop_rhs(n, x, u, model, scr, bufs[0]), repeat) / n,
        "rk4_step_us": 1e6 * _median_time(lambda: loop_rk4(n, x, model, scr, *bufs), repeat) / n,
    }


def appendage_model_figures(boat, scenario, repeat):
    """loads_eval_us with every appendage on each load model (docs/models.md §4), both at the
    demo's (lifting-line) trimmed state and controls, so that the same strips are wet."""
    from dvpp.equilibrium import solve_equilibrium
    from dvpp.simulation.model import build_model

    out = {}
    saved = [a.model for a in boat.appendages]
    eq = solve_equilibrium(build_model(boat, scenario))
    try:
        for model in ("strip", "lifting_line"):
            for a in boat.appendages:
                a.model = model
            built = build_model(boat, scenario)
            out[f"loads_eval_us_{model}"] = kernel_figures(built, eq, repeat)["loads_eval_us"]
    finally:
        for a, m in zip(boat.appendages, saved):
            a.model = m
    return out


# --------------------------------------------------------------------------- waves

def wave_figures(boat, eq, repeat):
    """300 s runs in regular and irregular seas from the calm trim ``eq``, and the cost of the
    sea per component and point (kernel_figures at t = 60 s, after the ramp-in)."""
    from numba import njit

    from dvpp.core.jit import HOT_KERNEL_OPTIONS
    from dvpp.core.loads import total_loads
    from dvpp.run import load_case
    from dvpp.simulation.model import build_model, calm_copy
    from dvpp.simulation.simulate import simulate

    @njit(**dict(HOT_KERNEL_OPTIONS, cache=False))
    def loop_loads(n, t, x, u, m, scr):
        for _ in range(n):
            total_loads(t, x, u, m, scr, False, scr.tau)

    out = {}
    for key, name in (("sim_300s_regular_wave_wall_s", "head_seas.yaml"),
                      ("sim_300s_irregular_100_components_wall_s", "jonswap.yaml")):
        _, sc = load_case(BOAT, ROOT / "scenarios" / name)
        sc = sc.model_copy(update={"simulation": sc.simulation.model_copy(
            update={"duration": 300.0})})
        built = build_model(boat, sc)
        res = simulate(built, equilibrium=eq)  # warm
        walls = [simulate(built, equilibrium=eq).wall_time for _ in range(max(repeat // 3, 1))]
        out[key] = statistics.median(walls)
        out[key.replace("_wall_s", "_status")] = res.status
    _, sc = load_case(BOAT, ROOT / "scenarios" / "jonswap.yaml")
    built = build_model(boat, sc)
    calm = calm_copy(built)
    u = np.asarray(eq.controls, dtype=float)
    x = eq.state.copy()
    n = 5000
    per = {}
    for label, b in (("calm", calm), ("waves", built)):
        scr = b.scratch()
        loop_loads(1, 60.0, x, u, b.model, scr)
        per[label] = 1e6 * _median_time(lambda: loop_loads(n, 60.0, x, u, b.model, scr),
                                        repeat) / n
    # points that evaluate the sea at this state: wet (or reachable) strips + hull stations
    scr = built.scratch()
    total_loads(60.0, x, u, built.model, scr, True, scr.tau)
    n_app = built.n_app
    n_wet = int(np.count_nonzero(scr.strip_load[:, 2] > 0.0))
    n_comp = int(built.model.wave_par[2])
    out["loads_eval_us_irregular_100"] = per["waves"]
    out["loads_eval_us_calm_same_state"] = per["calm"]
    out["wave_wet_strips_at_trim"] = n_wet
    out["wave_cost_ns_per_component_point"] = (1e3 * (per["waves"] - per["calm"])
                                               / (n_comp * max(n_wet, 1)))
    out["wave_n_appendages"] = n_app
    return out


def cold_compile_seconds():
    """Wall time of a first simulation in a fresh process with an empty numba cache."""
    code = ("import time; t = time.perf_counter(); from dvpp.run import run_simulation; "
            f"run_simulation(r'{BOAT}', r'{SCENARIO}'); print(time.perf_counter() - t)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                             text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "bench" / "results.json"))
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()

    from dvpp.equilibrium import find_equilibria, solve_equilibrium
    from dvpp.run import load_case
    from dvpp.simulation.model import build_model
    from dvpp.simulation.simulate import simulate

    boat, scenario = load_case(BOAT, SCENARIO)
    build_s = _median_time(lambda: build_model(boat, scenario), 3)
    built = build_model(boat, scenario)
    simulate(built)  # warm the JIT cache
    eq_s = _median_time(lambda: solve_equilibrium(built), args.repeat)
    eq = solve_equilibrium(built)
    # every branch from the standard starts, each state linearised (dvpp.equilibrium.search)
    branches_s = _median_time(lambda: find_equilibria(built), args.repeat)
    walls = [simulate(built, equilibrium=eq).wall_time for _ in range(args.repeat)]
    sim_wall = statistics.median(walls)
    results = {
        "sim_300s_wall_s": sim_wall,
        "sim_300s_wall_runs_s": walls,
        "realtime_factor": scenario.simulation.duration / sim_wall,
        "dt_s": scenario.simulation.dt,
        "n_strips": int(built.model.strip.shape[0]),
        "equilibrium_wall_s": eq_s,
        "equilibrium_all_branches_wall_s": branches_s,
        "equilibrium_n_branches": len(find_equilibria(built)[0]),
        "build_model_s": build_s,
        **kernel_figures(built, eq, args.repeat),
        **appendage_model_figures(boat, scenario, args.repeat),
        **wave_figures(boat, eq, args.repeat),
        "compile_cold_s": cold_compile_seconds(),
        "machine": {"python": platform.python_version(), "processor": platform.machine(),
                    "cpus": os.cpu_count()},
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2))
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
