"""Polars: the polar Dataset (dvpp.polar.dataset), its file formats (dvpp.polar.formats), the
driver that computes one (dvpp.polar.driver) and its per-point solve (dvpp.polar.point).

``dvpp.polar.compute(boat, tws_kn, twa_deg, ...)`` returns the polar Dataset;
``dvpp.polar.write(ds, path, format)`` / ``dvpp.polar.read(path, format)``; formats
``opencpn``, ``qtvlm``, ``expedition``, ``csv``, ``json``, ``netcdf`` (docs/polars.md).
``compute`` imports the solver (numba) only when called.
"""

from .dataset import best_vmg, check_polar, polar_dataset
from .formats import FORMATS, read, write

__all__ = ["FORMATS", "best_vmg", "check_polar", "compute", "polar_dataset", "read", "write"]


def compute(boat, tws_kn, twa_deg, **options):
    """The polar of a boat file (dvpp.polar.driver.compute: options sail_sets, rule, workers,
    scheduler, store_dir, resume, progress, full_every)."""
    from .driver import compute as _compute

    return _compute(boat, tws_kn, twa_deg, **options)
