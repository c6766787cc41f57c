# DFAL18 gust and maneuver response of the D270A during blade folding at 175 kt (AFFDL-TR-71-7 IV.A.6, Figures
# 86-87). The structure is examples/d270a/folding.yaml's `folding:` section (read from there; its header lists
# its sources and assumptions). Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# From the report:
#   175 kt airspeed (Figure 86 caption, l. 3360); 25-wing-chord 1-cosine vertical gust and a sharp-edged gust
#     (l. 3055); 50 ft/s gust (MIL-A-8860 requirement, l. 3065, 3528); rigid-body vertical motion of the fuselage
#     included, pitching neglected (l. 3055); gross weight 66,000 lb (IV.B: "66,000-pound gross weight FPR", l. 3496);
#   fold hinge lug limit bending moment 2.2e6 in-lb (l. 3049); roots above 200 Hz dropped (eq. 211 notes).
# NOT GIVEN in the report, assumed (say so in any result):
#   wing root limit bending moment 3.0e7 in-lb (no number in the report; the report says only that the wing root
#     becomes critical past 20 deg fold, l. 3051) -- its limit gust is illustrative only;
#   steady (1 g) loads at the stations 0 (only increments are computed, as DFAL18 itself, l. 2134);
#   the wing chord of the gust length: the root chord 157 in; sea-level density;
#   blade lift-curve slope not reduced with fold angle (the measured variation, l. 3059, is not available).
title: D270A folding gust response at 175 kt (reconstructed structure; see folding.yaml)
units: in-lbf-s
gust:
  folding_case: folding.yaml
  fold_angles_deg: [0, 15, 30, 45, 60, 75, 90]
  airspeeds: [3544.4]            # 175 kt
  density: 1.1463e-7
  modal_basis: 20
  shapes: [one_minus_cosine, sharp_edged]
  amplitude: 600                 # 50 ft/s
  gust_chords: 25                # of the wing's root chord (aircraft.yaml)
  methods: [transfer_function, state_space]
  transfer_function: {roots: pk, cutoff_hz: 200, pole_zero_tolerance: 0.01}
  aircraft: {weight: 66000, rigid_body_vertical: true}
  maneuver: true
  maneuver_load_factors: [1, 1.5, 2]  # tip deflections at Table VI's n = 1 and 2 and Table VIII's 1.5 (n x the 1-g state)
  loads:
    - {name: fold hinge lug blade 1, element: blade 1 element 1, end: i, quantity: bending, allowable: 2.2e6}
    - {name: fold hinge lug blade 2, element: blade 2 element 1, end: i, quantity: bending, allowable: 2.2e6}
    - {name: fold hinge lug blade 3, element: blade 3 element 1, end: i, quantity: bending, allowable: 2.2e6}
    - {name: wing root, element: wing element 1, end: i, quantity: bending_normal, allowable: 3.0e7}
    - {name: wing station 2, element: wing element 3, end: i, quantity: bending_normal, report_method: true}
    # Control-system (pitch-link) load: the moment about the axis of the flexible feathering spring, here the
    # outboard one (the D270A's spindle outboard of the fold hinge, l. 3049). No allowable: the report gives none
    # (gust_alternate_fold_hinge.yaml, docs/VALIDATION.md Figure 108).
    - {name: pitch link blade 1, element: blade 1 element 1, end: i, quantity: control}
    - {name: pitch link blade 2, element: blade 2 element 1, end: i, quantity: control}
    - {name: pitch link blade 3, element: blade 3 element 1, end: i, quantity: control}
