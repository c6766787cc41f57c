# Study: blade tip deflections and fold hinge loads in a 50-ft/s gust while folding, hingeless soft-inplane versus the
# gimballed D270A (report IV.B.2.d, Table VIII, l. 3177: "The calculated blade tip deflections for several gust and
# maneuver conditions are given in Table VIII and are large compared to those for the gimbaled semirigid type ... The
# associated fold hinge loads are somewhat lower, due to the relieving effect of the blade motion"; Table VIII folding,
# 50-fps gust: in-plane 153.0, out-of-plane 47.8 in; Table VI (the D270A): 19.4 and 7.6 in). Baseline: ../gust.yaml
# (the D270A's DFAL18 gust response at 175 kt: 50 ft/s, 25-chord 1-cosine and sharp-edged gusts, transfer-function and
# state-space methods; its assumptions), zero fold only (the largest in-plane deflections of both decks; Table VIII
# does not say at which fold angle); the hingeless case takes the folding structure of ../hingeless/folding.yaml.
# Collected from the 1-cosine gust by the report's transfer-function method (runs[0]): the three blades' tip
# deflections and fold hinge lug bending moments. Table VIII's n = 1 and n = 1.5 folding rows (Table VIII continued:
# hingeless in-plane 2.9 and 57.4 in, out of plane 0.91 and 18.0; Table VI, the D270A, n = 1 2.6 and 0.2, n = 2 9.6
# and 0.52): the quasi-static maneuver's tip deflections at n = 1 and 1.5 (the baseline's `gust.maneuver_load_factors`: n times
# the 1-g state, from the unloaded blade, the lift balancing the weight with the fuselage plunge's inertia). For
# Table IX's limits column (scripts/table_ix.py, "proprotor blade stiffness and hub type": "slightly higher gust and
# maneuver limits (during folding) could result with the hingeless prop rotor", l. 3177): the fold hinge lugs' limit
# gust (1-cosine, transfer-function method) and maneuver limit load factor.
# Checked by example.d270a_hingeless (tests/study_hingeless.cmake); results in docs/VALIDATION.md (Studies).
# Run: featherfold study examples/d270a/studies/table8_hingeless_folding_gust.yaml --out out/d270a-hingeless-folding-gust
title: Hingeless soft-inplane versus gimballed D270A, 50-ft/s gust while folding, zero fold (Table VIII)
baseline: ../gust.yaml
command: gust
overrides:
  gust.fold_angles_deg: [0]
cases:
  - name: hingeless
    overrides: {gust.folding_case: hingeless/folding.yaml}
  - name: d270a
collect:
  - {name: tip_in_1, path: "points[0].runs[0].tip_deflections[0].peak", unit: in}
  - {name: tip_out_1, path: "points[0].runs[0].tip_deflections[1].peak", unit: in}
  - {name: tip_in_2, path: "points[0].runs[0].tip_deflections[2].peak", unit: in}
  - {name: tip_out_2, path: "points[0].runs[0].tip_deflections[3].peak", unit: in}
  - {name: tip_in_3, path: "points[0].runs[0].tip_deflections[4].peak", unit: in}
  - {name: tip_out_3, path: "points[0].runs[0].tip_deflections[5].peak", unit: in}
  - {name: fold_hinge_1, path: "points[0].runs[0].peaks[station=fold hinge lug blade 1].peak", unit: lbf*in}
  - {name: fold_hinge_2, path: "points[0].runs[0].peaks[station=fold hinge lug blade 2].peak", unit: lbf*in}
  - {name: fold_hinge_3, path: "points[0].runs[0].peaks[station=fold hinge lug blade 3].peak", unit: lbf*in}
  - {name: man_in_1_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[0].in_plane", unit: in}
  - {name: man_out_1_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[0].out_of_plane", unit: in}
  - {name: man_in_2_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[1].in_plane", unit: in}
  - {name: man_out_2_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[1].out_of_plane", unit: in}
  - {name: man_in_3_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[2].in_plane", unit: in}
  - {name: man_out_3_n1, path: "points[0].maneuver.at_load_factors[0].tip_deflections[2].out_of_plane", unit: in}
  - {name: man_in_1_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[0].in_plane", unit: in}
  - {name: man_out_1_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[0].out_of_plane", unit: in}
  - {name: man_in_2_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[1].in_plane", unit: in}
  - {name: man_out_2_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[1].out_of_plane", unit: in}
  - {name: man_in_3_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[2].in_plane", unit: in}
  - {name: man_out_3_n1.5, path: "points[0].maneuver.at_load_factors[1].tip_deflections[2].out_of_plane", unit: in}
  - {name: limit_gust_1, path: "points[0].runs[0].peaks[station=fold hinge lug blade 1].limit_gust", unit: in/s}
  - {name: limit_gust_2, path: "points[0].runs[0].peaks[station=fold hinge lug blade 2].limit_gust", unit: in/s}
  - {name: limit_gust_3, path: "points[0].runs[0].peaks[station=fold hinge lug blade 3].limit_gust", unit: in/s}
  - {name: limit_n_1, path: "points[0].maneuver.stations[station=fold hinge lug blade 1].limit_load_factor"}
  - {name: limit_n_2, path: "points[0].maneuver.stations[station=fold hinge lug blade 2].limit_load_factor"}
  - {name: limit_n_3, path: "points[0].maneuver.stations[station=fold hinge lug blade 3].limit_load_factor"}
