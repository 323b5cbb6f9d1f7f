# The thesis's heave stability test (Part III §2.3): the boat is trimmed to an equilibrium (sail
# flat adjusted so that compared runs start from a comparable ride height, Part III §2.1), then
# displaced by a 20 cm Dirac in heave with the heading fixed; the response is simulated for 300 s
# and the convergence time measured.
# The trim is fully flying: all three hulls clear, the central hull 3.0 m above the water, where
# ultime32's L-foil tip runs 0.63 of its chord below the surface, the leeward float rudder's
# elevator 0.36 chords deep and the central one's at the surface; that equilibrium (41.1 kn) is
# stable with fixed sheets and rake (every eigenvalue has a negative real part, the least damped
# -0.123 1/s: dvpp modes; docs/models.md "Known behaviour of the example boat"). It is the demo's
# fixed-control trim, not how a crew sails the boat: the crew trims of the redesigned ultime32
# (issue 19; `dvpp equilibrium --adjust crew`, the polars) keep every tip and elevator a chord
# deep and are unstable with fixed controls; scenarios/twa_hold.yaml flies one with a TWA law
# and a ride-height LQR. At the previous demo angle, TWA 120 and 2.8 m, the redesigned boat has
# a slow sway-surge divergence (+0.0065 1/s) with fixed controls (scenarios/heave_dirac_lqr.yaml).
name: heave_dirac
description: 20 cm heave Dirac at 20 kn TWA 140, heading fixed, from a trimmed fully flying equilibrium
wind:
  tws: "20 kn"
  twa: "140 deg"
  tack: port
sail_set: upwind
dofs:
  locked: [yaw]
equilibrium:
  adjust: flat_for_ride_height
  target_ride_height: "3.0 m"
  branch: flying
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
perturbations:
  - {type: dirac, at: "5 s", dof: heave, amount: "0.2 m"}
convergence:
  band: {heave: "0.01 m", heel: "0.2 deg", trim: "0.1 deg", boat_speed: "0.1 kn", leeway: "0.2 deg"}
