# The thesis's heave stability test (Part III §2.3): the boat is trimmed to an equilibrium (sail
# flat adjusted so that compared runs start from a comparable ride height, Part III §2.1), then
# displaced by a 20 cm Dirac in heave with the heading fixed; the response is simulated for 300 s
# and the convergence time measured.
# The trim is the hybrid mode of Part I §5 (foiling with a small part of the central hull in the
# water, ride height -0.15 m): with fixed sheets and rake the fully flying equilibrium of ultime32
# is unstable in a speed-heave mode (rising sheds appendage drag, the boat accelerates and the
# foil lifts more; see docs/models.md), so it would not return to its start.
name: heave_dirac
description: 20 cm heave Dirac at 20 kn TWA 120, heading fixed, from a trimmed hybrid foiling equilibrium
wind:
  tws: "20 kn"
  twa: "120 deg"
  tack: port
sail_set: upwind
dofs:
  locked: [yaw]
equilibrium:
  adjust: flat_for_ride_height
  target_ride_height: "-0.15 m"
  initial_guess: {boat_speed: "33 kn", heel: "3 deg", trim: "0.6 deg", leeway: "0.8 deg", ride_height: "-0.15 m"}
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
perturbations:
  - {type: dirac, at: "5 s", dof: heave, amount: "0.2 m"}
convergence:
  band: {heave: "0.01 m", heel: "0.2 deg", trim: "0.1 deg", boat_speed: "0.1 kn", leeway: "0.2 deg"}
