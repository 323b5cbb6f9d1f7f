# Regular head seas, the thesis's §II.4.5 case: a boat at about 30 kn into waves of period 10 s and
# amplitude 1 m (encounter period 5.03 s, delta = 0.08; `dvpp seakeeping --speed 30kn --period 10s
# --heading 180deg --amplitude 1m`). The boat is trimmed in calm water (fully flying, 2.8 m ride
# height), then sails into the waves, whose amplitude is ramped in over 20 s. The speed is
# 42.5 kn, not 30 kn: 20 kn of true wind at TWA 120 trims the demo boat flying at 42.5 kn, and it
# has no steady flying state at 30 kn (equilibrium.adjust flat_for_boat_speed "30 kn" finds none
# on the flying branch), so at this speed T_e = 4.17 s and delta = 0.069 (`dvpp seakeeping --speed
# 42.5kn ...`). The waves come from dead ahead of the initial heading (direction 180 deg: mu,
# 0 following, 180 head seas). With fixed controls the boat comes off its foils within about
# 40 s and sails on its hulls, heaving with the waves.
name: head_seas
description: regular head seas T 10 s, amplitude 1 m, from a trimmed flying equilibrium at 20 kn TWA 120
wind:
  tws: "20 kn"
  twa: "120 deg"
  tack: port
sail_set: upwind
dofs:
  locked: [yaw]
equilibrium:
  adjust: flat_for_ride_height
  target_ride_height: "2.8 m"
  branch: flying
waves:
  kind: regular
  amplitude: "1 m"
  period: "10 s"
  direction: "180 deg"
  ramp: "20 s"
simulation:
  duration: "120 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
