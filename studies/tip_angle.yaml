# Thesis Part III §2.3, Fig. 34: the heave-vs-cant study for three tip-shaft angles,
# beta0 - 10 deg, beta0 and beta0 + 10 deg with ultime32's beta0 = 115 deg, over the cants of
# heave_cant.yaml.
name: tip_angle
description: heave Dirac response vs cant for tip angles beta0 - 10, beta0, beta0 + 10 deg, Part III Fig. 34
boat: ../boats/ultime32.yaml
# base scenario: 20 kn TWA 120 port tack, yaw locked, trimmed fully flying with the sail flat
# adjusted for a 2.8 m central-hull ride height (Part III §2.1: every case starts from a
# comparable state); its own Dirac is replaced by the perturbations below.
scenario: ../scenarios/heave_dirac.yaml
duration: "300 s"
perturbations: [heave]
outputs: {static_indices: true, eigenvalues: true}
sweep:
  mode: product
  parameters:
    - name: tip_angle
      path: ["appendages[foil_port].tip.angle", "appendages[foil_starboard].tip.angle"]
      values: ["105 deg", "115 deg", "125 deg"]
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["22.5 deg in", "27.5 deg in", "32.5 deg in", "37.5 deg in", "42.5 deg in"]
