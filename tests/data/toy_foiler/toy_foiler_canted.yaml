# Variant of toy_foiler.yaml for the closed-form Istab at iso-F_y
# (tests/validation/test_indices_toy_foiler.py, SOURCE.md): the front T-foil is replaced by an
# L-foil canted 20 deg in (thesis Gamma, Appendix A) with a level tip (beta = 110 deg =
# 90 deg + Gamma), constant chords, no rake: the tip carries nothing at zero trim, and the
# canted shaft's lift under leeway carries the weight with the rear elevator. The boat trims in
# heave only (surge, sway, roll, pitch and yaw locked) at a given leeway.
name: toy_foiler_canted
description: a canted L-foil and a T-foil under a dry box hull, strip model, for a hand-derived Istab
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
    kind: l_foil
    side: starboard
    model: strip
    root: ["7 m", "0 m", "-0.5 m"]
    cant: "20 deg in"
    spray_drag_coefficient: 0.0
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0, cd2: 0.0}
    shaft: {span: "3.5 m", chord_root: "0.3 m", chord_tip: "0.3 m", thickness_ratio: 0.1, n_strips: 7}
    tip: {span: "1.5 m", chord_root: "0.25 m", chord_tip: "0.25 m", thickness_ratio: 0.1, n_strips: 6, angle: "110 deg", direction: inboard}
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
