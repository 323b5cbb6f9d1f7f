# ultime30 — a 30 m foiling offshore trimaran on the published particulars of Macif 100
# (VPLP / CDK Technologies 2015; thesis Table 1):
#   length 30 m, beam 21 m, displacement 14.5 t, draught 4.5 m, air draught 35 m,
#   sail area 430 m2 upwind and 650 m2 downwind.
# Everything else is a plausible choice for this kind of boat, explained where it is set: no
# drawing of the real boat is public. Most choices are those of boats/ultime32.yaml (Banque
# Populaire IX, 32 m) scaled to this boat: lengths along the boat by 30/32, heights in the rig by
# 35/38 (air draughts), the beam by 21/23. Design frame: x forward from the central hull's
# transom, y to port, z up from the design waterline (DWL) of the central hull.
name: ultime30
description: >
  30 m foiling offshore trimaran (Macif 100 particulars): central hull, two floats, two L-foils,
  three T-rudders and a centreboard.

mass:
  # 14.5 t displacement (Table 1) = 13.0 t lightship + crew + stores below (475 + 1025 kg).
  lightship: "13.0 t"
  # CG 42 % of the length from the transom (0.42 x 30 m = 12.6 m; with the point masses the
  # total CG is at 12.53 m, 41.8 %), as on ultime32 and multihulls whose foils sit just forward
  # of the CG; 1.4 m above the DWL (ultime32's 1.5 m x 35/38, the air draughts: light
  # platform, heavy carbon wingmast and rigging).
  cg: ["12.6 m", "0 m", "1.4 m"]
  # Radii of gyration: roll 0.3 x beam = 6.3 m (mass spread into the floats and beams), pitch
  # 0.27 x length = 8.1 m, yaw 9.4 m (ultime32's 10.0 m x 30/32); the ratios of ultime32.
  gyradius: ["6.3 m", "8.1 m", "9.4 m"]
  products_of_inertia: {ixy: "0 kg m^2", ixz: "0 kg m^2", iyz: "0 kg m^2"}
  added_mass: {}   # no extra term: the appendages' and the sails' are computed (below)
    # The appendages' added mass is computed from their geometry (thesis eq. 58, pi/4 rho c^2 ds
    # per wetted strip along its normal, with every coupling at the CG: docs/models.md) and
    # ADDED to the terms below. On port tack (starboard foil down, canted 25 deg in) it gives
    # heave 1.71 t and pitch 4.9e4 kg m^2, where the old hand estimate from the tip's and the
    # elevators' mean chords was 1.3 t and 4.5e4 kg m^2: the canted shaft adds sin^2(25 deg) of
    # its share. The vertical shafts, blades and board also give sway 5.6 t, roll 1.1e5 kg m^2,
    # yaw 1.5e5 kg m^2 and the couplings (e.g. heave-roll -9.0e3 kg m), computed at rest on
    # the DWL (in flight the shafts' upper parts are dry: docs/models.md §4.1).
    # The sails' added mass is also computed (eq. 73 generalised: each sail of the set a flat
    # plate pi/4 rho_air c A lumped at its CE, dvpp.elements.added_mass.sail_added_mass) and
    # added. The roll term this file used to set (pi/4 rho_air c A z_CE, eq. 73 as printed) is
    # the sway-roll coupling in kg m, mis-used as a roll inertia; the roll term is
    # pi/4 rho_air c A z_CE^2, about ten times larger (docs/models.md "Sail added mass").
    # No extra term is set here.

point_masses:
  # Positions: ultime32's x 30/32 along the boat, heights x ~0.93.
  - {name: crew, mass: "475 kg", position: ["9.4 m", "0 m", "1.7 m"]}   # 5 sailors x 95 kg in the cockpit (crewed configuration, as ultime32)
  - {name: stores, mass: "1025 kg", position: ["13.1 m", "0 m", "0.75 m"]}   # food, water, safety gear, spares: the rest of the 14.5 t

hulls:
  # Parametric slender hulls (boats/tools/make_data.py): central hull 30 m, 2.2 m waterline
  # beam, 0.62 m canoe depth; floats 28 m, 1.6 m beam, deep V 0.66 m, their DWL 0.52 m above the
  # central hull's (ultime32's 0.55 m x 30/32). At 14.5 t the boat floats ~0.16 m above the
  # central hull's DWL, so upright at rest the floats' sterns only skim the water (0.13 m3 each,
  # 1 % of the weight; ultime32 behaves the same) and the leeward float takes load from a few
  # degrees of heel.
  - name: central
    position: ["0 m", "0 m", "0 m"]
    offsets: data/ultime30_central_offsets.csv
    lwl: "29 m"           # as ultime32: 1 m shorter than the hull (raked stem, transom overhang)
    form_factor: 0.08     # slender high-speed hull (Molland et al. 1996: 1+k = 1.06-1.10)
    residuary: &slender_rr
      # Residuary resistance per unit weight of a slender demihull, L/vol^(1/3) ~ 8.5: shape of
      # the Southampton catamaran series (Molland, Wellicome & Couser 1996) C_R, converted with
      # the hull's wetted area and volume; hump at Fn 0.5, decreasing in the planing range. The
      # hulls are ultime32's scaled by ~0.94 in every direction, so the slenderness and the
      # curve are the same.
      froude: [0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.5]
      rr_over_weight: [0.0, 0.001, 0.006, 0.020, 0.030, 0.027, 0.018, 0.012, 0.007, 0.004]
  - name: float_port
    # Float centreline at 9.62 m = 21 m / 2 - 0.88 m (the float's largest half-breadth, at the
    # deck, in its offsets): 21.0 m overall beam (Table 1). x = 1.0 m centres the 28 m float on
    # the 30 m central hull, as on ultime32.
    position: ["1.0 m", "9.62 m", "0.52 m"]
    offsets: data/ultime30_float_offsets.csv
    lwl: "27 m"           # 1 m shorter than the float, as the central hull
    form_factor: 0.08
    residuary: *slender_rr
  - name: float_starboard
    position: ["1.0 m", "-9.62 m", "0.52 m"]
    offsets: data/ultime30_float_offsets.csv
    lwl: "27 m"
    form_factor: 0.08
    residuary: *slender_rr

appendages:
  # The lifting line's table over the wetted start has the default 8 nodes a strip
  # (`immersion_nodes_per_strip`), the cut strip's wet part re-meshed: it follows AVL through
  # partial immersion (docs/models.md §4b).
  # L-foils leave the floats' bottom on their centreline (y = +-9.62 m), 2.9 m forward of the
  # total CG (ultime32: 3.1 m, x 30/32): they carry most of the weight in flight and the
  # T-rudders ~12 m aft trim the boat (pitch stability, Part III §1.4). The same choices as
  # ultime32, checked the same way (eigenvalues of the fixed-controls linearisation at 20 kn
  # TWA 120, docs/models.md "the example boat"): cant "25 deg in" (thesis Gamma > 0, Appendix A:
  # the shaft's lift under leeway pushes up, and rising loses it); tip-shaft angle 115 deg, so
  # beta - Gamma = 90 deg and the tip is level upright; fully flying at a 2.8 m ride height the
  # tip runs 0.1-0.25 m below the surface and its loss of lift as it rises (the lifting line's
  # tip law) makes the flying state stable with fixed sheets and rake.
  # Shaft 3.75 m + tip 3.4 m (ultime32's 4.0 m + 3.6 m x 30/32): the foil reaches 3.8 m below
  # the DWL at most, within the 4.5 m draught of Table 1. Chords ultime32's x 30/32. Strips: 6 per foil
  # panel, 4 per rudder panel, 6 on the board (midpoint rule; the lift slope changes < 1 %).
  # Sections: 12-14 % thick foil profiles, stall at 12 deg. Rake 3.5 deg (tip forward) sets the
  # tip's angle of attack.
  - name: foil_port
    kind: l_foil
    side: port
    root: ["15.4 m", "9.62 m", "0.0 m"]
    cant: "25 deg in"
    rake: "3.5 deg"
    retract_when_windward: true
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0065, cd2: 0.3}
    shaft: {span: "3.75 m", chord_root: "0.89 m", chord_tip: "0.80 m", thickness_ratio: 0.14, n_strips: 6}
    tip: {span: "3.4 m", chord_root: "0.80 m", chord_tip: "0.42 m", thickness_ratio: 0.12, n_strips: 6, angle: "115 deg", direction: inboard}
  - name: foil_starboard
    kind: l_foil
    side: starboard
    root: ["15.4 m", "-9.62 m", "0.0 m"]
    cant: "25 deg in"
    rake: "3.5 deg"
    retract_when_windward: true
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0065, cd2: 0.3}
    shaft: {span: "3.75 m", chord_root: "0.89 m", chord_tip: "0.80 m", thickness_ratio: 0.14, n_strips: 6}
    tip: {span: "3.4 m", chord_root: "0.80 m", chord_tip: "0.42 m", thickness_ratio: 0.12, n_strips: 6, angle: "115 deg", direction: inboard}
  # T-rudders: central one on the transom, one per float 0.6 m forward of the float's transom,
  # roots at ultime32's heights (z -0.3 m, -0.1 m: just below the transoms' bottoms); spans and
  # chords ultime32's x 30/32; elevators with 2 deg incidence, as ultime32 (its comment says why).
  - name: rudder_central
    kind: t_rudder
    root: ["0.4 m", "0 m", "-0.3 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "3.2 m", chord_root: "0.52 m", chord_tip: "0.42 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "1.9 m", chord_root: "0.39 m", chord_tip: "0.26 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  - name: rudder_port
    kind: t_rudder
    side: port
    retract_when_windward: true   # float rudders are lifted on the windward side
    root: ["1.6 m", "9.62 m", "-0.1 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "2.8 m", chord_root: "0.47 m", chord_tip: "0.38 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "1.5 m", chord_root: "0.36 m", chord_tip: "0.23 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  - name: rudder_starboard
    kind: t_rudder
    side: starboard
    retract_when_windward: true
    root: ["1.6 m", "-9.62 m", "-0.1 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "2.8 m", chord_root: "0.47 m", chord_tip: "0.38 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "1.5 m", chord_root: "0.36 m", chord_tip: "0.23 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  # Centreboard in the central hull, 1.6 m forward of the total CG (ultime32's 15.0 m x 30/32),
  # root 0.45 m below the DWL (inside the 0.62 m deep hull), 4.0 m blade: 4.45 m draught fully
  # down (Table 1: 4.5 m; ultime32's 4.4 m blade x 30/32 would give 4.6 m). Chords x 30/32.
  - name: board
    kind: board
    root: ["14.1 m", "0 m", "-0.45 m"]
    extension: 1.0
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "4.0 m", chord_root: "1.03 m", chord_tip: "0.84 m", thickness_ratio: 0.13, n_strips: 6}

sails:
  # 430 m2 upwind = 280 m2 mainsail + 150 m2 J2; 650 m2 downwind = main + 370 m2 gennaker
  # (Table 1; the main is 65 % of the upwind area, as on ultime32). Centres of effort: main 40 %
  # up a 30.4 m luff above a 2.4 m boom (ultime32's 33 m and 2.5 m x 35/38), headsails on the
  # forestay, heights and effective heights ultime32's x 35/38, x positions x 30/32. ORC VPP
  # 2013 coefficient tables (shared/reference/06).
  - name: main
    kind: main
    area: "280 m^2"
    ce: ["12.9 m", "0 m", "14.6 m"]
    coefficients: data/orc2013_main_high.csv
    effective_height: "30.4 m"
    fractionality: 1.0
  - name: j2
    kind: headsail
    area: "150 m^2"
    ce: ["20.2 m", "0 m", "10.1 m"]
    coefficients: data/orc2013_jib_high.csv
    effective_height: "22.1 m"
    fractionality: 1.0
  # J0 (the foilers' reaching/downwind headsail, see ultime32): ultime32's 330 m2 x 430/610
  # (the upwind areas), ORC 2013 code zero table, CE ultime32's scaled (x 30/32, z 35/38).
  - name: j0
    kind: headsail
    area: "230 m^2"
    ce: ["22.0 m", "0 m", "11.5 m"]
    coefficients: data/orc2013_code_zero.csv
    effective_height: "27.6 m"
    fractionality: 1.0
  - name: gennaker
    kind: downwind
    area: "370 m^2"
    ce: ["20.6 m", "0 m", "12.9 m"]
    coefficients: data/orc2013_asym_spinnaker_centreline.csv
    effective_height: "27.6 m"
    fractionality: 1.0

windage:
  # Platform (three hulls' topsides, faired beams, crew pod): ultime32's 34 m2 x 21/23 (beam)
  # = 31 m2 frontal, with ultime32's Cd 0.33 (its comment builds it from the parts), at
  # ultime32's position scaled (x 30/32, z x 35/38).
  - {name: platform, area: "31 m^2", cd: 0.33, position: ["13.1 m", "0 m", "2.3 m"]}
  # Mast and rigging: 33 m x 0.42 m (ultime32's 36 m x 0.45 m scaled; masthead at ~34 m, under
  # the 35 m air draught), Cd 0.45 (a rotating wing mast and its rigging, as ultime32),
  # centred at mid height (1 m base + 16.5 m) on the mast at x = 15.5 m (ultime32's 16.5 m
  # x 30/32).
  - {name: rig, area: "14 m^2", cd: 0.45, position: ["15.5 m", "0 m", "17.5 m"]}

sail_sets:
  upwind: [main, j2]
  reaching: [main, j0]
  downwind: [main, gennaker]

limits:
  capsize_heel: "45 deg"      # past this the windward float is far beyond recovery for a trimaran
  pitchpole_trim: "20 deg"

# How the crew sails her: ultime32's sailing limits and trimmed settings (its comment explains
# each), the rudders' and foils' ranges the same in degrees.
sailing:
  max_heel: "10 deg"
  max_windward_heel: "1 deg"
  max_leeway: "8 deg"
  min_tip_depth: 1.0
  min_elevator_depth: 1.0
  min_ride_height: "0.5 m"
  min_cavitation_margin: 0.0
  trim:
    - {name: foil_rake, controls: [foil_port.rake, foil_starboard.rake], min: "-1 deg", max: "9 deg"}
    - {name: rudder_rake, controls: [rudder_central.rake, rudder_port.rake, rudder_starboard.rake], min: "-2 deg", max: "4 deg"}
    - {name: flat, controls: [main.flat, j2.flat, j0.flat, gennaker.flat], min: 0.2, max: 1.0}
    - {name: reef, controls: [main.reef], min: 0.6, max: 1.0}
    - {name: board, controls: [board.extension], min: 0.0, max: 1.0}
