#!/usr/bin/env python3
"""The report's Figure 77 from Python: flutter and divergence speed of the D270A folding proprotor versus
fold angle (DFAL17; examples/d270a/folding.yaml), and the same with the wing's torsional stiffness doubled.

    PYTHONPATH=build/python python3 examples/python/figure77_boundaries.py [--out DIR] [--quick]

Writes DIR/figure77.csv (the curves, speeds in kt) and, where matplotlib is installed (python3-matplotlib),
DIR/figure77.png. --quick runs two fold angles on a coarse sweep (the test of this script). The report's
curves are lost (docs/VALIDATION.md, Folding flutter): on the reconstructed deck the rising divergence
speed is reproduced, and the flutter near 890 kt at 60 deg fold comes out at 923 kt (with another partner mode).
"""

import argparse
import csv
import math
import os

import featherfold as ff

HERE = os.path.dirname(os.path.abspath(__file__))
KNOT = 0.514444 / 0.0254  # in/s per knot (the case is in in-lbf-s)


def boundaries(case):
    """Fold angle [deg] and the flutter (k, p-k) and divergence speeds [kt] of each (NaN: none found)."""
    t = case.run("flutter")["boundaries"]
    assert t.unit("velocity") == "in/s"
    curves = {}
    for fold, method, kind, v in zip(t["fold_angle"], t["method"], t["instability"], t["velocity"]):
        curves.setdefault(f"{kind} ({method})", {})[float(fold)] = v / KNOT
    return curves


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="out/python-figure77")
    p.add_argument("--quick", action="store_true", help="two fold angles, a coarse sweep")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)

    case = ff.load(os.path.join(HERE, "..", "d270a", "folding.yaml"))
    if args.quick:
        case["folding.fold_angles_deg"] = [0, 45]
        case["flutter.reduced_frequencies.count"] = 30
        case["flutter.modal_basis"] = 8
    base = boundaries(case)
    stiff_case = case.copy()
    stiff_case.scale("folding.wing.sections.gj", 2.0)  # the wing GJ doubled: every row of the column
    stiff = boundaries(stiff_case)

    rows = []
    for label, curves in (("baseline", base), ("wing GJ x2", stiff)):
        for name, points in curves.items():
            for fold, kt in sorted(points.items()):
                rows.append([label, name, fold, kt])
    with open(os.path.join(args.out, "figure77.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "boundary", "fold_angle [deg]", "velocity [kt]"])
        w.writerows(rows)
    for r in rows:
        print(f"{r[0]:11s} {r[1]:24s} fold {r[2]:5.1f} deg: " + ("none" if math.isnan(r[3]) else f"{r[3]:7.1f} kt"))

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"matplotlib not installed: the curves are in {args.out}/figure77.csv")
        return
    fig, ax = plt.subplots(figsize=(6, 4.5))
    colours = {name: f"C{i}" for i, name in enumerate(base)}  # one colour per boundary, dashed: GJ x2
    for label, curves, style in (("", base, "-"), (", wing GJ x2", stiff, "--")):
        for name, points in curves.items():
            folds = sorted(points)
            ax.plot(folds, [points[x] for x in folds], style, marker="o", color=colours.get(name), label=name + label)
    ax.set_xlabel("fold angle [deg]")
    ax.set_ylabel("speed [kt]")
    ax.set_title("D270A folding flutter and divergence (report Figure 77)")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "figure77.png"), dpi=150)
    print(f"written {args.out}/figure77.png")


if __name__ == "__main__":
    main()
