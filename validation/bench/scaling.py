#!/usr/bin/python3
"""O(N) check: granref's time per particle-step at N = 1000, 8000, 64000 grains.

    /usr/bin/python3 validation/bench/scaling.py [--granref build/release/reference/granref]
        [--reps 3] [--skins 0.05,0.2] [--steps 60000] [--rounds 30] [--out build/scaling]

Scenes: the paper's (N = 1000, 20 x 5) and validation/cases/scaling-n8000.toml
(80 x 10, same density, pressure and mass per plate grain), each prepared once
(`granref export-lammps ... --steps 0`, which writes start.ckpt); N = 64000
(160 x 40) is the N = 8000 state tiled 2 x 4 (`granref tile`; a tile of a
packing at rest is at rest; preparing it directly did not come to rest in an
hour here). Each repetition times the three in ONE `granref bench` call,
interleaved in `rounds` chunks, N = 1000 for `steps` steps and the others
for the same number of particle-steps, so that they share
the machine's speed (which drifts by ~40% within minutes here), once per skin
(results do not depend on the skin, tests/unit/test_threads.cpp). The
reference engine (O(N^2)) is timed at N = 1000 and 8000 for a few steps; at
64000 it would need ~25 s per step and is left out.
Prints every run, the ratios t(N) / t(1000) and their medians per skin;
writes OUT/scaling.json.
"""
import argparse
import json
import os
import statistics
import subprocess
import time

CASES = {1000: "", 8000: "validation/cases/scaling-n8000.toml"}


def bench(binary, ckpts, steps, rounds=1, engine="cell_list", skin=None):
    """granref bench's JSON of each checkpoint, timed interleaved in one call (the first runs `steps`)."""
    cmd = [binary, "bench", *ckpts, "--steps", str(steps), "--rounds", str(rounds), "--engine", engine] + (
        ["--skin", skin] if skin else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granref", default="build/release/reference/granref")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--skins", default="0.05,0.2")
    ap.add_argument("--steps", type=int, default=60000, help="steps of N = 1000 per repetition")
    ap.add_argument("--rounds", type=int, default=30)
    ap.add_argument("--out", default="build/scaling")
    a = ap.parse_args()
    ckpts = {}
    for n, case in CASES.items():
        d = os.path.join(a.out, "n%d" % n)
        ckpts[n] = os.path.join(d, "start.ckpt")
        if not os.path.exists(ckpts[n]):
            t0 = time.time()
            subprocess.run([a.granref, "export-lammps"] + ([case] if case else []) + ["-o", d, "--steps", "0"],
                           check=True, stdout=subprocess.DEVNULL)
            print("prepared N = %d in %.0f s" % (n, time.time() - t0), flush=True)
    ckpts[64000] = os.path.join(a.out, "n64000", "start.ckpt")
    if not os.path.exists(ckpts[64000]):
        os.makedirs(os.path.dirname(ckpts[64000]), exist_ok=True)
        subprocess.run([a.granref, "tile", ckpts[8000], "--nx", "2", "--ny", "4", "-o", ckpts[64000]],
                       check=True, stdout=subprocess.DEVNULL)
    sizes = sorted(ckpts)
    skins = [s for s in a.skins.split(",") if s]
    runs = []
    for rep in range(a.reps):
        for skin in skins:
            r = bench(a.granref, [ckpts[n] for n in sizes], a.steps, a.rounds, skin=skin)
            t = {n: x["seconds_per_particle_step"] for n, x in zip(sizes, r)}
            runs.append({"rep": rep, "skin": skin, "seconds_per_particle_step": t,
                         "candidates": {n: x["candidates"] for n, x in zip(sizes, r)},
                         "list_builds": {n: x["list_builds"] for n, x in zip(sizes, r)},
                         "ratio": {n: t[n] / t[1000] for n in sizes}})
            print("rep %d skin %s: %s ns per particle-step; ratios to N = 1000: %s" % (
                rep, skin, ", ".join("N = %d %.2f" % (n, 1e9 * t[n]) for n in sizes),
                ", ".join("%.3f" % (t[n] / t[1000]) for n in sizes[1:])), flush=True)
    medians = {skin: {n: statistics.median(r["ratio"][n] for r in runs if r["skin"] == skin) for n in sizes}
               for skin in skins}
    for skin in skins:
        print("skin %s: median t(N) / t(1000): %s" % (
            skin, ", ".join("N = %d %.3f" % (n, medians[skin][n]) for n in sizes[1:])))
    ref = {}
    for n, steps in ((1000, 200), (8000, 5)):
        ref[n] = bench(a.granref, [ckpts[n]], steps, engine="reference")[0]["seconds_per_particle_step"]
        print("reference engine N = %d: %.4g us per particle-step" % (n, 1e6 * ref[n]), flush=True)
    res = {"date": time.strftime("%Y-%m-%d %H:%M"), "runs": runs, "median_ratio": medians, "reference": ref}
    path = os.path.join(a.out, "scaling.json")
    with open(path + ".partial", "w") as f:
        json.dump(res, f, indent=2)
    os.replace(path + ".partial", path)
    print("wrote", path)


if __name__ == "__main__":
    main()
