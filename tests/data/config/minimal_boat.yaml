# Minimal valid boat: one 10 m box-like hull, one sail.
name: box10
mass:
  lightship: "2 t"
  cg: ["5 m", "0 m", "0.5 m"]
  gyradius: ["1.5 m", "3 m", "3 m"]
hulls:
  - name: hull
    position: ["0 m", "0 m", "0 m"]
    offsets: data/box_offsets.csv
    lwl: "10 m"
    residuary:
      froude: [0.0, 0.5, 1.0]
      rr_over_weight: [0.0, 0.004, 0.003]
sails:
  - name: main
    kind: main
    area: "40 m^2"
    ce: ["5 m", "0 m", "6 m"]
    coefficients: data/main_coefficients.csv
    effective_height: "11 m"
sail_sets:
  upwind: [main]
