# Supplement to pitch_elevator_area.yaml (thesis Part III §2.2, Fig. 29), added for
# docs/stability-report.md: on ultime32 the elevator scales 0.6-2.0 of that study give
# Vstab = 2.0-7.2 (measured with dvpp, December 2026), all above the thesis's range
# (Vstab about 0.6-1.4, "good convergence already for Vstab = 0.9"). The leeward foil tip,
# the only front surface, is just 2.1 m ahead of the effective CG against 13.9 m for the
# elevators (docs/stability.md). Vstab is about linear in the elevator scale (1.96 at 0.6),
# so scales 0.2-0.5 reach Vstab = 0.65-1.65 and test the finding on this boat. Same base
# trim, perturbation and duration as pitch_elevator_area.yaml. Result in December 2026 (before
# the faster, more robust study trim): no flying trim at 2.8 m ride height for any of these
# scales (EquilibriumNotFound, best scaled residuals 9e-3 to 4e-2), so every case is failed;
# re-run with `make studies` when the trim changes.
name: pitch_elevator_area_low
description: pitch Dirac response vs small rudder elevator areas (Vstab about 0.6-1.7), Part III Fig. 29 supplement
boat: ../boats/ultime32.yaml
scenario: ../scenarios/heave_dirac.yaml
duration: "300 s"
perturbations: [pitch]
outputs: {static_indices: true, eigenvalues: true}
sweep:
  mode: product
  parameters:
    - name: elevator_area_scale
      path:
        - "appendages[rudder_central].elevator.span"
        - "appendages[rudder_port].elevator.span"
        - "appendages[rudder_starboard].elevator.span"
      scale: [0.2, 0.25, 0.3, 0.35, 0.4, 0.5]
