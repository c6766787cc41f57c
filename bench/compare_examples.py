#!/usr/bin/env python3
"""Runs every example analysis (what scripts/run_example.sh runs on the semispan model, and the D270A cases) with two
featherfold binaries in one run and prints CPU and wall time per command, the totals and the ratios.

Usage: bench/compare_examples.py --before OLD_BINARY --after NEW_BINARY [--jobs 1 2] [--skip-featherstop]
The `after` binary runs once per --jobs value; the `before` binary runs without --jobs (it may predate it)."""
import argparse
import os
import resource
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def cases(skip_featherstop):
    out = []
    for model in ("semispan", "d270a"):
        ex = os.path.join(HERE, "examples", model)
        out += [(model, ["modes", "blade"], "blade.yaml"), (model, ["fan"], "blade.yaml"),
                (model, ["modes", "airframe"], "airframe.yaml"), (model, ["flutter"], "folding.yaml"),
                (model, ["gust"], "gust.yaml")]
        if not skip_featherstop:
            for f in sorted(os.listdir(ex)):
                if f.startswith("featherstop_") and f.endswith(".yaml"):
                    out.append((model, ["featherstop"], f))
    return out


def run(binary, words, case, out, jobs):
    # featherstop runs one case (no --jobs): its -jN rows repeat the one-thread run
    takes_jobs = words[0] != "featherstop"
    args = [binary] + words + [case, "--out", out] + (["--jobs", str(jobs)] if jobs and takes_jobs else [])
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    w0 = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - w0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), wall


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--before", required=True)
    p.add_argument("--after", required=True)
    p.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    p.add_argument("--skip-featherstop", action="store_true")
    a = p.parse_args()
    runs = [("before", a.before, None)] + [(f"after -j{j}", a.after, j) for j in a.jobs]
    totals = {name: [0.0, 0.0] for name, _, _ in runs}
    print(f"{'case':<44}" + "".join(f"{name + ' cpu/wall s':>26}" for name, _, _ in runs))
    with tempfile.TemporaryDirectory() as tmp:
        for model, words, f in cases(a.skip_featherstop):
            case = os.path.join(HERE, "examples", model, f)
            line = f"{model + ' ' + ' '.join(words) + ' ' + f:<44}"
            for name, binary, jobs in runs:
                cpu, wall = run(binary, words, case, os.path.join(tmp, name.replace(' ', '_'), model, f, *words), jobs)
                totals[name][0] += cpu
                totals[name][1] += wall
                line += f"{cpu:>17.2f} /{wall:>7.2f}"
            print(line, flush=True)
    print(f"{'total':<44}" + "".join(f"{totals[n][0]:>17.2f} /{totals[n][1]:>7.2f}" for n, _, _ in runs))
    b = totals["before"]
    for name, _, _ in runs[1:]:
        t = totals[name]
        print(f"{name}: CPU {b[0] / t[0]:.2f}x less than before, wall {b[1] / t[1]:.2f}x faster")
    if len(a.jobs) > 1:
        t1, t2 = totals[f"after -j{a.jobs[0]}"], totals[f"after -j{a.jobs[-1]}"]
        print(f"wall-time speed-up from -j{a.jobs[0]} to -j{a.jobs[-1]}: {t1[1] / t2[1]:.2f}x")


if __name__ == "__main__":
    main()
