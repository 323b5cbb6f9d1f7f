# The demo's trim (scenarios/heave_dirac.yaml: 20 kn TWA 140 deg, port tack, 3.0 m ride height)
# with every DOF free for 300 s: with fixed controls a yaw-sway oscillation grows (+0.109 +-
# 0.53i 1/s, dvpp modes). A PID law on the central T-rudder's angle holds the true wind angle;
# its gains are negative on port tack, where a larger heading is a smaller TWA and a positive
# rudder angle turns the bow to port (docs/conventions.md); on starboard they change sign. A
# 2 deg yaw Dirac at 5 s is taken back (docs/control.md). The gains were chosen from the
# closed-loop eigenvalues (`dvpp modes ... --scenario`) so that the loop stays stable from 18 to
# 23 kn of wind at this TWA (slowest mode -0.062 1/s at 18-20 kn, -0.063 at 23 kn); the
# previous gains (-2 deg/deg, -0.2 deg/deg/s, -2 deg s/deg) were stable at 20 kn but not at
# 23 kn (+0.058 +- 1.05i 1/s), where a gust takes the boat.
name: twa_hold
description: TWA held by a PID on the central rudder, every DOF free for 300 s, 2 deg yaw Dirac
wind:
  tws: "20 kn"
  twa: "140 deg"
  tack: port
sail_set: upwind
dofs:
  locked: []
equilibrium:
  adjust: flat_for_ride_height
  target_ride_height: "3.0 m"
  branch: flying
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
perturbations:
  - {type: dirac, at: "5 s", dof: yaw, amount: "2 deg"}
control:
  - name: twa_hold
    law: pid
    control: rudder_central.rudder_angle
    sensor: twa
    gain: "-3 deg/deg"
    integral_gain: "-0.3 deg/deg/s"
    derivative_gain: "-6 deg s/deg"
convergence:
  band: {heave: "0.01 m", heel: "0.2 deg", trim: "0.1 deg", boat_speed: "0.1 kn", leeway: "0.2 deg"}
