# The D270A with the reconstructed elastic fuselage (examples/d270a/elastic_fuselage/, Figure II-4 lost) in the
# feather-stop: the crew-station response of Figure 83 (examples/d270a/elastic_fuselage/study_fig83_crew_station.yaml, two runs
# of 5.2 and 9.2 s, ~1.5 s wall; Figure 84: five more, ~2 s; rigid-body modes: three more, ~1 s; Figure 96: six more, ~2.5 s). What the report says and the program gives: docs/VALIDATION.md (Elastic fuselage).
# -DFEATHERFOLD=<cli> -DANSWERS_TOOL=<answers tool> -DEXAMPLE_DIR=<examples/d270a> -DOUT_DIR=<dir>
set(QUICK OFF)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/example_checks.cmake)  # empties OUT_DIR; ff_run, ff_run_study, ff_expect_between

# The frequency [Hz] of the identified mode with the largest energy share in an identify summary.json.
function(ff_dominant_frequency summary out)
  file(READ ${summary} id)
  string(JSON nm LENGTH "${id}" modes)
  math(EXPR last "${nm} - 1")
  set(best_e -1)
  foreach(m RANGE ${last})
    string(JSON e GET "${id}" modes ${m} energy_share)
    if(e GREATER best_e)
      set(best_e ${e})
      string(JSON best_f GET "${id}" modes ${m} frequency_hz)
    endif()
  endforeach()
  set(${out} ${best_f} PARENT_SCOPE)
endfunction()

# The airframe's wing 1st beam mode with the rotor group lumped rigid (the deck's symmetric modes).
ff_run(modes airframe ${EXAMPLE_DIR}/elastic_fuselage/airframe.yaml --out ${OUT_DIR}/modes)
file(READ ${OUT_DIR}/modes/summary.json modes)
string(JSON beam_name GET "${modes}" conversion_angles 0 modes 0 name)
string(JSON beam_hz GET "${modes}" conversion_angles 0 modes 0 frequency_hz)
ff_expect_match("elastic-fuselage deck: symmetric mode 1" "${beam_name}" "^wing 1st beam$" "Table V, l. 2960")

# The study's cases 0..LAST (the study.json `doc` of the last ff_run_study) each completed; their peak crew-station
# vertical acceleration printed in g beside the report's +-0.65 g (l. 3500).
function(ff_crew_station_peaks prefix last note)
  foreach(i RANGE ${last})
    string(JSON name GET "${doc}" cases ${i} case)
    string(JSON status GET "${doc}" cases ${i} status)
    ff_expect_match("${prefix}${name}: status" "${status}" "^ok$" "the run completes")
    string(JSON acc GET "${doc}" cases ${i} values crew_acc_z)
    ff_ratio(${acc} 386.08858 g)
    message(STATUS "${prefix}${name}: peak crew-station vertical acceleration ${g} g (report +-0.65 g, l. 3500${note})")
  endforeach()
endfunction()

ff_run_study(${EXAMPLE_DIR}/elastic_fuselage/study_fig83_crew_station.yaml fig83)
ff_crew_station_peaks("" 1 ": not reproduced, docs")

# "The largest response occurs at a frequency of approximately two cycles per second, the wing beam bending natural
# frequency" (l. 3500). After the rotor stops, the crew station rings at the wing beam mode: the dominant mode (largest
# energy share, matrix pencil) of crew_acc_z over the last 2.7 s of the 1-s case and the last 3 s of the 5-s case is
# (a) at about 2 cps, asserted 1.6-2.4 Hz ("approximately"), and (b) the wing beam mode: within 20 % of the airframe's
# wing 1st beam (1.97 Hz with the rotor lumped rigid; the stopped blades' flexibility and aerodynamics shift the coupled
# mode, 1.80 Hz computed), whose neighbours lie at 1.9 x (chord) and 3.9 x (fuselage vertical): 20 % tells them apart.
foreach(run "feather_1s;2.5;5.2" "feather_5s;6.2;9.2")
  list(GET run 0 name)
  list(GET run 1 t0)
  list(GET run 2 t1)
  ff_run(identify ${OUT_DIR}/fig83/${name}/time_history.csv --channels crew_acc_z --start ${t0} --end ${t1}
         --out ${OUT_DIR}/identify_${name})
  ff_dominant_frequency(${OUT_DIR}/identify_${name}/summary.json best_f)
  ff_expect_between("${name}: dominant crew-station frequency after the stop [Hz]" ${best_f} 1.6 2.4
                    "approximately two cycles per second (l. 3500)")
  ff_ratio(${best_f} ${beam_hz} r)
  ff_expect_between("${name}: that frequency / the airframe's wing 1st beam (${beam_hz} Hz)" ${r} 0.8 1.2
                    "the wing beam bending mode (l. 3500)")
endforeach()

# Figure 84 (elastic_fuselage/study_fig84_airspeed.yaml: five 1-s feathering runs at 150, 175 and 200 kt, ~2 s): runs
# and prints the crew-station peaks. Not asserted: the report's "relative insensitivity to airspeed" (l. 3039) holds
# between 175 and 200 kt but not at 150 kt (docs/VALIDATION.md).
ff_run_study(${EXAMPLE_DIR}/elastic_fuselage/study_fig84_airspeed.yaml fig84)
string(JSON n LENGTH "${doc}" cases)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${doc}" cases ${i} case)
  string(JSON status GET "${doc}" cases ${i} status)
  ff_expect_match("fig84 ${name}: status" "${status}" "^ok$" "the run completes")
endforeach()

# Rigid-body plunge and pitch kept (elastic_fuselage/study_fig83_rigid_body.yaml: three runs of 5.2 and 9.2 s, ~1 s
# wall): the runs complete with the balanced start, and the 1-s case still rings at the wing beam mode after the
# stop (as above, 1.6-2.4 Hz: computed 1.88 Hz). The crew-station peaks are printed (docs/VALIDATION.md: 0.30 / 0.44 g
# against the report's +-0.65 g); the plunge and pitch displacements drift with the flight path (no gravity, no
# pilot) and are not asserted.
ff_run_study(${EXAMPLE_DIR}/elastic_fuselage/study_fig83_rigid_body.yaml fig83_rigid)
ff_crew_station_peaks("rigid-body " 2 "")
ff_run(identify ${OUT_DIR}/fig83_rigid/feather_1s/time_history.csv --channels crew_acc_z --start 2.5 --end 5.2
       --out ${OUT_DIR}/identify_rigid)
ff_dominant_frequency(${OUT_DIR}/identify_rigid/summary.json best_f)
ff_expect_between("rigid-body feather_1s: dominant crew-station frequency after the stop [Hz]" ${best_f} 1.6 2.4
                  "approximately two cycles per second (l. 3500)")

# Figure 96 (studies/fig96_crew_station_hingeless.yaml: six 4-s feathering runs of 5.2 s on the elastic fuselage, ~2.5 s
# wall): "more sensitive to load factor" (l. 3171). Asserted: the hingeless crew-station peak grows more from n = 1 to
# 1.5 than the gimballed D270A's (computed x 13.9 against x 2.5; the threshold, the D270A's growth, is the report's
# comparison itself).
ff_run_study(${EXAMPLE_DIR}/studies/fig96_crew_station_hingeless.yaml fig96)
foreach(i RANGE 5)
  string(JSON name GET "${doc}" cases ${i} case)
  string(JSON status GET "${doc}" cases ${i} status)
  ff_expect_match("fig96 ${name}: status" "${status}" "^ok$" "the run completes")
  string(JSON acc_${i} GET "${doc}" cases ${i} values crew_acc_z)
endforeach()
ff_ratio(${acc_1} ${acc_0} growth_hingeless)
ff_ratio(${acc_4} ${acc_3} growth_d270a)
message(STATUS "fig96: crew-station peak growth n 1 -> 1.5: hingeless x ${growth_hingeless}, D270A x ${growth_d270a}")
ff_expect_between("fig96: hingeless growth / D270A growth, n 1 -> 1.5" "${growth_hingeless}" ${growth_d270a} 1000000
                  "the hingeless more sensitive to load factor (l. 3171)")
