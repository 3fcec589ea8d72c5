#!/usr/bin/python3
"""Speed-up of the cell-list engine's threaded force path (integrate.threads)
on one large system, measured as paired ratios in one run.

    /usr/bin/python3 validation/bench/threads.py CKPT [--steps 2000] [--reps 5] [--skin S]
        [--granref build/release/reference/granref]

CKPT: e.g. build/scaling/n8000/start.ckpt (validation/bench/scaling.py
prepares it). Alternates `granref bench --threads 1` and `--threads 2`;
prints each pair and the median of t(1 thread) / t(2 threads). The forces
are bitwise the same for any thread count (tests/unit/test_threads.cpp).
"""
import argparse
import json
import statistics
import subprocess


def bench(binary, ckpt, steps, threads, skin=None):
    cmd = [binary, "bench", ckpt, "--steps", str(steps), "--threads", str(threads)] + (["--skin", skin] if skin else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ckpt")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--skin", default=None, help="Verlet skin (default: the checkpoint's integrate.skin)")
    ap.add_argument("--granref", default="build/release/reference/granref")
    a = ap.parse_args()
    ratios = []
    for r in range(a.reps):
        one = bench(a.granref, a.ckpt, a.steps, 1, a.skin)
        two = bench(a.granref, a.ckpt, a.steps, 2, a.skin)
        ratios.append(one["seconds"] / two["seconds"])
        print(f"rep {r}: 1 thread {1e6 * one['seconds_per_particle_step']:.4f} us, 2 threads "
              f"{1e6 * two['seconds_per_particle_step']:.4f} us per particle-step; speed-up {ratios[-1]:.3f}")
    print(f"particles {one['particles']}, median speed-up with 2 threads: {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
