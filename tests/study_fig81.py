#!/usr/bin/env python3
"""The example study of report Figure 81 (examples/d270a/studies/fig81_pylon_time_history.yaml): the time history of
the D270A's pylon conversion-axis vibration during feathering at 175 kt, flapping locked, feathered in 1 s and in 3 s
and run to 5 s after the stop. Asserts what the report's text says of it (IV.A.5, l. 3029-3035, l. 3500) where the
program reproduces it; results in docs/VALIDATION.md (Feather-stop analysis, Examples against the report).
Usage: study_fig81.py FEATHERFOLD STUDY STABILITY_CASE OUT_DIR"""
import csv
import json
import math
import os
import subprocess
import sys

cli, study, stability_case, out = sys.argv[1:5]


def check(what, ok, why):
    print(("ok: " if ok else "FAILED: ") + what + f" ({why})")
    if not ok:
        sys.exit(1)


run = subprocess.run([cli, "study", study, "--out", f"{out}/fig81", "--jobs", "2"], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"study: exit {run.returncode}\n{run.stdout}\n{run.stderr}")
with open(f"{out}/fig81/study.json") as f:
    cases = {c["case"]: c for c in json.load(f)["cases"]}
assert set(cases) == {"t1s", "t3s"} and all(c["status"] == "ok" for c in cases.values()), cases
for name, c in cases.items():
    print(name, {k: round(x, 5) if isinstance(x, float) else x for k, x in c["values"].items()})


def history(case):
    with open(f"{out}/fig81/{case}/time_history.csv") as f:
        rows = list(csv.reader(f))
    head = [h.split(" [")[0] for h in rows[0]]
    cols = {h: i for i, h in enumerate(head)}
    return {h: [float(r[cols[h]]) for r in rows[1:]] for h in ("time", "conversion_axis_z", "rotor_speed_rpm")}


def ring(h, t_from):
    """Frequency [Hz] and damping ratio of the conversion axis's vertical ringing after t_from: the mean crossing
    rate of z - mean(z), and the log decrement of the successive positive peaks."""
    t = [x for x in h["time"] if x >= t_from]
    z = h["conversion_axis_z"][len(h["time"]) - len(t):]
    m = sum(z) / len(z)
    d = [v - m for v in z]
    ups = [t[i] - d[i] * (t[i + 1] - t[i]) / (d[i + 1] - d[i]) for i in range(len(d) - 1) if d[i] < 0 <= d[i + 1]]
    freq = (len(ups) - 1) / (ups[-1] - ups[0])
    peaks = [max(d[i] for i in range(len(d)) if a <= t[i] < b) for a, b in zip(ups, ups[1:])]
    n = len(peaks) - 1
    delta = math.log(peaks[0] / peaks[-1]) / n
    return freq, delta / math.sqrt(4 * math.pi ** 2 + delta ** 2), len(ups) - 1


# The stopped rotor's wing beam mode by an independent method: the linearised stability analysis (eigenvalues of the
# same equations about the 0-rpm, 175-kt equilibrium, the feathered collective of zero aerodynamic torque at rest).
stab_study = f"{out}/stability_0rpm.yaml"
with open(stab_study, "w") as f:
    f.write(f"baseline: {stability_case}\ncommand: stability\noverrides:\n  stability.rotor_speed_rpm: [0]\n"
            f"  stability.airspeed_kt: [175, 200]\ncases:\n  - name: baseline\n")
run = subprocess.run([cli, "study", stab_study, "--out", f"{out}/stability_0rpm"], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"stability study: exit {run.returncode}\n{run.stdout}\n{run.stderr}")
with open(f"{out}/stability_0rpm/baseline/eigenvalues.csv") as f:
    rows = list(csv.DictReader(f))
beam = [r for r in rows if abs(float(r["airspeed [kt]"]) - 175) < 1e-6 and r["dominant"] == "q1 (wing 1st beam)"]
assert len(beam) == 1, beam
beam = {"frequency_hz": float(beam[0]["frequency [Hz]"]), "damping_ratio": float(beam[0]["damping_ratio [-]"])}
print("stability at 0 rpm, 175 kt: wing 1st beam", beam)

for name, t_stop in (("t1s", 1.2), ("t3s", 3.2)):
    h = history(name)
    # the rotor has stopped within 1 % of its 225 rpm by the end (the ring is the stopped rotor's)
    check(f"{name}: final rotor speed {h['rotor_speed_rpm'][-1]:.2f} rpm", abs(h["rotor_speed_rpm"][-1]) < 2.25, "stopped")
    f_ring, zeta_ring, cycles = ring(h, t_stop + 1.0)
    print(f"{name}: ring after {t_stop + 1.0} s: {f_ring:.4f} Hz over {cycles} cycles, damping ratio {zeta_ring:.4f}")
    # l. 3500: the largest response "at a frequency of approximately two cycles per second, the wing beam bending
    # natural frequency". The ring's frequency equals the linearised stopped rotor's wing beam mode within 3 %: the
    # linearisation holds blade 1 at azimuth 0, the runs stop at 61 deg (t1s) and 20 deg (t3s) modulo 120 (the
    # feathered blades' coupling with the wing depends on where they stop; measured +2.1 % and -2.0 %), and the
    # crossing rate is taken over 3-5 cycles of a decaying ring; the report's "approximately two" within 15 %.
    check(f"{name}: ring {f_ring:.4f} Hz against the stability analysis's wing 1st beam {beam['frequency_hz']:.4f} Hz",
          abs(f_ring / beam["frequency_hz"] - 1) < 0.03, "independent method: the eigenvalue at 0 rpm, 175 kt")
    check(f"{name}: ring {f_ring:.3f} Hz", abs(f_ring / 2.0 - 1) < 0.15, "approximately two cycles per second, l. 3500")

# l. 3035, "the peak wing tip deflection (referenced to the shaft centerline) is +-1.6 inches": the 1-s feathering's
# excursion is asserted by the d270a example (examples/d270a/check.cmake); printed here beside the 3-s one. The 3-s
# feathering (the report's recommended 3-5 s, l. 3033) vibrates the pylon less than the 1-s one.
v1, v3 = cases["t1s"]["values"], cases["t3s"]["values"]
print(f"wing-tip excursion from the trim: t1s {v1['tip_z_change']:.3f} in, t3s {v3['tip_z_change']:.3f} in (report +-1.6)")
check(f"t3s: pylon vertical acceleration {v3['ca_acc_z']:.1f} against t1s {v1['ca_acc_z']:.1f} in/s^2",
      v3["ca_acc_z"] < v1["ca_acc_z"], "3 to 5 s desirable, l. 3033")
