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
  - surge_speed: 19.6217 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1831923237 rad/m
        heel: -0.677942193 rad/rad
        trim: -1.145069887 rad/rad
        surge_velocity: -0.01975095727 rad s/m
        sway_velocity: 0.005599260707 rad s/m
        heave_velocity: 0.0411928959 rad s/m
        roll_rate: -0.1715690777 rad s/rad
        pitch_rate: -0.4298408255 rad s/rad
      rudder_central.rake:
        heave: -0.002771856046 rad/m
        heel: 0.1877037146 rad/rad
        trim: 0.2442751506 rad/rad
        surge_velocity: 0.006683137973 rad s/m
        sway_velocity: -0.003532700549 rad s/m
        heave_velocity: 0.01374601985 rad s/m
        roll_rate: 0.1327479992 rad s/rad
        pitch_rate: 0.2631399604 rad s/rad
      rudder_starboard.rake:
        heave: 0.06469826554 rad/m
        heel: -0.9032719626 rad/rad
        trim: 0.9323209586 rad/rad
        surge_velocity: -0.0225483901 rad s/m
        sway_velocity: 0.02165573532 rad s/m
        heave_velocity: -0.009082949688 rad s/m
        roll_rate: -0.433141746 rad s/rad
        pitch_rate: 0.347614079 rad s/rad
      board.rake:
        heave: 3.206324025e-05 rad/m
        heel: -0.0008096031488 rad/rad
        trim: -0.0006149484418 rad/rad
        surge_velocity: -3.494374994e-05 rad s/m
        sway_velocity: 8.462523359e-06 rad s/m
        heave_velocity: -3.910420668e-05 rad s/m
        roll_rate: -0.0004639511815 rad s/rad
        pitch_rate: -0.0007158030649 rad s/rad
  - surge_speed: 21.0364 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1791243935 rad/m
        heel: -0.396987479 rad/rad
        trim: -1.159084371 rad/rad
        surge_velocity: -0.01718371891 rad s/m
        sway_velocity: 3.752022245e-05 rad s/m
        heave_velocity: 0.04408330954 rad s/m
        roll_rate: -0.0969046397 rad s/rad
        pitch_rate: -0.4375114 rad s/rad
      rudder_central.rake:
        heave: -0.005312947166 rad/m
        heel: 0.140668925 rad/rad
        trim: 0.2366114915 rad/rad
        surge_velocity: 0.007140823636 rad s/m
        sway_velocity: -0.002527653642 rad s/m
        heave_velocity: 0.01404326333 rad s/m
        roll_rate: 0.1097139641 rad s/rad
        pitch_rate: 0.2901014686 rad s/rad
      rudder_starboard.rake:
        heave: 0.04401327299 rad/m
        heel: -0.5012052732 rad/rad
        trim: 0.6177066469 rad/rad
        surge_velocity: -0.01326458815 rad s/m
        sway_velocity: 0.01383904106 rad s/m
        heave_velocity: -0.006213494806 rad s/m
        roll_rate: -0.3214581887 rad s/rad
        pitch_rate: 0.3173244862 rad s/rad
      board.rake:
        heave: -1.134492638e-06 rad/m
        heel: 0.0003310834065 rad/rad
        trim: -0.001264430521 rad/rad
        surge_velocity: -4.682454907e-06 rad s/m
        sway_velocity: -1.057373021e-05 rad s/m
        heave_velocity: 5.542609935e-06 rad s/m
        roll_rate: 0.0002360386644 rad s/rad
        pitch_rate: -0.0007634757241 rad s/rad
  - surge_speed: 22.5496 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1304175367 rad/m
        heel: -0.451071156 rad/rad
        trim: -0.8802510989 rad/rad
        surge_velocity: -0.06424657295 rad s/m
        sway_velocity: 0.04631008669 rad s/m
        heave_velocity: 0.02302806938 rad s/m
        roll_rate: -0.7002495802 rad s/rad
        pitch_rate: -0.2365236196 rad s/rad
      rudder_central.rake:
        heave: 0.05301098806 rad/m
        heel: -0.3780477573 rad/rad
        trim: 1.063007875 rad/rad
        surge_velocity: -0.02143877868 rad s/m
        sway_velocity: 0.0200975037 rad s/m
        heave_velocity: 0.007541574854 rad s/m
        roll_rate: -0.3527283891 rad s/rad
        pitch_rate: 0.639114081 rad s/rad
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
        heave: 7.415687648e-05 rad/m
        heel: -0.00249676589 rad/rad
        trim: 0.001063268777 rad/rad
        surge_velocity: -0.0001495022863 rad s/m
        sway_velocity: 0.0001760506529 rad s/m
        heave_velocity: -0.0001325426126 rad s/m
        roll_rate: -0.003067740117 rad s/rad
        pitch_rate: 0.0002731617395 rad s/rad
