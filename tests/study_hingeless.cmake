# The hingeless soft-inplane proprotor deck (examples/d270a/hingeless/: a derived aircraft file of the D270A deck,
# report IV.B.2) and its studies: the tuned first in-plane frequency, the 1/rev passage during feathering, and the
# report's findings where the program reproduces them (docs/VALIDATION.md, Studies: the hingeless proprotor).
# Figure 92 (stability versus rpm, hingeless/stability.yaml) is not run here: the program disagrees with the report there.
# -DFEATHERFOLD=<cli> -DANSWERS_TOOL=<answers tool> -DEXAMPLE_DIR=<examples/d270a> -DOUT_DIR=<dir>
set(QUICK OFF)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/example_checks.cmake)  # empties OUT_DIR; ff_run_study, ff_expect_between, ff_ratio

# The first in-plane mode of a set: per rev of the lowest mode whose dominant motion is lag.
function(first_lag doc solver set rpm collective var)
  string(JSON n LENGTH "${doc}" cases)
  math(EXPR last "${n} - 1")
  foreach(c RANGE ${last})
    string(JSON s GET "${doc}" cases ${c} solver)
    string(JSON m GET "${doc}" cases ${c} mode_set)
    string(JSON w GET "${doc}" cases ${c} rotor_speed_rpm)
    string(JSON t GET "${doc}" cases ${c} collective_deg)
    if(s STREQUAL solver AND m STREQUAL set AND w EQUAL rpm AND t EQUAL collective)
      string(JSON nm LENGTH "${doc}" cases ${c} modes)
      math(EXPR lm "${nm} - 1")
      foreach(j RANGE ${lm})
        string(JSON d GET "${doc}" cases ${c} modes ${j} dominant)
        string(JSON p GET "${doc}" cases ${c} modes ${j} per_rev)
        if(d STREQUAL "lag" AND p GREATER 0.01)  # not the rigid collective lag (0/rev)
          set(${var} ${p} PARENT_SCOPE)
          return()
        endif()
      endforeach()
    endif()
  endforeach()
  message(FATAL_ERROR "no ${solver} ${set} lag mode at ${rpm} rpm, collective ${collective}")
endfunction()

# Blade modes (hingeless/blade.yaml, ~1 s): the deck's one tuned number, the lag stiffness scale, puts the first
# cyclic in-plane mode at "about 0.7-per-rev" (l. 3173) at 225 rpm, zero collective: 0.7016 (Myklestad and FE).
# Bound 0.69-0.71: the scale is typed to 3 digits (0.0534; one unit of the last digit moves the mode by 0.0007/rev),
# while a wrong factor on any blade column (weight, EI_lag) moves it by percents. The two solvers are independent
# (transfer matrix, finite elements): they agree within 1e-3 per rev (measured 1e-5).
ff_run(modes blade ${EXAMPLE_DIR}/hingeless/blade.yaml --out ${OUT_DIR}/modes)
file(READ ${OUT_DIR}/modes/summary.json modes)
first_lag("${modes}" myklestad cyclic 225 0 lag_m)
first_lag("${modes}" finite_element cyclic 225 0 lag_fe)
ff_expect_between("first cyclic in-plane at 225 rpm, Myklestad [per rev]" ${lag_m} 0.69 0.71 "about 0.7-per-rev, l. 3173 (tuned)")
ff_ratio(${lag_m} ${lag_fe} r)
ff_expect_between("Myklestad / FE first in-plane" ${r} 0.9986 1.0014 "independent solvers, 1e-3 per rev")
# Below 1/rev at the operating rpm and above it at low rpm, so 1/rev passes through the first in-plane mode as the
# rotor slows during feathering (l. 3173): the in-plane mode (2.14 Hz at rest) is above 1/rev below about 140 rpm.
# At 80 rpm 1.71/rev (bound > 1.2: the crossing, not its rpm, is the finding).
first_lag("${modes}" myklestad cyclic 80 0 lag_80)
ff_expect_between("first cyclic in-plane at 80 rpm [per rev]" ${lag_80} 1.2 10 "above 1/rev at low rpm: 1/rev resonance passed")

# Figures 94-95 (studies/fig94_95_hingeless_folding.yaml, 2 flutter cases, ~1 s): "With the blades stopped, blade
# flutter and divergence are more of a problem than with the D270A proprotor" (l. 3163). At 60 deg fold the p-k
# flutter speed of the hingeless deck is 352 kt (blade beam, 5.5 Hz) against the D270A's 923 kt: the hingeless
# blade's flapwise EI is 2.2 % of the D270A's (its beam modes at 0.75 Hz in vacuo), so its bending modes, rising with
# airspeed, reach the wing modes at lower speeds. Bound: below 0.8 of the D270A's (measured 0.381).
ff_run_study(${EXAMPLE_DIR}/studies/fig94_95_hingeless_folding.yaml fig94)
string(JSON v_h GET "${doc}" cases 0 values v_pk_60)
string(JSON v_d GET "${doc}" cases 1 values v_pk_60)
ff_ratio(${v_h} ${v_d} q)
ff_expect_between("60-deg-fold p-k flutter, hingeless / D270A" ${q} 0 0.8 "flutter more of a problem, l. 3163")

# Figures 97-98 and Table VIII (studies/fig97_99_hingeless_feathering.yaml, 4 feather-stop runs of 5.2 s, ~0.5 s):
# "the larger blade tip deflections associated with the blade flexibility" (l. 3171). Largest peak over the three
# blades, hingeless / D270A (gimbal locked): out of plane 3.6, in plane 7.1 at n = 1 (report: Table VIII 9.8 and 15.5
# against Table VI's 2.4 and 5.5 in, 4.1 and 2.8); with the 50-ft/s gust 1.55 and 3.66 (report 5.5 and 3.4). The
# blade is 2.2 % (flap) and 5.3 % (lag) as stiff for 55 % of the weight. Bounds: > 2 at n = 1 (the stiffness ratio
# is the cause: 20-45 times softer), > 1.2 with the gust (the gimballed D270A's flapping response to the gust is part
# of its deflection: the ratio is smaller).
ff_run_study(${EXAMPLE_DIR}/studies/fig97_99_hingeless_feathering.yaml fig97)
foreach(i RANGE 3)
  foreach(dir out in)
    set(m 0)
    foreach(k 1 2 3)
      string(JSON v GET "${doc}" cases ${i} values tip_${dir}_${k})
      if(v GREATER m)
        set(m ${v})
      endif()
    endforeach()
    set(tip_${dir}_${i} ${m})
  endforeach()
  string(JSON w GET "${doc}" cases ${i} values final_rotor_speed)
  string(JSON name GET "${doc}" cases ${i} case)
  # every run stops the rotor (l. 2498): within 1 % of the initial 225 rpm (23.56 rad/s)
  ff_expect_between("${name}: final rotor speed [rad/s]" ${w} -0.236 0.236 "rotor stops, l. 2498")
endforeach()
foreach(dir out in)
  ff_ratio(${tip_${dir}_0} ${tip_${dir}_1} q1)
  ff_expect_between("n = 1, hingeless / D270A peak tip deflection (${dir})" ${q1} 2 1000 "larger tip deflections, l. 3171")
  ff_ratio(${tip_${dir}_2} ${tip_${dir}_3} qg)
  ff_expect_between("50-ft/s gust, hingeless / D270A peak tip deflection (${dir})" ${qg} 1.2 1000 "larger tip deflections, l. 3177")
endforeach()

# Figure 93 (studies/fig93_hingeless_sideslip.yaml, 7 flutter cases at zero fold, ~2 s): "The blade divergence
# boundary is greatly reduced ... Since the divergence dynamic pressure is essentially proportional to the blade
# stiffness, it appears divergence is a fundamental problem associated with a hingeless type folding proprotor"
# (l. 3163-3165). Sideslip beta turns the stream in the strips (docs/THEORY.md, Sideslip): the spread blade whose span
# points away from the tip side is swept forward by up to beta and diverges in bending, q_D ~ EI / (sin L cos L).
# Hingeless divergence 491 kt at 0 deg (the wing's torsion, as the D270A's), 164.5 / 116.9 / 82.6 kt at 5 / 10 / 20 deg.
ff_run_study(${EXAMPLE_DIR}/studies/fig93_hingeless_sideslip.yaml fig93)
string(JSON v0 GET "${doc}" cases 0 values v_div)
string(JSON v5 GET "${doc}" cases 1 values v_div)
string(JSON v10 GET "${doc}" cases 2 values v_div)
string(JSON v20 GET "${doc}" cases 3 values v_div)
string(JSON q10 GET "${doc}" cases 2 values q_div)
string(JSON vd10 GET "${doc}" cases 5 values v_div)
string(JSON qx2 GET "${doc}" cases 6 values q_div)
# "greatly reduced": below half the zero-sideslip divergence speed from 5 deg (measured 0.335), and falling with beta
# (the forward sweep grows; each step 1.41 in speed, against sqrt(sin 2L' / sin 2L) = 1.40 and 1.37 for the
# bending-divergence law; bound 1.2: the order with a margin)
ff_ratio(${v5} ${v0} r5)
ff_expect_between("5-deg sideslip / zero-sideslip divergence speed" ${r5} 0 0.5 "blade divergence greatly reduced, l. 3163")
ff_ratio(${v5} ${v10} s1)
ff_ratio(${v10} ${v20} s2)
ff_expect_between("divergence speed 5 deg / 10 deg sideslip" ${s1} 1.2 100 "falls with sideslip (Figure 93)")
ff_expect_between("divergence speed 10 deg / 20 deg sideslip" ${s2} 1.2 100 "falls with sideslip (Figure 93)")
# the D270A at 10 deg keeps its wing's divergence (471 kt; its blades are 45 times stiffer in flap): the hingeless
# one below half of it (measured 0.248), "more of a problem than with the D270A proprotor" (l. 3163)
ff_ratio(${v10} ${vd10} rd)
ff_expect_between("10-deg sideslip divergence speed, hingeless / D270A" ${rd} 0 0.5 "l. 3163")
# proportional to the blade stiffness: flapwise EI x 2 gives q_D x 1.94 (pure bending divergence: exactly 2; the
# blade's torsion on its feathering spring takes a little). Bound 1.8-2.02.
ff_ratio(${qx2} ${q10} rq)
ff_expect_between("blade EI_flap x 2: divergence dynamic pressure ratio at 10 deg" ${rq} 1.8 2.02 "proportional to the blade stiffness, l. 3165")

# Table VIII, folding in a 50-ft/s gust (studies/table8_hingeless_folding_gust.yaml, 2 gust cases at zero fold, ~1.4 s):
# tip deflections "large compared to those for the gimbaled semirigid type", fold hinge loads "somewhat lower, due to
# the relieving effect of the blade motion" (l. 3177). 1-cosine gust, transfer-function method: largest in-plane tip
# deflection 253.7 in against the D270A's 12.3 (x 20.6; report 153.0 against Table VI's 19.4, x 7.9); largest fold
# hinge lug moment 354.7 against 718.4 klbf in (x 0.494). The soft blade (flap EI 2.2 %, lag 5.3 % of the D270A's)
# deflects instead of carrying the gust's airload into the hinge. Bounds: > 3 and < 0.8 (the report's direction with
# a margin: "somewhat lower"). Before the p-k transfer function kept the blades' overdamped quasi-steady pair
# (docs/VALIDATION.md) these were 128.5 in (x 10.4) and 83.2 klbf in (x 0.116) and the bound was 0.5.
ff_run_study(${EXAMPLE_DIR}/studies/table8_hingeless_folding_gust.yaml table8)
foreach(i 0 1)
  set(tip_${i} 0)
  set(hinge_${i} 0)
  foreach(k 1 2 3)
    string(JSON v GET "${doc}" cases ${i} values tip_in_${k})
    if(v GREATER tip_${i})
      set(tip_${i} ${v})
    endif()
    string(JSON v GET "${doc}" cases ${i} values fold_hinge_${k})
    if(v GREATER hinge_${i})
      set(hinge_${i} ${v})
    endif()
  endforeach()
endforeach()
ff_ratio(${tip_0} ${tip_1} rt)
ff_expect_between("folding gust, hingeless / D270A in-plane tip deflection" ${rt} 3 1000 "large compared to the gimbaled, l. 3177")
ff_ratio(${hinge_0} ${hinge_1} rh)
ff_expect_between("folding gust, hingeless / D270A fold hinge moment" ${rh} 0 0.8 "fold hinge loads lower, l. 3177")
# Table VIII's folding maneuver rows (the same study: the quasi-static maneuver at n = 1 and 1.5, n times the 1-g state
# from the unloaded blade): the hingeless tip deflections "large compared to those for the gimbaled" (l. 3177; Table
# VIII n = 1 in-plane 2.9 in against Table VI's 2.6). Measured: the largest in-plane 445.6 in hingeless against 10.05
# (the soft blade's own weight sags it: far outside the linear range, docs/VALIDATION.md), so only the direction is
# asserted: ratio > 1.5.
foreach(i 0 1)
  set(man_${i} 0)
  foreach(k 1 2 3)
    string(JSON v GET "${doc}" cases ${i} values man_in_${k}_n1)
    string(REGEX REPLACE "^-" "" v "${v}")
    if(v GREATER man_${i})
      set(man_${i} ${v})
    endif()
  endforeach()
endforeach()
ff_ratio(${man_0} ${man_1} rm)
ff_expect_between("folding 1-g maneuver, hingeless / D270A in-plane tip deflection" ${rm} 1.5 1e6 "large compared to the gimbaled, l. 3177")
