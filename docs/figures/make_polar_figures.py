"""Draw docs/figures/polar_yd41_polar.png and polar_yd41_sails.png: the YD-41 polar of
docs/polars.md, computed by dvpp.polar.compute on boats/yd41.yaml over the python-vpp comparison
grid of bench/peers (TWS 6-20 kn step 2 x TWA 30-180 deg step 5; rule fastest, both sail sets),
figures by dvpp.viz.polar_plots (the PNGs `dvpp polar` writes beside its output).

Run:  .venv/bin/python docs/figures/make_polar_figures.py   (about two minutes on one core)
"""

from pathlib import Path

import numpy as np

from dvpp import polar
from dvpp.viz.polar_plots import write_polar_plots

ROOT = Path(__file__).resolve().parents[2]


def main():
    ds = polar.compute(ROOT / "boats" / "yd41.yaml", np.arange(6.0, 20.1, 2.0),
                       np.arange(30.0, 180.1, 5.0))
    out = Path(__file__).resolve().parent
    paths = write_polar_plots(ds, out / "polar_yd41")
    for p in paths:
        if p.stem.endswith(("_vmg", "_branches")):
            p.unlink()  # docs/polars.md shows the polar and the crossover chart
    print(f"{int(ds['valid'].values.sum())} of {ds['valid'].size} points valid, "
          f"{ds.attrs['wall_s']:.1f} s")


if __name__ == "__main__":
    main()
