# End-to-end test study (tests/studies): four cases of ultime32, one 20 cm heave Dirac, 20 s
# runs, from the flying trim of scenarios/heave_dirac.yaml (20 kn TWA 140, ride height 3.0 m).
# Observed on this boat (issue 19's redesign, December 2026; re-check if the flight physics
# change):
#   0000  cant 25 deg in: stable trim (-0.21 1/s), converges within the run;
#   0001  cant 32.5 deg in: a flying trim just unstable (a real eigenvalue +0.023 1/s, time
#         constant 43 s); the 20 cm Dirac does not settle within the run, the "not converged"
#         case (on the previous design this was cant 22.5 deg, at the edge of stability);
#   0002  the leeward (starboard) L-foil raised (extension 0): no flying trim can exist, a
#         failed case;
#   0003  cant 27.5 deg in: stable trim (-0.14 1/s).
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
      values: ["25 deg in", "32.5 deg in", "25 deg in", "27.5 deg in"]
    - name: leeward_foil_extension
      path: "appendages[foil_starboard].extension"
      values: [1.0, 1.0, 0.0, 1.0]
