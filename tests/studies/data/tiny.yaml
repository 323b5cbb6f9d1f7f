# End-to-end test study (tests/studies): four cants of ultime32's L-foils, one 20 cm heave
# Dirac, 20 s runs. On this boat at 20 kn TWA 120 (scenarios/heave_dirac.yaml trim):
# 25 deg in trims stable and converges; 22.5 deg in trims on an unstable flying state (a
# positive real eigenvalue) whose response diverges; 20 deg in has no flying trim (a failed
# case); 27.5 deg in trims stable.
name: tiny
description: end-to-end test study (4 cases)
boat: ../../../boats/ultime32.yaml
scenario: ../../../scenarios/heave_dirac.yaml
perturbations: [heave]
duration: "20 s"
outputs: {static_indices: false, eigenvalues: true}
sweep:
  mode: zip
  parameters:
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["25 deg in", "22.5 deg in", "20 deg in", "27.5 deg in"]
