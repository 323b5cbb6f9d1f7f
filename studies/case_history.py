"""Re-run one case of a study and show its time history and the element loads at its trim.

Usage (from the repository root)::

    python studies/case_history.py studies/radar_cant_board.yaml 0003 heave [--out studies-output]

The case is rebuilt, trimmed and perturbed exactly as `dvpp study` does it
(dvpp.studies.case: the same validation, base-trim start, equilibrium and Dirac model), so
its numbers are those of the study row. Writes OUT/<study>/history_<case>_<perturbation>.png
(heave, heel, trim, leeway and boat speed minus their trim values against time after the
Dirac) and prints:

* the trim and the run's status;
* each element's force at the trim in the body frame Rb (x forward, y to port, z up;
  docs/conventions.md), with its wetted area for appendages;
* the late-time behaviour: the range of each state over the last 60 s of the run (a bounded
  oscillation has a steady range; a diverging run grows).

docs/stability-report.md uses it for the evidence on single cases.
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
DEG = 180.0 / math.pi
STATES = [("z0", "heave [m]", 1.0), ("heel", "heel [deg]", DEG), ("trim", "trim [deg]", DEG),
          ("leeway", "leeway [deg]", DEG), ("boat_speed", "speed [kn]", 3600.0 / 1852.0)]


def run_case(study_path, case_id, perturbation, duration=None):
    """(study, built, eq, simulation result) of one case and one perturbation."""
    from dvpp.simulation.simulate import simulate
    from dvpp.studies.case import base_trim_start, build_model, solve_case_equilibrium
    from dvpp.studies.responses import DEFAULT_AT, perturbed_model
    from dvpp.studies.spec import load_study, validate_case

    study = load_study(Path(study_path))
    case = next(c for c in study.cases if c.case_id == case_id)
    built = build_model(*validate_case(study, case))
    start = base_trim_start(study)
    eq = solve_case_equilibrium(built, extra_starts=[start] if start else ())
    duration = duration or study.spec.duration or built.scenario.simulation.duration
    run = perturbed_model(built, perturbation, at=DEFAULT_AT, duration=duration)
    return study, built, eq, simulate(run, equilibrium=eq), DEFAULT_AT


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", type=Path)
    ap.add_argument("case_id")
    ap.add_argument("perturbation", choices=["heave", "pitch", "heel_pos", "heel_neg"])
    ap.add_argument("--out", type=Path, default=HERE.parent / "studies-output")
    args = ap.parse_args(argv)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    study, built, eq, res, at = run_case(args.study, args.case_id, args.perturbation)
    ds = res.dataset
    t = ds["time"].values
    q = {k: float(v) for k, v in eq.quantities.items()}
    print(f"case {args.case_id} {dict(study.cases[int(args.case_id)].inputs)}: trim "
          + ", ".join(f"{k}={v:.4g}" for k, v in q.items()))
    print(f"run status: {res.status}, convergence time: {res.convergence_time}")
    f0 = ds["element_force"].values[0]
    names = list(built.element_names)
    print("| element | F_x [kN] | F_y [kN] | F_z [kN] |\n|---|---|---|---|")
    for e, name in enumerate(names):
        print(f"| {name} | {f0[e, 0] / 1e3:.1f} | {f0[e, 1] / 1e3:.1f} | {f0[e, 2] / 1e3:.1f} |")
    if "appendage_wetted_area" in ds:
        wet = ds["appendage_wetted_area"].values[0]
        print("appendage wetted area at the trim [m2]: "
              + ", ".join(f"{n}={w:.2f}" for n, w in zip(ds["appendage"].values, wet)))
    late = t >= t[-1] - 60.0
    fig, axes = plt.subplots(len(STATES), 1, figsize=(7.0, 8.5), sharex=True)
    for ax, (var, label, scale) in zip(axes, STATES):
        x = ds[var].values
        x0 = float(x[0])
        ax.plot(t - at, (x - x0) * scale, lw=0.8)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
        span = (np.nanmax(x[late]) - np.nanmin(x[late])) * scale
        print(f"{var}: range over the last 60 s {span:.4g} ({label}), "
              f"final offset {(x[-1] - x0) * scale:.4g}")
    axes[-1].set_xlabel(f"time after the {args.perturbation} Dirac [s]")
    fig.suptitle(f"{study.spec.name} case {args.case_id}: states minus their trim values", fontsize=9)
    fig.tight_layout()
    out = args.out / study.spec.name
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"history_{args.case_id}_{args.perturbation}.png"
    fig.savefig(path, dpi=100)
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
