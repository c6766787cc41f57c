# The D270A with an elastic beam fuselage, a derived aircraft file: examples/d270a/aircraft.yaml (the D270A,
# DL 16.8: every source and assumption of the wing, pylon and rotor in its header) with its rigid fuselage
# replaced. FIGURE II-4 (the D270A fuselage stiffness and mass distribution) IS LOST: THIS IS A RECONSTRUCTION
# from Appendix II's text. Written by scripts/make_fuselage_deck.py (change it there; it prints the derivation).
# Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt. Whole-aircraft values (the semispan model
# carries half of each). Stations are fuselage stations (in, aft positive).
#
# FROM THE REPORT: semi-monocoque, 72 ft long, circular 10 ft diameter, 7075-T6 skins, zee frames on 18-in
#   centres, zee stringers every 9 deg (40 around), strength set by flight gust and landing loads (l. 4089-4093);
#   fuselage station 0 is 130 in ahead of the nose (l. 3936): nose FS 130, aft end FS 994; conversion
#   axis FS 526 (l. 3997); horizontal and vertical tail 1/4 MAC at FS 1004.5 and 954 (l. 3961, 3948), areas 250
#   and 205 ft^2 (l. 3957, 3941), the horizontal tail at about the fin's midspan (l. 4069); gross weight 66,000 lb,
#   empty 43,505, crew 1,200, oil and trapped fuel 624 (l. 4166-4169; Table VII l. 3139 gives empty 44,900, not
#   used: the gross weight fixes the total); airplane limit load factor 3.0 g (l. 4009), sink speed 12 ft/s (l. 4014).
# MASS (total fixed by the base deck): the fuselage group is the base deck's rigid fuselage, 66,000 lb less the
#   wing, pylons, rotors and engines typed there (2 x 10453.5 lb) = 45093 lb,
#   so the aircraft still weighs 66,000 lb. Split (statistical group weights: Raymer, Aircraft Design: A
#   Conceptual Approach, Table 15.2, transport: fuselage 5.0 lb/ft^2 of wetted area, tails 5.5 lb/ft^2):
#   fuselage structure 10181 lb (wetted area 2036 ft^2 of the profile below), distributed with the
#   local perimeter; empennage 2502.5 lb (horizontal 1375.0, vertical 1127.5) lumped at FS 981.7
#   (the area-weighted 1/4 MACs); crew 1,200 lb spread over the cockpit FS 180-280; the rest,
#   31210 lb (systems and landing gear 9915 lb = empty weight in the fuselage 22598 - structure -
#   empennage; fuel, payload, oil and trapped fuel 21295 lb), as two uniform blocks: forward equipment
#   2563 lb over FS 130-280 (avionics, nose gear) and the cabin 28646 lb over FS 280-754. Their split
#   puts the hover cg on the conversion axis, FS 526 (a tilt rotor's hover trim: the thrust line passes through
#   the conversion axis with the mast vertical; wing group at FS 529.0 in hover): fuselage group cg FS
#   524.5; in airplane mode (rotors 122 in forward) the aircraft cg is FS 510.3 (22 % MAC), the
#   cg_station below. Block edges are linear ramps of +-20 in (same integral). Table integral 42590 lb
#   + empennage = 45093 lb (the FE model's 20 midpoint-sampled elements: 45188 lb).
# STIFFNESS: thin-walled circular section, I = pi R^3 t_eff (skin) plus the 40 stringers (40 A_s R^2 / 2 =
#   pi R^3 x 40 A_s / (2 pi R)), E = 10.3e6 psi, G = 3.9e6 psi, 0.101 lb/in^3 (7075-T6, MIL-HDBK-5). Assumed
#   minimum-gauge construction: skin 0.040 in (transport practice; the Boeing 737's fuselage skin is 0.036-0.040
#   in), stringers 0.12 in^2 (a 0.050-in zee, 0.9-in web, 0.75-in flanges): t_eff = 0.040 + 40 x 0.12 / (2 pi 60)
#   = 0.0527 in on the cylinder, EI = 10.3e6 pi 60^3 0.0527 = 3.686e+11 lb-in^2 (vertical and lateral: circular);
#   GJ = G 2 pi R^3 t_skin (the skin carries the shear) = 2.117e+11 (cutouts, which lower it, not modelled).
#   Sizing check (strength by gust and landing loads, l. 4093): ultimate = 1.5 x limit; allowable 45 ksi for
#   the stiffened shell in compression (assumed: crippling below F_cy = 70 ksi); t_req = M_ult / (pi R^2 sigma).
#   Limit cases: (a) 3.0 g on the fuselage's own weight with the wing as support (M at the wing station
#   9.44e+06 lb-in aft); (b) 1 g plus a 50-ft/s gust on the horizontal tail at 340 kt (Table II-II's best-range
#   speed, given at altitude) with sea-level density (conservative), 1/2 rho V U a_t S_t = 34810 lb with a_t = 4.08 /rad (AR 4.5), no alleviation:
#   1.86e+07 lb-in; landing (12 ft/s, an assumed 15-in stroke at 80 % efficiency, 2/3 of the weight on the
#   rotors) gives 2.57 g, below (a). The largest t_req is 0.0548 in, at the wing station in case (b) (with a
#   typical gust alleviation factor of 0.8: 0.0439), falling to 0.0281 at FS 754 and 0.0043 at FS 300:
#   the minimum-gauge shell meets the sizing cases within 4 % and is kept everywhere (R^3 scaling in the nose and
#   tail cones, the 40 stringers kept). The shell (skin, stringers, frames of 0.25 in^2 on 18 in) weighs
#   2.54 lb/in on the cylinder, 19 % of the statistical structure (13.09 lb/in; the rest:
#   floor, bulkheads, doors, ramp, fittings).
# ASSUMED (the report is silent): radius profile (FS: R in) 130: 15, 160: 40, 190: 52, 220: 58, 250: 60, 754: 60,
#   814: 52.5, 874: 45, 934: 37.5, 994: 30 (a blunt 1.2-D nose fairing, the 10-ft cylinder, a 2.4-D tail cone
#   to a 5-ft end under the fin, whose root runs to about FS 1055); crew station FS 230 (pilot seat 100 in aft
#   of the nose; the inboard profile, Figure II-6, is lost); wing station FS 560.27: the base deck's conversion
#   axis (6.2 in aft of its tip elastic axis, the tip 40.47 in ahead of the root on the forward-swept axis)
#   at its Table II-I FS 526 (the planform's root chord at 30 % would give FS 547.6); roll inertia per length:
#   structure on the skin radius, the rest a uniform disc
#   (R^2 / 2); empennage inertias of slender surfaces about the empennage cg (roll 5.956e+04, pitch 2.28e+04,
#   yaw 5.94e+04 lbf*s^2*in); the program puts the fuselage axis, the wing root and the empennage cg at one
#   height (a high wing: the root elastic axis near WL 187, about 60 in above a fuselage axis near WL 125; the
#   empennage cg at WL 296, about 170 in above it:
#   not modelled), no shear deformation or rotary inertia.
# HORIZONTAL TAIL (the feather-stop's tail airload on the modes in a case with rigid-body modes; not used by the modes): area
#   250 ft^2 = 36000 in^2 (l. 3957), lift slope 4.08 /rad (Helmbold, AR 4.5, as the sizing above), downwash
#   gradient 0.49 = 2 a_w / (pi A_w) (the far-field value of an elliptic wing, an upper bound at the tail; wing
#   AR 5.85 from the 64.25-ft span between rotor centrelines and 706 ft^2, Table VII l. 3144-3145, a_w 4.49 /rad by Helmbold),
#   at the empennage station (its own 1/4 MAC at FS 1004.5 not modelled: 23 in further aft).
units: in-lbf-s
title: D270A with a reconstructed elastic fuselage (DL 16.8)
aircraft: ../aircraft.yaml
overrides:
  airframe.name: D270A (DL 16.8), elastic fuselage, symmetric
  airframe.fuselage:              # replaces the base's rigid fuselage (weight 45093 lb and its inertias)
    elastic:
      sections:
        columns: [station, ei_vertical, ei_lateral, gj, weight_per_length, roll_inertia]
        rows:
        - [130, 9.93e+09, 9.93e+09, 3.308e+09, 20.362, 6.887]
        - [160, 1.224e+11, 1.224e+11, 6.273e+10, 25.816, 71.57]
        - [190, 2.488e+11, 2.488e+11, 1.378e+11, 37.434, 170.8]
        - [200, 2.759e+11, 2.759e+11, 1.543e+11, 40.87, 198.8]
        - [220, 3.357e+11, 3.357e+11, 1.912e+11, 41.743, 237]
        - [250, 3.686e+11, 3.686e+11, 2.117e+11, 42.179, 257.7]
        - [260, 3.686e+11, 3.686e+11, 2.117e+11, 42.179, 257.7]
        - [300, 3.686e+11, 3.686e+11, 2.117e+11, 73.525, 403.8]
        - [734, 3.686e+11, 3.686e+11, 2.117e+11, 73.525, 403.8]
        - [754, 3.686e+11, 3.686e+11, 2.117e+11, 43.308, 262.9]
        - [774, 3.278e+11, 3.278e+11, 1.863e+11, 12.545, 107.4]
        - [814, 2.554e+11, 2.554e+11, 1.418e+11, 11.454, 81.77]
        - [874, 1.68e+11, 1.68e+11, 8.932e+10, 9.8175, 51.49]
        - [934, 1.03e+11, 1.03e+11, 5.169e+10, 8.1812, 29.8]
        - [994, 5.72e+10, 5.72e+10, 2.646e+10, 6.545, 15.26]
      wing_station: 560.27
      crew_station: 230
      cg_station: 510.3
      empennage: {station: 981.7, weight: 2502.5, roll_inertia: 5.956e+04,
                  pitch_inertia: 2.28e+04, yaw_inertia: 5.94e+04,
                  horizontal_tail: {area: 36000, lift_slope: 4.083, downwash_gradient: 0.49}}
