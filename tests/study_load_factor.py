#!/usr/bin/env python3
"""The example study of report Table VIII's and Table VI's feathering load-factor rows and Figures 97 and 99
(examples/d270a/studies/table8_load_factor_feathering.yaml): the hingeless soft-inplane deck and the gimballed
D270A feathered in 4 s at 175 kt, the flight trimmed to load factor 1.5 (and 2 for the D270A) by the feather-stop
load-factor trim (the limits' maneuver trim). Asserts the trim and what the report's text says where the program
reproduces it; results in docs/VALIDATION.md (Studies, the hingeless soft-inplane proprotor).
Usage: study_load_factor.py FEATHERFOLD STUDY OUT_DIR"""
import csv
import json
import subprocess
import sys

cli, study, out = sys.argv[1:4]


def check(what, ok, why):
    print(("ok: " if ok else "FAILED: ") + what + f" ({why})")
    if not ok:
        sys.exit(1)


run = subprocess.run([cli, "study", study, "--out", out, "--jobs", "2"], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"study: exit {run.returncode}\n{run.stdout}\n{run.stderr}")
with open(f"{out}/study.json") as f:
    cases = {c["case"]: c for c in json.load(f)["cases"]}
assert len(cases) == 5 and all(c["status"] == "ok" for c in cases.values()), cases
v = {k: c["values"] for k, c in cases.items()}
for k, x in v.items():
    print(k, {q: round(y, 4) if isinstance(y, float) else y for q, y in x.items()})


def peak(case, kind):
    return max(v[case][f"tip_{kind}_{k}"] for k in (1, 2, 3))


# The trim (featherstop::load_factor_trim): n reached within 1 % of n - 1 (its secant step's tolerance), the lift
# increment (wing strips + rotor normal force, one side) (n - 1) W / 2 with W the design gross weight.
for case, n in (("hingeless_n1.5", 1.5), ("d270a_n1.5", 1.5), ("d270a_n2", 2.0)):
    t = v[case]
    check(f"{case}: achieved n {t['trim_n']:.4f}", abs(t["trim_n"] - n) <= 0.01 * (n - 1), "the trim's 1 % of n - 1")
    lift = 2 * (t["wing_lift_increment"] + t["rotor_lift_increment"])
    check(f"{case}: lift increment {lift:.1f} lbf = (n - 1) W = {(t['trim_n'] - 1) * t['weight']:.1f}",
          abs(lift - (t["trim_n"] - 1) * t["weight"]) <= 1e-9 * t["weight"], "definition of the achieved n")
    check(f"{case}: weight {t['weight']}", t["weight"] == 66000, "rotor.design_gross_weight, aircraft.yaml")
for k in ("hingeless_n1", "d270a_n1"):
    check(f"{k}: no trim", v[k]["trim_n"] is None, "load factor 1: the case as typed")

# Tables VI and VIII: the tip deflections grow with the load factor, in and out of plane (the report's smallest
# growth: the D270A's out-of-plane 2.4 -> 4.8 in from n = 1 to 2, x 2.0; the hingeless 9.8 -> 22.5 in from 1 to
# 1.5, x 2.3): each ratio above 1.5.
for kind in ("in", "out"):
    for lo, hi in (("hingeless_n1", "hingeless_n1.5"), ("d270a_n1", "d270a_n2")):
        r = peak(hi, kind) / peak(lo, kind)
        check(f"tip {kind}-of-plane: {hi} / {lo} = {peak(hi, kind):.1f} / {peak(lo, kind):.1f} in = {r:.2f}", r > 1.5,
              "Tables VI and VIII: x 2.0 to x 4.2")
# l. 3171: "The pylon vibration levels during blade feathering are similar to those with the gimballed proprotor,
# but are more sensitive to load factor ... caused by the larger blade tip deflections": from n = 1 to 1.5 the
# hingeless pylon acceleration grows more than the D270A's, and its tip deflections at n = 1.5 are the larger.
rh = v["hingeless_n1.5"]["ca_acc_z"] / v["hingeless_n1"]["ca_acc_z"]
rd = v["d270a_n1.5"]["ca_acc_z"] / v["d270a_n1"]["ca_acc_z"]
check(f"pylon vertical acceleration n 1.5 / 1: hingeless {rh:.2f}, D270A {rd:.2f}", rh > rd, "more sensitive, l. 3171")
for kind in ("in", "out"):
    check(f"n = 1.5 tip {kind}-of-plane: hingeless {peak('hingeless_n1.5', kind):.1f}, D270A {peak('d270a_n1.5', kind):.1f} in",
          peak("hingeless_n1.5", kind) > peak("d270a_n1.5", kind), "larger tip deflections, l. 3171")


# Figure 99 (l. 3179): "the very large deflections at low rpm": the hingeless n = 1.5 in-plane envelope (largest
# |tip in-plane deflection| over the blades, 25-rpm bins of the run's rotor speed) below 50 rpm against 175 rpm and
# above, more than 1.5 times.
def envelope(case, kind):
    with open(f"{out}/{case}/time_history.csv") as f:
        rows = list(csv.reader(f))
    col = {h.split(" [")[0]: i for i, h in enumerate(rows[0])}
    bins = {}
    for r in rows[1:]:
        b = int(max(float(r[col["rotor_speed_rpm"]]), 0.0) // 25) * 25
        x = max(abs(float(r[col[f"blade{k}_tip_{kind}_plane"]])) for k in (1, 2, 3))
        bins[b] = max(bins.get(b, 0.0), x)
    return bins


env = envelope("hingeless_n1.5", "in")
print("Figure 99, hingeless n = 1.5, in-plane envelope by 25-rpm bin [in]:", {k: round(x, 1) for k, x in sorted(env.items())})
low = max(x for b, x in env.items() if b < 50)
high = max(x for b, x in env.items() if b >= 175)
check(f"in-plane envelope below 50 rpm {low:.1f} in against 175 rpm and above {high:.1f} in", low > 1.5 * high,
      "very large deflections at low rpm, l. 3179")
print("out-of-plane envelope:", {k: round(x, 1) for k, x in sorted(envelope("hingeless_n1.5", "out_of").items())})
