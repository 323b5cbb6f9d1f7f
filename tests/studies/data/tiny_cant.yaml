# Tiny end-to-end study for the tests: 3 cants of ultime32's L-foils, one short heave Dirac.
name: tiny_cant
description: three foil cants, 20 cm heave Dirac, 30 s runs (test study)
boat: ../../../boats/ultime32.yaml
scenario: ../../../scenarios/heave_dirac.yaml
perturbations: [heave]
duration: "30 s"
outputs: {static_indices: false, eigenvalues: true}
sweep:
  mode: product
  parameters:
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["20 deg in", "25 deg in", "30 deg in"]
