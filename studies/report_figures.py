"""Redraw the study figures from each study.nc, split the radar study as the thesis does, and
optionally copy the report's key figures into docs/figures/.

Usage (from the repository root, after `make studies`)::

    python studies/report_figures.py [--out studies-output] [--docs docs/figures]

* Every study's PNGs are redrawn in OUT/<name>/ from its study.nc by
  dvpp.viz.study_plots.write_study_figures (the same function `dvpp study` calls), so a fix
  of the figures needs no re-run of the cases.
* radar_cant_board is a zip of four cases: the cants Gamma0 - 5, Gamma0, Gamma0 + 10 deg at
  full board (cases 0-2, thesis Fig. 35-36) and Gamma0 at 50 % board (case 3, Fig. 37). The
  radars are adimensionalised over the cases drawn, so the thesis's two comparisons are drawn
  separately: OUT/radar_cant_board/cants/radar_{static,dynamic}.png (cases 0-2) and
  OUT/radar_cant_board/board/radar_{static,dynamic}.png (cases 1 and 3).
* Fig. 30 as the thesis draws it: the pitch convergence time against Vstab for both CG
  positions on one axes (pitch_elevator_area and pitch_elevator_area_cg_aft), written to
  OUT/pitch_cg_overlay.png.
* ``--docs DIR`` copies the figures that docs/stability-report.md shows into DIR as
  ``study_<name>_<figure>.png`` (each well under 150 KB at the figures' 110 dpi).
"""

import argparse
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from run_all import STUDIES  # noqa: E402

#: radar study subsets: sub-directory -> case positions along the `case` dimension
RADAR_SUBSETS = {"cants": [0, 1, 2], "board": [1, 3]}

#: figures of the report: (study, path under its output directory)
REPORT_FIGURES = [
    ("pitch_elevator_area", "convergence_pitch_vs_vstab.png"),
    ("pitch_elevator_area", "convergence_pitch_vs_dmy_deta5.png"),
    ("rudder_split", "convergence_pitch_vs_vstab.png"),
    ("heave_cant", "convergence_heave_vs_istab_heave.png"),
    ("shaft_length", "convergence_heave_vs_istab_heave.png"),
    ("tip_angle", "convergence_heave_vs_istab_heave.png"),
    ("", "pitch_cg_overlay.png"),
    ("radar_cant_board", "cants/radar_static.png"),
    ("radar_cant_board", "cants/radar_dynamic.png"),
    ("radar_cant_board", "board/radar_static.png"),
    ("radar_cant_board", "board/radar_dynamic.png"),
]


def redraw(study_dir):
    """Redraw one study's figures from its study.nc; the PNG paths."""
    import xarray as xr

    from dvpp.viz.study_plots import write_study_figures

    nc = study_dir / "study.nc"
    if not nc.exists():
        return []
    with xr.open_dataset(nc) as ds:
        ds = ds.load()
    paths = write_study_figures(ds, study_dir)
    if study_dir.name == "radar_cant_board" and "case" in ds.dims:
        for sub, cases in RADAR_SUBSETS.items():
            cases = [c for c in cases if c < ds.sizes["case"]]
            (study_dir / sub).mkdir(exist_ok=True)
            paths += write_study_figures(ds.isel(case=cases), study_dir / sub)
    return paths


def pitch_cg_overlay(out_dir):
    """Fig. 30: t_conv after the pitch Dirac against Vstab, CG at the design position and 2 m
    aft, on one axes; not-converged cases as open triangles on the top edge. The path or None."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    import xarray as xr

    series = [("pitch_elevator_area", "CG at design position"),
              ("pitch_elevator_area_cg_aft", "CG 2 m aft")]
    data = []
    for name, label in series:
        nc = out_dir / name / "study.nc"
        if not nc.exists():
            return None
        with xr.open_dataset(nc) as ds:
            v = np.asarray(ds["vstab"].values, float).ravel()
            t = np.asarray(ds["pitch_convergence_time_s"].values, float).ravel()
            c = np.asarray(ds["pitch_converged"].values, float).ravel()
        data.append((label, v, t, c))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    top = 1.15 * max(np.nanmax(t) for _, _, t, _ in data)
    for k, (label, v, t, c) in enumerate(data):
        ok = np.isfinite(v) & np.isfinite(t)
        order = np.argsort(v[ok])
        ax.plot(v[ok][order], t[ok][order], "o-", color=f"C{k}", label=f"{label}: converged")
        div = np.isfinite(v) & (c == 0)
        if div.any():
            ax.plot(v[div], np.full(div.sum(), top), "^", color=f"C{k}", mfc="none", ms=8,
                    label=f"{label}: not converged (infinity)")
    ax.set_xlabel("vstab [-]")
    ax.set_ylabel("convergence time after the pitch Dirac [s]")
    ax.set_ylim(0, top * 1.05)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Part III Fig. 30: pitch study for two CG positions (ultime32)", fontsize=9)
    fig.tight_layout()
    path = out_dir / "pitch_cg_overlay.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=HERE.parent / "studies-output")
    ap.add_argument("--docs", type=Path, default=None, help="copy the report's figures here")
    args = ap.parse_args(argv)
    for name in STUDIES:
        for p in redraw(args.out / name):
            print(p)
    print(pitch_cg_overlay(args.out))
    if args.docs:
        args.docs.mkdir(parents=True, exist_ok=True)
        for name, fig in REPORT_FIGURES:
            src = args.out / name / fig
            if src.exists():
                dst = args.docs / f"study_{name + '_' if name else ''}{fig.replace('/', '_')}"
                shutil.copyfile(src, dst)
                print(f"{dst} ({dst.stat().st_size // 1024} KB)")
            else:
                print(f"missing: {src}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
