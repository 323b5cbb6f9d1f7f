# Test study: candidate diverging cases (tip angle and rear elevator area far from the design).
name: tiny_diverge
boat: ../../../boats/ultime32.yaml
scenario: ../../../scenarios/heave_dirac.yaml
perturbations: [heave]
duration: "60 s"
sweep:
  mode: zip
  parameters:
    - name: tip_angle
      path: ["appendages[foil_port].tip.angle", "appendages[foil_starboard].tip.angle"]
      values: ["115 deg", "125 deg", "135 deg", "115 deg", "115 deg"]
    - name: elevator_scale
      path: ["appendages[rudder_central].elevator.span", "appendages[rudder_port].elevator.span", "appendages[rudder_starboard].elevator.span"]
      scale: [1.0, 1.0, 1.0, 0.3, 0.1]
