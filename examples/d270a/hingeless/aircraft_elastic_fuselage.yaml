# The hingeless soft-inplane proprotor on the D270A airframe with the reconstructed elastic fuselage (AFFDL-TR-71-7
# IV.B.2.c, Figure 96: "Comparison of Crew Station Vibration During Blade Feathering", l. 3171), a derived aircraft
# file of a derived one: aircraft.yaml here (the hingeless rotor on the D270A, a reconstruction: Figure 90 is lost;
# every source and assumption in its header), with the fuselage of ../elastic_fuselage/aircraft.yaml (the D270A's
# rigid fuselage replaced by a beam rebuilt from Appendix II's text: Figure II-4 is lost; its header gives the
# derivation). Each variant is typed once, in its own file: this one only combines them.
# The fuselage group is that deck's 45,093 lb (the base deck's rigid fuselage, unchanged by the hingeless rotor), so
# the aircraft weighs what the hingeless deck weighs (its lighter rotor group, 2703.3 lb per side against 3760.5).
units: in-lbf-s
title: Hingeless soft-inplane proprotor on the D270A airframe with the reconstructed elastic fuselage
aircraft: aircraft.yaml
overrides:
  airframe.name: D270A airframe, hingeless soft-inplane rotor, elastic fuselage, symmetric
  airframe.fuselage: {from: ../elastic_fuselage/aircraft.yaml}
