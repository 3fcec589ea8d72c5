#!/usr/bin/python3
"""O(N) check: granref's time per particle-step at N = 1000, 8000, 64000 grains.

    /usr/bin/python3 validation/bench/scaling.py [--granref build/release/reference/granref] [--reps 3]

The paper's scene and its lateral scalings (validation/cases/scaling-n*.toml:
same density and pressure). Each scene is prepared once (`granref
export-lammps ... --steps 0`, which writes start.ckpt), then `granref bench`
runs each size in turn, round-robin over the repetitions, for about 2 s of
wall time each. The reference engine (O(N^2)) is timed at N = 1000 and 8000
(a few steps); at 64000 it would need ~3 ms per particle-step and is left out.
Prints each run and the median per size; writes build/scaling/scaling.json.
"""
import argparse
import json
import os
import statistics
import subprocess
import time

SIZES = [(1000, ""), (8000, "validation/cases/scaling-n8000.toml"), (64000, "validation/cases/scaling-n64000.toml")]


def bench(binary, ckpt, steps, engine="cell_list"):
    out = subprocess.run([binary, "bench", ckpt, "--steps", str(steps), "--engine", engine],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granref", default="build/release/reference/granref")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--out", default="build/scaling")
    a = ap.parse_args()
    ckpts = {}
    for n, case in SIZES:
        d = os.path.join(a.out, "n%d" % n)
        ckpt = os.path.join(d, "start.ckpt")
        if not os.path.exists(ckpt):
            t0 = time.time()
            subprocess.run([a.granref, "export-lammps"] + ([case] if case else []) + ["-o", d, "--steps", "0"],
                           check=True, stdout=subprocess.DEVNULL)
            print("prepared N = %d in %.0f s" % (n, time.time() - t0), flush=True)
        ckpts[n] = ckpt
    per = {n: [] for n, _ in SIZES}
    for rep in range(a.reps):
        for n, _ in SIZES:
            particles = bench(a.granref, ckpts[n], 10)["particles"]
            steps = max(10, int(2.0 / (particles * 30e-9)))
            r = bench(a.granref, ckpts[n], steps)
            per[n].append(r["seconds_per_particle_step"])
            print("rep %d N = %d (%d particles, %d steps): %.4g ns per particle-step"
                  % (rep, n, r["particles"], steps, 1e9 * r["seconds_per_particle_step"]), flush=True)
    ref = {}
    for n, steps in ((1000, 200), (8000, 5)):
        ref[n] = bench(a.granref, ckpts[n], steps, "reference")["seconds_per_particle_step"]
        print("reference engine N = %d: %.4g us per particle-step" % (n, 1e6 * ref[n]), flush=True)
    med = {n: statistics.median(v) for n, v in per.items()}
    base = med[1000]
    for n, _ in SIZES:
        print("N = %d: median %.4g ns per particle-step, %.2f x N = 1000" % (n, 1e9 * med[n], med[n] / base))
    res = {"date": time.strftime("%Y-%m-%d %H:%M"), "cell_list": per, "median": med, "reference": ref}
    with open(os.path.join(a.out, "scaling.json"), "w") as f:
        json.dump(res, f, indent=2)


if __name__ == "__main__":
    main()
