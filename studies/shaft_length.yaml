# Thesis Part III §2.3, Fig. 33: the heave-vs-cant study of heave_cant.yaml for two shaft
# lengths, ultime32's 4.0 m and a 0.5 m shorter shaft (same chords, strips and tip), over the
# cants of heave_cant.yaml.
name: shaft_length
description: heave Dirac response vs cant for two shaft lengths, Part III Fig. 33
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
    - name: shaft_span
      path: ["appendages[foil_port].shaft.span", "appendages[foil_starboard].shaft.span"]
      values: ["4.0 m", "3.5 m"]
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["22.5 deg in", "27.5 deg in", "32.5 deg in", "37.5 deg in", "42.5 deg in"]
