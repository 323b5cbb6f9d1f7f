# Thesis Part III §2.2, Fig. 31: at equal total rear elevator area (so at equal Vstab), the
# share of the central and the leeward float rudders varied. Elevator areas of ultime32:
# central 2.0 m x (0.42 + 0.28) / 2 m = 0.700 m2, each float rudder 1.6 m x (0.38 + 0.25) / 2 m
# = 0.504 m2; on port tack the leeward (starboard) float rudder and the central one are down,
# 1.204 m2 in all. The central area is scaled by f_c (through its span) and the float rudders'
# (both, the boat stays symmetric) by f_l = (1.204 - 0.700 f_c) / 0.504, so the total stays
# 1.204 m2.
name: rudder_split
description: pitch Dirac response vs central / leeward elevator split at equal total area, Part III Fig. 31
boat: ../boats/ultime32.yaml
# base scenario: 20 kn TWA 120 port tack, yaw locked, trimmed fully flying with the sail flat
# adjusted for a 2.8 m central-hull ride height (Part III §2.1: every case starts from a
# comparable state); its own Dirac is replaced by the perturbations below.
scenario: ../scenarios/heave_dirac.yaml
duration: "300 s"
perturbations: [pitch]
outputs: {static_indices: true, eigenvalues: true}
sweep:
  mode: zip
  parameters:
    - name: central_area_scale
      path: "appendages[rudder_central].elevator.span"
      scale: [0.5, 0.75, 1.0, 1.25, 1.5]
    - name: float_area_scale
      path: ["appendages[rudder_port].elevator.span", "appendages[rudder_starboard].elevator.span"]
      scale: [1.694444, 1.347222, 1.0, 0.652778, 0.305556]
