# The demo (`make demo`): ultime32 flown as its crew sails it. 20 kn TWA 140, port tack, calm
# water, every DOF free; trimmed like a crew (`adjust: crew`: rake, sheets, reef, board and the
# rudders balancing the yaw moment, within the boat file's sailing limits: every tip and
# elevator a chord deep, no strip past cavitation inception) with the ride-height limit of
# scenarios/jonswap_flown.yaml (1.5 m: the trim that flies Hs 2 m). That trim is unstable with
# fixed controls; the laws of jonswap_flown.yaml fly it: a TWA PI on the central rudder and a
# ride-height LQR on the rakes (designed at this trim by the command in that file). The thesis's
# 20 cm heave Dirac at 5 s (Part III §2.3) is taken back; the response is simulated for 300 s.
# The thesis's fixed-control test, on a trim stable without laws, is scenarios/heave_dirac.yaml.
name: demo
description: the crew's trim at 20 kn TWA 140 flown with every DOF free by the TWA and ride-height laws, 20 cm heave Dirac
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
