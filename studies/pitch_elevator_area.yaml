# Thesis Part III §2.2, Fig. 29: convergence time after a pitch Dirac against the static pitch
# index Vstab (eq. 79), the rear lifting area varied through the T-rudders' elevators.
# The elevator area of all three rudders is scaled by the same factor through the span (the
# chords are kept: area and aspect ratio proportional to the factor); only the leeward float
# rudder and the central one are in the water on this tack, as in the thesis.
name: pitch_elevator_area
description: pitch Dirac response vs rudder elevator area (Vstab), Part III Fig. 29
boat: ../boats/ultime32.yaml
# base scenario: 20 kn TWA 120 port tack, yaw locked, trimmed fully flying with the sail flat
# adjusted for a 2.8 m central-hull ride height (Part III §2.1: every case starts from a
# comparable state); its own Dirac is replaced by the perturbations below.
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
      scale: [0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]
