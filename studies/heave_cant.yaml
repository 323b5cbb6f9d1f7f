# Thesis Part III §2.3, Fig. 32: convergence time after the 20 cm heave Dirac against the heave
# stability index Istab (eq. 80), for 5 foil cants 5 deg apart (thesis convention, Appendix A:
# positive canted in). Both foils are canted alike (the windward one is raised on this tack);
# the tip-shaft angle stays beta = 115 deg. The thesis centres its cants on its reference; on
# ultime32 (Gamma0 = 25 deg in) no flying trim at 2.8 m ride height exists below about 22.5 deg
# in at 20 kn TWA 120 (measured with dvpp, December 2026: 15, 17.5 and 20 deg in find none),
# so the five cants start there: 22.5 (a flying trim with a growing mode) to 42.5 deg in.
name: heave_cant
description: heave Dirac response vs foil cant (Istab), Part III Fig. 32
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
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["22.5 deg in", "27.5 deg in", "32.5 deg in", "37.5 deg in", "42.5 deg in"]
