"""The numba kernels against the memory floor, in separate processes (issue 29):

    python benchmarks/floor.py [--processes 5] [--points 1000000] [--repeats 9]

Each process times (roughdisks.report.numba_against_floor) evaluate(..., backend="numba")
of `paper` and `exact` at the report's law, with fresh outputs and with out= (nine arrays
the process made once), each right after np.copyto of nine float64 arrays (the floor),
round after round, and reports the median over the rounds of each case / its floor.  Whether fresh outputs come
with page faults depends on the allocator (glibc's mmap threshold, which adapts as a
process frees large blocks), so the fresh figure varies from process to process; out=
does not allocate.  Printed: one markdown row per process, the ratios to that
process's floor, then the worst over the processes; the exit status is 1 if out= of
either model exceeds 1.5x the floor in any process (the target of issue 29).
"""

import argparse
import json
import subprocess
import sys

CHILD = """
import json, sys
import numpy as np
from roughdisks.report import NUMBA_MODELS, numba_against_floor
n, repeats = int(sys.argv[1]), int(sys.argv[2])
rng = np.random.default_rng(0)
t = numba_against_floor(rng.uniform(0, 1, n), rng.uniform(0.05, 0.85, n), repeats)
print(json.dumps({"floor_ms": t["floor"] * 1e3, **{f"{m} {k}": t[m, k] for m in NUMBA_MODELS
                                                   for k in ("fresh", "out")}}))
"""
TARGET = 1.5


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--processes", type=int, default=5)
    ap.add_argument("--points", type=int, default=10**6)
    ap.add_argument("--repeats", type=int, default=9)
    a = ap.parse_args(argv)
    rows = []
    for _ in range(a.processes):
        done = subprocess.run([sys.executable, "-c", CHILD, str(a.points), str(a.repeats)], capture_output=True,
                              text=True, check=True)
        rows.append(json.loads(done.stdout.splitlines()[-1]))
    keys = [k for k in rows[0] if k != "floor_ms"]
    print(f"{a.points:.0e} points, {a.repeats} rounds per process; medians of case / its floor (np.copyto of nine "
          "arrays, timed right before it); floor: median time")
    print("| process | floor (ms) | " + " | ".join(keys) + " |")
    print("|---|---|" + "---|" * len(keys))
    for i, r in enumerate(rows, 1):
        print(f"| {i} | {r['floor_ms']:.2f} | " + " | ".join(f"{r[k]:.2f}" for k in keys) + " |")
    worst = {k: max(r[k] for r in rows) for k in keys}
    print("| worst | | " + " | ".join(f"{worst[k]:.2f}" for k in keys) + " |")
    return 0 if all(v <= TARGET for k, v in worst.items() if k.endswith(" out")) else 1


if __name__ == "__main__":
    sys.exit(main())
