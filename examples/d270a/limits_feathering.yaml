# Gust and maneuver limits of the D270A during blade feathering at 175 kt (AFFDL-TR-71-7 IV.A.6, the feathering
# half of Figures 86-87; the folding half is gust.yaml). The model is featherstop_feather_1s.yaml's (aircraft.yaml's
# rotor and airframe, flapping locked, its tolerances and sampling), run at constant rpm. Line numbers refer to
# shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# From the report:
#   ARAP06 at constant rpm, rpm varied from 0 to 80 % of hover rpm; aircraft in unaccelerated flight for the gusts;
#     the allowable limit load defines the limit gust; for maneuvers the wing and shaft angles of attack adjusted to
#     provide the required lift, a fatigue oscillatory load limit defines the maneuver limit (l. 3057);
#   a 25-wing-chord 1-cosine vertical gust (l. 3055); 50 ft/s required (l. 3065); 175 kt (Figure 86, l. 3360);
#   "A sharp edged gust was also investigated; the loads imposed were about 15 percent higher" (l. 3055): the
#     sharp-edged gust of the same amplitude beside the 1-cosine one (sharp_edged);
#   the fold hinge lug governs; limit bending moment 2.2e6 in-lb, nonrotating (l. 3049); fold hinge at 26.75 in
#     (Table II-I, aircraft.yaml);
#   the oscillatory schedule: endurance limit 16,000 psi between 80 and 40 % hover rpm, 30,000 psi (10^4 cycles)
#     at 20 %, the static limit at 0 rpm (l. 3069);
#   hover rpm 314 (100 % helicopter tip speed 822 ft/s on the 25-ft radius, Table II-I l. 3902, three-view
#     "283-314 RPM"); gross weight 66,000 lb (Table VII).
# NOT GIVEN in the report, assumed (say so in any result):
#   the stresses turned into lug moments in proportion to the 2.2e6 in-lb limit moment, read as the ultimate
#     130,000 psi over the usual 1.5 ultimate factor (86,667 psi): 16,000 psi -> 4.06e5, 30,000 psi -> 7.62e5 in-lb;
#     linear between the report's rpm points;
#   the collective at each rpm: the windmilling one (zero rotor torque; the collective a slow feathering passes
#     through at that rpm; at 0 rpm zero aerodynamic torque at rest, the feathered pitch);
#   the gust's wing chord: the root chord 157 in (aircraft.yaml), as gust.yaml;
#   no rigid-body plunge of the aircraft (the airframe modes are the report's elastic ones): no plunge relief,
#     although the report included the fuselage's vertical motion (l. 3055); with it (the free-free elastic
#     fuselage and wing_pylon.rigid_body_modes): elastic_fuselage/study_limits_plunge_relief.yaml (docs/THEORY.md,
#     Feathering limits);
#   load factor 2 for the maneuver trim (the increments are scaled linearly to the limit); the push-over limit
#     (n < 1, push_over) from the same trim's load per g, the search run at angles below the 1-g one; the report
#     gives only the pull-up side (l. 3057).
units: in-lbf-s
title: D270A gust and maneuver limits during feathering at 175 kt
limits:
  featherstop_case: featherstop_feather_1s.yaml
  hover_rpm: 314
  rpm_percent: [0, 20, 40, 60, 80]
  load_station_radius: 26.75     # the fold hinge
  amplitude: 600                 # 50 ft/s, the gust run's size
  gust_chords: 25                # of the wing's root chord (aircraft.yaml)
  linearity_ratio: 0.5           # the second gust run at 25 ft/s
  settle_time: 0.5
  ring_time: 1.0
  aircraft: {weight: 66000}
  load_factor: 2
  push_over: true                # the limit load factor below 1 as well
  sharp_edged: true              # a sharp-edged gust of the same amplitude beside the 1-cosine one
  allowable: {values: 2.2e6}     # the limit load (static strength), every rpm
  maneuver_allowable: {rpm_percent: [0, 20, 40, 80], values: [2.2e6, 7.62e5, 4.06e5, 4.06e5]}
