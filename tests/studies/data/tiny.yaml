# End-to-end test study (tests/studies): four cases of ultime32, one 20 cm heave Dirac, 20 s
# runs, from the flying trim of scenarios/heave_dirac.yaml (20 kn TWA 120, ride height 2.8 m).
# Observed on this boat (branch study, December 2026; re-check if the flight physics change):
#   0000  cant 25 deg in: stable trim, converges within the run;
#   0001  cant 22.5 deg in: a flying trim at the edge of stability (since the sails' added
#         mass, a barely damped sway-surge pair, about -0.005 +- 0.08i 1/s; before it, a
#         growing one); the 20 cm Dirac does not settle within the run (over 300 s it crashes
#         onto the hulls: docs/stability-report.md), the "not converged" case;
#   0002  the leeward (starboard) L-foil raised (extension 0): no flying trim can exist, a
#         failed case;
#   0003  cant 27.5 deg in: stable trim.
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
      values: ["25 deg in", "22.5 deg in", "25 deg in", "27.5 deg in"]
    - name: leeward_foil_extension
      path: "appendages[foil_starboard].extension"
      values: [1.0, 1.0, 0.0, 1.0]
