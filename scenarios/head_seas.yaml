# Regular head seas, the thesis's §II.4.5 case: a boat at about 30 kn into waves of period 10 s and
# amplitude 1 m (encounter period 5.03 s, delta = 0.08; `dvpp seakeeping --speed 30kn --period 10s
# --heading 180deg --amplitude 1m`). The boat is trimmed in calm water (fully flying, 3.0 m ride
# height: the demo trim of scenarios/heave_dirac.yaml), then sails into the waves, whose
# amplitude is ramped in over 20 s. The speed is 41.1 kn, not 30 kn: 20 kn of true wind at TWA
# 140 trims the demo boat flying at 41.1 kn, so at this speed T_e = 4.25 s and delta = 0.070
# (`dvpp seakeeping --speed 41.1kn ...`). The waves come from dead ahead of the initial heading
# (direction 180 deg: mu, 0 following, 180 head seas). With fixed controls the boat does not
# hold its flight in these waves (docs/models.md §11.6).
name: head_seas
description: regular head seas T 10 s, amplitude 1 m, from a trimmed flying equilibrium at 20 kn TWA 140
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
