# Two-surface toy foiler for the closed-form checks of the static stability indices
# (tests/validation/test_indices_toy_foiler.py; SOURCE.md). Not a real boat: every choice makes
# the strip model (docs/models.md §4) reducible to hand formulas.
# - Two T-foils on the centre line, strip model, sections without profile drag (cd0 = cd2 = 0)
#   or spray drag: the only drag is the elevators' induced drag k_i C_L^2.
# - The CG is at the depth of the two elevators (z = -3 m, x = 5 m), so that their forces along
#   x_b have no pitching arm; front elevator 2 m forward of it, rear one 4 m aft.
# - Same chord (0.25 m), spans 2.0 m and 1.6 m. The rear incidence is 1.5 deg and the front one
#   2.2655887676 deg = x_r S_r a_r i_r / (x_f S_f a_f) (Helmbold slopes a of aspect ratios 8 and
#   6.4), so that the boat trims level (theta = 0) at the speed where the lifts carry the weight.
# - The sail has zero coefficients: the boat is towed by its locked surge.
name: toy_foiler
description: two T-foils under a dry box hull, strip model, for hand-derived stability indices
mass:
  lightship: "1 t"
  cg: ["5 m", "0 m", "-3 m"]
  gyradius: ["1 m", "1.5 m", "1.5 m"]
hulls:
  - name: hull
    position: ["0 m", "0 m", "0 m"]
    offsets: data/box_offsets.csv
    lwl: "10 m"
    residuary:
      froude: [0.0, 1.0]
      rr_over_weight: [0.0, 0.0]
appendages:
  - name: front
    kind: t_rudder
    model: strip
    root: ["7 m", "0 m", "-0.5 m"]
    spray_drag_coefficient: 0.0
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0, cd2: 0.0}
    blade: {span: "2.5 m", chord_root: "0.2 m", chord_tip: "0.2 m", thickness_ratio: 0.1, n_strips: 5}
    elevator: {span: "2.0 m", chord_root: "0.25 m", chord_tip: "0.25 m", thickness_ratio: 0.1, n_strips: 8, incidence: "2.265588767649479 deg"}
  - name: rear
    kind: t_rudder
    model: strip
    root: ["1 m", "0 m", "-0.5 m"]
    spray_drag_coefficient: 0.0
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0, cd2: 0.0}
    blade: {span: "2.5 m", chord_root: "0.2 m", chord_tip: "0.2 m", thickness_ratio: 0.1, n_strips: 5}
    elevator: {span: "1.6 m", chord_root: "0.25 m", chord_tip: "0.25 m", thickness_ratio: 0.1, n_strips: 8, incidence: "1.5 deg"}
sails:
  - name: towline
    kind: main
    area: "1 m^2"
    ce: ["5 m", "0 m", "2 m"]
    coefficients: data/zero_sail.csv
    effective_height: "2 m"
sail_sets:
  upwind: [towline]
