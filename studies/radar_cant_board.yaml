# Thesis Part III §2.4, Fig. 35-37: heave, positive heel and negative heel Diracs (and the
# static indices of eq. 80-82 with their leeway indices) for the cants Gamma0 - 5 deg, Gamma0,
# Gamma0 + 10 deg at full board (Fig. 35-36), and the board at 100 % and 50 % extension at
# Gamma0 (Fig. 37). Gamma0, the thesis's "reference value", is 27.5 deg in here, 2.5 deg more
# than ultime32's design cant: Gamma0 - 5 deg must have a flying trim at 2.8 m ride height,
# and on this boat none exists below about 22.5 deg in (see heave_cant.yaml). Case by case
# (zip): the first three are the cants at 100 %, the fourth Gamma0 at 50 %.
name: radar_cant_board
description: heave and heel Dirac responses for three cants and two board extensions, Part III Fig. 35-37
boat: ../boats/ultime32.yaml
# base scenario: 20 kn TWA 120 port tack, yaw locked, trimmed fully flying with the sail flat
# adjusted for a 2.8 m central-hull ride height (Part III §2.1: every case starts from a
# comparable state); its own Dirac is replaced by the perturbations below.
scenario: ../scenarios/heave_dirac.yaml
duration: "300 s"
perturbations: [heave, heel_pos, heel_neg]
outputs: {static_indices: true, eigenvalues: true}
sweep:
  mode: zip
  parameters:
    - name: cant
      path: ["appendages[foil_port].cant", "appendages[foil_starboard].cant"]
      values: ["22.5 deg in", "27.5 deg in", "37.5 deg in", "27.5 deg in"]
    - name: board_extension
      path: "appendages[board].extension"
      values: [1.0, 1.0, 1.0, 0.5]
