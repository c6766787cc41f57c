#!/usr/bin/env python3
"""Checks scripts/table_ix.py on made-up study outputs: a favourable change, an unfavourable one, a change within
the "small" threshold, a failed case, a zero quantity (no boundary) and a missing study each give the row the
script's rules say, and the rows land in their parameter's row and characteristic's column of the report's form (docs/VALIDATION.md, Section IV in one command).
Usage: table_ix_check.py SCRIPT WORK_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

script, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)


def study(name, cases):
    os.makedirs(os.path.join(work, name))
    doc = {"cases": [{"case": c, "status": s, "values": v} for c, (s, v) in cases.items()]}
    with open(os.path.join(work, name, "study.json"), "w") as f:
        json.dump(doc, f)


# Stability boundary up 20 % from DL 12 to DL 20 (favourable, as the report says); locked: a failed case.
study("study_fig88_disc_loading_free", {"dl12_free": ("ok", {"boundary_2": 300.0, "kind_2": "flutter"}),
                                        "dl20_free": ("ok", {"boundary_2": 360.0, "kind_2": "divergence"})})
study("study_fig88_disc_loading_locked", {"dl12_locked": ("ok", {"boundary_100": 300.0, "kind_100": "flutter"}),
                                          "dl20_locked": ("not_converged", {})})
# Vibration up 50 % at 5 s (unfavourable: the report says higher disc loading lowers it), down 5 % at 1 s (small).
study("study_fig89_disc_loading_feathering", {"dl12_5s": ("ok", {"ca_acc_z": 10.0}), "dl20_5s": ("ok", {"ca_acc_z": 15.0}),
                                              "dl12_1s": ("ok", {"ca_acc_z": 10.0}), "dl20_1s": ("ok", {"ca_acc_z": 9.5})})
# No divergence found at the low stiffness (0: no relative change).
study("study_wing_torsion", {"gj=0.5x": ("ok", {"divergence_0": 0.0}), "gj=4x": ("ok", {"divergence_0": 9.0e3})})


def table(folder):
    """(study, cases, characteristic) -> row of table_ix.csv."""
    subprocess.run([sys.executable, script, folder], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "table_ix.csv"), newline="") as f:
        return {(r["study"], r["cases"], r["characteristic"]): r for r in csv.DictReader(f)}


def find(rows, study_name, cases, characteristic=None):
    """The one row of the study and cases (and the characteristic, where a study gives more than one)."""
    found = [r for (s, c, ch), r in rows.items()
             if s == study_name and c == cases and characteristic in (None, ch)]
    assert len(found) == 1, (study_name, cases, characteristic, found)
    return found[0]


# Hub type's crew-station response at n = 1: up 80 % from the hingeless rotor to the D270A (unfavourable; the
# report: stiffer blades lower the response, "+").
study("study_fig96_crew_station_hingeless", {"hingeless_n1": ("ok", {"crew_acc_z": 60.0}),
                                             "d270a_n1": ("ok", {"crew_acc_z": 108.0})})
rows = table(work)


def expect(study_name, cases, agrees, favourable, change=None, note=None, characteristic=None):
    r = find(rows, study_name, cases, characteristic)
    assert r["agrees"] == agrees, (study_name, cases, r)
    assert r["favourable"] == favourable, (study_name, cases, r)
    if change is not None:
        assert abs(float(r["relative_change"]) - change) < 1e-12, r
    if note is not None:
        assert note in r["note"], r


expect("study_fig88_disc_loading_free", "dl12_free -> dl20_free", "yes", "yes", 0.2)
expect("study_fig88_disc_loading_locked", "dl12_locked -> dl20_locked", "not computed", "", note="not a number")
expect("study_fig89_disc_loading_feathering", "dl12_5s -> dl20_5s", "no", "no", 0.5)
expect("study_fig89_disc_loading_feathering", "dl12_1s -> dl20_1s", "no", "small", -0.05)  # under SMALL = 10 %
expect("study_wing_torsion", "gj=0.5x -> gj=4x", "not computed", "", note="is 0", characteristic="divergence, fold 0")
expect("study_wing_torsion", "gj=0.5x -> gj=4x", "not computed", "", note="not a number",
       characteristic="flutter, fold 60 deg (p-k)")
expect("study_fig96_crew_station_hingeless", "hingeless_n1 -> d270a_n1", "no", "no", 0.8)
# The same rows in the form of the report's Table IX: one row per parameter, a column per characteristic.
with open(os.path.join(work, "table_ix_form.csv"), newline="") as f:
    form = {r["parameter"]: r for r in csv.DictReader(f)}
dl = form["Disc loading"]
assert dl["table_ix_row"] == "Disc Loading: stability, response", dl
assert dl["stability"].startswith("gimbal free, mid rpm: +20 %, agrees yes; flapping locked, 100 rpm: not computed"), dl
assert "1-s feathering: -5 %, agrees no" in dl["response"] and dl["flutter/divergence"] == "-", dl
assert dl["limits"].count("not computed") == 4, dl  # gust and maneuver, folding and feathering: no study here
gj = form["Wing stiffness (torsion)"]
assert gj["flutter/divergence"] == "divergence, fold 0: not computed; flutter, fold 60 deg (p-k): not computed", gj
hub = form["Proprotor blade stiffness and hub type"]
assert hub["response"].startswith("crew station, 4-s feathering, n = 1: +80 %, agrees no"), hub
assert form["Pylon incidence (0 -> +5 deg)"]["table_ix_row"] == "not in Table IX (IV.B.5)"
# The limits rows: the smallest of the listed quantities (a limit over fold angles and blades); hub type hingeless
# -> D270A lower (the report: higher limits with the hingeless, "-"), disc loading small (l. 3107).
lim = os.path.join(work, "limits")
g = {f"limit_gust_f{f}_b{b}": 900.0 for f in (0, 30, 60, 90) for b in (1, 2, 3)}
n = {f"limit_n_f{f}_b{b}": 3.0 for f in (0, 30, 60, 90) for b in (1, 2, 3)}
low_g = dict(g, limit_gust_f60_b2=500.0)  # the governing one: 500 -> 400 is -20 %
high_g = dict(g, limit_gust_f30_b3=400.0)
study("limits/study_table9_limits_folding", {"hingeless": ("ok", {**low_g, **n}), "d270a": ("ok", {**high_g, **n}),
                                            "dl12": ("ok", {**g, **n}), "dl20": ("ok", {**high_g, **n})})
subprocess.run([sys.executable, script, lim], check=True, stdout=subprocess.DEVNULL)
with open(os.path.join(lim, "table_ix.csv"), newline="") as f:
    lr = {(r["cases"], r["characteristic"]): r for r in csv.DictReader(f) if r["study"] == "study_table9_limits_folding"}
r = lr[("hingeless -> d270a", "limits, gust while folding")]
assert (r["low"], r["high"], r["relative_change"], r["favourable"], r["agrees"]) == ("500", "400", "-0.200", "no", "yes"), r
r = lr[("hingeless -> d270a", "limits, maneuver while folding")]
assert (r["relative_change"], r["favourable"], r["agrees"]) == ("+0.000", "small", "no"), r
r = lr[("dl12 -> dl20", "limits, gust while folding")]
assert (r["relative_change"], r["favourable"], r["agrees"]) == ("-0.556", "no", "no"), r  # the report: small
r = lr[("dl12 -> dl20", "limits, maneuver while folding")]
assert (r["relative_change"], r["favourable"], r["agrees"]) == ("+0.000", "small", "yes"), r
r = lr[("gj0.5 -> gj2", "limits, gust while folding")]
assert r["agrees"] == "not computed" and "no case gj0.5" in r["note"], r
# The feathering limits rows: the smallest over the rotor speeds; hub type's gust row has no report statement
# ("none": computed, "no statement"), its maneuver row "small" (l. 3179).
fg = {f"limit_gust_{p}": 800.0 for p in (20, 40, 60, 80)}
fn = {f"limit_n_{p}": 1.2 for p in (20, 40, 60, 80)}
study("limits/study_table9_limits_feathering", {"hingeless": ("ok", {**fg, **fn, "limit_gust_20": 1000.0}),
                                               "d270a": ("ok", {**fg, **fn, "limit_gust_60": 600.0, "limit_n_80": 1.05})})
subprocess.run([sys.executable, script, lim], check=True, stdout=subprocess.DEVNULL)
with open(os.path.join(lim, "table_ix.csv"), newline="") as f:
    fr = {(r["cases"], r["characteristic"]): r for r in csv.DictReader(f) if r["study"] == "study_table9_limits_feathering"}
r = fr[("hingeless -> d270a", "limits, gust while feathering")]
assert (r["low"], r["high"], r["relative_change"], r["favourable"], r["agrees"]) == ("800", "600", "-0.250", "no",
                                                                                    "no statement"), r
r = fr[("hingeless -> d270a", "limits, maneuver while feathering")]
assert (r["relative_change"], r["favourable"], r["agrees"]) == ("-0.125", "no", "no"), r
assert os.path.isfile(os.path.join(work, "table_ix.md"))
# A case that is not ok but has its boundary (a point that did not trim elsewhere): compared, its status noted.
partial = os.path.join(work, "partial")
study("partial/study_fig88_disc_loading_locked", {"dl12_locked": ("ok", {"boundary_100": 300.0, "kind_100": "flutter"}),
                                                 "dl20_locked": ("not_converged", {"boundary_100": 330.0, "kind_100": "flutter"})})
r = find(table(partial), "study_fig88_disc_loading_locked", "dl12_locked -> dl20_locked")
assert (r["relative_change"], r["agrees"]) == ("+0.100", "yes") and "not_converged" in r["note"], r
# A boundary above the range at the low disc loading (kind `none`, boundary 0): the decrease is unfavourable.
beyond = os.path.join(work, "beyond")
study("beyond/study_fig88_disc_loading_free", {"dl12_free": ("ok", {"boundary_2": 0.0, "kind_2": "none"}),
                                               "dl20_free": ("ok", {"boundary_2": 556.0, "kind_2": "flutter"})})
r = find(table(beyond), "study_fig88_disc_loading_free", "dl12_free -> dl20_free")
assert (r["low"], r["relative_change"], r["favourable"], r["agrees"]) == ("above range", "-inf", "no", "no"), r
with open(os.path.join(beyond, "table_ix_form.csv"), newline="") as f:  # the form names both ends, not a change
    cell = next(r for r in csv.DictReader(f) if r["parameter"] == "Disc loading")["stability"]
assert cell.startswith("gimbal free, mid rpm: above range -> 556, agrees no"), cell
# A folder without the studies: every row "not computed", naming the missing study.json.
empty = os.path.join(work, "empty")
os.makedirs(empty)
for r in table(empty).values():
    assert r["agrees"] == "not computed" and "study.json missing" in r["note"], r
print("table_ix: every rule gave the expected row")
