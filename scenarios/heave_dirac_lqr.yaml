# The demo's heave Dirac (scenarios/heave_dirac.yaml: 20 cm at 5 s, 20 kn TWA 120, heading
# fixed, trimmed at 2.8 m ride height) flown by the LQR ride-height law that `dvpp tune`
# designs on the foil and rudder rakes, gain-scheduled on the surge speed between the trims
# at 18, 20 and 22 kn TWS (docs/control.md). Made by:
#   dvpp tune boats/ultime32.yaml --scenario scenarios/heave_dirac.yaml --tws 18kn,20kn,22kn
# `dvpp modes boats/ultime32.yaml --scenario scenarios/heave_dirac_lqr.yaml` prints the
# closed-loop eigenvalues beside the fixed-control ones. The gains belong to the boat (here
# main a71c707, whose trim is unstable with fixed controls): re-run the command when it changes.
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
  - surge_speed: 21.6354 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1463214534 rad/m
        heel: -0.4261385258 rad/rad
        trim: -1.496910236 rad/rad
        surge_velocity: -0.01196794478 rad s/m
        sway_velocity: 0.006767078971 rad s/m
        heave_velocity: 0.0436922842 rad s/m
        roll_rate: -0.1145106971 rad s/rad
        pitch_rate: -0.4404315231 rad s/rad
      rudder_central.rake:
        heave: 0.03486148593 rad/m
        heel: 0.3244089918 rad/rad
        trim: 0.5943548111 rad/rad
        surge_velocity: 0.01680105692 rad s/m
        sway_velocity: -0.01920073476 rad s/m
        heave_velocity: 0.02581661919 rad s/m
        roll_rate: 0.2974595288 rad s/rad
        pitch_rate: 0.3682584927 rad s/rad
      rudder_starboard.rake:
        heave: 0.03665742602 rad/m
        heel: -0.7354678555 rad/rad
        trim: 0.8453471149 rad/rad
        surge_velocity: -0.03027159514 rad s/m
        sway_velocity: 0.03645955271 rad s/m
        heave_velocity: -0.0147467796 rad s/m
        roll_rate: -0.542689944 rad s/rad
        pitch_rate: 0.3166586253 rad s/rad
      board.rake:
        heave: -0.0001431549912 rad/m
        heel: -0.001700032919 rad/rad
        trim: 0.0006138548701 rad/rad
        surge_velocity: -0.0001856016991 rad s/m
        sway_velocity: 0.0001440131923 rad s/m
        heave_velocity: -0.0001109455013 rad s/m
        roll_rate: -0.001685417038 rad s/rad
        pitch_rate: -0.0002084059581 rad s/rad
  - surge_speed: 22.9176 m/s
    gains:
      foil_starboard.rake:
        heave: 0.2390531282 rad/m
        heel: 0.211400692 rad/rad
        trim: -1.771402258 rad/rad
        surge_velocity: 0.2819809006 rad s/m
        sway_velocity: -0.03599450586 rad s/m
        heave_velocity: 0.07064031763 rad s/m
        roll_rate: 0.3461494618 rad s/rad
        pitch_rate: -0.500246916 rad s/rad
      rudder_central.rake:
        heave: -0.1366948342 rad/m
        heel: -1.237110478 rad/rad
        trim: 2.622908766 rad/rad
        surge_velocity: -0.4433886261 rad s/m
        sway_velocity: 0.1813056587 rad s/m
        heave_velocity: -0.06739137483 rad s/m
        roll_rate: -2.118832526 rad s/rad
        pitch_rate: 1.072759216 rad s/rad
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
        heave: -0.02062381164 rad/m
        heel: -0.1021698572 rad/rad
        trim: 0.1541120475 rad/rad
        surge_velocity: -0.04629125274 rad s/m
        sway_velocity: 0.0179696148 rad s/m
        heave_velocity: -0.008698864214 rad s/m
        roll_rate: -0.2014084235 rad s/rad
        pitch_rate: 0.04625764904 rad s/rad
  - surge_speed: 24.1504 m/s
    gains:
      foil_starboard.rake:
        heave: 0.2557664278 rad/m
        heel: 0.4333087277 rad/rad
        trim: -2.118692669 rad/rad
        surge_velocity: 0.3213171459 rad s/m
        sway_velocity: -0.08156046808 rad s/m
        heave_velocity: 0.09084150018 rad s/m
        roll_rate: 0.8615525572 rad s/rad
        pitch_rate: -0.6155175321 rad s/rad
      rudder_central.rake:
        heave: -0.1067175515 rad/m
        heel: -1.28105469 rad/rad
        trim: 2.636284681 rad/rad
        surge_velocity: -0.3891109765 rad s/m
        sway_velocity: 0.1916178867 rad s/m
        heave_velocity: -0.0697677199 rad s/m
        roll_rate: -2.247658792 rad s/rad
        pitch_rate: 1.106899693 rad s/rad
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
        heave: -0.02374214678 rad/m
        heel: -0.1368864158 rad/rad
        trim: 0.2018105059 rad/rad
        surge_velocity: -0.05433374956 rad s/m
        sway_velocity: 0.02473895524 rad s/m
        heave_velocity: -0.01170421251 rad s/m
        roll_rate: -0.2782027009 rad s/rad
        pitch_rate: 0.0632642528 rad s/rad
