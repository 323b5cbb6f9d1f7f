# Thesis Part III §2.2, Fig. 30: the pitch study of pitch_elevator_area.yaml with the centre
# of gravity 2 m aft. The crew (475 kg at x = 10 m) and stores (1125 kg at x = 14 m) stay, so the
# lightship CG moves 2 m x 15 t / 13.4 t = 2.24 m aft, from 13.4 m to 11.16 m: the total CG
# (15 t) then moves 2.0 m aft.
name: pitch_elevator_area_cg_aft
description: pitch Dirac response vs rudder elevator area with the CG 2 m aft, Part III Fig. 30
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
    - name: lightship_cg_x
      path: "mass.cg[0]"
      values: ["11.16 m"]
