"""The visual interface's entry points (issue 22): ``dvpp view`` (dvpp.visual.view) and
``dvpp play`` (dvpp.visual.play). Above dvpp.run in the layers: they load the files
(dvpp.config), run (dvpp.run) and draw (dvpp.viz)."""
