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
  study_100_wall_s    a 100-case study (10 cants x 10 elevator areas, each a trim plus one
                      300 s heave Dirac) on a 2-worker LocalCluster, cases only
  study_100_wall_1_worker_s, study_cases_per_s, study_parallel_efficiency
                      the same on 1 worker; cases/s on 2; wall(1) / (2 wall(2))
  study_cluster_startup_s
                      LocalCluster start-up + worker warm-up (reported apart from the cases)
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


def cold_compile_seconds():
    """Wall time of a first simulation in a fresh process with an empty numba cache."""
    code = ("import time; t = time.perf_counter(); from dvpp.run import run_simulation; "
            f"run_simulation(r'{BOAT}', r'{SCENARIO}'); print(time.perf_counter() - t)")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                             text=True, check=True)
    return float(out.stdout.strip().splitlines()[-1])


# --- studies (issue 7): a 100-case study on 1 and 2 workers ----------------------------------

STUDY_100 = """
name: bench_100
description: benchmark, 10 cants x 10 elevator areas, trim + one 300 s heave Dirac each
boat: {boat}
scenario: {scenario}
perturbations: [heave]
duration: "300 s"
outputs: {{static_indices: false, eigenvalues: true}}
sweep:
  mode: product
  parameters:
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      range: {{start: 23, stop: 32, step: 1, unit: "deg in"}}
    - name: elevator_area_scale
      path:
        - "appendages[rudder_central].elevator.span"
        - "appendages[rudder_port].elevator.span"
        - "appendages[rudder_starboard].elevator.span"
      scale: [0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6]
"""


def study_figures():
    """Wall time of the 100-case study on 1 and on 2 workers (cluster start-up apart)."""
    from dvpp.studies.runner import run_study_cases
    from dvpp.studies.spec import load_study, validate_all

    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_100.yaml"
        path.write_text(STUDY_100.format(boat=BOAT, scenario=SCENARIO))
        study = load_study(path)
        validate_all(study)
        assert len(study.cases) == 100
        for workers in (1, 2):
            s = run_study_cases(study, Path(tmp) / f"w{workers}", workers=workers)
            out[workers] = s
    w1, w2 = out[1]["wall_s"], out[2]["wall_s"]
    return {
        "study_100_wall_s": w2,
        "study_100_wall_1_worker_s": w1,
        "study_cases_per_s": 100.0 / w2,
        "study_parallel_efficiency": w1 / (2.0 * w2),
        "study_cluster_startup_s": out[2]["startup_s"] + out[2]["warm_up"].get("workers_s", 0.0),
        "study_cluster_startup_1_worker_s": (out[1]["startup_s"]
                                             + out[1]["warm_up"].get("workers_s", 0.0)),
        "study_failed_cases": out[2]["failed"],
        "study_workers_compiled": any(w["compiled"] for w in out[2]["warm_up"]["workers"]),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "bench" / "results.json"))
    parser.add_argument("--repeat", type=int, default=9)
    parser.add_argument("--only-study", action="store_true",
                        help="run only the 100-case study benchmark (and merge it into --out)")
    args = parser.parse_args()
    if args.only_study:
        old = json.loads(Path(args.out).read_text()) if Path(args.out).exists() else {}
        old.update(study_figures())
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(old, indent=2))
        print(json.dumps(old, indent=2))
        return

    from dvpp.equilibrium import find_equilibria, solve_equilibrium
    from dvpp.run import load_case
    from dvpp.simulation.model import build_model
    from dvpp.simulation.simulate import simulate

    boat, scenario = load_case(BOAT, SCENARIO)
    from dvpp.preprocess import cache as build_cache

    # a full build each time: the geometry cache (dvpp.preprocess.cache) would serve repeats
    build_s = _median_time(lambda: (build_cache.clear(), build_model(boat, scenario)), 3)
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
        "compile_cold_s": cold_compile_seconds(),
        **study_figures(),
        "machine": {"python": platform.python_version(), "processor": platform.machine(),
                    "cpus": os.cpu_count()},
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(results, indent=2))
    print(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
