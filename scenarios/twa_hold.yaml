# Every DOF free for 300 s at the crew's trim of 20 kn TWA 140 deg, port tack (`adjust: crew`:
# settings trimmed for speed within the boat file's sailing limits, the rudders balancing the
# yaw moment; docs/models.md "Trim like a crew"). With fixed controls that trim is unstable, a
# heave-yaw oscillation (+0.222 +- 0.349i 1/s, dvpp modes). Two laws fly it (docs/control.md):
# - twa_hold: a PI law on the central T-rudder's angle holding the true wind angle. Its gains
#   are negative on port tack, where a larger heading is a smaller TWA and a positive rudder
#   angle turns the bow to port (docs/conventions.md); on starboard they change sign. They were
#   chosen from the closed-loop eigenvalues over 18-23 kn of wind (`dvpp modes ... --scenario`,
#   a scan of K_p, K_i, K_d): the slowest closed-loop mode is set by K_i; a derivative gain
#   adds nothing the ride-height law does not already damp, and a yaw Dirac kicks it.
# - ride_height: the LQR on the immersed rakes, designed with yaw free at the crew's trims of
#   18, 20 and 23 kn, scheduled on the surge speed, with the heading and the surge velocity
#   left out: the heading is the TWA law's (a ride-height law feeding back the heading fights
#   it after a wind shift), and the speed must follow the wind (a law feeding back the surge
#   velocity trades ride height for the trim's speed in a gust: 14 cm lower at 23 kn, the
#   hulls touching, scenarios/free_heading_gust.yaml). Made by
#     dvpp tune boats/ultime32.yaml --scenario scenarios/twa_hold.yaml --tws 18kn,20kn,23kn \
#       --without heading,surge_velocity
#   (its gains replace the ride_height entry below; re-run it when the boat changes).
# A 2 deg yaw Dirac at 5 s is taken back: the heading is within 0.01 deg of its trim from 20 s.
name: twa_hold
description: every DOF free at the crew's trim of 20 kn TWA 140, TWA held by a PI law on the central rudder, ride height by an LQR on the rakes; 2 deg yaw Dirac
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
simulation:
  duration: "300 s"
  dt: "0.01 s"
  record_every: "0.05 s"
  start: equilibrium
perturbations:
  - {type: dirac, at: "5 s", dof: yaw, amount: "2 deg"}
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
    - surge_speed: 21.8858 m/s
      gains:
        foil_starboard.rake:
          heave: 0.1601972404 rad/m
          heel: -0.2450991835 rad/rad
          trim: -1.629754227 rad/rad
          sway_velocity: -0.007667965034 rad s/m
          heave_velocity: 0.05161838873 rad s/m
          roll_rate: 0.057528332 rad s/rad
          pitch_rate: -0.4244494027 rad s/rad
          yaw_rate: -0.07009194181 rad s/rad
        rudder_central.rake:
          heave: 0.05799572454 rad/m
          heel: 0.4281727336 rad/rad
          trim: 0.8121232222 rad/rad
          sway_velocity: -0.0106765148 rad s/m
          heave_velocity: 0.02776865558 rad s/m
          roll_rate: 0.3431774069 rad s/rad
          pitch_rate: 0.3693286859 rad s/rad
          yaw_rate: 0.0186061665 rad s/rad
        rudder_starboard.rake:
          heave: 0.03047889999 rad/m
          heel: -0.6806114005 rad/rad
          trim: 0.9496706147 rad/rad
          sway_velocity: 0.02540434904 rad s/m
          heave_velocity: -0.0143451312 rad s/m
          roll_rate: -0.4537503226 rad s/rad
          pitch_rate: 0.2904266521 rad s/rad
          yaw_rate: -0.1428278873 rad s/rad
        board.rake:
          heave: -5.202862765e-05 rad/m
          heel: -0.0007981925071 rad/rad
          trim: 0.0009244794994 rad/rad
          sway_velocity: 3.706482767e-05 rad s/m
          heave_velocity: -4.447231163e-05 rad s/m
          roll_rate: -0.0006436414589 rad s/rad
          pitch_rate: 0.0001801121784 rad s/rad
          yaw_rate: -9.76800007e-05 rad s/rad
    - surge_speed: 23.5441 m/s
      gains:
        foil_starboard.rake:
          heave: 0.1554019302 rad/m
          heel: -0.1411289132 rad/rad
          trim: -1.760421782 rad/rad
          sway_velocity: -0.01179674767 rad s/m
          heave_velocity: 0.05333562309 rad s/m
          roll_rate: 0.0967886151 rad s/rad
          pitch_rate: -0.4310717457 rad s/rad
          yaw_rate: -0.02733143776 rad s/rad
        rudder_central.rake:
          heave: 0.061041456 rad/m
          heel: 0.3759491446 rad/rad
          trim: 0.7215642424 rad/rad
          sway_velocity: -0.01450211481 rad s/m
          heave_velocity: 0.02695845918 rad s/m
          roll_rate: 0.3419329541 rad s/rad
          pitch_rate: 0.3679267861 rad s/rad
          yaw_rate: 0.03183669384 rad s/rad
        rudder_starboard.rake:
          heave: 0.01561309326 rad/m
          heel: -0.49528418 rad/rad
          trim: 0.9087685067 rad/rad
          sway_velocity: 0.02320939612 rad s/m
          heave_velocity: -0.01063203008 rad s/m
          roll_rate: -0.3961928334 rad s/rad
          pitch_rate: 0.2924439714 rad s/rad
          yaw_rate: -0.06196688798 rad s/rad
        board.rake:
          heave: 0 rad/m
          heel: 0 rad/rad
          trim: 0 rad/rad
          sway_velocity: 0 rad s/m
          heave_velocity: 0 rad s/m
          roll_rate: 0 rad s/rad
          pitch_rate: 0 rad s/rad
          yaw_rate: 0 rad s/rad
    - surge_speed: 24.2515 m/s
      gains:
        foil_starboard.rake:
          heave: 0.1564299744 rad/m
          heel: -0.1145792339 rad/rad
          trim: -1.792243158 rad/rad
          sway_velocity: -0.01264250219 rad s/m
          heave_velocity: 0.05417842461 rad s/m
          roll_rate: 0.1085751751 rad s/rad
          pitch_rate: -0.4342748191 rad s/rad
          yaw_rate: -0.02103992233 rad s/rad
        rudder_central.rake:
          heave: 0.06087536701 rad/m
          heel: 0.342783177 rad/rad
          trim: 0.7232687202 rad/rad
          sway_velocity: -0.01512534532 rad s/m
          heave_velocity: 0.02623571337 rad s/m
          roll_rate: 0.3156557683 rad s/rad
          pitch_rate: 0.3737678294 rad s/rad
          yaw_rate: 0.03047290363 rad s/rad
        rudder_starboard.rake:
          heave: 0.01395058806 rad/m
          heel: -0.432538552 rad/rad
          trim: 0.8740786039 rad/rad
          sway_velocity: 0.02228278521 rad s/m
          heave_velocity: -0.009289416423 rad s/m
          roll_rate: -0.3637537857 rad s/rad
          pitch_rate: 0.2877878268 rad s/rad
          yaw_rate: -0.03299199228 rad s/rad
        board.rake:
          heave: -0.0002098201293 rad/m
          heel: -0.00128217388 rad/rad
          trim: 0.002395427088 rad/rad
          sway_velocity: 0.0001042501661 rad s/m
          heave_velocity: -0.0001083055325 rad s/m
          roll_rate: -0.001358226516 rad s/rad
          pitch_rate: 0.0003924552639 rad s/rad
          yaw_rate: 0.0002623464977 rad s/rad
