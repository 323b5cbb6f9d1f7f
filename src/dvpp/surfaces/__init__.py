"""Response surfaces of element loads (docs/surfaces.md): sampling dvpp's own physical models
into tables (:mod:`dvpp.surfaces.sample`), fitting scattered CFD / tank / AVL data onto a
table (:mod:`dvpp.surfaces.fit`). The table files are dvpp.config.table_file's; the numba
evaluation is dvpp.core.table."""
