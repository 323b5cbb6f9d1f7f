# The demo's heave Dirac (scenarios/heave_dirac.yaml: 20 cm at 5 s, 20 kn TWA 120, heading
# fixed, trimmed at 2.8 m ride height) flown by the LQR ride-height law that `dvpp tune`
# designs on the foil and rudder rakes, gain-scheduled on the surge speed between the trims
# at 18, 20 and 22 kn TWS (docs/control.md). Made by:
#   dvpp tune boats/ultime32.yaml --scenario scenarios/heave_dirac.yaml --tws 18kn,20kn,22kn
# `dvpp modes boats/ultime32.yaml --scenario scenarios/heave_dirac_lqr.yaml` prints the
# closed-loop eigenvalues beside the fixed-control ones.
name: heave_dirac_lqr
description: the 20 cm heave Dirac of the demo with the LQR ride-height law on the rakes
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
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
perturbations:
  - {type: dirac, at: "5 s", dof: heave, amount: "0.2 m"}
convergence:
  band: {heave: "0.01 m", heel: "0.2 deg", trim: "0.1 deg", boat_speed: "0.1 kn", leeway: "0.2 deg"}
control:
- name: ride_height
  law: lqr
  schedule:
  - surge_speed: 20.6633 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1008398597 rad/m
        heel: 0.04480786428 rad/rad
        trim: -1.193591468 rad/rad
        surge_velocity: -0.0002675747161 rad s/m
        sway_velocity: 0.004193296889 rad s/m
        heave_velocity: 0.04554910656 rad s/m
        roll_rate: -0.03655233666 rad s/rad
        pitch_rate: -0.4163092898 rad s/rad
      rudder_central.rake:
        heave: 0.04545485133 rad/m
        heel: 0.2037870963 rad/rad
        trim: 0.6490517633 rad/rad
        surge_velocity: 0.01499581665 rad s/m
        sway_velocity: -0.01809132766 rad s/m
        heave_velocity: 0.02382657242 rad s/m
        roll_rate: 0.2639035725 rad s/rad
        pitch_rate: 0.3867238251 rad s/rad
      rudder_starboard.rake:
        heave: 0.03197527283 rad/m
        heel: -0.7045454769 rad/rad
        trim: 0.7968289066 rad/rad
        surge_velocity: -0.02755716824 rad s/m
        sway_velocity: 0.03516547106 rad s/m
        heave_velocity: -0.01663506875 rad s/m
        roll_rate: -0.5310465983 rad s/rad
        pitch_rate: 0.2934383374 rad s/rad
      board.rake:
        heave: 3.483828728e-07 rad/m
        heel: -0.003878053344 rad/rad
        trim: 0.001970929611 rad/rad
        surge_velocity: -5.005563973e-05 rad s/m
        sway_velocity: 0.0001354919466 rad s/m
        heave_velocity: -0.0001675859029 rad s/m
        roll_rate: -0.002885828494 rad s/rad
        pitch_rate: 0.0002293222734 rad s/rad
  - surge_speed: 21.8238 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1810390447 rad/m
        heel: -0.7112877297 rad/rad
        trim: -0.2085947292 rad/rad
        surge_velocity: 0.01255282946 rad s/m
        sway_velocity: -0.01570623226 rad s/m
        heave_velocity: 0.06025791493 rad s/m
        roll_rate: 0.1618704361 rad s/rad
        pitch_rate: -0.4243209548 rad s/rad
      rudder_central.rake:
        heave: 0.02410442857 rad/m
        heel: 0.3056673666 rad/rad
        trim: 0.4788912063 rad/rad
        surge_velocity: 0.007210147079 rad s/m
        sway_velocity: -0.01690644144 rad s/m
        heave_velocity: 0.02785292165 rad s/m
        roll_rate: 0.2492875814 rad s/rad
        pitch_rate: 0.4120933708 rad s/rad
      rudder_starboard.rake:
        heave: -0.008195169933 rad/m
        heel: 0.01034122144 rad/rad
        trim: 0.05881307462 rad/rad
        surge_velocity: 0.001953517621 rad s/m
        sway_velocity: 0.001961226138 rad s/m
        heave_velocity: -0.001389294065 rad s/m
        roll_rate: -0.07744300801 rad s/rad
        pitch_rate: 0.101178169 rad s/rad
      board.rake:
        heave: -0.0002639559274 rad/m
        heel: -0.001512297308 rad/rad
        trim: -0.0003639655841 rad/rad
        surge_velocity: 1.218167124e-05 rad s/m
        sway_velocity: 5.213913257e-05 rad s/m
        heave_velocity: -0.000170324225 rad s/m
        roll_rate: -0.002164786571 rad s/rad
        pitch_rate: 0.0002446086899 rad s/rad
  - surge_speed: 22.8852 m/s
    gains:
      foil_starboard.rake:
        heave: 0.009541969018 rad/m
        heel: -1.118382718 rad/rad
        trim: -0.1159440921 rad/rad
        surge_velocity: -0.2451507476 rad s/m
        sway_velocity: 0.148562184 rad s/m
        heave_velocity: -0.02235076273 rad s/m
        roll_rate: -1.796570127 rad s/rad
        pitch_rate: 0.006370025368 rad s/rad
      rudder_central.rake:
        heave: 0.04501140264 rad/m
        heel: -0.7295464053 rad/rad
        trim: 1.466312704 rad/rad
        surge_velocity: -0.07216846041 rad s/m
        sway_velocity: 0.05488870865 rad s/m
        heave_velocity: -0.008296293837 rad s/m
        roll_rate: -0.752225293 rad s/rad
        pitch_rate: 0.7505749487 rad s/rad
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
        heave: -0.002681737042 rad/m
        heel: -0.04513937612 rad/rad
        trim: 0.03638271567 rad/rad
        surge_velocity: -0.007865351077 rad s/m
        sway_velocity: 0.005206135296 rad s/m
        heave_velocity: -0.002562868035 rad s/m
        roll_rate: -0.06349525418 rad s/rad
        pitch_rate: 0.01414057351 rad s/rad
