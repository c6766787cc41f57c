# No memory growth over 1000 repeated small runs (each: an override set from Python, the case read, blade
# modes computed, three files written and the tables brought back as arrays).
import gc
import os

import featherfold as ff
from small_blade import small_blade_case

RUNS = 1000
# Allowed growth of the resident set over the 1000 runs after a warm-up: 2 MiB. One run's result (its tables
# as Python lists and arrays, its summary) is about 10 KiB, so keeping one per run grows the resident set by
# about 10 MiB (measured below as the control); allocator noise after the warm-up is under 0.5 MiB here.
THRESHOLD = 2 * 1024 * 1024


def rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def runs(case, n, keep=None):
    for i in range(n):
        case["blade_modes.rotor_speed_rpm"] = [float(i % 5)]
        r = ff.run(case, "modes blade", jobs=1)
        assert r.ok and len(r["frequencies"]) == 2
        if keep is not None:
            keep.append(r)


def test_no_memory_growth_over_1000_runs(tmp_path):
    case = small_blade_case(tmp_path / "case.yaml", segments=10)
    runs(case, 50)  # warm-up: allocator pools, the module's import-time caches
    gc.collect()
    before = rss()
    runs(case, RUNS)
    gc.collect()
    growth = rss() - before
    print(f"resident set growth over {RUNS} runs: {growth / 1024:.0f} KiB (threshold {THRESHOLD / 1024:.0f} KiB)")
    assert growth < THRESHOLD
    # Control: the measure sees a leak of one result per run (so the check above can fail).
    kept = []
    before = rss()
    runs(case, 100, kept)
    leak = rss() - before
    print(f"keeping 100 results: {leak / 1024:.0f} KiB")
    assert leak * RUNS / 100 > 2 * THRESHOLD
