# Study: blade tip deflections during feathering, hingeless soft-inplane versus the gimballed D270A (report IV.B.2.c-d,
# Figures 97-99 and Table VIII, l. 3171-3200: "The increased sensitivity of the hingeless proprotor is caused by the
# larger blade tip deflections associated with the blade flexibility"; Table VIII, 175 kt: feathering n = 1, in-plane
# 15.5, out-of-plane 9.8; 50-fps gust 83.6 and 26.2; Table VI, the D270A: n = 1 5.5 and 2.4, gust 24.4 and 4.8, inches).
# Figures 97-99 are lost (captions only). Baseline: ../hingeless/featherstop_feather_4s.yaml (the hingeless deck, a
# reconstruction, feathered in 4 s at 175 kt as Figure 98); the D270A case: the same flight and feathering with the
# D270A's rotor, gimbal locked out (as ../featherstop_feather_5s.yaml). Each also with a 50-ft/s vertical 1-cosine gust
# of 25 wing root chords (the folding gust's, ../gust.yaml; 3925 in, 1.1 s at 175 kt) starting at 1.2 s, a quarter of
# the way through the feathering (assumed: the report does not say when; the hingeless in-plane resonance near
# 1/rev comes later, l. 3173). Load factor 1 only: the n = 1.5 rows and Figure 99 are table8_load_factor_feathering.yaml
# (the feather-stop load-factor trim). Collected: each blade's peak tip
# deflection out of plane and in plane (channels blade<k>_tip_*), the pylon vertical acceleration, the final rotor speed.
# Checked by example.d270a_hingeless (tests/study_hingeless.cmake); results in docs/VALIDATION.md (Studies).
# Run: featherfold study examples/d270a/studies/fig97_99_hingeless_feathering.yaml --out out/d270a-hingeless-feathering
title: Hingeless soft-inplane versus gimballed D270A, tip deflections during a 4-s feathering at 175 kt (Figures 97-99, Table VIII)
baseline: ../hingeless/featherstop_feather_4s.yaml
command: featherstop
cases:
  - name: hingeless              # the baseline as it is
  - name: d270a
    overrides:
      aircraft: ../aircraft.yaml         # relative to the baseline's folder (hingeless/)
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
  - name: hingeless_gust
    overrides:
      featherstop.excitation.gust.vertical.amplitude: 600   # 50 ft/s
  - name: d270a_gust
    overrides:
      aircraft: ../aircraft.yaml
      featherstop.rotor.flapping: gimbal
      featherstop.rotor.lockout: {locked: true}
      featherstop.excitation.gust.vertical.amplitude: 600   # 50 ft/s
collect:
  - {name: tip_out_1, path: "channels[name=blade1_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_out_2, path: "channels[name=blade2_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_out_3, path: "channels[name=blade3_tip_out_of_plane].peak_abs", unit: in}
  - {name: tip_in_1, path: "channels[name=blade1_tip_in_plane].peak_abs", unit: in}
  - {name: tip_in_2, path: "channels[name=blade2_tip_in_plane].peak_abs", unit: in}
  - {name: tip_in_3, path: "channels[name=blade3_tip_in_plane].peak_abs", unit: in}
  - {name: ca_acc_z, path: "channels[name=conversion_axis_acc_z].peak_abs", unit: in/s^2}
  - {name: final_rotor_speed, path: "channels[name=rotor_speed].final", unit: rad/s}
