# The crew's trim flown in the sea of scenarios/jonswap.yaml (JONSWAP Hs 2 m, Tp 8 s, gamma 3.3,
# cos-2s spreading s = 10, 100 components, seed 1, from 30 deg off the port bow, ramped in over
# 20 s): 20 kn TWA 140, port tack, every DOF free, trimmed in calm water like a crew
# (`adjust: crew`) with the ride-height limit raised for the sea: the central hull at least
# 1.5 m clear (`equilibrium.min_ride_height`, replacing the boat file's flat-water 0.5 m).
# 45.2 kn, 0.7 kn slower than the 0.5 m trim of scenarios/twa_hold.yaml; the L-foil's tip and
# the elevators a chord deep, as at every crew trim. The laws of scenarios/twa_hold.yaml,
# re-designed at this trim:
# - twa_hold: the PI law on the central rudder (the same gains);
# - ride_height: the LQR on the rakes at the crew's trims of 18, 20 and 23 kn with this limit,
#   the heading and the surge velocity left out, made by
#     dvpp tune boats/ultime32.yaml --scenario scenarios/jonswap_flown.yaml \
#       --tws 18kn,20kn,23kn --without heading,surge_velocity
#   (its gains replace the ride_height entry below).
# It flies the 300 s without touching down, the foil never breaching (docs/control.md, "Flight
# in waves").
name: jonswap_flown
description: the crew's trim at a 1.5 m ride-height limit flown by the TWA and ride-height laws in JONSWAP Hs 2 m, every DOF free
wind:
  tws: "20 kn"
  twa: "140 deg"
  tack: port
sail_set: upwind
dofs:
  locked: []
equilibrium:
  adjust: crew
  branch: flying
  min_ride_height: "1.5 m"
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
convergence:
  band: {heave: "0.01 m", heel: "0.2 deg", trim: "0.1 deg", boat_speed: "0.1 kn", leeway: "0.2 deg"}
control:
  - name: twa_hold
    law: pi
    control: rudder_central.rudder_angle
    sensor: twa
    gain: "-1 deg/deg"
    integral_gain: "-0.3 deg/deg/s"
  - name: ride_height
    law: lqr
    schedule:
    - surge_speed: 21.8367 m/s
      gains:
        foil_starboard.rake:
          heave: 0.1550212365 rad/m
          heel: -0.3083504308 rad/rad
          trim: -1.6143206 rad/rad
          sway_velocity: -0.003922054203 rad s/m
          heave_velocity: 0.04930338583 rad s/m
          roll_rate: 0.01203132694 rad s/rad
          pitch_rate: -0.4187785627 rad s/rad
          yaw_rate: -0.08558964339 rad s/rad
        rudder_central.rake:
          heave: 0.04877285759 rad/m
          heel: 0.5396748418 rad/rad
          trim: 0.7253704136 rad/rad
          sway_velocity: -0.01205010914 rad s/m
          heave_velocity: 0.02863804664 rad s/m
          roll_rate: 0.3827370422 rad s/rad
          pitch_rate: 0.3510970553 rad s/rad
          yaw_rate: 0.04123817702 rad s/rad
        rudder_starboard.rake:
          heave: 0.03343047058 rad/m
          heel: -0.8319996978 rad/rad
          trim: 0.9601550406 rad/rad
          sway_velocity: 0.02646562854 rad s/m
          heave_velocity: -0.01452029496 rad s/m
          roll_rate: -0.488533784 rad s/rad
          pitch_rate: 0.3098260218 rad s/rad
          yaw_rate: -0.1734902317 rad s/rad
    - surge_speed: 23.2169 m/s
      gains:
        foil_starboard.rake:
          heave: 0.2348508859 rad/m
          heel: -1.287611669 rad/rad
          trim: -2.919479018 rad/rad
          sway_velocity: -0.0127989094 rad s/m
          heave_velocity: 0.0544494702 rad s/m
          roll_rate: 0.03298678706 rad s/rad
          pitch_rate: -0.4869074852 rad s/rad
          yaw_rate: 0.1449662389 rad s/rad
        rudder_central.rake:
          heave: 0.06194670973 rad/m
          heel: 0.6767430825 rad/rad
          trim: 0.8152664079 rad/rad
          sway_velocity: -0.01809079319 rad s/m
          heave_velocity: 0.02909421856 rad s/m
          roll_rate: 0.4309085986 rad s/rad
          pitch_rate: 0.3687873621 rad s/rad
          yaw_rate: -0.01454097767 rad s/rad
        rudder_starboard.rake:
          heave: 0.008718177556 rad/m
          heel: -0.607867221 rad/rad
          trim: 0.9401046182 rad/rad
          sway_velocity: 0.02594226503 rad s/m
          heave_velocity: -0.01096036576 rad s/m
          roll_rate: -0.4372605543 rad s/rad
          pitch_rate: 0.3002166055 rad s/rad
          yaw_rate: -0.04979969478 rad s/rad
    - surge_speed: 23.9968 m/s
      gains:
        foil_starboard.rake:
          heave: 0.1546714338 rad/m
          heel: -0.1122702428 rad/rad
          trim: -1.798765119 rad/rad
          sway_velocity: -0.01145594341 rad s/m
          heave_velocity: 0.05225531909 rad s/m
          roll_rate: 0.0944611337 rad s/rad
          pitch_rate: -0.4306789282 rad s/rad
          yaw_rate: -0.01677798593 rad s/rad
        rudder_central.rake:
          heave: 0.05862264374 rad/m
          heel: 0.3557854666 rad/rad
          trim: 0.6900433374 rad/rad
          sway_velocity: -0.01555627357 rad s/m
          heave_velocity: 0.02489484263 rad s/m
          roll_rate: 0.3177102863 rad s/rad
          pitch_rate: 0.3653819079 rad s/rad
          yaw_rate: 0.03991156919 rad s/rad
        rudder_starboard.rake:
          heave: 0.01620314886 rad/m
          heel: -0.459049966 rad/rad
          trim: 0.9237836615 rad/rad
          sway_velocity: 0.02269518228 rad s/m
          heave_velocity: -0.007311099247 rad s/m
          roll_rate: -0.3693100305 rad s/rad
          pitch_rate: 0.293771612 rad s/rad
          yaw_rate: -0.04575863876 rad s/rad
