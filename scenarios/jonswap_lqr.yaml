# The sea of scenarios/jonswap.yaml flown by an LQR ride-height law. An irregular short-crested sea: JONSWAP Hs 2 m, Tp 8 s, gamma 3.3, cos-2s spreading s = 10,
# 100 components (equal-energy bins, seeded random frequencies, directions and phases: the same
# seed gives the same sea), coming from 30 deg off the port bow (direction mu = -150 deg: the
# waves travel towards 150 deg starboard of the initial heading; docs/conventions.md).
# The boat is trimmed in calm water (fully flying, 3.0 m ride height: the demo trim of
# scenarios/heave_dirac.yaml), then sails into the sea,
# ramped in over 20 s.
# The law: `dvpp tune boats/ultime32.yaml --scenario scenarios/jonswap.yaml --tws 18kn,20kn,22kn`
# (gains on the foil and rudder rakes, scheduled on the surge speed; no actuator: the rakes follow
# the law at once). docs/control.md, "Flight in waves", compares the run with the fixed-control one.
name: jonswap_lqr
description: the LQR ride-height law in JONSWAP Hs 2 m Tp 8 s, 30 deg off the port bow, from a trimmed flying equilibrium at 20 kn TWA 140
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
control:
- name: ride_height
  law: lqr
  schedule:
  - surge_speed: 19.8643 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1665459894 rad/m
        heel: -0.7124573393 rad/rad
        trim: -1.329437715 rad/rad
        surge_velocity: -0.02357784572 rad s/m
        sway_velocity: 0.009234589898 rad s/m
        heave_velocity: 0.0396212258 rad s/m
        roll_rate: -0.2071478668 rad s/rad
        pitch_rate: -0.4277681279 rad s/rad
      rudder_central.rake:
        heave: 0.02073552927 rad/m
        heel: 0.2542847569 rad/rad
        trim: 0.5419223338 rad/rad
        surge_velocity: 0.006979843074 rad s/m
        sway_velocity: -0.006358184514 rad s/m
        heave_velocity: 0.01888937014 rad s/m
        roll_rate: 0.1757465538 rad s/rad
        pitch_rate: 0.3319087712 rad s/rad
      rudder_starboard.rake:
        heave: 0.06508290713 rad/m
        heel: -0.825621432 rad/rad
        trim: 0.8958355775 rad/rad
        surge_velocity: -0.0251495359 rad s/m
        sway_velocity: 0.02330023229 rad s/m
        heave_velocity: -0.009250381758 rad s/m
        roll_rate: -0.4443412969 rad s/rad
        pitch_rate: 0.33523651 rad s/rad
      board.rake:
        heave: 2.272794728e-06 rad/m
        heel: -0.001263420913 rad/rad
        trim: -0.001089162259 rad/rad
        surge_velocity: -3.491914192e-05 rad s/m
        sway_velocity: 1.439468666e-05 rad s/m
        heave_velocity: -5.26691648e-05 rad s/m
        roll_rate: -0.0007027571413 rad s/rad
        pitch_rate: -0.0007483511126 rad s/rad
  - surge_speed: 21.5675 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1411970412 rad/m
        heel: -0.157939103 rad/rad
        trim: -1.014857936 rad/rad
        surge_velocity: -0.01433324206 rad s/m
        sway_velocity: 0.004496069198 rad s/m
        heave_velocity: 0.04357910496 rad s/m
        roll_rate: -0.09225565496 rad s/rad
        pitch_rate: -0.4199784895 rad s/rad
      rudder_central.rake:
        heave: 0.008613995544 rad/m
        heel: 0.02567452014 rad/rad
        trim: 0.3339133895 rad/rad
        surge_velocity: 0.006411657769 rad s/m
        sway_velocity: -0.002219295161 rad s/m
        heave_velocity: 0.01417615341 rad s/m
        roll_rate: 0.06362533183 rad s/rad
        pitch_rate: 0.3439607244 rad s/rad
      rudder_starboard.rake:
        heave: 0.04427395498 rad/m
        heel: -0.6405365714 rad/rad
        trim: 0.7382979705 rad/rad
        surge_velocity: -0.020571757 rad s/m
        sway_velocity: 0.02093212788 rad s/m
        heave_velocity: -0.009285705698 rad s/m
        roll_rate: -0.4110212596 rad s/rad
        pitch_rate: 0.3127947708 rad s/rad
      board.rake:
        heave: -1.741159651e-05 rad/m
        heel: -2.589055672e-05 rad/rad
        trim: -0.0006975728913 rad/rad
        surge_velocity: -2.362593124e-05 rad s/m
        sway_velocity: 1.081805212e-06 rad s/m
        heave_velocity: -2.205079296e-05 rad s/m
        roll_rate: -7.276813364e-05 rad s/rad
        pitch_rate: -0.0006413115793 rad s/rad
  - surge_speed: 23.3946 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1074678021 rad/m
        heel: -0.4440056916 rad/rad
        trim: -0.6852741278 rad/rad
        surge_velocity: -0.0784374131 rad s/m
        sway_velocity: 0.0538550178 rad s/m
        heave_velocity: 0.02321127922 rad s/m
        roll_rate: -0.7373498062 rad s/rad
        pitch_rate: -0.2267168807 rad s/rad
      rudder_central.rake:
        heave: 0.05749382525 rad/m
        heel: -0.5756673304 rad/rad
        trim: 1.385612639 rad/rad
        surge_velocity: -0.06221250102 rad s/m
        sway_velocity: 0.03788043262 rad s/m
        heave_velocity: 0.002512908292 rad s/m
        roll_rate: -0.5668272439 rad s/rad
        pitch_rate: 0.7262526291 rad s/rad
      rudder_starboard.rake:
        heave: 0 rad/m
        heel: 0 rad/rad
        trim: 0 rad/rad
        surge_velocity: 0 rad s/m
        sway_velocity: 0 rad s/m
        heave_velocity: 0 rad s/m
        roll_rate: 0 rad s/rad
        pitch_rate: 0 rad s/rad
      board.rake:
        heave: 5.211030547e-05 rad/m
        heel: -0.007964193614 rad/rad
        trim: 0.007794975806 rad/rad
        surge_velocity: -0.0006039723166 rad s/m
        sway_velocity: 0.0008856657695 rad s/m
        heave_velocity: -0.0004598726041 rad s/m
        roll_rate: -0.01186475098 rad s/rad
        pitch_rate: 0.002352393475 rad s/rad
