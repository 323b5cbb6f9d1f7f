# ultime32_tables — boats/ultime32.yaml with its two L-foils, three T-rudders and centreboard
# on AVL response surfaces (issue 21 items 3 and 5, docs/surfaces.md §9): the same boat, every
# line below equal to ultime32.yaml's but the name and each appendage's `model: table` and
# `table:` (tests/unit/test_surfaces_avl_cli.py checks it). The tables are not in git: build them
# (about 1 min on 2 workers, cached by geometry, so an unchanged appendage is never recomputed)
# with
#     make avl-tables        # = dvpp surfaces avl boats/ultime32.yaml --workers 2
# which writes boats/tables/ultime32/<appendage>.nc. Each table: AVL (optvl) vortex lattice of
# the wetted part with the negative free-surface image, plus the section polar's profile drag
# and the spray drag, over aoa, sideslip (+-8 deg) and immersion (dvpp.surfaces.avl).
# The appendages keep their geometry: it gives their added mass, the probe points of their
# immersion and their element axes (docs/surfaces.md §1).
# ultime32 — a 32 m foiling offshore trimaran on the published particulars of Banque Populaire IX
# (VPLP / CDK Technologies 2017; thesis Table 1, data from ultimboat.com):
#   length 32 m, beam 23 m, displacement 15 t, draught 5 m, air draught 38 m,
#   sail area 610 m2 upwind and 890 m2 downwind.
# Everything else is a plausible choice for this kind of boat, explained where it is set: no
# drawing of the real boat is public. Design frame: x forward from the central hull's transom,
# y to port, z up from the design waterline (DWL) of the central hull.
name: ultime32_tables
description: >
  32 m foiling offshore trimaran (Banque Populaire IX particulars): central hull, two floats,
  two L-foils, three T-rudders and a centreboard.

mass:
  # 15 t displacement (Table 1) = 13.4 t lightship + crew + stores below.
  lightship: "13.4 t"
  # CG 42 % of the length from the transom, as on multihulls whose foils sit just forward of the
  # CG; 1.5 m above the DWL (light platform, heavy 36 m carbon mast and wingmast rigging).
  cg: ["13.4 m", "0 m", "1.5 m"]
  # Radii of gyration: roll 0.3 x beam (mass spread into the floats and beams), pitch
  # 0.27 x length, yaw from both (usual ratios for racing trimarans).
  gyradius: ["6.8 m", "8.6 m", "10.0 m"]
  products_of_inertia: {ixy: "0 kg m^2", ixz: "0 kg m^2", iyz: "0 kg m^2"}
  added_mass: {}   # no extra term: the appendages' and the sails' are computed (below)
    # The appendages' added mass is computed from their geometry (thesis eq. 58, pi/4 rho c^2 ds
    # per wetted strip along its normal, with every coupling at the CG: docs/models.md) and
    # ADDED to the terms below. On port tack (starboard foil down, canted 25 deg in) it gives
    # heave 2.06 t and pitch 6.9e4 kg m^2, where the old hand estimate from the tip's and the
    # elevators' mean chords was 1.55 t and 6.3e4 kg m^2: the canted shaft adds sin^2(25 deg) of
    # its share. The vertical shafts, blades and board also give sway 6.9 t, roll 1.6e5 kg m^2,
    # yaw 2.1e5 kg m^2 and the couplings (e.g. heave-roll -1.2e4 kg m), computed at rest on
    # the DWL (in flight the shafts' upper parts are dry: docs/models.md §4.1).
    # The sails' added mass is also computed (eq. 73 generalised: each sail of the set a flat
    # plate pi/4 rho_air c A lumped at its CE, dvpp.elements.added_mass.sail_added_mass) and
    # added. The roll term this file used to set (pi/4 rho_air c A z_CE, eq. 73 as printed) is
    # the sway-roll coupling in kg m, mis-used as a roll inertia; the roll term is
    # pi/4 rho_air c A z_CE^2, about ten times larger (docs/models.md "Sail added mass").
    # No extra term is set here.

point_masses:
  - {name: crew, mass: "475 kg", position: ["10 m", "0 m", "1.8 m"]}   # 5 sailors x 95 kg in the cockpit
  - {name: stores, mass: "1125 kg", position: ["14 m", "0 m", "0.8 m"]}   # food, water, safety gear, spares

hulls:
  # Parametric slender hulls (boats/tools/make_data.py): central hull 32 m, 2.3 m waterline
  # beam, 0.65 m canoe depth; floats 30 m, 1.7 m beam, deep V 0.7 m, their DWL 0.55 m above the
  # central hull's: upright at rest they only skim the water (0.11 m3 each, usual for Ultimes)
  # and the leeward one takes weight from a few degrees of heel.
  - name: central
    position: ["0 m", "0 m", "0 m"]
    offsets: data/ultime32_central_offsets.csv
    lwl: "31 m"
    form_factor: 0.08     # slender high-speed hull (Molland et al. 1996: 1+k = 1.06-1.10)
    residuary: &slender_rr
      # Residuary resistance per unit weight of a slender demihull, L/vol^(1/3) ~ 8.5: shape of
      # the Southampton catamaran series (Molland, Wellicome & Couser 1996) C_R, converted with
      # the hull's wetted area and volume; hump at Fn 0.5, decreasing in the planing range.
      froude: [0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.5]
      rr_over_weight: [0.0, 0.001, 0.006, 0.020, 0.030, 0.027, 0.018, 0.012, 0.007, 0.004]
  - name: float_port
    position: ["1.0 m", "10.3 m", "0.55 m"]    # float centreline at 10.3 m: 23 m overall beam
    offsets: data/ultime32_float_offsets.csv
    lwl: "29 m"
    form_factor: 0.08
    residuary: *slender_rr
  - name: float_starboard
    position: ["1.0 m", "-10.3 m", "0.55 m"]
    offsets: data/ultime32_float_offsets.csv
    lwl: "29 m"
    form_factor: 0.08
    residuary: *slender_rr

appendages:
  # The lifting line's tables over the wetted start: the default 8 nodes a strip, as on
  # boats/ultime32.yaml (docs/models.md §4b).
  # L-foils leave the floats' bottom on their centreline (y = +-10.3 m), 3.1 m forward of the
  # CG: they carry most of the weight in flight and the T-rudders 13-15 m aft trim the boat
  # (pitch stability, Part III §1.4). Each choice below was checked with the eigenvalues of the
  # fixed-controls linearisation at 20 kn TWA 120 (dvpp modes; docs/models.md, "the example
  # boat"):
  # - cant "25 deg in" (thesis Gamma = +25 deg, Appendix A, docs/conventions.md): the shaft's
  #   lower end is inboard of its root, so its lift under leeway pushes up and the shaft area
  #   lost when the boat rises is lift lost (the Fy/Fz coupling of Part III §1.5). Canted out
  #   (the previous geometry) every flying state was unstable;
  # - tip-shaft angle beta = 115 deg: beta - Gamma = 90 deg, the tip is level upright and its
  #   side force is zero (no drift penalty, Part III §2.1);
  # - the flight ride height (docs/models.md): at 2.8 m of central-hull clearance the tip flies
  #   0.2-0.3 m (a third of its chord) below the surface, where it loses lift as it rises
  #   (the tip law of the lifting line). That stiffness is what makes the flying state stable
  #   with fixed sheets and rake: with the tip deeper (ride height 2.4 m and below) the
  #   speed-heave and heave-roll-sway couplings win and a real eigenvalue turns positive.
  # Shaft 4.0 m + tip 3.6 m keep the draught within the 5 m of Table 1 upright at rest (the
  # canted shaft reaches 3.6 m below its root). Strips: 6 per foil panel, 4 per rudder panel,
  # 6 on the board (the lifting line solves 3 sub-strips per strip, docs/models.md §4b).
  # Sections: 12-14 % thick foil profiles, stall at 12 deg. Rake 3.5 deg (tip forward) sets the
  # tip's angle of attack.
  - name: foil_port
    kind: l_foil
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/foil_port.nc
    side: port
    root: ["16.5 m", "10.3 m", "0.0 m"]
    cant: "25 deg in"
    rake: "3.5 deg"
    retract_when_windward: true
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0065, cd2: 0.3}
    shaft: {span: "4.0 m", chord_root: "0.95 m", chord_tip: "0.85 m", thickness_ratio: 0.14, n_strips: 6}
    tip: {span: "3.6 m", chord_root: "0.85 m", chord_tip: "0.45 m", thickness_ratio: 0.12, n_strips: 6, angle: "115 deg", direction: inboard}
  - name: foil_starboard
    kind: l_foil
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/foil_starboard.nc
    side: starboard
    root: ["16.5 m", "-10.3 m", "0.0 m"]
    cant: "25 deg in"
    rake: "3.5 deg"
    retract_when_windward: true
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.0065, cd2: 0.3}
    shaft: {span: "4.0 m", chord_root: "0.95 m", chord_tip: "0.85 m", thickness_ratio: 0.14, n_strips: 6}
    tip: {span: "3.6 m", chord_root: "0.85 m", chord_tip: "0.45 m", thickness_ratio: 0.12, n_strips: 6, angle: "115 deg", direction: inboard}
  # T-rudders: central one on the transom, one per float. Elevators with 2 deg incidence (was 1
  # deg): with the crew's rudder rake of -2..4 deg the elevators reach their 4-6 deg of lift in
  # flight at 25-30 kn without the hull pitching bow up for them (issue 19's redesign).
  - name: rudder_central
    kind: t_rudder
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/rudder_central.nc
    root: ["0.4 m", "0 m", "-0.3 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "3.4 m", chord_root: "0.55 m", chord_tip: "0.45 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "2.0 m", chord_root: "0.42 m", chord_tip: "0.28 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  - name: rudder_port
    kind: t_rudder
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/rudder_port.nc
    side: port
    retract_when_windward: true   # float rudders are lifted on the windward side
    root: ["1.6 m", "10.3 m", "-0.1 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "3.0 m", chord_root: "0.5 m", chord_tip: "0.4 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "1.6 m", chord_root: "0.38 m", chord_tip: "0.25 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  - name: rudder_starboard
    kind: t_rudder
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/rudder_starboard.nc
    side: starboard
    retract_when_windward: true
    root: ["1.6 m", "-10.3 m", "-0.1 m"]
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "3.0 m", chord_root: "0.5 m", chord_tip: "0.4 m", thickness_ratio: 0.13, n_strips: 4}
    elevator: {span: "1.6 m", chord_root: "0.38 m", chord_tip: "0.25 m", thickness_ratio: 0.12, n_strips: 4, incidence: "2 deg"}
  # Centreboard in the central hull, 4.4 m below the hull: 4.9 m draught fully down (Table 1: 5 m).
  - name: board
    kind: board
    model: table          # AVL surface: make avl-tables (dvpp surfaces avl)
    table: tables/ultime32/board.nc
    root: ["15.0 m", "0 m", "-0.5 m"]
    extension: 1.0
    section: {lift_slope: 6.0, stall_angle: "12 deg", cd0: 0.007, cd2: 0.3}
    blade: {span: "4.4 m", chord_root: "1.1 m", chord_tip: "0.9 m", thickness_ratio: 0.13, n_strips: 6}

sails:
  # 610 m2 upwind = 400 m2 mainsail + 210 m2 J2; 890 m2 downwind = main + 490 m2 gennaker
  # (Table 1). Centres of effort: main 40 % up a 33 m luff above a 2.5 m boom, headsails on the
  # forestay. ORC VPP 2013 coefficient tables (shared/reference/06).
  # The J0 is the foilers' reaching and downwind headsail (a code zero on a furler at the bow):
  # flying at 35-45 kn their apparent wind stays at AWA 15-35 deg even at TWA 150, where a
  # gennaker's table has no lift (ORC's asymmetric spinnaker: c_l 0.03 at AWA 28 deg). 330 m2 is
  # a plausible choice between the J2 and the gennaker (no public figure); its table is ORC
  # 2013's code zero, valid from AWA 7 deg; CE at a third of a 34 m luff from the bow.
  - name: main
    kind: main
    area: "400 m^2"
    ce: ["13.8 m", "0 m", "15.5 m"]
    coefficients: data/orc2013_main_high.csv
    effective_height: "33 m"
    fractionality: 1.0
  - name: j2
    kind: headsail
    area: "210 m^2"
    ce: ["21.5 m", "0 m", "11.0 m"]
    coefficients: data/orc2013_jib_high.csv
    effective_height: "24 m"
    fractionality: 1.0
  - name: j0
    kind: headsail
    area: "330 m^2"
    ce: ["23.5 m", "0 m", "12.5 m"]
    coefficients: data/orc2013_code_zero.csv
    effective_height: "30 m"
    fractionality: 1.0
  - name: gennaker
    kind: downwind
    area: "490 m^2"
    ce: ["22.0 m", "0 m", "14.0 m"]
    coefficients: data/orc2013_asym_spinnaker_centreline.csv
    effective_height: "30 m"
    fractionality: 1.0

windage:
  # Platform, from its parts (frontal areas; drag coefficients from Hoerner, Fluid-Dynamic
  # Drag, 1965, ch. 3 and 10): two beams, 2 x 21 m between the hulls x 0.5 m deep, faired
  # (streamlined sections, Cd ~0.25: CdA 5.3 m2); the three hulls' topsides, 2.3 m x 2.2 m and
  # 2 x 1.7 m x 2.3 m with the crew pod (rounded bluff bodies, Cd ~0.45: CdA 5.8 m2). 34 m2 at
  # Cd 0.33 is that CdA of 11.1 m2. (The Ultimes' platforms are faired for flight: "very
  # carefully studied platform aerodynamics", Gitana 17. The earlier bluff-body 30 m2 x Cd 0.7
  # made 40 % of the drag upwind, where the apparent wind is 35-40 kn.)
  - {name: platform, area: "34 m^2", cd: 0.33, position: ["14 m", "0 m", "2.5 m"]}
  # Mast and rigging: 36 m x 0.45 m = 16 m2. The wing mast rotates into the flow (a thick
  # streamlined section, Cd ~0.2: 3.2 m2) and the shrouds, stays and running backstays, about
  # 3.2 m2 of 10-20 mm lines, add Cd 1.2 (3.9 m2): CdA 7.1 m2, Cd 0.45 on the mast's 16 m2
  # (was 0.9, a fixed bluff section).
  - {name: rig, area: "16 m^2", cd: 0.45, position: ["16.5 m", "0 m", "19 m"]}

sail_sets:
  upwind: [main, j2]
  reaching: [main, j0]
  downwind: [main, gennaker]

limits:
  capsize_heel: "45 deg"      # past this the windward float is far beyond recovery for a trimaran
  pitchpole_trim: "20 deg"

# How the crew sails her (dvpp.equilibrium.trim, `--adjust crew`; docs/models.md "Trim like a
# crew"). The 32 m trimarans are sailed at 5-10 deg of heel, on the leeward float or flying:
# 10 deg is the limit here; a float flying to windward is allowed 1 deg of windward heel; the
# leeward L-foil's tip and every wet elevator at least one chord under the surface (nearer,
# a foil ventilates: issue 19), and no wet strip cavitating (its cavitation number above its
# inception number: dvpp.equilibrium.cavitation; the 14 % shaft and 12 % tip reach inception
# at 46-48 kn, the speed barrier of the foilers); in flight the central hull at least 0.5 m
# clear of the water ("To fly 50 cm above the water is enough", S. Josse on Gitana 17, Yachting
# World, January 2018: without it the optimum skims at 1-5 cm, deepest foils). Trimmed: the L-foils' rake (one value for
# both, -1 to 9 deg: the windward one is raised anyway; 9 deg leaves 3 deg of margin to the
# section's 12 deg
# stall, and upwind in 16 kn the foil needs 8 deg to fly at 25 kn), the three T-rudders' rake
# together (-2 to 4 deg), the sheets (flat, one value for every sail of the set), the
# mainsail's reef, and the centreboard's extension (0: fully raised; the crew raises it in
# flight, so that the leeward L-foil's shaft carries the side force: with the board fully
# down it took 39 kN of the 70 kN at 47 kn).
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
