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
  - surge_speed: 22.0267 m/s
    gains:
      foil_starboard.rake:
        heave: 0.1462479535 rad/m
        heel: -0.3066063469 rad/rad
        trim: -1.538061529 rad/rad
        surge_velocity: -0.003630252238 rad s/m
        sway_velocity: 0.001357739105 rad s/m
        heave_velocity: 0.04676958471 rad s/m
        roll_rate: -0.04717195381 rad s/rad
        pitch_rate: -0.4479024017 rad s/rad
      rudder_central.rake:
        heave: 0.01870450286 rad/m
        heel: 0.3403821917 rad/rad
        trim: 0.4509807418 rad/rad
        surge_velocity: 0.01062948607 rad s/m
        sway_velocity: -0.01555451064 rad s/m
        heave_velocity: 0.02295464575 rad s/m
        roll_rate: 0.2902036899 rad s/rad
        pitch_rate: 0.3258783798 rad s/rad
      rudder_starboard.rake:
        heave: 0.03723078221 rad/m
        heel: -0.6334252475 rad/rad
        trim: 0.8606637741 rad/rad
        surge_velocity: -0.01564147149 rad s/m
        sway_velocity: 0.02857538778 rad s/m
        heave_velocity: -0.01096863708 rad s/m
        roll_rate: -0.4408399057 rad s/rad
        pitch_rate: 0.3268559361 rad s/rad
      board.rake:
        heave: -0.0001270135125 rad/m
        heel: -0.0001459703657 rad/rad
        trim: -7.661047265e-06 rad/rad
        surge_velocity: -0.0001091320868 rad s/m
        sway_velocity: 8.288481252e-05 rad s/m
        heave_velocity: -4.961910527e-05 rad s/m
        roll_rate: -0.0005167272549 rad s/rad
        pitch_rate: -0.0003480468854 rad s/rad
  - surge_speed: 23.1073 m/s
    gains:
      foil_starboard.rake:
        heave: 0.0638340441 rad/m
        heel: -0.670652495 rad/rad
        trim: -0.7666517708 rad/rad
        surge_velocity: -0.1942034534 rad s/m
        sway_velocity: 0.09203214645 rad s/m
        heave_velocity: 0.003750295946 rad s/m
        roll_rate: -1.1149018 rad s/rad
        pitch_rate: -0.1570649896 rad s/rad
      rudder_central.rake:
        heave: 0.03503680971 rad/m
        heel: -0.4100200151 rad/rad
        trim: 1.31384405 rad/rad
        surge_velocity: -0.04216684065 rad s/m
        sway_velocity: 0.04774080283 rad s/m
        heave_velocity: -0.003758394345 rad s/m
        roll_rate: -0.6262700788 rad s/rad
        pitch_rate: 0.7004583994 rad s/rad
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
        heave: -0.003202659778 rad/m
        heel: -0.02231272633 rad/rad
        trim: 0.03205661131 rad/rad
        surge_velocity: -0.008233254228 rad s/m
        sway_velocity: 0.004829008874 rad s/m
        heave_velocity: -0.00219732695 rad s/m
        roll_rate: -0.05387389337 rad s/rad
        pitch_rate: 0.01155786005 rad s/rad
  - surge_speed: 24.3717 m/s
    gains:
      foil_starboard.rake:
        heave: 0.0545498516 rad/m
        heel: -0.6102204406 rad/rad
        trim: -0.9118951467 rad/rad
        surge_velocity: -0.2292355966 rad s/m
        sway_velocity: 0.06928695893 rad s/m
        heave_velocity: 0.01156543327 rad s/m
        roll_rate: -0.8743353773 rad s/rad
        pitch_rate: -0.207198287 rad s/rad
      rudder_central.rake:
        heave: 0.03888544899 rad/m
        heel: -0.4536890365 rad/rad
        trim: 1.376046731 rad/rad
        surge_velocity: -0.03406586367 rad s/m
        sway_velocity: 0.06069423865 rad s/m
        heave_velocity: -0.008029075284 rad s/m
        roll_rate: -0.7689118466 rad s/rad
        pitch_rate: 0.7416940797 rad s/rad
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
        heave: -0.00952798024 rad/m
        heel: -0.04634892564 rad/rad
        trim: 0.07470096023 rad/rad
        surge_velocity: -0.02423331395 rad s/m
        sway_velocity: 0.01092306969 rad s/m
        heave_velocity: -0.00510508159 rad s/m
        roll_rate: -0.1203003505 rad s/rad
        pitch_rate: 0.02646127624 rad s/rad
