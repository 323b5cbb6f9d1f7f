# An irregular short-crested sea: JONSWAP Hs 2 m, Tp 8 s, gamma 3.3, cos-2s spreading s = 10,
# 100 components (equal-energy bins, seeded random frequencies, directions and phases: the same
# seed gives the same sea), coming from 30 deg off the port bow (direction mu = -150 deg: the
# waves travel towards 150 deg starboard of the initial heading; docs/conventions.md).
# The boat is trimmed in calm water (fully flying, 3.0 m ride height: the demo trim of
# scenarios/heave_dirac.yaml), then sails into the sea,
# ramped in over 20 s.
name: jonswap
description: JONSWAP Hs 2 m Tp 8 s, 30 deg off the port bow, from a trimmed flying equilibrium at 20 kn TWA 140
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
waves:
  kind: jonswap
  height: "2 m"
  tp: "8 s"
  gamma: 3.3
  direction: "-150 deg"
  spreading: 10
  components: 100
  seed: 1
  ramp: "20 s"
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
