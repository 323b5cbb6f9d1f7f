name: heave_dirac
description: "every section"
wind:
  tws: "15 kn"
  twa: "90 deg"
  tack: starboard
  gradient: {law: power, exponent: 0.11, reference_height: "10 m"}
  table:
    time: ["0 s", "30 s", "32 s", "40 s"]
    tws_factor: [1.0, 1.0, 1.3, 1.0]
    direction_change: ["0 deg", "0 deg", "5 deg", "0 deg"]
  changes:
    - {at: "100 s", kind: step, tws: "18 kn"}
    - {at: "150 s", kind: ramp, duration: "10 s", direction_change: "10 deg"}
heading: "10 deg"
sail_set: upwind
settings:
  sails: {main: {flat: 0.8, reef: 1.0}}
  appendages: {foil_port: {rake: "1 deg", extension: 1.0}, rudder: {rudder_angle: "0.5 deg"}}
dofs:
  locked: [yaw, sway]
equilibrium:
  adjust: flat_for_boat_speed
  target_boat_speed: "12 kn"
  initial_guess: {boat_speed: "10 kn", heel: "5 deg"}
simulation:
  duration: "200 s"
  dt: "0.01 s"
  record_every: "0.05 s"
perturbations:
  - {type: dirac, at: "10 s", dof: heave, amount: "0.2 m"}
  - {type: dirac, at: "12 s", dof: pitch, amount: "1 deg"}
  - {type: impulse, at: "20 s", duration: "0.5 s", force: ["0 N", "0 N", "1e4 N"]}
  - {type: control, at: "30 s", target: "rudder.rudder_angle", kind: step, value: "1 deg"}
  - {type: control, at: "40 s", target: "main.flat", kind: ramp, duration: "5 s", value: 0.7}
events:
  capsize_heel: "65 deg"
convergence:
  band: {heave: "0.02 m", boat_speed: "0.2 kn"}
