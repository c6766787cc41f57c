#!/usr/bin/env python3
"""Report Table IX (AFFDL-TR-71-7 IV.C, "Folding-proprotor dynamics design guidelines") computed from the
section IV studies that scripts/run_section4.sh ran.

Usage: scripts/table_ix.py SECTION4_OUT
  SECTION4_OUT  the folder scripts/run_section4.sh wrote (one folder per study, each with its study.json)

Writes SECTION4_OUT/table_ix.csv, SECTION4_OUT/table_ix_form.csv and SECTION4_OUT/table_ix.md and prints the
table: per design parameter of Table IX and characteristic affected (stability, response, flutter/divergence,
limits), the study and the two cases compared (the parameter low -> high), the quantity and its relative change, whether the change is favourable,
the report's guideline and whether the computed influence agrees with it. A study that is missing from the folder,
or a case without the quantity, gives the row "not computed" with the reason; nothing is guessed. A case whose
status is not ok (a stability point that did not trim, say) but which has the quantity is compared, its status
named in the row's note.

An item's quantity may be a list of collected names: the smallest of them is compared (a limit over fold angles
and blades: the governing one).

Each evidence item states its quantity's sense: "higher" when a larger value is favourable (a stability boundary, a
divergence speed, a limit), "lower" when a smaller one is (a vibration peak). Agreement: the report's guideline
says whether raising the parameter is favourable ("+"), unfavourable ("-") or of small influence ("small": within
SMALL of no change); "none" where the report says nothing of that characteristic (the row is computed, its
"agrees" is "no statement").
"""
import csv
import json
import math
import os
import sys

SMALL = 0.10  # "small influence": a relative change under 10 % (the report's "small", "negligible" and
#               "not strong" read as a change a designer would not act on; the threshold is this script's choice)

# Each item: the Table IX parameter and characteristic, the study folder, the two cases compared (the parameter
# low -> high), the collected quantity, its sense, the report's guideline and its sense ("+", "-", "small"), and
# for a stability boundary the collected boundary kind (`none`: stable up to the sweep's top airspeed, so the
# boundary is above the range; `below_range`: unstable at its lowest airspeed). The report's text for each row:
# Table IX and the discussion before it (l. 3502-3526).
DL_STABILITY = "higher disc loading has a favorable influence on proprotor stability (IV.C (1))"
DL_RESPONSE = "higher disc loading has a favorable influence ... on dynamic response (IV.C (1))"
WING_STABILITY = "increasing the torsional and chordwise stiffness increases the stability (IV.C (3))"
WING_RESPONSE = "the influence of wing stiffness on the dynamic response is small for a reasonable variation (IV.C (3))"
HUB_LIMITS = ("Table IX: blade stiffness and hub type affect the gust and maneuver limits; \"slightly higher gust "
              "and maneuver limits (during folding) could result with the hingeless prop rotor\" (IV.B.2, l. 3177)")
DL_LIMITS = ("disc loading: \"no significant influence ... on the gust and maneuver limits\" (IV.B.1, l. 3107, "
             "3117); Table IX does not list the limits for it")
WING_LIMITS = ("wing stiffness: \"The influence on gust and maneuver limits is small, since in general the blade "
               "loads are more critical\" (IV.B.3, l. 3201)")
SPACING_LIMITS = ("wing-rotor spacing: \"The influence on gust and maneuver limits is small since the blade is "
                  "critical\" (IV.B.4, l. 3225)")
HUB_LIMITS_FEATHERING = ("Table IX: hub type affects the gust and maneuver limits; of feathering the report says only: "
                         "the hingeless rotor's blade loads \"may result in maneuver limit during feathering, in the "
                         "same range as those of the stiffer, gimbaled semirigid prop rotor\" (IV.B.2.d, l. 3179)")
HUB_GUST_FEATHERING = ("Table IX: hub type affects the gust and maneuver limits; the gust limit during feathering of "
                       "the hingeless rotor is not discussed (IV.B.2.d speaks of folding, l. 3177)")
SWEEP_LIMITS = ("wing-rotor spacing, \"two means ... wing sweep and mast length\": \"The influence on gust and maneuver "
                "limits is small since the blade is critical\" (IV.B.4, l. 3225)")
INCIDENCE_LIMITS = ("pylon incidence: \"+-5 degrees of incidence reduces the response by about 25 percent. However this "
                    "approach to reducing response is limited by blade load considerations\" (IV.B.5, l. 3243)")
HUB_STABILITY = ("in the cruise rpm range the hingeless rotor's boundary is the gimbaled one's mode and \"slightly "
                 "higher\" (IV.B.2.b, l. 3157: a small change); IV.C (2)'s \"susceptible to instability at low rotor "
                 "speeds\" is not this row's (the D270A case has no low-rpm points)")
HUB_RESPONSE = ("highly flexible ... blades ... can contribute to higher response levels during feathering (IV.C (2)); "
                "the hingeless rotor's vibration levels \"similar\" but \"more sensitive to load factor\" (l. 3171)")
HUB_FLUTTER = ("with the blades stopped \"blade flutter and divergence are more of a problem than with the D270A "
               "proprotor\" (IV.B.2.b, l. 3163); Table IX does not list it")
LIMIT_GUST = [f"limit_gust_f{f}_b{b}" for f in (0, 30, 60, 90) for b in (1, 2, 3)]
LIMIT_N = [f"limit_n_f{f}_b{b}" for f in (0, 30, 60, 90) for b in (1, 2, 3)]
# The feathering limits (ARAP06 at constant rpm; the smallest over 20-80 % hover rpm).
FEATHERING_GUST = [f"limit_gust_{p}" for p in (20, 40, 60, 80)]
FEATHERING_N = [f"limit_n_{p}" for p in (20, 40, 60, 80)]


def feathering(parameter, low, high, report, expected, gust_expected=None, gust_report=None):
    """The two feathering-limits rows (gust, maneuver) of one parameter from table9_limits_feathering.yaml."""
    return [dict(parameter=parameter, characteristic="limits, gust while feathering",
                 study="study_table9_limits_feathering", low=low, high=high, quantity=FEATHERING_GUST, sense="higher",
                 report=gust_report or report, expected=gust_expected or expected),
            dict(parameter=parameter, characteristic="limits, maneuver while feathering",
                 study="study_table9_limits_feathering", low=low, high=high, quantity=FEATHERING_N, sense="higher",
                 report=report, expected=expected)]


EVIDENCE = [
    dict(parameter="Disc loading", characteristic="stability, gimbal free, mid rpm",
         study="study_fig88_disc_loading_free", low="dl12_free", high="dl20_free", quantity="boundary_2",
         kind="kind_2", sense="higher", report=DL_STABILITY, expected="+"),
    dict(parameter="Disc loading", characteristic="stability, flapping locked, 100 rpm",
         study="study_fig88_disc_loading_locked", low="dl12_locked", high="dl20_locked", quantity="boundary_100",
         kind="kind_100", sense="higher", report=DL_STABILITY, expected="+"),
    dict(parameter="Disc loading", characteristic="response, 5-s feathering",
         study="study_fig89_disc_loading_feathering", low="dl12_5s", high="dl20_5s", quantity="ca_acc_z",
         sense="lower", report=DL_RESPONSE, expected="+"),
    dict(parameter="Disc loading", characteristic="response, 1-s feathering",
         study="study_fig89_disc_loading_feathering", low="dl12_1s", high="dl20_1s", quantity="ca_acc_z",
         sense="lower", report=DL_RESPONSE, expected="+"),
    dict(parameter="Wing stiffness (torsion)", characteristic="divergence, fold 0",
         study="study_wing_torsion", low="gj=0.5x", high="gj=4x", quantity="divergence_0", sense="higher",
         report="divergence speed grows with the wing torsional stiffness (IV.B.3)", expected="+"),
    # Wing stiffness, thickness, spacing, sweep and feathering time (examples/d270a/studies/fig82-fig105, IV.C (3)-(5));
    # the torsion's gimbal-free row from the short version (225 rpm alone: the full one's GJ x 0.5 fails to trim at
    # 262 and 298 rpm, above its boundaries, so its row there is not `ok`).
    dict(parameter="Wing stiffness (torsion)", characteristic="stability, gimbal free, 225 rpm",
         study="study_fig100_wing_stiffness_free", low="gj0.5", high="gj2", quantity="boundary_225", kind="kind_225",
         sense="higher", report=WING_STABILITY, expected="+"),
    dict(parameter="Wing stiffness (chord)", characteristic="stability, gimbal free, 225 rpm",
         study="study_fig100_wing_stiffness_free", low="chord0.5", high="chord2", quantity="boundary_225",
         kind="kind_225", sense="higher", report=WING_STABILITY, expected="+"),
    dict(parameter="Wing stiffness (beam)", characteristic="stability, gimbal free, 225 rpm",
         study="study_fig100_wing_stiffness_free", low="beam0.5", high="beam2", quantity="boundary_225", kind="kind_225",
         sense="higher", report="the wing beamwise stiffness has a small influence (IV.C (3))", expected="small"),
    dict(parameter="Wing stiffness (torsion)", characteristic="stability, flapping locked, 300 rpm",
         study="study_fig101_wing_stiffness_locked", low="gj0.5", high="gj2", quantity="boundary_300", kind="kind_300",
         sense="higher", report=WING_STABILITY, expected="+"),
    dict(parameter="Wing stiffness (torsion)", characteristic="response, 1-s feathering",
         study="study_fig102_wing_stiffness_feathering", low="gj=0.5x_ei_beam=1x", high="gj=2x_ei_beam=1x",
         quantity="ca_acc_z", sense="lower", report=WING_RESPONSE, expected="small"),
    dict(parameter="Wing stiffness (beam)", characteristic="response, 1-s feathering",
         study="study_fig102_wing_stiffness_feathering", low="gj=1x_ei_beam=0.5x", high="gj=1x_ei_beam=2x",
         quantity="ca_acc_z", sense="lower", report=WING_RESPONSE, expected="small"),
    dict(parameter="Wing thickness", characteristic="response, 1-s feathering",
         study="study_fig103_wing_thickness_feathering", low="t0.8", high="t1.2", quantity="ca_acc_z", sense="lower",
         report="wing thickness ratio ... was found to have a small influence on dynamic response (IV.C (3))",
         expected="small"),
    dict(parameter="Wing-rotor spacing (mast length)", characteristic="stability, gimbal free, 225 rpm",
         study="study_fig104_spacing_free", low="mast100", high="mast144", quantity="boundary_225", kind="kind_225",
         sense="higher", report="a longer mast has a destabilizing influence when the blades are free to flap (IV.C (4))",
         expected="-"),
    dict(parameter="Wing-rotor spacing (mast length)", characteristic="stability, flapping locked, 300 rpm",
         study="study_fig104_spacing_locked", low="mast100", high="mast144", quantity="boundary_300", kind="kind_300",
         sense="higher", report="... but is stabilizing when flapping is locked out (IV.C (4))", expected="+"),
    dict(parameter="Wing-rotor spacing (mast length)", characteristic="response, 1-s feathering",
         study="study_fig105_spacing_sweep_feathering", low="mast100", high="mast144", quantity="ca_acc_z",
         sense="lower", report="a longer mast decreases the dynamic response (IV.C (4))", expected="+"),
    dict(parameter="Wing forward sweep", characteristic="response, 1-s feathering",
         study="study_fig105_spacing_sweep_feathering", low="sweep0", high="sweep12", quantity="ca_acc_z",
         sense="lower", report="forward sweep may be used to increase the effective spacing and thus reduce the "
         "response (IV.C (4))", expected="+"),
    dict(parameter="Wing forward sweep", characteristic="stability, gimbal free, 225 rpm",
         study="study_fig104_spacing_free", low="sweep0", high="sweep12", quantity="boundary_225", kind="kind_225",
         sense="higher", report="... and does not significantly influence stability (IV.C (4))", expected="small"),
    # The limits column (examples/d270a/studies/table9_limits_folding.yaml: DFAL18 at 175 kt, fold 0-90 deg, the fold
    # hinge lug's allowable 2.2e6 in-lb; the smallest limit over the fold angles and the three blades).
    dict(parameter="Proprotor blade stiffness and hub type", characteristic="limits, gust while folding",
         study="study_table9_limits_folding", low="hingeless", high="d270a", quantity=LIMIT_GUST, sense="higher",
         report=HUB_LIMITS, expected="-"),
    dict(parameter="Proprotor blade stiffness and hub type", characteristic="limits, maneuver while folding",
         study="study_table9_limits_folding", low="hingeless", high="d270a", quantity=LIMIT_N, sense="higher",
         report=HUB_LIMITS, expected="-"),
    dict(parameter="Disc loading", characteristic="limits, gust while folding", study="study_table9_limits_folding",
         low="dl12", high="dl20", quantity=LIMIT_GUST, sense="higher", report=DL_LIMITS, expected="small"),
    dict(parameter="Disc loading", characteristic="limits, maneuver while folding", study="study_table9_limits_folding",
         low="dl12", high="dl20", quantity=LIMIT_N, sense="higher", report=DL_LIMITS, expected="small"),
    dict(parameter="Wing stiffness (torsion)", characteristic="limits, gust while folding",
         study="study_table9_limits_folding", low="gj0.5", high="gj2", quantity=LIMIT_GUST, sense="higher",
         report=WING_LIMITS, expected="small"),
    dict(parameter="Wing stiffness (torsion)", characteristic="limits, maneuver while folding",
         study="study_table9_limits_folding", low="gj0.5", high="gj2", quantity=LIMIT_N, sense="higher",
         report=WING_LIMITS, expected="small"),
    dict(parameter="Wing-rotor spacing (mast length)", characteristic="limits, gust while folding",
         study="study_table9_limits_folding", low="mast100", high="mast144", quantity=LIMIT_GUST, sense="higher",
         report=SPACING_LIMITS, expected="small"),
    dict(parameter="Wing-rotor spacing (mast length)", characteristic="limits, maneuver while folding",
         study="study_table9_limits_folding", low="mast100", high="mast144", quantity=LIMIT_N, sense="higher",
         report=SPACING_LIMITS, expected="small"),
    # The limits column during feathering (examples/d270a/studies/table9_limits_feathering.yaml: ARAP06 at 175 kt,
    # 20-80 % hover rpm, the fold hinge lug's allowables; the smallest limit over the rotor speeds).
    *feathering("Proprotor blade stiffness and hub type", "hingeless", "d270a", HUB_LIMITS_FEATHERING, "small",
                gust_expected="none", gust_report=HUB_GUST_FEATHERING),
    *feathering("Disc loading", "dl12", "dl20", DL_LIMITS, "small"),
    *feathering("Wing stiffness (torsion)", "gj0.5", "gj2", WING_LIMITS, "small"),
    *feathering("Wing-rotor spacing (mast length)", "mast100", "mast144", SPACING_LIMITS, "small"),
    *feathering("Wing forward sweep", "sweep0", "sweep12", SWEEP_LIMITS, "small"),
    *feathering("Pylon incidence (0 -> +5 deg)", "d270a", "inc5", INCIDENCE_LIMITS, "-"),
    *feathering("Pylon incidence (0 -> -5 deg)", "d270a", "inc-5", INCIDENCE_LIMITS, "-"),
    # Hub type's stability, response and flutter (studies/table9_hub_type_stability.yaml: Figure 92's case against
    # Figure 73's at 225 rpm; IV.C (2): flexible blades "can contribute to higher response levels during
    # feathering"; IV.B.2.b, l. 3163: with the blades stopped "blade flutter and divergence are more of a problem than
    # with the D270A proprotor"): the hingeless deck against the D270A (studies/fig96_crew_station_hingeless.yaml,
    # both on the elastic fuselage, 4-s feathering; studies/fig94_95_hingeless_folding.yaml, p-k at 60 deg fold).
    dict(parameter="Proprotor blade stiffness and hub type", characteristic="stability, proprotor mode, 225 rpm",
         study="study_table9_hub_type_stability", low="hingeless", high="d270a", quantity="boundary_225",
         kind="kind_225", sense="higher", report=HUB_STABILITY, expected="small"),
    dict(parameter="Proprotor blade stiffness and hub type", characteristic="response, crew station, 4-s feathering, n = 1",
         study="study_fig96_crew_station_hingeless", low="hingeless_n1", high="d270a_n1", quantity="crew_acc_z",
         sense="lower", report=HUB_RESPONSE, expected="+"),
    dict(parameter="Proprotor blade stiffness and hub type",
         characteristic="response, crew station, 4-s feathering, n = 1.5", study="study_fig96_crew_station_hingeless",
         low="hingeless_n1.5", high="d270a_n1.5", quantity="crew_acc_z", sense="lower", report=HUB_RESPONSE,
         expected="+"),
    dict(parameter="Proprotor blade stiffness and hub type", characteristic="flutter, fold 60 deg (p-k)",
         study="study_fig94_95_hingeless_folding", low="hingeless", high="d270a", quantity="v_pk_60", sense="higher",
         report=HUB_FLUTTER, expected="+"),
    dict(parameter="Wing stiffness (torsion)", characteristic="flutter, fold 60 deg (p-k)",
         study="study_wing_torsion", low="gj=0.5x", high="gj=4x", quantity="pk_flutter_60", sense="higher",
         report="\"The flutter velocity was not sensitive\" to the wing torsional stiffness (IV.B.3, l. 3211)",
         expected="small"),
    dict(parameter="Feathering time", characteristic="response, 1 s -> 3 s",
         study="study_fig82_feathering_time", low="t2=1.2_end_time=2.2", high="t2=3.2_end_time=4.2",
         quantity="ca_acc_z", sense="lower",
         report="optimum feathering time 2.75 sqrt(D / 38.5) s = 3.1 s for the 50-ft D270A (IV.C (5), eq. 225)",
         expected="+"),
]


# The report's Table IX rows (its parameter and "characteristics affected", l. 3546-3551) for each parameter here;
# pylon incidence is IV.B.5's, not in Table IX.
TABLE_IX_ROWS = {
    "Disc loading": "Disc Loading: stability, response",
    "Proprotor blade stiffness and hub type": "Proprotor Blade Stiffness and Hub Type: stability, flapping, gust and "
                                              "maneuver limits, response",
    "Wing stiffness (torsion)": "Wing Stiffness and Planform: stability, response",
    "Wing stiffness (chord)": "Wing Stiffness and Planform: stability, response",
    "Wing stiffness (beam)": "Wing Stiffness and Planform: stability, response",
    "Wing thickness": "Wing Stiffness and Planform: stability, response",
    "Wing forward sweep": "Wing Stiffness and Planform; Wing-Proprotor Spacing: stability, response",
    "Wing-rotor spacing (mast length)": "Wing-Proprotor Spacing: stability, response, flapping",
    "Feathering time": "Feathering Rate: response",
}
# The columns of the report's form: a row's characteristic begins with one of these words.
COLUMNS = [("stability", ("stability",)), ("response", ("response",)),
           ("flutter/divergence", ("flutter", "divergence")), ("limits", ("limits",))]


def cell_entry(r, column):
    """One row in a column of the report's form: the characteristic's qualifier (all of it where the column names
    two characteristics), the change, the agreement."""
    ch = r["characteristic"]
    qualifier = ch.split(",", 1)[1].strip() if "," in ch and "/" not in column else ch
    if r["agrees"] == "not computed":
        return f"{qualifier}: not computed"
    change = r["relative_change"]
    text = f"{r['low']} -> {r['high']}" if "inf" in change else f"{float(change) * 100:+.0f} %"  # beyond a range
    return f"{qualifier}: {text}, agrees {r['agrees']}"


def in_table_ix_form(rows):
    """Rows per parameter (in the order of EVIDENCE) with the columns stability, response, flutter/divergence and
    limits, each cell the parameter's rows of that characteristic ("-": none computed)."""
    out = {}
    for r in rows:
        form = out.setdefault(r["parameter"], {
            "parameter": r["parameter"], "table_ix_row": TABLE_IX_ROWS.get(r["parameter"], "not in Table IX (IV.B.5)"),
            **{c: [] for c, _ in COLUMNS}})
        column = next(c for c, words in COLUMNS if r["characteristic"].split(",")[0].split()[0] in words)
        form[column].append(cell_entry(r, column))
    return [{k: ("; ".join(v) or "-") if isinstance(v, list) else v for k, v in f.items()} for f in out.values()]


def load_cases(folder):
    """case name -> (status, values) from folder/study.json."""
    with open(os.path.join(folder, "study.json")) as f:
        doc = json.load(f)
    return {c["case"]: (c.get("status", ""), c.get("values", {})) for c in doc["cases"]}


def value(cases, case, item):
    """(number or None, cell text): the quantity, or for a boundary beyond the range +-inf and its text."""
    values = cases[case][1]
    kind = values.get(item.get("kind", ""), "")
    if kind == "none":
        return float("inf"), "above range"
    if kind == "below_range":
        return float("-inf"), "below range"
    names = item["quantity"] if isinstance(item["quantity"], list) else [item["quantity"]]
    try:
        x = min(float(values[n]) for n in names)
    except (KeyError, TypeError, ValueError):
        return None, ""
    if math.isnan(x):
        return None, ""
    return x, f"{x:.6g}"


def assess(root, item):
    low, high, study, quantity = item["low"], item["high"], item["study"], item["quantity"]
    if isinstance(quantity, list):  # the smallest of them: name the set by its first and last
        quantity = f"min({quantity[0]} .. {quantity[-1]})"
    row = {"parameter": item["parameter"], "characteristic": item["characteristic"], "study": study,
           "cases": f"{low} -> {high}", "quantity": quantity, "low": "", "high": "", "relative_change": "",
           "favourable": "", "report": item["report"], "report_sense": item["expected"], "agrees": "not computed",
           "note": ""}
    folder = os.path.join(root, study)
    if not os.path.isfile(os.path.join(folder, "study.json")):
        row["note"] = f"{study}/study.json missing"
        return row
    cases = load_cases(folder)
    notes = []
    for name in (low, high):
        if name not in cases:
            row["note"] = f"no case {name} in {study}"
            return row
        if cases[name][0] != "ok":  # e.g. a stability point that did not trim: the boundary may still be there
            notes.append(f"case {name}: status {cases[name][0]}")
    row["note"] = "; ".join(notes)
    (a, row["low"]), (b, row["high"]) = value(cases, low, item), value(cases, high, item)
    if a is None or b is None:
        row["note"] = "; ".join(notes + [f"{quantity} not a number in both cases"])
        return row
    if a == b:  # also both beyond the same end of the range
        change = 0.0
    elif math.isinf(a) or math.isinf(b):
        change = math.copysign(math.inf, b - a)  # only the direction is known
    elif a == 0.0:
        row["note"] = f"{quantity} is 0 at {low}: no relative change"
        return row
    else:
        change = (b - a) / abs(a)
    row["relative_change"] = f"{change:+.3f}"
    gain = change if item["sense"] == "higher" else -change
    row["favourable"] = "small" if abs(change) < SMALL else ("yes" if gain > 0 else "no")
    if item["expected"] == "none":
        row["agrees"] = "no statement"
    elif item["expected"] == "small":
        row["agrees"] = "yes" if abs(change) < SMALL else "no"
    else:
        want = 1.0 if item["expected"] == "+" else -1.0
        row["agrees"] = "yes" if gain * want > 0 and abs(change) >= SMALL else "no"
    return row


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    rows = [assess(root, item) for item in EVIDENCE]
    fields = list(rows[0].keys())
    with open(os.path.join(root, "table_ix.csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    os.replace(os.path.join(root, "table_ix.csv.tmp"), os.path.join(root, "table_ix.csv"))
    lines = ["# Table IX, computed (AFFDL-TR-71-7 IV.C)", "",
             "| parameter | characteristic | cases | quantity | low | high | change | favourable | report | agrees |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        agrees = r["agrees"] + (f" ({r['note']})" if r["note"] else "")
        lines.append(f"| {r['parameter']} | {r['characteristic']} | {r['study']}: {r['cases']} | {r['quantity']} | "
                     f"{r['low']} | {r['high']} | {r['relative_change']} | {r['favourable']} | {r['report']} | "
                     f"{agrees} |")
    form = in_table_ix_form(rows)
    with open(os.path.join(root, "table_ix_form.csv.tmp"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(form[0].keys()))
        w.writeheader()
        w.writerows(form)
    os.replace(os.path.join(root, "table_ix_form.csv.tmp"), os.path.join(root, "table_ix_form.csv"))
    lines += ["", "## In the form of the report's Table IX", "",
              "Per design parameter, its influence on each characteristic: the rows above (the parameter low -> high, "
              "the relative change, whether it agrees with the report); \"-\": no study here computes it.", "",
              "| parameter | report's Table IX row: characteristics affected | stability | response | "
              "flutter/divergence | limits |", "|---|---|---|---|---|---|"]
    for f in form:
        lines.append(f"| {f['parameter']} | {f['table_ix_row']} | {f['stability']} | {f['response']} | "
                     f"{f['flutter/divergence']} | {f['limits']} |")
    lines += ["", "Not in the form's cells: the flapping that Table IX lists for hub type and spacing (no study "
              "collects it)."]
    with open(os.path.join(root, "table_ix.md.tmp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(os.path.join(root, "table_ix.md.tmp"), os.path.join(root, "table_ix.md"))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
