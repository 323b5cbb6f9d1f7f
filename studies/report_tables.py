"""Print the markdown tables that docs/stability-report.md quotes, from studies-output/.

Usage (from the repository root, after `make studies`)::

    python studies/report_tables.py [--out studies-output] [--only NAME ...]

For each study of studies/run_all.py it reads OUT/<name>/study.csv (one row per case, the
flat outputs of dvpp.studies: docs/cli.md "Output files") and prints:

* the case table: the swept levels, the trim (speed, leeway, heel, sail flat), the static
  indices the study's perturbations are compared with (Vstab and dM_y/d eta5 for pitch,
  Istab for heave, the heel indices and the leeway indices for the radar study), the
  least-damped eigenvalue at the trim and its decay time -1/sigma;
* per perturbation: the convergence time overall and per state (``inf`` where the state has
  not settled within the run: the thesis's infinity), the leeway variation amplitude, the
  peak heave and heel, the touch-down and emergence events;
* the failed cases with their messages.

Angles are printed in degrees, speeds in knots; everything else SI. Nothing is computed here
beyond unit conversion: the numbers are those of the study outputs.
"""

import argparse
import json
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run_all import STUDIES  # noqa: E402

DEG = 180.0 / math.pi
KN = 3600.0 / 1852.0
STATES = ("heave", "pitch", "heel", "leeway", "boat_speed")
INDEX_COLUMNS = {
    "pitch": [("vstab", "Vstab", 1.0, "{:.2f}"), ("dmy_deta5", "dMy/dη5 [MN m/rad]", 1e-6, "{:.1f}")],
    "heave": [("istab_heave", "Istab [kN/m]", 1e-3, "{:.0f}"),
              ("istab_heave_fixed_leeway", "Istab fixed leeway [kN/m]", 1e-3, "{:.0f}"),
              ("leeway_index_heave", "leeway idx heave [deg/m]", DEG, "{:.2f}")],
    "heel_pos": [("istab_heel_pos", "Istab heel+ [MN/rad]", 1e-6, "{:.2f}"),
                 ("leeway_index_heel_pos", "leeway idx heel+ [deg/deg]", 1.0, "{:.3f}")],
    "heel_neg": [("istab_heel_neg", "Istab heel- [MN/rad]", 1e-6, "{:.2f}"),
                 ("leeway_index_heel_neg", "leeway idx heel- [deg/deg]", 1.0, "{:.3f}")],
}


def fmt(v, spec="{:.2f}", scale=1.0, none="—"):
    """A cell: None/NaN as ``none``, else the scaled value."""
    if v is None or v == "":
        return none
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(x):
        return none
    return spec.format(x * scale)


def table(header, rows):
    """Markdown table text."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def _params(df):
    """The swept parameter columns (those with an ``_si`` twin)."""
    return [c[:-3] for c in df.columns if c.endswith("_si") and c[:-3] in df.columns]


def _perturbations(df):
    return [p for p in ("pitch", "heave", "heel_pos", "heel_neg")
            if f"{p}_convergence_time_s" in df.columns]


def _conv(row, pert, key):
    """Convergence time cell: 'inf' when the run ended outside the band (null + flag)."""
    v = row.get(key)
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "inf"  # only done cases come here: a null time is "not settled in the run"
    return f"{float(v):.1f}"


def case_table(df):
    params = _params(df)
    perts = _perturbations(df)
    header = ["case"] + params + ["V [kn]", "leeway [deg]", "heel [deg]", "flat"]
    cols = []
    for p in perts:
        for c in INDEX_COLUMNS[p]:
            if c[0] in df.columns and c not in cols:
                cols.append(c)
    header += [c[1] for c in cols] + ["least-damped λ [1/s]", "decay [s]", "mode"]
    rows = []
    for _, r in df.iterrows():
        cells = [str(r["case_id"])] + [str(r[p]) for p in params]
        if r["status"] != "done":
            rows.append(cells + ["failed"] + [""] * (len(header) - len(cells) - 1))
            continue
        cells += [fmt(r.get("trim_boat_speed"), "{:.1f}", KN),
                  fmt(r.get("trim_leeway"), "{:.2f}", DEG), fmt(r.get("trim_heel"), "{:.2f}", DEG),
                  fmt(r.get("trim_flat"), "{:.3f}")]
        cells += [fmt(r.get(k), spec, scale) for k, _, scale, spec in cols]
        lam = fmt(r.get("least_damped_real_1_s"), "{:+.3f}")
        im = r.get("least_damped_imag_1_s")
        if lam != "—" and im is not None and not math.isnan(float(im)) and abs(float(im)) > 0:
            lam += f" ± {abs(float(im)):.2f}i"
        cells += [lam, fmt(r.get("least_damped_decay_time_s"), "{:.1f}", none="∞ (growing)"),
                  str(r.get("least_damped_name") or "")]
        rows.append(cells)
    return table(header, rows)


def response_table(df, pert):
    params = _params(df)
    header = (["case"] + params + ["t_conv [s]"] + [f"{s} [s]" for s in STATES]
              + ["leeway ampl. [deg]", "peak heave [m]", "peak heel [deg]", "run status",
                 "touch-down", "emergence"])
    rows = []
    for _, r in df.iterrows():
        cells = [str(r["case_id"])] + [str(r[p]) for p in params]
        if r["status"] != "done":
            rows.append(cells + ["failed"] + [""] * (len(header) - len(cells) - 1))
            continue
        r = r.to_dict()
        cells.append(_conv(r, pert, f"{pert}_convergence_time_s"))
        cells += [_conv(r, pert, f"{pert}_convergence_{s}_s") for s in STATES]
        cells += [fmt(r.get(f"{pert}_leeway_amplitude_rad"), "{:.2f}", DEG),
                  fmt(r.get(f"{pert}_peak_heave_m"), "{:.3f}"),
                  fmt(r.get(f"{pert}_peak_heel_rad"), "{:.2f}", DEG),
                  str(r.get(f"{pert}_status") or "")]
        for ev in ("touchdown", "emergence"):
            n = r.get(f"{pert}_{ev}_count")
            if n is None or (isinstance(n, float) and math.isnan(n)) or int(n) == 0:
                cells.append("none")
            else:
                cells.append(f"{int(n)}: {r.get(f'{pert}_{ev}_elements')} "
                             f"(first {fmt(r.get(f'{pert}_{ev}_first_s'), '{:.1f}')} s)")
        rows.append(cells)
    return table(header, rows)


def failures(df):
    bad = df[df["status"] != "done"]
    if bad.empty:
        return "No failed case."
    lines = []
    for _, r in bad.iterrows():
        levels = ", ".join(f"{p}={r[p]}" for p in _params(df))
        err = " ".join(str(r.get("error") or "").split())
        lines.append(f"- case {r['case_id']} ({levels}): {err}")
    return "\n".join(lines)


def report(name, out_dir):
    import pandas as pd

    d = out_dir / name
    csv = d / "study.csv"
    if not csv.exists():
        return f"## {name}\n\nNo output: {csv} is missing (run `make studies`).\n"
    df = pd.read_csv(csv, dtype={"case_id": str})
    summary = {}
    if (d / "study_summary.json").exists():
        summary = json.loads((d / "study_summary.json").read_text())
    n_done = int((df["status"] == "done").sum())
    parts = [f"## {name}", "",
             f"{n_done} of {len(df)} cases done; outputs in {d}."
             + (f" Study summary: {json.dumps({k: v for k, v in summary.items() if not isinstance(v, (dict, list))})}"
                if summary else ""), "",
             "### Trims, static indices and the least-damped mode", "", case_table(df), ""]
    for p in _perturbations(df):
        parts += [f"### {p} Dirac", "", response_table(df, p), ""]
    parts += ["### Failures", "", failures(df), ""]
    return "\n".join(parts)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=HERE.parent / "studies-output")
    ap.add_argument("--only", nargs="*", choices=STUDIES)
    args = ap.parse_args(argv)
    for name in args.only or STUDIES:
        print(report(name, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
