"""Polars: the polar Dataset (dvpp.polar.dataset) and its file formats (dvpp.polar.formats).

``dvpp.polar.write(ds, path, format)`` / ``dvpp.polar.read(path, format)``; formats
``opencpn``, ``qtvlm``, ``expedition``, ``csv``, ``json``, ``netcdf`` (docs/polars.md).
"""

from .dataset import best_vmg, check_polar, polar_dataset
from .formats import FORMATS, read, write

__all__ = ["FORMATS", "best_vmg", "check_polar", "polar_dataset", "read", "write"]
