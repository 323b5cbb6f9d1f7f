# yd41_delft — boats/yd41.yaml with its canoe body on a response surface fitted to the
# Delft Systematic Yacht Hull Series tank data (boats/tools/yd41_delft.py; docs/surfaces.md).
# Everything else as boats/yd41.yaml, whose notes follow.
# yd41 — the YD-41 of Larsson & Eliasson (Principles of Yacht Design) as python-vpp 1.0 models it
# (marinlauber/Python-VPP runVPP.py; shared/reference/08_yd41): a 12.5 m cruiser-racer, LWL
# 11.90 m, BWL 3.18 m, canoe draught 0.40 m, canoe volume 6.05 m3, 6500 kg, draught 2.30 m, keel,
# rudder, main + jib + asymmetric kite. A monohull to compare side by side with python-vpp
# (bench/peers/run_peers.py, docs/polars.md). Every number below names its source; where
# python-vpp has no geometry (positions), the choice is explained.
# Design frame: x forward from the aft end of the design waterline, y to port, z up from the DWL.
name: yd41_delft
description: >
  YD-41 (Larsson & Eliasson) monohull as modelled by python-vpp 1.0: DSYHS canoe body from the
  published particulars, fin keel, spade rudder, ORC main / jib / asymmetric kite tables.

mass:
  # 6500 kg in all (python-vpp Mass) = 6279 kg lightship + the 221 kg crew point below.
  lightship: "6279 kg"
  # Whole-boat CG (lightship + crew): x over the canoe body's LCB (5.534 m from the aft end of
  # the DWL, boats/tools/yd41_offsets.py, assumed 3.5 % LWL aft of midship) for zero trim;
  # z 0.0749 m above the DWL, the height that fits python-vpp's GZ curve at 10/20/30 deg
  # (boats/tools/yd41_offsets.py ZG; tests/validation/test_yd41_hull.py). The lightship CG is
  # that less the crew: x (6500 x 5.534 - 221 x 5.0) / 6279, z (6500 x 0.0749 - 221 x 1.2) / 6279.
  cg: ["5.553 m", "0 m", "0.0353 m"]
  # Radii of gyration of a monohull (Larsson & Eliasson ch. 11 typical ratios): roll 0.34 BOA,
  # pitch and yaw 0.25-0.26 LOA (python-vpp is 3-DOF and has no inertia).
  gyradius: ["1.43 m", "3.1 m", "3.25 m"]

point_masses:
  # python-vpp's crew righting moment is carm (cw + 0.7 bmax bdwt) cos(heel) = 3.56 m x 1159 kg
  # = 4126, used as N m (python_vpp/YachtMod.py _get_RmC has no g: 420.6 kg m), ramped in from
  # 2.5 to 7.5 deg. The same moment from a mass on the windward rail (port: the windward side on
  # port tack, dvpp's default tack): 221 kg x 1.9 m = 420 kg m, at deck height 1.2 m. On
  # starboard tack this crew would sit to leeward: run this boat on port tack.
  - {name: crew, mass: "221 kg", position: ["5.0 m", "1.9 m", "1.2 m"]}

hulls:
  # Canoe body generated from the particulars (boats/tools/yd41_offsets.py; Cp 0.484, Cm 0.824,
  # volume 6.03 m3, wetted area 27.6 m2, checked in tests/validation/test_yd41_hull.py).
  - name: canoe
    position: ["0 m", "0 m", "0 m"]
    offsets: data/yd41_canoe_offsets.csv
    lwl: "11.9 m"
    dynamic_lift: none      # a displacement hull (Fn < 0.6): no planing lift
    # Friction: dvpp applies ITTC-57 on Re = U LWL; python-vpp applies 1.05 x its 0.066 /
    # (log Re - 2.03)^2 line on 0.85 LWL (HydroMod._get_Rv). 1 + k = 1.08 on LWL gives the same
    # viscous resistance within ~1 % over Re 1e7-6e7 (0.85 LWL -> LWL lowers Cf by ~3 %).
    # Hydrodynamics from towing-tank data (issue 21 item 4; docs/surfaces.md): resistance vs
    # speed fitted by `dvpp surfaces fit` to the measured Rr of the nearest Delft series model
    # scaled to this canoe body, plus ITTC-57 friction (boats/tools/yd41_delft.py, which
    # rebuilds the table). Upright, zero-leeway data: no hull side force or moments; the
    # hydrostatics stay the offsets'.
    model: table
    table: data/yd41_canoe_delft.csv
    interpolation: monotone_cubic
    out_of_domain: extrapolate_linear

appendages:
  # Keel: python-vpp Keel(Cu=1.00, Cl=0.78, Span=1.90), 20 % thick (its Keel Tc_ratio); root
  # quarter chord on the canoe body's bottom (z -0.40 m) just forward of the CG, so the tip
  # reaches the 2.30 m draught. Section: 2 pi x 0.9 (thick section), stall 14 deg; cd0 0.0104
  # = 2 x ITTC Cf(Re 2e6) x 1.31 (python-vpp's keel form factor for t/c 0.20).
  - name: keel
    kind: board
    root: ["5.9 m", "0 m", "-0.40 m"]
    section: {lift_slope: 5.65, stall_angle: "14 deg", cd0: 0.0104, cd2: 0.3}
    blade: {span: "1.90 m", chord_root: "1.00 m", chord_tip: "0.78 m", thickness_ratio: 0.20, n_strips: 6}
  # Rudder: python-vpp Rudder(Cu=0.48, Cl=0.22, Span=1.15), 10 % thick (its Tc_ratio); stock
  # 0.5 m forward of the aft end of the DWL, root 0.1 m below the DWL (the canoe body is
  # shallow there). cd0 0.0104 = 2 x Cf(Re 1.3e6) x 1.21 (python-vpp's rudder form factor).
  - name: rudder
    kind: board
    root: ["0.5 m", "0 m", "-0.10 m"]
    section: {lift_slope: 5.9, stall_angle: "14 deg", cd0: 0.0104, cd2: 0.3}
    blade: {span: "1.15 m", chord_root: "0.48 m", chord_tip: "0.22 m", thickness_ratio: 0.10, n_strips: 4}

sails:
  # python-vpp's sail plan (runVPP.py): main P 16.6, E 5.6, roach 0.1, BAD 1.0; jib I 16.2,
  # J 5.1, LPG 5.4, HBI 1.8; kite A2 150 m2, its CE 9.55 m above the HBI. Areas and CE heights
  # as python-vpp computes them (SailMod): main 0.5 P E (1 + roach) = 51.1 m2, CE 1.8 + P/3
  # (1 + roach) + BAD = 8.89 m; jib 0.5 I max(J, LPG) = 43.7 m2, CE 1.8 + I/3 = 7.20 m; kite CE
  # 1.8 + 9.55 = 11.35 m. CE x: mast at 7.0 m, forestay at 12.1 m (J 5.1 m ahead): main CE E/3
  # aft of the mast; jib CE on its luff at the CE height less LPG/3; kite 1.5 m aft of the stem.
  # Coefficients: python-vpp's ORC "high" tables (boats/data/yd41_*_pythonvpp.csv from
  # shared/reference/06_sail_coefficients/pythonvpp_*.dat, boats/tools/yd41_data.py).
  # Effective height (b + HBI) x eff_span_corr x kheff = (17.6 + 1.8) x 1.064 x 1.127 = 23.3 m
  # for main and jib (ORC 2013 eq. 38 as python-vpp AeroMod; kheff at AWA 29 deg: python-vpp
  # varies it with AWA, 0.80-1.22, dvpp holds it); kite (tf + HBI) = 19.4 m.
  # Fractionality I / (P + BAD) = 16.2 / 17.6 = 0.92 (python-vpp AeroMod._measure_sails).
  - name: main
    kind: main
    area: "51.1 m^2"
    ce: ["5.13 m", "0 m", "8.89 m"]
    coefficients: data/yd41_main_pythonvpp.csv
    effective_height: "23.3 m"
    fractionality: 0.92
  - name: jib
    kind: headsail
    area: "43.7 m^2"
    ce: ["8.6 m", "0 m", "7.20 m"]
    coefficients: data/yd41_jib_pythonvpp.csv
    effective_height: "23.3 m"
    fractionality: 0.92
  - name: kite
    kind: downwind
    area: "150 m^2"
    ce: ["10.6 m", "0 m", "11.35 m"]
    coefficients: data/yd41_kite_pythonvpp.csv
    effective_height: "19.4 m"
    fractionality: 0.92

windage:
  # python-vpp's hull windage (AeroMod): 0.816 x its reference area fbav x BOA head on
  # (fbav = 0.625 x 1.5 + 0.375 x 1.5 m), at half the mean freeboard. python-vpp has no
  # separate mast windage.
  - {name: hull, area: "6.3 m^2", cd: 0.816, position: ["6.0 m", "0 m", "0.75 m"]}

sail_sets:
  upwind: [main, jib]
  downwind: [main, kite]

limits:
  capsize_heel: "70 deg"    # a ballasted monohull: dvpp's default
  pitchpole_trim: "30 deg"

# How the crew sails her (dvpp.equilibrium.trim, `--adjust crew`; docs/models.md "Trim like a
# crew"): heel held at 35 deg at most, python-vpp 1.0's own limit (VPPMod.set_analysis,
# phi_max = 35 deg), so that the two programmes' polars compare like with like; the sheets
# (flat, one value for every sail) and the mainsail's reef trimmed (flat 0.3-1 here: below a
# third of its lift a sail is luffing, not trimmed).
sailing:
  max_heel: "35 deg"
  max_windward_heel: "10 deg"   # deep downwind under the kite she is sailed a little to windward
  trim:
    - {name: flat, controls: [main.flat, jib.flat, kite.flat], min: 0.3, max: 1.0}
    - {name: reef, controls: [main.reef], min: 0.6, max: 1.0}
