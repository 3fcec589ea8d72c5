#!/usr/bin/python3
"""Two granref binaries on the same checkpoint, alternated: the cost of a change.

    /usr/bin/python3 validation/bench/ab.py A_BINARY B_BINARY CHECKPOINT [--steps 20000] [--reps 9]

Runs `granref bench CHECKPOINT --steps N` with A and B in turn (the order
swapped every repetition, so that neither always runs on a warmer or a
quieter machine), reads each one's seconds per particle-step, and prints the
paired ratios B / A and their median. The checkpoint must be one both
binaries read (a version 1 checkpoint, from the older, is read by both).
"""
import argparse
import json
import statistics
import subprocess


def bench(binary, ckpt, steps):
    out = subprocess.run([binary, "bench", ckpt, "--steps", str(steps)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)["seconds_per_particle_step"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("checkpoint")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--reps", type=int, default=9)
    args = ap.parse_args()
    ratios = []
    for rep in range(args.reps):
        t = {}
        for who in (("a", "b") if rep % 2 == 0 else ("b", "a")):
            t[who] = bench(getattr(args, who), args.checkpoint, args.steps)
        ratios.append(t["b"] / t["a"])
        print(f"rep {rep}: A {1e6 * t['a']:.4f} us, B {1e6 * t['b']:.4f} us per particle-step, B / A {ratios[-1]:.3f}",
              flush=True)
    print(f"median B / A over {args.reps} pairs: {statistics.median(ratios):.3f} "
          f"(range {min(ratios):.3f}-{max(ratios):.3f})")


if __name__ == "__main__":
    main()
