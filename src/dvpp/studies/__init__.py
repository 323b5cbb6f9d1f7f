"""Stability studies (thesis Part III): study files, case evaluation, dask runner, store, figures.

``dvpp.studies.spec`` reads a study file and expands its sweep into cases (its key paths are
read by ``keypaths``); ``case`` evaluates one case (overrides -> validated config -> build ->
trim -> Dirac responses, eigenvalues, optional static indices: ``indices``); ``responses`` measures the
Dirac responses from one trim; ``store`` is the resumable SQLite store (DIR/study.sqlite);
``runner`` runs the cases on dask.distributed; ``dataset`` turns the store into an xarray
Dataset and CSV. The figures are drawn by dvpp.viz.study_plots from that Dataset. The command
line entry is ``dvpp study`` (dvpp.cli) and the library entry ``dvpp.run.run_study``.
"""
