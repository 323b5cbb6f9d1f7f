# The previous demo's heave Dirac (20 cm at 5 s, 20 kn TWA 120, heading fixed, trimmed at 2.8 m
# ride height: scenarios/heave_dirac.yaml before issue 19's redesign moved the fixed-control demo
# to TWA 140) flown by the LQR ride-height law that `dvpp tune`
# designs on the foil and rudder rakes, gain-scheduled on the surge speed between the trims
# at 18, 20 and 22 kn TWS (docs/control.md). Made by:
#   dvpp tune boats/ultime32.yaml --scenario scenarios/heave_dirac_lqr.yaml --tws 18kn,20kn,22kn
# `dvpp modes boats/ultime32.yaml --scenario scenarios/heave_dirac_lqr.yaml` prints the
# closed-loop eigenvalues beside the fixed-control ones. The gains belong to the boat (here the
# redesigned ultime32 of issue 19, whose trim at TWA 120 and 2.8 m is unstable with fixed
# controls: a sway-surge divergence): re-run the command when it changes.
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
  - surge_speed: 22.0285 m/s
    gains:
      foil_starboard.rake:
        heave: 0.3448406748 rad/m
        heel: -3.328273994 rad/rad
        trim: 0.6386597197 rad/rad
        surge_velocity: -0.01627411742 rad s/m
        sway_velocity: 0.04212162897 rad s/m
        heave_velocity: 0.02971537038 rad s/m
        roll_rate: -0.8578468677 rad s/rad
        pitch_rate: -0.1363714164 rad s/rad
      rudder_central.rake:
        heave: 0.2476185456 rad/m
        heel: -2.479949392 rad/rad
        trim: 2.729353726 rad/rad
        surge_velocity: -0.009557410816 rad s/m
        sway_velocity: 0.01257048636 rad s/m
        heave_velocity: 0.01589368138 rad s/m
        roll_rate: -0.3146014171 rad s/rad
        pitch_rate: 0.6247992381 rad s/rad
      rudder_starboard.rake:
        heave: 0.3384964808 rad/m
        heel: -4.517424002 rad/rad
        trim: 3.512394449 rad/rad
        surge_velocity: -0.02116190664 rad s/m
        sway_velocity: 0.05655874036 rad s/m
        heave_velocity: -0.01983531032 rad s/m
        roll_rate: -1.165729935 rad s/rad
        pitch_rate: 0.6047104426 rad s/rad
      board.rake:
        heave: -0.0003034992268 rad/m
        heel: 0.001816042215 rad/rad
        trim: -0.002018200059 rad/rad
        surge_velocity: 2.258846136e-06 rad s/m
        sway_velocity: 4.151815808e-05 rad s/m
        heave_velocity: -6.588794811e-05 rad s/m
        roll_rate: -0.0002622743898 rad s/rad
        pitch_rate: -0.0005328653393 rad s/rad
  - surge_speed: 23.4191 m/s
    gains:
      foil_starboard.rake:
        heave: 0.2617352702 rad/m
        heel: 0.3817399816 rad/rad
        trim: -2.003056344 rad/rad
        surge_velocity: 0.3367767991 rad s/m
        sway_velocity: -0.0667779009 rad s/m
        heave_velocity: 0.08509618696 rad s/m
        roll_rate: 0.6935366082 rad s/rad
        pitch_rate: -0.5778641048 rad s/rad
      rudder_central.rake:
        heave: -0.1730259008 rad/m
        heel: -1.477336505 rad/rad
        trim: 2.937745197 rad/rad
        surge_velocity: -0.5315228406 rad s/m
        sway_velocity: 0.2241932635 rad s/m
        heave_velocity: -0.0876675266 rad s/m
        roll_rate: -2.603889861 rad s/rad
        pitch_rate: 1.184060999 rad s/rad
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
        heave: -0.03097023917 rad/m
        heel: -0.1575662056 rad/rad
        trim: 0.2338082276 rad/rad
        surge_velocity: -0.07012957638 rad s/m
        sway_velocity: 0.02800445943 rad s/m
        heave_velocity: -0.01350456784 rad s/m
        roll_rate: -0.3139510558 rad s/rad
        pitch_rate: 0.07171625784 rad s/rad
  - surge_speed: 24.6645 m/s
    gains:
      foil_starboard.rake:
        heave: 0.2756147431 rad/m
        heel: 0.5968986247 rad/rad
        trim: -2.337966773 rad/rad
        surge_velocity: 0.3700555888 rad s/m
        sway_velocity: -0.1127880001 rad s/m
        heave_velocity: 0.1054063771 rad s/m
        roll_rate: 1.212579336 rad s/rad
        pitch_rate: -0.6932522865 rad s/rad
      rudder_central.rake:
        heave: -0.1202023683 rad/m
        heel: -1.41135365 rad/rad
        trim: 2.790468575 rad/rad
        surge_velocity: -0.4253205251 rad s/m
        sway_velocity: 0.2160927655 rad s/m
        heave_velocity: -0.08107462755 rad s/m
        roll_rate: -2.525716396 rad s/rad
        pitch_rate: 1.170694224 rad s/rad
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
        heave: -0.03083955243 rad/m
        heel: -0.183363958 rad/rad
        trim: 0.2662820309 rad/rad
        surge_velocity: -0.07115619747 rad s/m
        sway_velocity: 0.03354018432 rad s/m
        heave_velocity: -0.01582324509 rad s/m
        roll_rate: -0.3772485148 rad s/rad
        pitch_rate: 0.08532270797 rad s/rad
