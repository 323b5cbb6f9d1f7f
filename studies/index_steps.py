"""Step sensitivity of the static heave and heel indices over the cases of a study.

Usage (from the repository root)::

    python studies/index_steps.py studies/heave_cant.yaml [--heave-steps 0.01 0.02 0.05 0.1 0.2]
                                                         [--heel-steps 0.5 1 2]

Every case is trimmed as `dvpp study` does it (dvpp.studies.case), and then
dvpp.studies.indices.static_indices is evaluated at each step. docs/stability.md, "Why finite
steps", explains why the steps matter on a boat whose tip flies near the surface. The study's
own numbers use the defaults (5 cm, 1 deg). The printout is a markdown table per index, with
one row per case and one column per step: Istab [kN/m] at iso-F_y and the heel indices
[MN/rad]. docs/stability-report.md quotes it, to show whether a trend across the cases depends
on the step.
"""

import argparse
import math
import sys
from pathlib import Path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", type=Path)
    ap.add_argument("--heave-steps", type=float, nargs="+", default=[0.01, 0.02, 0.05, 0.10, 0.20],
                    help="heave steps [m]")
    ap.add_argument("--heel-steps", type=float, nargs="+", default=[0.5, 1.0, 2.0],
                    help="heel steps [deg]")
    args = ap.parse_args(argv)

    from dvpp.studies.case import base_trim_start, build_model, solve_case_equilibrium
    from dvpp.studies.indices import static_indices
    from dvpp.studies.spec import load_study, validate_case

    study = load_study(args.study)
    start = base_trim_start(study)
    rows = []
    for case in study.cases:
        label = ", ".join(f"{k}={v}" for k, v in case.inputs.items())
        try:
            built = build_model(*validate_case(study, case))
            eq = solve_case_equilibrium(built, extra_starts=[start] if start else ())
        except Exception as exc:  # noqa: BLE001 - a case without a trim is reported
            rows.append((case.case_id, label, None, str(exc).split(":")[0]))
            continue
        heave = [static_indices(built, eq, heave_step=h)["istab_heave"] for h in args.heave_steps]
        heel = [static_indices(built, eq, heel_step=math.radians(d)) for d in args.heel_steps]
        rows.append((case.case_id, label, (heave, heel), None))

    def cell(v, scale):
        return "—" if v is None else f"{v * scale:.0f}" if scale == 1e-3 else f"{v * scale:.2f}"

    head = "| case | levels | " + " | ".join(f"{h * 100:g} cm" for h in args.heave_steps) + " |"
    print("Istab heave at iso-F_y [kN/m] against the heave step\n\n" + head)
    print("|---|---|" + "---|" * len(args.heave_steps))
    for cid, label, res, err in rows:
        cells = [cell(v, 1e-3) for v in res[0]] if res else [f"failed: {err}"] + [""] * (
            len(args.heave_steps) - 1)
        print(f"| {cid} | {label} | " + " | ".join(cells) + " |")
    for key in ("istab_heel_pos", "istab_heel_neg"):
        head = "| case | levels | " + " | ".join(f"{d:g} deg" for d in args.heel_steps) + " |"
        print(f"\n{key} [MN/rad] against the heel step\n\n" + head)
        print("|---|---|" + "---|" * len(args.heel_steps))
        for cid, label, res, err in rows:
            cells = [cell(r[key], 1e-6) for r in res[1]] if res else [f"failed: {err}"] + [""] * (
                len(args.heel_steps) - 1)
            print(f"| {cid} | {label} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
